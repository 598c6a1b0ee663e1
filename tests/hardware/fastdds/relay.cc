#include "relay.h"

#include <cstdio>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <hardware/topics.h>

#include "loopback_participant.h"
#include "ros2_types.h"

namespace gf::fastdds_peer {

namespace dds = eprosima::fastdds::dds;

namespace {

template <typename Qos>
void Apply(RosQos preset, Qos& qos) {
  switch (preset) {
    case RosQos::kDefault:
      qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 10;
      break;
    case RosQos::kSensorData:
      qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 5;
      break;
    case RosQos::kLatched:
      qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      break;
  }
  qos.data_sharing().off();
}

// "/ns/topic" as ROS 2 names it on DDS.
std::string Dds(const std::string& ns, const std::string& topic) {
  return "rt/" + ns + "/" + topic;
}

}  // namespace

struct Relay::Route {
  virtual ~Route() = default;
};

namespace {

// Takes every sample `reader` receives and writes it to `writer`, on Fast DDS's receive thread.
// Says on stderr when the other side's writers and readers come and go, and which QoS refused.
template <typename T>
struct Forward : Relay::Route, dds::DataReaderListener, dds::DataWriterListener {
  dds::DataWriter* writer = nullptr;
  std::atomic<uint64_t>* count = nullptr;
  std::string from, to;

  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    std::fprintf(stderr, "ros2-fastdds-relay: %s: %d writer(s)\n", from.c_str(), s.current_count);
  }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    std::fprintf(stderr, "ros2-fastdds-relay: %s: %d reader(s)\n", to.c_str(), s.current_count);
  }
  void on_requested_incompatible_qos(dds::DataReader*,
                                     const dds::RequestedIncompatibleQosStatus& s) override {
    std::fprintf(stderr, "ros2-fastdds-relay: %s: a writer's QoS is incompatible (policy %u)\n",
                 from.c_str(), static_cast<unsigned>(s.last_policy_id));
  }
  void on_offered_incompatible_qos(dds::DataWriter*,
                                   const dds::OfferedIncompatibleQosStatus& s) override {
    std::fprintf(stderr, "ros2-fastdds-relay: %s: a reader's QoS is incompatible (policy %u)\n",
                 to.c_str(), static_cast<unsigned>(s.last_policy_id));
  }

  void on_data_available(dds::DataReader* reader) override {
    T sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (writer->write(&sample)) ++*count;
    }
  }
};

}  // namespace

Relay::Relay(RelayOptions options) : options_(std::move(options)) {}

Relay::~Relay() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

std::unique_ptr<Relay> Relay::Create(const RelayOptions& options, std::string* error) {
  for (const std::string* ns : {&options.front, &options.back}) {
    if (std::string problem = hardware::CheckNamespace(*ns); !problem.empty()) {
      *error = problem;
      return nullptr;
    }
  }
  if (options.front == options.back) {
    *error = "the front and back namespaces must differ";
    return nullptr;
  }
  std::unique_ptr<Relay> relay(new Relay(options));
  relay->participant_ =
      CreateLoopbackParticipant(options.domain, "guidefleet_fastdds_relay", relay.get(), error);
  if (relay->participant_ == nullptr) return nullptr;
  for (dds::TypeSupport type :
       {dds::TypeSupport(new RosType<Twist>()), dds::TypeSupport(new RosType<PoseStamped>()),
        dds::TypeSupport(new RosType<Bool>()), dds::TypeSupport(new RosType<String>())}) {
    if (type.register_type(relay->participant_) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      *error = std::string("Fast DDS refused the type ") + type.get_type_name();
      return nullptr;
    }
  }
  relay->publisher_ = relay->participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  relay->subscriber_ = relay->participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (relay->publisher_ == nullptr || relay->subscriber_ == nullptr) {
    *error = "Fast DDS could not create a publisher and a subscriber";
    return nullptr;
  }
  const std::string& f = options.front;
  const std::string& b = options.back;
  Relay& r = *relay;
  if (!r.AddRoute<Twist>(Dds(f, "cmd_vel"), Dds(b, "cmd_vel"), RosQos::kDefault, RosQos::kDefault,
                         &r.cmd_vel_, error) ||
      !r.AddRoute<String>(Dds(f, "setup"), Dds(b, "setup"), RosQos::kDefault, RosQos::kDefault,
                          &r.setup_, error) ||
      !r.AddRoute<Bool>(Dds(f, "estop"), Dds(b, "estop"), RosQos::kDefault, RosQos::kLatched,
                        &r.estop_, error) ||
      !r.AddRoute<Bool>(Dds(f, "estop"), Dds(b, "estop"), RosQos::kLatched, RosQos::kLatched,
                        &r.estop_, error))
    return nullptr;
  return relay;
}

