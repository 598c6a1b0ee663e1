#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <hardware/motion_capture.h>

namespace gf::hardware {
namespace {

idl::ros2::PoseStamped Pose(double x, double y, double yaw) {
  idl::ros2::PoseStamped m;
  m.position = {x, y, 0.48};
  m.orientation = YawQuaternion(yaw);
  m.stamp = {1700000000, 5};
  return m;
}

TEST(MotionCaptureTest, APoseBecomesItsPlanarPoseAndTilt) {
  const BodySample s = SampleFromPose(Pose(1.5, -0.1, 0.7), 3.0);
  EXPECT_DOUBLE_EQ(s.pose.x, 1.5);
  EXPECT_DOUBLE_EQ(s.pose.y, -0.1);
  EXPECT_NEAR(s.pose.yaw, 0.7, 1e-12);
  EXPECT_NEAR(s.tilt_rad, 0.0, 1e-7);
  EXPECT_DOUBLE_EQ(s.received_s, 3.0);
  EXPECT_EQ(s.stamp_ns, 1700000000LL * 1000000000LL + 5);

  // Tipped 0.3 rad about x, then turned: the tilt and the yaw both come through.
  idl::ros2::PoseStamped tipped = Pose(1.5, -0.1, 0.0);
  tipped.orientation = {std::sin(0.15), 0.0, 0.0, std::cos(0.15)};
  EXPECT_NEAR(SampleFromPose(tipped, 0.0).tilt_rad, 0.3, 1e-9);
  // Unnormalised quaternions are normalised.
  idl::ros2::PoseStamped scaled = Pose(0, 0, -2.0);
  scaled.orientation.z *= 3.0;
  scaled.orientation.w *= 3.0;
  EXPECT_NEAR(SampleFromPose(scaled, 0.0).pose.yaw, -2.0, 1e-12);
}

TEST(MotionCaptureTest, BodiesAreStaleAfterTheLimitAndMissingUntilSeen) {
  MotionCapture mocap;
  mocap.Update("end_effector", SampleFromPose(Pose(1.2, 0, 0), 10.0));
  mocap.Update("o1", SampleFromPose(Pose(1.5, 0, 0), 10.4));
  const std::vector<std::string> bodies = {"end_effector", "o1", "o2"};

  Freshness f = mocap.Check(bodies, 10.5, 0.5);
  EXPECT_FALSE(f.ok());
  EXPECT_TRUE(f.stale.empty());  // exactly at the limit: still fresh
  EXPECT_EQ(f.missing, std::vector<std::string>{"o2"});
  EXPECT_EQ(f.Describe(), "not seen by motion capture: o2");

  mocap.Update("o2", SampleFromPose(Pose(1.6, 0, 0), 10.5));
  EXPECT_TRUE(mocap.Check(bodies, 10.5, 0.5).ok());

  f = mocap.Check(bodies, 10.8, 0.5);
  EXPECT_EQ(f.stale, std::vector<std::string>{"end_effector"});
  EXPECT_NEAR(f.oldest_age_s, 0.8, 1e-9);
  EXPECT_EQ(f.Describe(), "motion capture stale: end_effector (nothing for over 0.5 s)");
  ASSERT_TRUE(mocap.Latest("o1").has_value());
  EXPECT_DOUBLE_EQ(mocap.Latest("o1")->pose.x, 1.5);
  EXPECT_FALSE(mocap.Latest("o9").has_value());
}

}  // namespace
}  // namespace gf::hardware
