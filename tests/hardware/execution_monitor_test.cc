#include <gtest/gtest.h>

#include <core/robot_geometry.h>
#include <hardware/execution_monitor.h>
#include <sim/builtin_scenes.h>

namespace gf::hardware {
namespace {

using worker::grtc::ExecutionFailure;

core::Scene Scene() {
  auto s = sim::LoadSceneSpec("builtin:paper-s1");
  EXPECT_TRUE(s.ok());
  return *s;
}

Observed AtStart(const core::Scene& scene) {
  Observed o;
  o.robot = scene.robot;
  for (const core::SceneObject& obj : scene.objects) {
    o.objects.push_back(obj.pose);
    o.tilts_rad.push_back(0.0);
  }
  return o;
}

// The plan: straight into the shelf along x at 0.1 m/s for 2 s.
PredictedPath Straight(const core::Pose2& from) {
  PredictedPath p;
  for (int k = 0; k <= 20; ++k) {
    p.t_s.push_back(0.1 * k);
    p.robot.push_back({from.x + 0.01 * k, from.y, from.yaw});
  }
  return p;
}

TEST(ExecutionMonitorTest, TheStartOfAPaperSceneBreaksNoRule) {
  const core::Scene scene = Scene();
  const ExecutionMonitor monitor(scene, {}, Straight(scene.robot));
  EXPECT_TRUE(monitor.Check(0.0, AtStart(scene)).ok());
}

TEST(ExecutionMonitorTest, TheRobotNearAWallIsAHitOnTheShelf) {
  const core::Scene scene = Scene();
  const ExecutionMonitor monitor(scene, {0.01, 0.05}, {});
  Observed o = AtStart(scene);
  // The fingers' outer edge 8 mm from the y_min wall.
  o.robot = {1.4, scene.shelf.y_min + core::Hand(scene.hand).parts[1].y_max + 0.008, 0.0};
  const Verdict v = monitor.Check(0.0, o);
  EXPECT_EQ(v.failure, ExecutionFailure::kHitShelf);
  EXPECT_NE(v.detail.find("y_min wall"), std::string::npos) << v.detail;
  o.robot.y += 0.005;  // 13 mm: outside the margin
  EXPECT_TRUE(monitor.Check(0.0, o).ok()) << monitor.Check(0.0, o).detail;
}

TEST(ExecutionMonitorTest, AnObjectOffTheShelfOrToppledIsSaid) {
  const core::Scene scene = Scene();
  const ExecutionMonitor monitor(scene, {}, {});
  Observed o = AtStart(scene);
  o.objects[1].y = scene.shelf.y_max + 0.01;
  Verdict v = monitor.Check(0.0, o);
  EXPECT_EQ(v.failure, ExecutionFailure::kObjectOffShelf);
  EXPECT_NE(v.detail.find("object o2 left the shelf"), std::string::npos) << v.detail;

  o = AtStart(scene);
  o.tilts_rad[3] = 0.2;
  v = monitor.Check(0.0, o);
  EXPECT_EQ(v.failure, ExecutionFailure::kObjectToppled);
  EXPECT_NE(v.detail.find("o4 tilted 0.20 rad"), std::string::npos) << v.detail;
}

TEST(ExecutionMonitorTest, TheRobotOffThePredictedPathIsADeviation) {
  const core::Scene scene = Scene();
  const ExecutionMonitor monitor(scene, {0.002, 0.03}, Straight(scene.robot));
  Observed o = AtStart(scene);
  // At t = 1.05 s the plan has the robot 0.105 m in; 0.02 m behind is within the tolerance.
  o.robot = {scene.robot.x + 0.085, scene.robot.y, scene.robot.yaw};
  EXPECT_TRUE(monitor.Check(1.05, o).ok());
  // Still at the start after 1.05 s: 0.105 m off.
  o.robot = scene.robot;
  const Verdict v = monitor.Check(1.05, o);
  EXPECT_EQ(v.failure, ExecutionFailure::kDeviation);
  EXPECT_NE(v.detail.find("0.105 m from the plan's path at t = 1.1 s"), std::string::npos)
      << v.detail;
  // After the plan's end the prediction holds its last pose.
  o.robot = {scene.robot.x + 0.2, scene.robot.y, scene.robot.yaw};
  EXPECT_TRUE(monitor.Check(5.0, o).ok());
}

TEST(ExecutionMonitorTest, ThePredictionInterpolatesBetweenSamples) {
  const PredictedPath p = Straight({1.0, 0.0, 0.0});
  EXPECT_NEAR(p.At(0.25).x, 1.025, 1e-12);
  EXPECT_NEAR(p.At(-1.0).x, 1.0, 1e-12);
  EXPECT_NEAR(p.At(9.0).x, 1.2, 1e-12);
}

}  // namespace
}  // namespace gf::hardware
