// ROS 2 topics over Cyclone DDS, without ROS: what a ROS 2 node on the same DDS domain reads and
// writes (docs/hardware.md). The ROS topic "/NS/cmd_vel" is the DDS topic "rt/NS/cmd_vel"; the
// message geometry_msgs/msg/Twist is the DDS type "geometry_msgs::msg::dds_::Twist_", keyless,
// final, serialized as XCDR1 (ros2_messages.idl), as ROS 2's Cyclone DDS layer does it.
//
// A Node is one DDS participant, created like every guidefleet participant (loopback only unless
// DdsOptions::config_file says otherwise). Handlers run on Cyclone DDS's receive thread, one
// sample at a time in arrival order; they must be quick and must not throw (a handler that throws
// is logged and the sample dropped). Publishing is thread-safe. The Node must outlive its
// Publishers; handlers stay registered until the Node is destroyed.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <core/status.h>
#include <idl/dds_bus.h>

namespace gf::idl::ros2 {

// The messages, field for field (std_msgs/Header is folded into PoseStamped).
struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
struct Time {  // builtin_interfaces/Time
  int32_t sec = 0;
  uint32_t nanosec = 0;
};
struct Twist {  // geometry_msgs/Twist
  Vector3 linear;
  Vector3 angular;
};
struct PoseStamped {  // geometry_msgs/PoseStamped
  Time stamp;
  std::string frame_id;
  Vector3 position;  // geometry_msgs/Point
  Quaternion orientation;
};
struct Bool {  // std_msgs/Bool
  bool data = false;
};
struct String {  // std_msgs/String
  std::string data;
};

Time TimeFromUnixNs(int64_t ns);
int64_t UnixNsFromTime(const Time& t);

// ROS 2's QoS presets: kDefault is rclcpp's default (reliable, volatile, keep last 10); kSensorData
// is rmw_qos_profile_sensor_data (best effort, volatile, keep last 5); kLatched is a latched
// topic's (reliable, transient local, keep last 1: `ros2 topic pub --qos-durability
// transient_local`), whose last sample reaches readers that join later. A best-effort reader
// matches writers of either kind; a reliable reader only reliable writers; a transient-local
// reader only transient-local writers (so a topic that must hear every writer and the latched
// state subscribes twice, kDefault or kSensorData and kLatched).
enum class Qos { kDefault, kSensorData, kLatched };

// "/r1/cmd_vel" or "r1/cmd_vel" -> "rt/r1/cmd_vel".
std::string DdsTopicName(std::string_view ros_topic);
// The DDS type name of a message: "geometry_msgs::msg::dds_::Twist_", ...
template <typename T>
std::string_view DdsTypeName();

class Node;

template <typename T>
class Publisher {
 public:
  ~Publisher();
  core::Status Publish(const T& message);
  int MatchedSubscriptions() const;
  // Waits until at least `count` subscriptions matched; false on timeout.
  bool WaitForSubscriptions(int count, double timeout_s) const;

 private:
  friend class Node;
  explicit Publisher(int32_t writer) : writer_(writer) {}
  int32_t writer_;
};

class Node {
 public:
  static core::Result<std::unique_ptr<Node>> Create(const DdsOptions& options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  template <typename T>
  core::Result<std::unique_ptr<Publisher<T>>> Advertise(std::string_view ros_topic, Qos qos);
  template <typename T>
  core::Status Subscribe(std::string_view ros_topic, Qos qos,
                         std::function<void(const T&)> handler);

  struct Impl;

 private:
  explicit Node(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace gf::idl::ros2
