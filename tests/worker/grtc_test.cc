#include <chrono>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <core/robot_geometry.h>
#include <worker/grtc/grtc.h>
#include <worker/grtc/run_result_json.h>
#include <worker/grtc/sim_robot.h>
#include <worker/grtc/speculative_reach.h>
#include <worker/guidance/no_guidance.h>
#include <worker/guidance/remote_guidance.h>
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

// An operator somewhere else, as Guided-RTC sees one (our own seam): it waits for someone, hands
// out scripted answers, never answers past the script (it then returns only when the robot has
// solved the reach itself, or after a minute), and records the look-aheads it was given.
class FarOperator : public guidance::GuidanceSource {
 public:
  explicit FarOperator(std::vector<core::HighLevelAction> script) : script_(std::move(script)) {}
  std::string Name() const override { return "operator"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override { return {}; }
  bool WaitsForSomeone() const override { return true; }
  guidance::Decision Next(const guidance::Observation& obs) override {
    if (next_ < script_.size()) return {script_[next_++], 0.0, "scripted"};
    const core::Stopwatch waited;
    while (waited.wall_s() < 60.0 && !(obs.solved != nullptr && obs.solved->load()))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return {core::HighLevelAction::Reach(), 0.0, "silent"};
  }
  void LookAhead(const guidance::Observation& expected) override { lookaheads.push_back(expected); }
  void SolvedOnItsOwn() override { solved_on_its_own = true; }
  void RunEnded() override { ended = true; }

  std::vector<guidance::Observation> lookaheads;
  bool solved_on_its_own = false;
  bool ended = false;

 private:
  std::vector<core::HighLevelAction> script_;
  size_t next_ = 0;
};

TEST(GrtcTest, SpeculationFindsTheReachWhileTheOperatorIsSilentAndTheRunGoesOn) {
  const core::Scene scene = testing::Cylinders({{1.62, 0.0}});  // nothing in the way
  const auto model = Model(scene);
  FarOperator silent({});
  GrtcOptions o = Quick(1);
  o.speculate = true;
  const RunResult r = RunGrtc(*model, silent, o);
  ASSERT_TRUE(r.success) << r.failure_detail;
  EXPECT_TRUE(r.solved_while_waiting);
  EXPECT_EQ(r.speculations, 1);
  EXPECT_GT(r.speculating_s, 0.0);
  EXPECT_LT(r.speculating_s, 60.0);  // it did not wait for the silent operator's minute
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.actions[0].source, "speculation");
  EXPECT_TRUE(r.actions[0].action.is_reach());
  EXPECT_EQ(r.reach_status, "exact");
  ASSERT_FALSE(r.planning_calls.empty());
  EXPECT_EQ(r.planning_calls[0].phase, "speculative_reach");
  EXPECT_EQ(r.planning_calls[0].status, "exact");
  EXPECT_TRUE(silent.ended);
  const nlohmann::json j = nlohmann::json::parse(RunResultJson(r, scene));
  EXPECT_EQ(j["requests"]["solved_while_waiting"], true);
  EXPECT_EQ(j["overlap"]["speculate"], true);
  EXPECT_NEAR(j["time_split"]["idle_s"].get<double>(), 0.0, 0.05);
}

TEST(GrtcTest, AReachFoundFirstIsExecutedWithoutAskingForGuidance) {
  const core::Scene scene = testing::Cylinders({{1.62, 0.0}});  // nothing in the way
  const auto model = Model(scene);
  guidance::ScriptedGuidance script({{core::HighLevelAction::Push(0, {1.6, 0.1}), 3.0}});
  GrtcOptions o = Quick(1);
  o.reach_first_s = 30.0;
  const RunResult r = RunGrtc(*model, script, o);
  ASSERT_TRUE(r.success) << r.failure_detail;
  EXPECT_TRUE(r.solved_first);
  EXPECT_FALSE(r.solved_while_waiting);
  EXPECT_EQ(r.reach_first_s, 30.0);
  EXPECT_EQ(r.guidance_time_s, 0.0);  // the script was never asked
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.actions[0].source, "reach_first");
  EXPECT_TRUE(r.actions[0].action.is_reach());
  ASSERT_EQ(r.planning_calls.size(), 1u);
  EXPECT_EQ(r.planning_calls[0].phase, "reach_first");
  EXPECT_EQ(r.planning_calls[0].status, "exact");
  EXPECT_NEAR(r.planning_time_s, r.phases.reach_s, 1e-9);
  const nlohmann::json j = nlohmann::json::parse(RunResultJson(r, scene));
  EXPECT_EQ(j["reach_first"]["limit_s"], 30.0);
  EXPECT_EQ(j["reach_first"]["solved"], true);
}

TEST(GrtcTest, WithLookAheadTheFirstActionIsAskedAsTheReachFirstBegins) {
  const core::Scene scene = testing::Cylinders({{1.62, 0.0}});  // nothing in the way
  const auto model = Model(scene);
  FarOperator silent({});
  GrtcOptions o = Quick(1);
  o.reach_first_s = 30.0;
  o.lookahead = true;
  const RunResult r = RunGrtc(*model, silent, o);
  ASSERT_TRUE(r.success) << r.failure_detail;
  EXPECT_TRUE(r.solved_first);
  ASSERT_EQ(silent.lookaheads.size(), 1u);  // asked before the try, on the scene as it stands
  const guidance::Observation& asked = silent.lookaheads[0];
  EXPECT_EQ(asked.expected_after, "its first try at the reach (30 s) fails");
  EXPECT_EQ(asked.actions_so_far, 0u);
  EXPECT_FALSE(asked.last_action.has_value());
  EXPECT_DOUBLE_EQ(asked.time_left_s, r.time_limit_s - 30.0);
  // The reach found first withdraws it as solved on its own.
  EXPECT_TRUE(silent.solved_on_its_own);
  EXPECT_TRUE(silent.ended);
}

