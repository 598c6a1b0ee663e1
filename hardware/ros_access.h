// Who writes and reads which of a ROS 2 robot's topics (hardware/topics.h), in DDS terms: what
// the DDS Security permissions of the participants on a robot's ROS domain grant (`guidefleet
// security init --ros-robots ID:NS,...`, docs/security.md). Three sides: the robot (its driver,
// or the twin) reads velocities, stops and setups and writes motion capture; the worker's link
// does the opposite and reads the stop too; the stop button writes every robot's stop.
//
// The link is not a participant of its own: it speaks with its worker's identity (robot ID),
// whose permissions add the link's to the fleet's. Cyclone DDS 0.10 gives every participant of
// one domain in one process the first one's permissions, and a worker's link and bus share the
// fleet's domain unless --ros-domain says otherwise.
#pragma once

#include <string>
#include <vector>

namespace gf::hardware {

enum class RosSide { kRobot, kLink, kEstop };

// DDS topic names or patterns (fnmatch), all in the default partition.
struct RosAccess {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

// For namespace `ns` (ignored for kEstop, which may stop any robot).
RosAccess RosAccessOf(RosSide side, const std::string& ns);

// The keystore participant of the robot side of namespace `ns` (its driver, or the twin):
// "ros-NS", a '/' of the namespace as '.'.
std::string RobotSideParticipant(const std::string& ns);
// The keystore participant of `guidefleet estop`.
inline constexpr const char* kEstopParticipant = "estop";

}  // namespace gf::hardware
