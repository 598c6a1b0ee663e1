#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <core/robot_geometry.h>
#include <worker/grtc/grtc.h>
#include <worker/grtc/run_result_json.h>
#include <worker/guidance/no_guidance.h>
#include <worker/guidance/scripted_guidance.h>
#include <worker/guidance/synthetic_operator.h>

#include "worker_scenes.h"

namespace gf::worker::grtc {
namespace {

std::unique_ptr<sim::WorldModel> Model(const core::Scene& scene) {
  auto model = sim::WorldModel::Create(scene, sim::PhysicsSettings::Fast());
  EXPECT_TRUE(model.ok()) << model.message();
  return std::move(model).value();
}

GrtcOptions Quick(uint64_t seed) {
  GrtcOptions o;
  o.seed = seed;
  o.time_limit_s = 120.0;
  o.clock = core::BudgetClock::kCpu;
  o.max_iterations_per_call = 2500;  // bit-reproducible
  return o;
}

TEST(GrtcTest, SyntheticGuidedRunSolvesTheEasySceneAndRecordsEverything) {
  const core::Scene scene = testing::EasyScene();
  const auto model = Model(scene);
  guidance::SyntheticOperator op(1);
  const RunResult r = RunGrtc(*model, op, Quick(1));
  ASSERT_TRUE(r.success) << r.failure_detail;
  EXPECT_EQ(r.failure, RunFailure::kNone);
  ASSERT_FALSE(r.actions.empty());
  EXPECT_TRUE(r.actions.back().action.is_reach());
  EXPECT_EQ(r.actions_proposed, static_cast<int>(r.actions.size()) - 1);
  EXPECT_GT(r.guidance_time_s, 0.0);  // the synthetic operator's thinking time counts
  EXPECT_NEAR(r.planning_time_s,
              r.phases.guidance_s + r.phases.approach_s + r.phases.push_s + r.phases.reach_s, 1e-9);
  EXPECT_EQ(r.guidance, "synthetic");
  EXPECT_EQ(r.seed, 1u);
  // The executed state is valid with the goal in the gripper.
  const core::Pose2 goal = r.final_objects[0];
  EXPECT_EQ(core::GraspDistance(scene.hand, r.final_robot, goal.position()), 0.0);

  const nlohmann::json j = nlohmann::json::parse(RunResultJson(r, scene));
  for (const char* key : {"success", "failure", "planning_time_s", "guidance_time_s",
                          "actions_proposed", "actions_succeeded", "seed", "budget_clock", "phases",
                          "actions", "final_state", "hand", "physics", "propagation"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["budget_clock"], "cpu");
  EXPECT_EQ(j["hand"], "prototype");
  // Every planning call's propagations add up to the run's, and each was counted by its rule.
  uint64_t propagations = 0;
  for (const auto& call : j["planning_calls"])
    propagations += call["propagation"]["propagations"].get<uint64_t>();
  EXPECT_EQ(j["propagation"]["propagations"].get<uint64_t>(), propagations);
  EXPECT_GT(propagations, 0u);
  EXPECT_TRUE(j["propagation"]["rejected"].contains("shelf_force"));
  EXPECT_TRUE(j["failure"].is_null());
}

TEST(GrtcTest, IterationLimitedRunsRepeat) {
  const auto model = Model(testing::EasyScene());
  guidance::SyntheticOperator a(4), b(4);
  const RunResult ra = RunGrtc(*model, a, Quick(4));
  const RunResult rb = RunGrtc(*model, b, Quick(4));
  // Timings are measured, so they differ; every decision and every state does not.
  EXPECT_EQ(ra.success, rb.success);
  ASSERT_EQ(ra.actions.size(), rb.actions.size());
  for (size_t i = 0; i < ra.actions.size(); ++i) {
    EXPECT_EQ(ra.actions[i].action.object, rb.actions[i].action.object);
    EXPECT_EQ(ra.actions[i].action.target, rb.actions[i].action.target);
    EXPECT_EQ(ra.actions[i].outcome, rb.actions[i].outcome);
  }
  EXPECT_EQ(ra.final_robot, rb.final_robot);
  EXPECT_EQ(ra.final_objects, rb.final_objects);
}

TEST(GrtcTest, NoGuidanceIsPlainKinodynamicPlanning) {
  const auto model = Model(testing::EasyScene());
  guidance::NoGuidance none;
  // KPIECE: RRT's 2500 iterations end the reach about a centimetre short of the prototype hand's
  // 4 cm-deep grasp region on this scene.
  GrtcOptions options = Quick(2);
  options.planner = planning::PlannerKind::kKpiece;
  const RunResult r = RunGrtc(*model, none, options);
  EXPECT_TRUE(r.success) << r.failure_detail;
  EXPECT_EQ(r.actions_proposed, 0);
  EXPECT_EQ(r.phases.approach_s + r.phases.push_s, 0.0);
}

TEST(GrtcTest, InvalidActionsAreRejectedAndTheRunGoesOn) {
  const core::Scene scene = testing::EasyScene();
  const auto model = Model(scene);
  guidance::ScriptedGuidance script(
      {{core::HighLevelAction::Push(0, {1.6, 0.0}), 0.0},  // the goal
       {core::HighLevelAction::Push(1, {1.0, 0.0}), 0.0},  // off the shelf
       {core::HighLevelAction::Reach(), 0.0}});
  const RunResult r = RunGrtc(*model, script, Quick(3));
  ASSERT_EQ(r.actions.size(), 3u);
  EXPECT_EQ(r.actions[0].outcome, core::ActionOutcome::kRejected);
  EXPECT_EQ(r.actions[1].outcome, core::ActionOutcome::kRejected);
  EXPECT_TRUE(r.actions[2].action.is_reach());
}

TEST(GrtcTest, TheBudgetCountsTheOperatorsTime) {
  const auto model = Model(testing::EasyScene());
  guidance::ScriptedGuidance slow({{core::HighLevelAction::Push(1, {1.55, 0.2}), 500.0}});
  const RunResult r = RunGrtc(*model, slow, Quick(5));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, RunFailure::kTimeLimit);
  EXPECT_GE(r.guidance_time_s, 500.0);
}

TEST(GrtcTest, ARealityGapTurnsPlansIntoExecutionFailures) {
  // Observation noise of 2 cm: plans made on what the robot sees miss in the real world.
  const auto model = Model(testing::EasyScene());
  int execution_failures = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    guidance::NoGuidance none;
    GrtcOptions o = Quick(seed);
    o.reality_gap.pose_noise_m = 0.03;
    o.reality_gap.seed = seed;
    const RunResult r = RunGrtc(*model, none, o);
    execution_failures += r.failure == RunFailure::kExecution;
  }
  EXPECT_GT(execution_failures, 0);
}

}  // namespace
}  // namespace gf::worker::grtc