TEST(GrtcTest, AReachFirstThatFailsLeavesTheRestOfTheBudgetToGuidance) {
  // S1: no plain reach within 300 iterations a call.
  const core::Scene scene = testing::PaperScene(1);
  const auto model = Model(scene);
  guidance::ScriptedGuidance script({{core::HighLevelAction::Reach(), 2.0}});
  GrtcOptions o = Quick(1);
  o.max_iterations_per_call = 300;
  o.reach_first_s = 10.0;
  const RunResult r = RunGrtc(*model, script, o);
  EXPECT_FALSE(r.solved_first);
  ASSERT_EQ(r.planning_calls.size(), 2u);
  EXPECT_EQ(r.planning_calls[0].phase, "reach_first");
  EXPECT_NE(r.planning_calls[0].status, "exact");
  EXPECT_EQ(r.planning_calls[1].phase, "reach");
  ASSERT_EQ(r.actions.size(), 1u);  // then the script was asked, and answered "reach"
  EXPECT_EQ(r.actions[0].source, "scripted");
  EXPECT_GE(r.guidance_time_s, 2.0);
  EXPECT_NEAR(r.phases.reach_s, r.planning_calls[0].duration_s + r.planning_calls[1].duration_s,
              1e-9);

  // Without guidance there is nothing to try it before: one reach, as the baselines plan it.
  guidance::NoGuidance none;
  const RunResult plain = RunGrtc(*model, none, o);
  EXPECT_EQ(plain.reach_first_s, 0.0);
  ASSERT_EQ(plain.planning_calls.size(), 1u);
  EXPECT_EQ(plain.planning_calls[0].phase, "reach");
}

TEST(GrtcTest, LookAheadAsksOnTheExpectedSceneThenOnThePlannedOne) {
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.50, 0.0}});
  const auto model = Model(scene);
  FarOperator op({core::HighLevelAction::Push(1, {1.50, 0.20}), core::HighLevelAction::Reach()});
  GrtcOptions o = Quick(2);
  o.lookahead = true;
  const RunResult r = RunGrtc(*model, op, o);
  ASSERT_GE(r.actions.size(), 1u);
  ASSERT_EQ(r.actions[0].outcome, core::ActionOutcome::kSucceeded) << r.actions[0].note;
  ASSERT_EQ(op.lookaheads.size(), 2u);
  EXPECT_EQ(op.lookaheads[0].expected_after, "push o1 -> (1.500, 0.200) succeeds");
  EXPECT_DOUBLE_EQ(op.lookaheads[0].objects[1].y, 0.20);
  EXPECT_EQ(op.lookaheads[1].expected_after, "push o1 -> (1.500, 0.200) as planned");
  // The planned end puts the object in its target region, where the push really left it.
  EXPECT_LT((op.lookaheads[1].objects[1].position() - core::Vec2(1.50, 0.20)).norm(), 0.1);
  EXPECT_EQ(op.lookaheads[1].actions_so_far, 1u);
  EXPECT_TRUE(r.lookahead);
}

TEST(SimRobotTest, PacedExecutionTakesTheMotionsOwnTimeUntilCancelled) {
  const auto model = Model(testing::Cylinders({{1.70, 0.0}}));
  const std::vector<sim::ControlSegment> forward = {{{0.02, 0.0, 0.0}, 0.5}};
  std::atomic<bool> cancel{false};
  SimRobot paced(*model, {}, core::ExecutionPace::kRealtime, &cancel);
  const core::Stopwatch half_second;
  ASSERT_TRUE(paced.Execute(forward, {}).ok());
  EXPECT_GE(half_second.wall_s(), 0.5);  // a real robot's 0.5 s
  // A cancel ends the pacing: 20 s of motion do not take 20 s.
  const std::vector<sim::ControlSegment> long_wait = {{{0.0, 0.0, 0.0}, 20.0}};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel = true;
  });
  const core::Stopwatch cancelled;
  paced.Execute(long_wait, {});
  canceller.join();
  EXPECT_LT(cancelled.wall_s(), 10.0);
  // Unpaced, the same world ends in the same state: pacing changes the time, not the motion.
  SimRobot fast(*model, {});
  fast.Execute(forward, {});
  SimRobot slow(*model, {}, core::ExecutionPace::kRealtime);
  slow.Execute(forward, {});
  EXPECT_DOUBLE_EQ(fast.world().RobotPose().x, slow.world().RobotPose().x);
}

TEST(SpeculativeReachTest, StopCancelsASearchThatHasNotFoundTheReach) {
  const auto model = Model(testing::PaperScene(7));  // no reach in a fraction of a second
  planning::PlannerSettings settings;
  settings.max_speed = 0.05;
  settings.max_turn_rate = 0.05;
  settings.goal_bias = 0.1;
  const sim::WorldState q = sim::World(*model).GetState();
  SpeculativeReach speculation(*model, settings, q, 300.0, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const planning::PlanResult r = speculation.Stop();
  EXPECT_FALSE(speculation.found().load());
  EXPECT_NE(r.status, planning::PlanStatus::kExact);
  EXPECT_LT(speculation.wall_s(), 30.0);  // cancelled, not run to its 300 s budget
}

}  // namespace
}  // namespace gf::worker::grtc
