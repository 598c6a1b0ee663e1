#include "loopback_participant.h"

#include <memory>

#include <arpa/inet.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace gf::fastdds_peer {
namespace {

using eprosima::fastdds::dds::DomainParticipant;
using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastdds::dds::DomainParticipantQos;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

uint32_t DiscoveryPort(uint32_t domain, int index) {
  return 7400 + 250 * domain + 10 + 2 * static_cast<uint32_t>(index);
}
uint32_t UserPort(uint32_t domain, int index) { return DiscoveryPort(domain, index) + 1; }

Locator_t Loopback(uint32_t port) {
  Locator_t locator;
  IPLocator::setIPv4(locator, 127, 0, 0, 1);
  locator.port = port;
  return locator;
}

// Whether UDP `port` on 127.0.0.1 can be bound now.
bool PortFree(uint32_t port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  close(fd);
  return free;
}

}  // namespace

DomainParticipant* CreateLoopbackParticipant(
    uint32_t domain, const std::string& name,
    eprosima::fastdds::dds::DomainParticipantListener* listener, std::string* error) {
  int index = kFirstIndex;
  while (index <= kLastIndex &&
         !(PortFree(DiscoveryPort(domain, index)) && PortFree(UserPort(domain, index))))
    ++index;
  if (index > kLastIndex) {
    *error = "no free participant index " + std::to_string(kFirstIndex) + ".." +
             std::to_string(kLastIndex) + " on domain " + std::to_string(domain);
    return nullptr;
  }

  DomainParticipantQos qos;
  qos.name(name);
  qos.transport().use_builtin_transports = false;  // no shared memory, no default UDP
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);

  auto& wire = qos.wire_protocol();
  wire.participant_id = index;
  wire.builtin.avoid_builtin_multicast = true;
  wire.builtin.metatrafficMulticastLocatorList.clear();
  wire.builtin.metatrafficUnicastLocatorList.push_back(Loopback(DiscoveryPort(domain, index)));
  wire.default_multicast_locator_list.clear();
  wire.default_unicast_locator_list.push_back(Loopback(UserPort(domain, index)));
  for (int peer = 0; peer <= kLastIndex; ++peer) {
    if (peer != index)
      wire.builtin.initialPeersList.push_back(Loopback(DiscoveryPort(domain, peer)));
  }

  // No status through the participant's listener: with data_on_readers in its mask, Fast DDS
  // would call the participant's (empty) on_data_on_readers instead of each reader's
  // on_data_available. Discovery callbacks are called whatever the mask.
  const auto mask = eprosima::fastdds::dds::StatusMask::none();
  DomainParticipant* participant = DomainParticipantFactory::get_instance()->create_participant(
      static_cast<eprosima::fastdds::dds::DomainId_t>(domain), qos, listener, mask);
  if (participant == nullptr) {
    *error = "Fast DDS could not create a participant on domain " + std::to_string(domain) +
             " (index " + std::to_string(index) + ")";
  }
  return participant;
}

}  // namespace gf::fastdds_peer
