#include <gtest/gtest.h>

#include <core/robot_geometry.h>

namespace gf::core {
namespace {

TEST(RobotGeometryTest, FingersLeaveRoomForThePaperCylinderAtTheEndEffector) {
  const auto parts = RobotFootprint({0.0, 0.0, 0.0});
  ASSERT_EQ(parts.size(), kRobotParts.size());
  const Circle object{{0.0, 0.0}, 0.03};
  for (const OrientedBox& part : parts) EXPECT_GT(Gap(object, part), 0.0);
}

TEST(RobotGeometryTest, FootprintFollowsThePose) {
  const auto parts = RobotFootprint({1.0, 2.0, 1.5707963267948966});
  // The forearm reaches back along -x of the hand, which is world -y at yaw pi/2.
  const OrientedBox& forearm = parts.back();
  EXPECT_NEAR(forearm.center.x(), 1.0, 1e-9);
  EXPECT_LT(forearm.center.y(), 2.0 - 0.3);
}

}  // namespace
}  // namespace gf::core
