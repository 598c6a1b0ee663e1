// RobotSpec: how one of the robots an orchestrator starts on its own machine runs (an
// experiment's [[robot]] table, docs/experiments.md): simulated, or as a real robot over ROS 2
// topics with a hardware twin standing in for the robot and its motion capture.
#pragma once

#include <string>

namespace gf::orchestrator {

// The id of the k-th robot (k from 1) an orchestrator starts on its own machine: "r1", "r2", ...
inline std::string LocalRobotId(int k) { return "r" + std::to_string(k); }

struct RobotSpec {
  std::string id;               // "r2": one of r1..rN, N the most robots a condition runs
  std::string backend = "sim";  // sim | ros2
  std::string ns;               // ros2: the ROS 2 namespace (default: the id)
  bool twin = true;             // ros2: start a hardware twin for it here
  double friction_min = 1.0, friction_max = 1.0;  // the twin's per-object friction factors
  double mass_min = 1.0, mass_max = 1.0;          // the twin's per-object mass factors
  double pose_noise_m = 0.0;                      // the twin's motion-capture noise on objects
  double max_speed = 0.0;  // the twin's actuator limit (m/s, rad/s); 0: its default (0.1)
};

}  // namespace gf::orchestrator
