#include <algorithm>

#include <hardware/ros_access.h>
#include <hardware/topics.h>
#include <idl/ros2.h>

namespace gf::hardware {

RosAccess RosAccessOf(RosSide side, const std::string& ns) {
  if (side == RosSide::kEstop) return {{idl::ros2::DdsTopicName(RobotTopics{"*"}.estop())}, {}};
  const RobotTopics t{ns};
  const std::string cmd_vel = idl::ros2::DdsTopicName(t.cmd_vel());
  const std::string setup = idl::ros2::DdsTopicName(t.setup());
  const std::string estop = idl::ros2::DdsTopicName(t.estop());
  const std::string mocap = idl::ros2::DdsTopicName(t.mocap("*"));
  if (side == RosSide::kRobot) return {{mocap}, {cmd_vel, estop, setup}};
  return {{cmd_vel, setup}, {mocap, estop}};
}

std::string RobotSideParticipant(const std::string& ns) {
  std::string name = "ros-" + ns;
  std::replace(name.begin(), name.end(), '/', '.');
  return name;
}

}  // namespace gf::hardware
