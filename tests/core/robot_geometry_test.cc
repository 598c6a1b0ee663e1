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

TEST(RobotGeometryTest, GraspRegionIsInFrontOfThePalmWithinTheFingers) {
  const Pose2 ee{1.0, 0.0, 0.0};
  EXPECT_EQ(GraspDistance(ee, {1.0, 0.0}), 0.0);             // on the end-effector point
  EXPECT_EQ(GraspDistance(ee, {1.04, 0.03}), 0.0);           // near a finger tip, inside
  EXPECT_EQ(GraspDistance(ee, {1.065, 0.0}), 0.0);           // just past the tips, within 0.07 m
  EXPECT_NEAR(GraspDistance(ee, {1.09, 0.0}), 0.02, 1e-12);  // 2 cm beyond 0.07 m
  EXPECT_NEAR(GraspDistance(ee, {1.0, 0.06}), 0.02, 1e-12);  // beside a finger: inside the disc
  EXPECT_NEAR(GraspDistance(ee, {0.95, 0.0}), 0.01, 1e-12);  // behind the palm face
  // The region turns with the hand.
  EXPECT_EQ(GraspDistance({1.0, 0.0, 1.5707963267948966}, {1.0, 0.04}), 0.0);
  EXPECT_GT(GraspDistance({1.0, 0.0, 1.5707963267948966}, {1.05, 0.0}), 0.0);
}

}  // namespace
}  // namespace gf::core
