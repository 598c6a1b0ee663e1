#include <atomic>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <worker/planning/kinodynamic_planner.h>

#include "worker_scenes.h"

namespace gf::worker::planning {
namespace {

std::unique_ptr<sim::WorldModel> Model(const core::Scene& scene) {
  auto model = sim::WorldModel::Create(scene, sim::PhysicsSettings::Fast());
  EXPECT_TRUE(model.ok()) << model.message();
  return std::move(model).value();
}

PlannerSettings Reach(PlannerKind kind, uint64_t seed) {
  PlannerSettings s;
  s.kind = kind;
  s.max_speed = 0.05;
  s.max_turn_rate = 0.05;
  s.goal_bias = 0.1;
  s.seed = seed;
  return s;
}

StopCondition Iterations(uint64_t n) {
  StopCondition stop;
  stop.max_iterations = n;
  return stop;
}

class PlannerKinds : public ::testing::TestWithParam<PlannerKind> {};

TEST_P(PlannerKinds, SolvesTheEasyThreeObjectSceneAndTheReplayConfirmsIt) {
  const auto model = Model(testing::EasyScene());
  KinodynamicPlanner planner(*model, Reach(GetParam(), 1));
  const sim::World start(*model);
  const PlanResult r = planner.Solve(start.GetState(), ReachGoal{}, Iterations(3000));
  ASSERT_EQ(r.status, PlanStatus::kExact) << r.problem;
  EXPECT_FALSE(r.plan.controls.empty());
  for (const auto& c : r.plan.controls) {
    EXPECT_LE(std::abs(c.control.vx), 0.05);
    EXPECT_DOUBLE_EQ(c.duration_s, 1.0);
  }
  EXPECT_EQ(ReplayProblem(*model, start.GetState(), r.plan, ReachGoal{}, true), "");
  // Replaying from scratch reproduces the planner's end state bit for bit.
  sim::World replay(*model);
  for (const auto& c : r.plan.controls) replay.Propagate(c.control, c.duration_s);
  EXPECT_EQ(replay.GetState(), r.plan.end);
  EXPECT_TRUE(replay.GoalInGripper());
}

INSTANTIATE_TEST_SUITE_P(RrtAndKpiece, PlannerKinds,
                         ::testing::Values(PlannerKind::kRrt, PlannerKind::kKpiece),
                         [](const auto& param_info) {
                           return std::string(PlannerName(param_info.param));
                         });

TEST(KinodynamicPlannerTest, IterationLimitedRunsAreBitReproducible) {
  const auto model = Model(testing::EasyScene());
  const sim::World start(*model);
  KinodynamicPlanner a(*model, Reach(PlannerKind::kRrt, 42)),
      b(*model, Reach(PlannerKind::kRrt, 42)), c(*model, Reach(PlannerKind::kRrt, 43));
  const PlanResult ra = a.Solve(start.GetState(), ReachGoal{}, Iterations(150), 7);
  const PlanResult rb = b.Solve(start.GetState(), ReachGoal{}, Iterations(150), 7);
  const PlanResult rc = c.Solve(start.GetState(), ReachGoal{}, Iterations(150), 7);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(ra.counts.propagations, rb.counts.propagations);
  EXPECT_EQ(ra.status, rb.status);
  EXPECT_EQ(ra.goal_distance, rb.goal_distance);
  ASSERT_EQ(ra.plan.controls.size(), rb.plan.controls.size());
  for (size_t i = 0; i < ra.plan.controls.size(); ++i) {
    EXPECT_EQ(ra.plan.controls[i].control.vx, rb.plan.controls[i].control.vx);
    EXPECT_EQ(ra.plan.controls[i].control.wz, rb.plan.controls[i].control.wz);
  }
  EXPECT_NE(ra.goal_distance == rc.goal_distance &&
                ra.plan.controls.size() == rc.plan.controls.size() &&
                (ra.plan.controls.empty() ||
                 ra.plan.controls[0].control.vx == rc.plan.controls[0].control.vx),
            true);
}

TEST(KinodynamicPlannerTest, ApproachAndPushGoals) {
  const core::Scene scene = testing::Cylinders({{1.72, -0.25}, {1.45, 0.0}});
  const auto model = Model(scene);
  const sim::World start(*model);
  PlannerSettings s = Reach(PlannerKind::kRrt, 3);
  s.max_speed = s.max_turn_rate = 0.1;
  s.goal_bias = 0.6;
  KinodynamicPlanner planner(*model, s);
  // Stand 5.5 cm behind o1, facing +x.
  const ApproachGoal approach{{{1.395, 0.0, 0.0}}};
  const PlanResult a = planner.Solve(start.GetState(), approach, Iterations(4000));
  ASSERT_EQ(a.status, PlanStatus::kExact) << a.problem;
  sim::World w(*model);
  w.SetState(a.plan.end);
  EXPECT_EQ(GoalDistance(w, approach), 0.0);
  // Then push o1 into a 10 cm circle 12 cm further in.
  s.goal_bias = 0.5;
  KinodynamicPlanner pusher(*model, s);
  const PushGoal push{1, {1.57, 0.0}, kPushRadius, w.RobotPose()};
  const PlanResult p = pusher.Solve(a.plan.end, push, Iterations(4000));
  ASSERT_EQ(p.status, PlanStatus::kExact) << p.problem;
  w.SetState(p.plan.end);
  EXPECT_LE((w.ObjectPose(1).position() - core::Vec2(1.57, 0.0)).norm(), kPushRadius);
}

TEST(KinodynamicPlannerTest, ReplayRejectsADoctoredPlan) {
  const auto model = Model(testing::EasyScene());
  KinodynamicPlanner planner(*model, Reach(PlannerKind::kRrt, 1));
  const sim::World start(*model);
  const PlanResult r = planner.Solve(start.GetState(), ReachGoal{}, Iterations(3000));
  ASSERT_EQ(r.status, PlanStatus::kExact);
  Plan doctored = r.plan;
  doctored.controls.back().control = {-0.05, 0.0, 0.0};  // the last step now backs away
  EXPECT_THAT(ReplayProblem(*model, start.GetState(), doctored, ReachGoal{}, true),
              ::testing::HasSubstr("short of the reach goal"));
  Plan into_wall = r.plan;
  // Sideways into the y_min wall: the robot, or an object it drags along, meets the shelf.
  into_wall.controls.push_back({{0.0, -0.1, 0.0}, 5.0});
  EXPECT_THAT(
      ReplayProblem(*model, start.GetState(), into_wall, ReachGoal{}, false),
      ::testing::AllOf(::testing::HasSubstr("replay: control"), ::testing::HasSubstr("shelf")));
}

TEST(KinodynamicPlannerTest, InvalidStartAndCancel) {
  const auto model = Model(testing::EasyScene());
  KinodynamicPlanner planner(*model, Reach(PlannerKind::kRrt, 1));
  sim::World w(*model);
  w.SetObjectPose(1, {1.10, 0.0, 0.0});  // off the shelf
  const PlanResult invalid = planner.Solve(w.GetState(), ReachGoal{}, Iterations(10));
  EXPECT_EQ(invalid.status, PlanStatus::kInvalidStart);
  EXPECT_THAT(invalid.problem, ::testing::HasSubstr("left the shelf"));

  // A goal no plan can reach within the bounds, cancelled from another thread.
  std::atomic<bool> cancel{false};
  StopCondition stop;
  stop.cancel = &cancel;
  stop.budget_s = 60.0;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel = true;
  });
  w.Reset();
  const PlanResult cancelled = planner.Solve(w.GetState(), ApproachGoal{{{3.0, 3.0, 0.0}}}, stop);
  canceller.join();
  EXPECT_EQ(cancelled.status, PlanStatus::kCancelled);
  EXPECT_LT(cancelled.wall_s, 10.0);
}

TEST(KinodynamicPlannerTest, CpuBudgetStopsOnTheThreadsCpuClock) {
  const auto model = Model(testing::EasyScene());
  KinodynamicPlanner planner(*model, Reach(PlannerKind::kRrt, 1));
  const sim::World w(*model);
  StopCondition stop;
  stop.clock = core::BudgetClock::kCpu;
  stop.budget_s = 0.5;
  int ticks = 0;
  stop.on_progress = [&](double) { ++ticks; };
  const PlanResult r = planner.Solve(w.GetState(), ApproachGoal{{{3.0, 3.0, 0.0}}}, stop);
  EXPECT_EQ(r.status, PlanStatus::kNoSolution);
  EXPECT_GE(r.cpu_s, 0.5);
  EXPECT_GT(r.counts.propagations, 10u);
  EXPECT_EQ(ticks, 0);  // progress is reported once a second
}

}  // namespace
}  // namespace gf::worker::planning
