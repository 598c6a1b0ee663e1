#include <cmath>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <core/robot_geometry.h>
#include <sim/world.h>
#include <sim/world_model.h>

#include "test_scenes.h"

namespace gf::sim {
namespace {

std::unique_ptr<WorldModel> Model(const core::Scene& scene,
                                  const PhysicsSettings& s = PhysicsSettings::Fast()) {
  auto model = WorldModel::Create(scene, s);
  EXPECT_TRUE(model.ok()) << model.message();
  return std::move(model).value();
}

// A state in the middle of a push, so that velocities and warm start are all non-zero.
WorldState MidPush(World& world) {
  const core::Pose2 o4 = world.ObjectPose(3);
  world.SetRobotPose({o4.x - 0.12, o4.y, 0.0});
  world.Propagate({0.1, 0.01, 0.02}, 0.6);
  return world.GetState();
}

TEST(WorldTest, StartsAtTheScenesPoses) {
  const core::Scene scene = testing::PaperScene(1);
  const auto model = Model(scene);
  World world(*model);
  EXPECT_EQ(world.RobotPose(), scene.robot);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_NEAR(world.ObjectPose(i).x, scene.objects[i].pose.x, 1e-12);
    EXPECT_NEAR(world.ObjectPose(i).yaw, scene.objects[i].pose.yaw, 1e-12);
    EXPECT_NEAR(world.ObjectTilt(i), 0.0, 1e-12);
  }
  EXPECT_TRUE(world.CheckValidity().ok());
  EXPECT_FALSE(world.GoalInGripper());
}

TEST(WorldTest, SetGetStateRoundTripsAndPropagationRepeatsBitForBit) {
  const auto model = Model(testing::PaperScene(1));
  World world(*model);
  const WorldState mid = MidPush(world);
  EXPECT_NE(mid.qvel, std::vector<double>(mid.qvel.size(), 0.0));
  world.Reset();
  world.SetState(mid);
  EXPECT_EQ(world.GetState(), mid);
  world.Propagate({0.1, -0.02, 0.0}, 1.0);
  const WorldState first = world.GetState();
  world.SetState(mid);
  world.Propagate({0.1, -0.02, 0.0}, 1.0);
  EXPECT_EQ(world.GetState(), first);
  EXPECT_NE(first, mid);
}

TEST(WorldTest, WorldsOnOtherThreadsComputeIdenticalResults) {
  const auto model = Model(testing::PaperScene(5));
  World here(*model);
  const WorldState start = MidPush(here);
  auto run = [&](World& world) {
    world.SetState(start);
    for (int k = 0; k < 4; ++k) world.Propagate({0.1 * std::cos(k), 0.1 * std::sin(k), 0.05}, 0.5);
    return world.GetState();
  };
  WorldState a, b;
  std::thread t1([&] {
    World w(*model);
    a = run(w);
  });
  std::thread t2([&] {
    World w(*model);
    b = run(w);
  });
  t1.join();
  t2.join();
  EXPECT_EQ(a, b);
  EXPECT_EQ(run(here), a);
}

TEST(WorldTest, PaperScenesRestStillAtBothSettings) {
  for (const PhysicsSettings& s : {PhysicsSettings::Fast(), PhysicsSettings::Authors()}) {
    for (int n : {1, 6}) {
      const core::Scene scene = testing::PaperScene(n);
      const auto model = Model(scene, s);
      World world(*model);
      const PropagateResult r = world.Propagate({0.0, 0.0, 0.0}, 2.0);
      EXPECT_TRUE(r.validity.ok()) << r.validity.Describe(scene);
      for (size_t i = 0; i < scene.objects.size(); ++i) {
        EXPECT_LT((world.ObjectPose(i).position() - scene.objects[i].pose.position()).norm(), 2e-4);
      }
    }
  }
}

TEST(WorldTest, ObjectOffTheShelfIsInvalid) {
  const core::Scene scene = testing::ShelfWith({{1.70, 0.0, 0.0}, {1.50, 0.1, 0.0}});
  const auto model = Model(scene);
  World world(*model);
  world.SetObjectPose(1, {scene.shelf.x_min - 0.01, 0.1, 0.0});
  const Validity v = world.CheckValidity();
  EXPECT_EQ(v.violation, Violation::kObjectOffShelf);
  EXPECT_EQ(v.object, 1);
  EXPECT_EQ(v.Describe(scene), "object c1 left the shelf");
}

TEST(WorldTest, RobotTouchingAWallIsInvalid) {
  const core::Scene scene = testing::ShelfWith({{1.70, 0.0, 0.0}});
  const auto model = Model(scene);
  World world(*model);
  // Slide sideways into the y_min wall from 1 cm away (the right finger's outer edge is `outer`
  // beside the end-effector point).
  const double outer = core::Hand(scene.hand).parts[1].y_max;
  world.SetRobotPose({1.35, scene.shelf.y_min + outer + 0.01, 0.0});
  EXPECT_FALSE(world.RobotTouchesShelf());
  const PropagateResult r = world.Propagate({0.0, -0.1, 0.0}, 1.0);
  EXPECT_EQ(r.validity.violation, Violation::kRobotTouchesShelf);
  EXPECT_LT(r.steps, 40);  // stopped at the contact, not after the full second
  EXPECT_TRUE(world.RobotTouchesShelf());
}

TEST(WorldTest, PressingAnObjectIntoTheBackWallIsInvalid) {
  // c1 stands 0.5 mm from the back wall, c2 1 mm in front of it; the palm pushes c2 into c1.
  const double back = 1.787 - 0.0305;
  const core::Scene scene =
      testing::ShelfWith({{1.45, -0.2, 0.0}, {back, 0.1, 0.0}, {back - 0.061, 0.1, 0.0}});
  const auto model = Model(scene);
  World world(*model);
  world.SetRobotPose({back - 0.061 - 0.02, 0.1, 0.0});
  ASSERT_TRUE(world.CheckValidity().ok());
  EXPECT_DOUBLE_EQ(world.MaxShelfContactForce(), 0.0);
  const PropagateResult r = world.Propagate({0.1, 0.0, 0.0}, 1.0);
  EXPECT_EQ(r.validity.violation, Violation::kShelfForce) << r.validity.Describe(scene);
  EXPECT_EQ(r.validity.object, 1);
  EXPECT_GT(r.validity.value, kMaxShelfForce);
  EXPECT_THAT(r.validity.Describe(scene),
              ::testing::StartsWith("object c1 pressed against the shelf with"));
  EXPECT_GT(world.MaxShelfContactForce(), 0.0);
}

TEST(WorldTest, TiltedObjectIsInvalid) {
  const core::Scene scene = testing::ShelfWith({{1.70, 0.0, 0.0}, {1.50, 0.1, 0.0}});
  const auto model = Model(scene);
  World world(*model);
  WorldState state = world.GetState();
  // Tilt c1 by 0.15 rad about x: quaternion (cos 0.075, sin 0.075, 0, 0).
  const int q = model->object_qpos(1);
  state.qpos[q + 3] = std::cos(0.075);
  state.qpos[q + 4] = std::sin(0.075);
  world.SetState(state);
  EXPECT_NEAR(world.ObjectTilt(1), 0.15, 1e-9);
  const Validity v = world.CheckValidity();
  EXPECT_EQ(v.violation, Violation::kObjectTilted);
  EXPECT_EQ(v.object, 1);
}

TEST(WorldTest, ReachingTheGoalPutsItInTheGripperWithoutTouchingIt) {
  const core::Scene scene = testing::ShelfWith({{1.50, 0.0, 0.0}});
  const auto model = Model(scene);
  World world(*model);
  world.SetRobotPose({1.30, 0.0, 0.0});
  EXPECT_FALSE(world.GoalInGripper());
  world.Propagate({0.1, 0.0, 0.0}, 1.2);  // end-effector at 1.42: the goal 8 cm ahead
  EXPECT_FALSE(world.GoalInGripper());
  world.Propagate({0.1, 0.0, 0.0}, 0.3);  // at 1.45: 5 cm ahead, at the finger tips
  EXPECT_TRUE(world.GoalInGripper());
  EXPECT_TRUE(world.ObjectsTouchedByRobot().empty());
  // Driving on, the palm meets the goal and pushes it; it stays between the fingers.
  world.Propagate({0.1, 0.0, 0.0}, 1.0);
  EXPECT_EQ(world.ObjectsTouchedByRobot(), std::vector<size_t>{0});
  EXPECT_GT(world.ObjectPose(0).x, 1.52);
  EXPECT_TRUE(world.GoalInGripper());
}

}  // namespace
}  // namespace gf::sim
