// A Fast DDS participant held to loopback the way guidefleet's own Cyclone DDS participants are
// (idl/domain.cc, docs/wire.md): UDPv4 on 127.0.0.1 only, no multicast, no shared memory, and
// discovery by unicast to the ports Cyclone's participants take on this machine.
//
// The RTPS port rules (PB 7400, DG 250, PG 2) put participant index i of domain d at UDP
// 7400 + 250 d + 10 + 2 i (discovery) and + 11 + 2 i (user data). Cyclone picks the first free
// index from 0 and sends discovery to indices 0..120 of its peer 127.0.0.1; this participant takes
// the first free index from 100 (so that it stays inside Cyclone's range and out of the way of
// the low indices guidefleet's processes take) and sends its discovery to indices 0..120.
#pragma once

#include <cstdint>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace gf::fastdds_peer {

inline constexpr int kFirstIndex = 100;
inline constexpr int kLastIndex = 120;  // Cyclone's MaxAutoParticipantIndex in idl/domain.cc

// The participant, or nullptr with `error` set. `listener` (may be null) hears discoveries.
eprosima::fastdds::dds::DomainParticipant* CreateLoopbackParticipant(
    uint32_t domain, const std::string& name,
    eprosima::fastdds::dds::DomainParticipantListener* listener, std::string* error);

}  // namespace gf::fastdds_peer
