#include <gtest/gtest.h>

#include <worker/geometry/corridor.h>

#include "worker_scenes.h"

namespace gf::worker::geometry {
namespace {

std::vector<core::Pose2> Poses(const core::Scene& scene) {
  std::vector<core::Pose2> poses;
  for (const auto& o : scene.objects) poses.push_back(o.pose);
  return poses;
}

TEST(CorridorTest, ObjectsOnTheStraightReachBlockInOrder) {
  // Robot at (1.268, -0.179); goal at (1.70, 0.0). o1 and o2 on the line, o3 well aside.
  const core::Scene scene =
      testing::Cylinders({{1.70, 0.0}, {1.60, -0.04}, {1.45, -0.10}, {1.45, 0.15}});
  const Corridor c = StraightReach(scene, scene.robot, scene.objects[0].pose.position());
  const auto blockers = Blockers(scene, Poses(scene), c, 0.0);
  ASSERT_EQ(blockers.size(), 2u);
  EXPECT_EQ(blockers[0].object, 2u);
  EXPECT_EQ(blockers[1].object, 1u);
  EXPECT_LT(blockers[0].along_m, blockers[1].along_m);
  EXPECT_NEAR(c.to.x, 1.70, 1e-12);
  EXPECT_LE(std::abs(c.to.yaw), 0.785398163397448 + 1e-12);
}

TEST(CorridorTest, AClearReachHasNoBlockers) {
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.45, 0.20}, {1.70, -0.25}});
  const Corridor c = StraightReach(scene, scene.robot, scene.objects[0].pose.position());
  EXPECT_TRUE(Blockers(scene, Poses(scene), c, 0.0).empty());
}

TEST(CorridorTest, FreePlacementRefusesWallsObjectsAndTheCorridor) {
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.60, -0.04}, {1.45, 0.15}});
  const auto poses = Poses(scene);
  const Corridor c = StraightReach(scene, scene.robot, scene.objects[0].pose.position());
  EXPECT_TRUE(FreePlacement(scene, poses, 1, {1.60, 0.20}, 0.003, {&c}, 0.01));
  EXPECT_FALSE(FreePlacement(scene, poses, 1, {1.46, 0.16}, 0.003, {}, 0.0));  // on o2
  EXPECT_FALSE(
      FreePlacement(scene, poses, 1, {1.60, 0.23}, 0.003, {}, 0.0));          // into the y_max wall
  EXPECT_FALSE(FreePlacement(scene, poses, 1, {1.20, 0.0}, 0.003, {}, 0.0));  // over the open side
  EXPECT_FALSE(FreePlacement(scene, poses, 1, {1.55, -0.02}, 0.003, {&c}, 0.0));  // in the corridor
}

}  // namespace
}  // namespace gf::worker::geometry
