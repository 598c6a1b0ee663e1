#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sim/mjcf.h>
#include <sim/world.h>
#include <sim/world_model.h>

#include "test_scenes.h"

namespace gf::sim {
namespace {

using ::testing::HasSubstr;

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(MjcfTest, PaperSceneHasShelfRobotAndFreeObjects) {
  const std::string xml = BuildMjcf(testing::PaperScene(1), PhysicsSettings::Authors());
  EXPECT_EQ(Count(xml, "<freejoint"), 10u);
  EXPECT_EQ(Count(xml, "name=\"wall_"), 3u);
  EXPECT_THAT(xml, HasSubstr("name=\"surface\" type=\"plane\""));
  EXPECT_THAT(xml, Not(HasSubstr("wall_x_min")));  // the open side
  EXPECT_THAT(xml, HasSubstr("timestep=\"0.001\""));
  // Paper friction: 1.0 against walls, 0.5 for objects by default.
  EXPECT_THAT(xml, HasSubstr("friction=\"1 0 0\""));
  EXPECT_THAT(xml, HasSubstr("type=\"cylinder\" size=\"0.029999999999999999 0.050000000000000003\" "
                             "friction=\"0.5 0 0\""));
  EXPECT_THAT(xml, HasSubstr("mass=\"10\""));
  EXPECT_EQ(Count(xml, "_proxy"), 0u);
  EXPECT_EQ(
      Count(BuildMjcf(testing::PaperScene(1), PhysicsSettings::Fast()), "_proxy\" type=\"sphere\""),
      10u);
}

TEST(MjcfTest, CompilesAndIndexesEveryGeom) {
  for (const PhysicsSettings& settings : {PhysicsSettings::Authors(), PhysicsSettings::Fast()}) {
    const auto model = WorldModel::Create(testing::PaperScene(2), settings);
    ASSERT_TRUE(model.ok()) << model.message();
    EXPECT_EQ((*model)->object_count(), 10u);
    EXPECT_EQ((*model)->nq(), 3 + 7 * 10);
    EXPECT_EQ((*model)->nv(), 3 + 6 * 10);
    EXPECT_EQ((*model)->goal_index(), core::GoalIndex(testing::PaperScene(2)));
  }
}

TEST(MjcfTest, ObjectFrictionAndBoxesReachTheModel) {
  core::Scene scene = testing::PaperScene(3);
  scene.objects[0].friction = 0.8;
  scene.objects[1].shape = core::ObjectShape::kBox;
  scene.objects[1].size_x = 0.04;
  scene.objects[1].size_y = 0.05;
  const std::string xml = BuildMjcf(scene, PhysicsSettings::Fast());
  EXPECT_THAT(xml, HasSubstr("friction=\"0.80000000000000004 0 0\""));
  EXPECT_THAT(xml, HasSubstr("name=\"object_1\" type=\"box\""));
  EXPECT_TRUE(WorldModel::Create(scene, PhysicsSettings::Fast()).ok());
}

TEST(MjcfTest, EveryOpenSideGivesAWorkingShelfWithTheRobotFacingIn) {
  const core::Scene base = testing::ShelfWith({{1.70, 0.0, 0.0}});
  struct Case {
    core::ShelfSide side;
    core::Pose2 robot;
  };
  const core::Shelf& s = base.shelf;
  const double cx = 0.5 * (s.x_min + s.x_max), cy = 0.5 * (s.y_min + s.y_max);
  for (const Case& c :
       {Case{core::ShelfSide::kXMin, {s.x_min + 0.08, cy, 0.0}},
        Case{core::ShelfSide::kXMax, {s.x_max - 0.08, cy, std::numbers::pi}},
        Case{core::ShelfSide::kYMin, {cx, s.y_min + 0.08, std::numbers::pi / 2}},
        Case{core::ShelfSide::kYMax, {cx, s.y_max - 0.08, -std::numbers::pi / 2}}}) {
    core::Scene scene = base;
    scene.shelf.open_side = c.side;
    scene.robot = c.robot;
    scene.objects[0].pose = {cx, cy, 0.0};
    const auto model = WorldModel::Create(scene, PhysicsSettings::Fast());
    ASSERT_TRUE(model.ok()) << model.message();
    World world(**model);
    EXPECT_TRUE(world.CheckValidity().ok()) << core::SideName(c.side);
    EXPECT_NEAR(world.RobotPose().yaw, c.robot.yaw, 1e-12);
    // Driving in for a second keeps it valid: the open side really is open.
    const double yaw = c.robot.yaw;
    const PropagateResult r =
        world.Propagate({0.05 * std::cos(yaw), 0.05 * std::sin(yaw), 0.0}, 1.0);
    EXPECT_TRUE(r.validity.ok()) << core::SideName(c.side) << ": " << r.validity.Describe(scene);
  }
}

}  // namespace
}  // namespace gf::sim