dds::Topic* Relay::TopicFor(const std::string& name, const char* type) {
  if (dds::TopicDescription* existing = participant_->lookup_topicdescription(name))
    return dynamic_cast<dds::Topic*>(existing);
  return participant_->create_topic(name, type, dds::TOPIC_QOS_DEFAULT);
}

template <typename T>
bool Relay::AddRoute(const std::string& from, const std::string& to, RosQos read_qos,
                     RosQos write_qos, std::atomic<uint64_t>* count, std::string* error) {
  dds::Topic* source = TopicFor(from, RosTypeName<T>());
  dds::Topic* target = TopicFor(to, RosTypeName<T>());
  if (source == nullptr || target == nullptr) {
    *error = "Fast DDS could not create the topics " + from + " and " + to;
    return false;
  }
  dds::DataWriterQos wqos = dds::DATAWRITER_QOS_DEFAULT;
  Apply(write_qos, wqos);
  dds::DataReaderQos rqos = dds::DATAREADER_QOS_DEFAULT;
  Apply(read_qos, rqos);
  auto route = std::make_unique<Forward<T>>();
  route->count = count;
  route->from = from;
  route->to = to;
  route->writer = publisher_->create_datawriter(target, wqos, route.get());
  dds::DataReader* reader = route->writer == nullptr
                                ? nullptr
                                : subscriber_->create_datareader(source, rqos, route.get());
  if (reader == nullptr) {
    *error = "Fast DDS could not create the relay " + from + " -> " + to;
    return false;
  }
  routes_.push_back(std::move(route));
  return true;
}

void Relay::on_publisher_discovery(dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  if (info.status != eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
  const std::string topic = info.info.topicName().to_string();
  const std::string prefix = Dds(options_.back, "mocap/");
  const std::string suffix = "/pose";
  if (topic.size() <= prefix.size() + suffix.size() || topic.rfind(prefix, 0) != 0 ||
      topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) != 0 ||
      info.info.typeName().to_string() != RosTypeName<PoseStamped>())
    return;
  const std::lock_guard<std::mutex> lock(mutex_);
  discovered_.insert(topic);
}

void Relay::Poll() {
  std::set<std::string> fresh;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    fresh.swap(discovered_);
  }
  const std::string prefix = Dds(options_.back, "mocap/");
  for (const std::string& topic : fresh) {
    const std::string body =
        topic.substr(prefix.size(), topic.size() - prefix.size() - std::string("/pose").size());
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!relayed_.insert(body).second) continue;
    }
    std::string error;
    if (!AddRoute<PoseStamped>(topic, Dds(options_.front, "mocap/" + body + "/pose"),
                               RosQos::kSensorData, RosQos::kSensorData, &mocap_, &error))
      std::fprintf(stderr, "ros2-fastdds-relay: %s\n", error.c_str());
  }
}

RelayCounts Relay::counts() const {
  RelayCounts c;
  c.cmd_vel = cmd_vel_;
  c.setup = setup_;
  c.estop = estop_;
  c.mocap = mocap_;
  const std::lock_guard<std::mutex> lock(mutex_);
  c.bodies.assign(relayed_.begin(), relayed_.end());
  return c;
}

int Relay::participant_index() const {
  return participant_->get_qos().wire_protocol().participant_id;
}

}  // namespace gf::fastdds_peer
