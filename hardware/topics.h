// The ROS 2 topics of one robot, under its namespace NS (docs/hardware.md). The robot side (the
// real robot's driver, or the twin) subscribes cmd_vel, estop and setup and publishes motion
// capture; the worker does the opposite.
#pragma once

#include <string>
#include <string_view>

namespace gf::hardware {

// The motion-capture body of the end-effector; objects' bodies are named as in the scene.
inline constexpr std::string_view kEndEffectorBody = "end_effector";
// The frame poses are given in: the scene's (shelf) frame.
inline constexpr std::string_view kWorldFrame = "world";

// "" when `ns` is a usable ROS 2 namespace for a robot, else what is wrong with it.
inline std::string CheckNamespace(const std::string& ns) {
  if (ns.empty()) return "a ros2 robot needs a namespace (--namespace)";
  if (ns.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_/") !=
          std::string::npos ||
      ns.front() == '/' || ns.back() == '/')
    return "namespace '" + ns +
           "': ROS 2 names are letters, digits, '_' and inner '/', without leading or trailing '/'";
  return "";
}

struct RobotTopics {
  std::string ns;
  // geometry_msgs/Twist: the end-effector's planar velocity in the world frame (linear.x,
  // linear.y in m/s, angular.z in rad/s), published at a fixed rate while executing.
  std::string cmd_vel() const { return "/" + ns + "/cmd_vel"; }
  // geometry_msgs/PoseStamped of one body, in the world frame.
  std::string mocap(std::string_view body) const {
    return "/" + ns + "/mocap/" + std::string(body) + "/pose";
  }
  // std_msgs/Bool: true halts the robot and the worker until false.
  std::string estop() const { return "/" + ns + "/estop"; }
  // std_msgs/String: how the worker asks the shelf to be set up for a job, as JSON
  // {"request": ID, "scene": SCENE} (SCENE in the scene format). Repeated every second until the
  // shelf matches; a cell acts on each request id once.
  std::string setup() const { return "/" + ns + "/setup"; }
  // The fault an emergency stop on this robot raises.
  std::string estop_fault() const { return "emergency stop on " + estop(); }
};

}  // namespace gf::hardware
