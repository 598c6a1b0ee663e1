// Relay: a ROS 2 robot as seen through eProsima Fast DDS. It stands between a guidefleet worker
// (`--backend ros2 --namespace FRONT`, Cyclone DDS) and a robot behind ROS 2 topics under BACK
// (here `guidefleet twin --namespace BACK`, Cyclone DDS too): everything the worker sends its
// robot and everything the robot's motion capture reports crosses a Fast DDS participant, read
// and written with ROS 2's type names, topic names and QoS. To the worker it is the robot's
// driver and motion-capture node; to the robot it is the worker.
//
//   /FRONT/cmd_vel, /FRONT/setup   -> /BACK/...   (reliable, volatile, keep last 10: rclcpp's
//   default) /FRONT/estop                   -> /BACK/estop (read default and latched, written
//   latched) /BACK/mocap/<body>/pose        -> /FRONT/...  (best effort, keep last 5: sensor data)
//
// Motion-capture bodies are found by discovery: each writer of /BACK/mocap/<body>/pose that
// appears gets its relay on the next Poll().
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

namespace gf::fastdds_peer {

struct RelayOptions {
  uint32_t domain = 0;
  std::string front;  // the namespace the worker drives
  std::string back;   // the robot's own namespace
};

// ROS 2's QoS presets (rclcpp's default, rmw_qos_profile_sensor_data, a latched topic's).
enum class RosQos { kDefault, kSensorData, kLatched };

struct RelayCounts {
  uint64_t cmd_vel = 0;
  uint64_t setup = 0;
  uint64_t estop = 0;
  uint64_t mocap = 0;  // samples, all bodies
  std::vector<std::string> bodies;
};

class Relay : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // nullptr with `error` set when the options or Fast DDS refuse.
  static std::unique_ptr<Relay> Create(const RelayOptions& options, std::string* error);
  ~Relay() override;
  Relay(const Relay&) = delete;
  Relay& operator=(const Relay&) = delete;

  // Starts relaying the motion-capture bodies discovered since the last call. One thread only.
  void Poll();
  RelayCounts counts() const;
  int participant_index() const;

  // DomainParticipantListener: runs on Fast DDS's discovery thread; only notes the topic.
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

  struct Route;  // one reader -> writer pair

 private:
  explicit Relay(RelayOptions options);
  template <typename T>
  bool AddRoute(const std::string& from, const std::string& to, RosQos read_qos, RosQos write_qos,
                std::atomic<uint64_t>* count, std::string* error);
  eprosima::fastdds::dds::Topic* TopicFor(const std::string& name, const char* type);

  RelayOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::vector<std::unique_ptr<Route>> routes_;
  std::atomic<uint64_t> cmd_vel_{0}, setup_{0}, estop_{0}, mocap_{0};

  mutable std::mutex mutex_;          // guards the two sets below
  std::set<std::string> discovered_;  // DDS topics of bodies seen, not yet relayed
  std::set<std::string> relayed_;     // bodies relayed
};

}  // namespace gf::fastdds_peer
