// What each side of a ROS 2 robot may write and read (hardware/ros_access.h): the DDS names of
// hardware/topics.h's topics, so that the permissions `security init` signs name what the link,
// the twin and the stop button really use.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <hardware/ros_access.h>

namespace gf::hardware {
namespace {

using ::testing::ElementsAre;
using ::testing::UnorderedElementsAre;

TEST(RosAccessTest, EachSideWritesWhatTheOtherReads) {
  const RosAccess link = RosAccessOf(RosSide::kLink, "arm2");
  const RosAccess robot = RosAccessOf(RosSide::kRobot, "arm2");
  EXPECT_THAT(link.publish, UnorderedElementsAre("rt/arm2/cmd_vel", "rt/arm2/setup"));
  EXPECT_THAT(link.subscribe, UnorderedElementsAre("rt/arm2/mocap/*/pose", "rt/arm2/estop"));
  EXPECT_THAT(robot.publish, ElementsAre("rt/arm2/mocap/*/pose"));
  EXPECT_THAT(robot.subscribe,
              UnorderedElementsAre("rt/arm2/cmd_vel", "rt/arm2/estop", "rt/arm2/setup"));
  const RosAccess estop = RosAccessOf(RosSide::kEstop, "ignored");
  EXPECT_THAT(estop.publish, ElementsAre("rt/*/estop"));
  EXPECT_TRUE(estop.subscribe.empty());
}

TEST(RosAccessTest, TheRobotSidesParticipantIsAPlainName) {
  EXPECT_EQ(RobotSideParticipant("r2"), "ros-r2");
  EXPECT_EQ(RobotSideParticipant("lab/arm2"), "ros-lab.arm2");
  EXPECT_STREQ(kEstopParticipant, "estop");
}

}  // namespace
}  // namespace gf::hardware
