#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <core/robot_geometry.h>
#include <worker/geometry/approach_states.h>

#include "worker_scenes.h"

namespace gf::worker::geometry {
namespace {

const ApproachState* Find(const std::vector<ApproachState>& states, const std::string& kind) {
  for (const auto& s : states) {
    if (s.kind == kind) return &s;
  }
  return nullptr;
}

TEST(ApproachStatesTest, ForwardAndSidewaysForTheCylinderFromTheEnclosingCircle) {
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.50, 0.0}});
  // Push o1 straight into the shelf, towards +x.
  const auto states = ApproachStates(scene, 1, scene.objects[1].pose, {1.60, 0.0});
  const ApproachState* forward = Find(states, "forward");
  ASSERT_NE(forward, nullptr);
  EXPECT_NEAR(forward->pose.x, 1.50 - 0.055, 1e-12);  // R + 0.025 behind, as the prototype's 0.055
  EXPECT_NEAR(forward->pose.y, 0.0, 1e-12);
  EXPECT_NEAR(forward->pose.yaw, 0.0, 1e-12);  // facing the target
  // Pushing straight in, a hand turned 90 degrees (sideways, rotated) would exceed the 45 degree
  // limit both ways: only the forward push is left.
  EXPECT_EQ(states.size(), 1u);
}

TEST(ApproachStatesTest, SidewaysPushTurnsTheHandWithinItsLimits) {
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.50, 0.0}});
  // Push o1 to the left (+y): facing +y is beyond the yaw limit, the sideways hand (yaw 0) is not.
  const auto states = ApproachStates(scene, 1, scene.objects[1].pose, {1.50, 0.15});
  const ApproachState* sideways = Find(states, "sideways");
  ASSERT_NE(sideways, nullptr);
  EXPECT_NEAR(sideways->pose.x, 1.50, 1e-12);
  EXPECT_NEAR(sideways->pose.y, -0.12, 1e-12);
  EXPECT_NEAR(sideways->pose.yaw, 0.0, 1e-12);
  for (const auto& s : states) EXPECT_LE(std::abs(s.pose.yaw), core::kRobotYawLimit + 1e-12);
  EXPECT_EQ(Find(states, "forward"), nullptr);
}

TEST(ApproachStatesTest, BoxesUseTheirMinimumEnclosingCircle) {
  core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.50, 0.0}});
  scene.objects[1].shape = core::ObjectShape::kBox;
  scene.objects[1].size_x = 0.06;
  scene.objects[1].size_y = 0.08;  // enclosing radius 0.05
  const auto states = ApproachStates(scene, 1, scene.objects[1].pose, {1.65, 0.0});
  const ApproachState* forward = Find(states, "forward");
  ASSERT_NE(forward, nullptr);
  EXPECT_NEAR(forward->pose.x, 1.50 - 0.075, 1e-12);
}

TEST(ApproachStatesTest, CandidatesHittingTheShelfAreRotatedAboutTheObject) {
  // o1 pushed at 0.3 rad: the forward pose's forearm would cross the y_min wall, so the pose is
  // turned 10 degrees about the object, the way that clears it.
  const core::Scene scene = testing::Cylinders({{1.72, 0.15}, {1.60, -0.20}});
  const core::Vec2 centre(1.60, -0.20);
  const core::Vec2 target = centre + 0.08 * core::Vec2(std::cos(0.3), std::sin(0.3));
  const core::Pose2 naive{centre.x() - 0.055 * std::cos(0.3), centre.y() - 0.055 * std::sin(0.3),
                          0.3};
  bool naive_hits = false;
  for (const auto& part : core::RobotFootprint(scene.hand, naive)) {
    for (const auto& wall : core::Walls(scene.shelf))
      naive_hits = naive_hits || core::Gap(part, wall.box) < 0.0;
  }
  ASSERT_TRUE(naive_hits);
  const auto states = ApproachStates(scene, 1, scene.objects[1].pose, target);
  const ApproachState* forward = Find(states, "forward");
  ASSERT_NE(forward, nullptr);
  EXPECT_NEAR((forward->pose.position() - centre).norm(), 0.055, 1e-9);
  EXPECT_NEAR(forward->pose.yaw, 0.3 - 10.0 * std::numbers::pi / 180.0, 1e-9);
  for (const auto& part : core::RobotFootprint(scene.hand, forward->pose)) {
    for (const auto& wall : core::Walls(scene.shelf)) EXPECT_GE(core::Gap(part, wall.box), 0.0);
  }
}

}  // namespace
}  // namespace gf::worker::geometry
