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
};

}  // namespace gf::hardware
