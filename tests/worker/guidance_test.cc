#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <core/statistics.h>
#include <worker/geometry/corridor.h>
#include <worker/guidance/corridor_clearing.h>
#include <worker/guidance/guidance_factory.h>
#include <worker/guidance/heuristic_guidance.h>
#include <worker/guidance/namo_guidance.h>
#include <worker/guidance/scripted_guidance.h>
#include <worker/guidance/synthetic_operator.h>

#include "worker_scenes.h"

namespace gf::worker::guidance {
namespace {

Observation Observe(const core::Scene& scene) {
  Observation obs;
  obs.scene = &scene;
  obs.robot = scene.robot;
  for (const auto& o : scene.objects) obs.objects.push_back(o.pose);
  obs.time_left_s = 300.0;
  return obs;
}

// Whether `target` is a legal place for `object`: on the shelf, on no other object.
bool Legal(const core::Scene& scene, const Observation& obs, size_t object,
           const core::Vec2& target) {
  return geometry::FreePlacement(scene, obs.objects, object, target, 0.0, {}, 0.0);
}

TEST(HeuristicGuidanceTest, PushesTheFirstBlockerOffTheProbe) {
  const core::Scene scene =
      testing::Cylinders({{1.70, 0.0}, {1.60, -0.04}, {1.45, -0.10}, {1.45, 0.15}});
  HeuristicGuidance heuristic(7);
  const Observation obs = Observe(scene);
  const Decision d = heuristic.Next(obs);
  ASSERT_FALSE(d.action.is_reach()) << d.note;
  EXPECT_EQ(d.action.object, 2u);  // o2 at (1.45, -0.10) is met first
  EXPECT_TRUE(Legal(scene, obs, 2, d.action.target));
  EXPECT_LE((d.action.target - obs.objects[2].position()).cwiseAbs().maxCoeff(), 0.3 + 1e-12);
  EXPECT_GE((d.action.target - obs.objects[2].position()).norm(), 0.2);
  const geometry::Corridor probe = geometry::StraightReach(scene, scene.robot, {1.70, 0.0});
  EXPECT_GE(geometry::GapToCorridor(
                probe, core::FootprintAt(scene.objects[2],
                                         {d.action.target.x(), d.action.target.y(), 0.0})),
            0.0);
  // Seeded: the same seed proposes the same target.
  HeuristicGuidance again(7);
  EXPECT_EQ(again.Next(obs).action.target, d.action.target);
}

TEST(HeuristicGuidanceTest, ReachesWhenTheProbeIsClear) {
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.45, 0.20}});
  HeuristicGuidance heuristic(1);
  EXPECT_TRUE(heuristic.Next(Observe(scene)).action.is_reach());
}

TEST(SyntheticOperatorTest, PushesTheFirstBlockerSidewaysIntoFreeSpace) {
  const core::Scene scene =
      testing::Cylinders({{1.70, 0.0}, {1.60, -0.04}, {1.45, -0.10}, {1.45, 0.15}});
  SyntheticOperator op(3);
  const Observation obs = Observe(scene);
  const Decision d = op.Next(obs);
  ASSERT_FALSE(d.action.is_reach());
  EXPECT_EQ(d.action.object, 2u);
  EXPECT_TRUE(Legal(scene, obs, 2, d.action.target));
  EXPECT_GT(d.extra_time_s, 0.0);
  EXPECT_THAT(d.note, ::testing::HasSubstr("o2 blocks the corridor"));
}

TEST(SyntheticOperatorTest, ReachesWhenHalfTheRunsBudgetIsGone) {
  const core::Scene scene =
      testing::Cylinders({{1.70, 0.0}, {1.60, -0.04}, {1.45, -0.10}, {1.45, 0.15}});
  SyntheticOperator::Options options;
  options.sd_decision_s = 1e-9;  // every decision takes 2.8 s
  SyntheticOperator op(3, options);
  Observation obs = Observe(scene);
  obs.time_left_s = 120.0;  // the run's first request: its budget
  EXPECT_FALSE(op.Next(obs).action.is_reach());
  obs.time_left_s = 63.0;  // 60.2 s left once it has decided: still clearing
  EXPECT_FALSE(op.Next(obs).action.is_reach());
  obs.time_left_s = 62.5;  // 59.7 s left once it has decided
  const Decision d = op.Next(obs);
  EXPECT_TRUE(d.action.is_reach());
  EXPECT_THAT(d.note, ::testing::HasSubstr("60 s of 120 s left: reaching for the goal now"));
  // The next run, on a 100 s budget, starts clearing again.
  obs.time_left_s = 100.0;
  EXPECT_FALSE(op.Next(obs).action.is_reach());
}

TEST(SyntheticOperatorTest, NeverTargetsOffTheShelfOrOnAnotherObject) {
  // Every paper scene, and after each proposal a failure, so that it works through its fallbacks.
  for (int n = 1; n <= 10; ++n) {
    const core::Scene scene = testing::PaperScene(n);
    SyntheticOperator op(static_cast<uint64_t>(n));
    Observation obs = Observe(scene);
    for (int k = 0; k < 12; ++k) {
      const Decision d = op.Next(obs);
      if (d.action.is_reach()) break;
      ASSERT_LT(d.action.object, scene.objects.size());
      EXPECT_FALSE(scene.objects[d.action.object].goal);
      EXPECT_TRUE(Legal(scene, obs, d.action.object, d.action.target))
          << scene.name << " proposal " << k;
      obs.last_outcome = core::ActionOutcome::kPushFailed;
      obs.actions_so_far++;
    }
  }
}

TEST(SyntheticOperatorTest, AfterAFailureAnotherTargetOrObject) {
  const core::Scene scene =
      testing::Cylinders({{1.70, 0.0}, {1.60, -0.04}, {1.45, -0.10}, {1.45, 0.15}});
  SyntheticOperator op(5);
  Observation obs = Observe(scene);
  const Decision first = op.Next(obs);
  obs.last_outcome = core::ActionOutcome::kApproachFailed;
  obs.actions_so_far = 1;
  const Decision second = op.Next(obs);
  ASSERT_FALSE(second.action.is_reach());
  EXPECT_TRUE(second.action.object != first.action.object ||
              (second.action.target - first.action.target).norm() >= 0.05);
  // Two failures on o2: it moves on to the next blocker, o1.
  obs.actions_so_far = 2;
  const Decision third = op.Next(obs);
  ASSERT_FALSE(third.action.is_reach());
  EXPECT_EQ(third.action.object, 1u);
}

// One operator serves a robot's runs one after another (the fleet keeps one per robot): a new
// run's first request forgets the failures of the runs before.
TEST(SyntheticOperatorTest, ANewRunForgetsTheFailuresOfTheRunsBefore) {
  const core::Scene scene =
      testing::Cylinders({{1.70, 0.0}, {1.60, -0.04}, {1.45, -0.10}, {1.45, 0.15}});
  SyntheticOperator op(5);
  Observation obs = Observe(scene);
  const Decision first = op.Next(obs);
  ASSERT_FALSE(first.action.is_reach());
  EXPECT_EQ(first.action.object, 2u);
  obs.last_outcome = core::ActionOutcome::kApproachFailed;
  obs.actions_so_far = 1;
  (void)op.Next(obs);
  obs.actions_so_far = 2;
  EXPECT_EQ(op.Next(obs).action.object, 1u);  // o2 failed twice: the next blocker
  const Decision next_run = op.Next(Observe(scene));
  ASSERT_FALSE(next_run.action.is_reach());
  EXPECT_EQ(next_run.action.object, 2u);
  EXPECT_LT((next_run.action.target - first.action.target).norm(), 1e-9);
}

TEST(SyntheticOperatorTest, DecisionTimesMatchThePaperCalibration) {
  SyntheticOperator op(11);
  std::vector<double> times;
  for (int i = 0; i < 4000; ++i) times.push_back(op.DrawDecisionTime());
  EXPECT_NEAR(core::Mean(times), 2.8, 0.15);
  EXPECT_NEAR(core::SampleStdDev(times), 2.0, 0.3);
  for (double t : times) EXPECT_GT(t, 0.0);
}

TEST(SyntheticOperatorTest, SwitchingRobotsCostsTime) {
  SyntheticOperator::Options options;
  options.switching_cost_s = 100.0;
  SyntheticOperator op(2, options);
  const core::Scene scene = testing::EasyScene();
  Observation obs = Observe(scene);
  obs.robot_id = "r1";
  EXPECT_LT(op.Next(obs).extra_time_s, 100.0);
  obs.robot_id = "r2";
  EXPECT_GE(op.Next(obs).extra_time_s, 100.0);
}

TEST(SyntheticOperatorTest, TakesASuggestionThatAgreesQuicklyAndSaysHowItAnswered) {
  const core::Scene scene =
      testing::Cylinders({{1.70, 0.0}, {1.60, -0.04}, {1.45, -0.10}, {1.45, 0.15}});
  const Observation plain = Observe(scene);
  // Its own choice first, from a twin with the same seed: the suggestion to compare with.
  const Decision own = SyntheticOperator(3).Next(plain);
  ASSERT_FALSE(own.action.is_reach());
  std::vector<double> taken, changed, ignored;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    Observation obs = plain;
    SyntheticOperator agreeing(seed), editing(seed), ignoring(seed);
    obs.suggestion = core::HighLevelAction::Push(
        own.action.object, own.action.target + core::Vec2(0.03, 0.0));  // within 5 cm
    const Decision a = agreeing.Next(obs);
    EXPECT_EQ(a.basis, "suggestion");
    EXPECT_DOUBLE_EQ(a.action.target.x(), obs.suggestion->target.x());  // sent as suggested
    taken.push_back(a.extra_time_s);
    obs.suggestion = core::HighLevelAction::Push(own.action.object, {1.70, 0.25});
    const Decision c = editing.Next(obs);
    EXPECT_EQ(c.basis, "changed");
    changed.push_back(c.extra_time_s);
    obs.suggestion = core::HighLevelAction::Reach();
    const Decision i = ignoring.Next(obs);
    EXPECT_EQ(i.basis, "own");
    ignored.push_back(i.extra_time_s);
    // Without a suggestion the same seed decides in the same time as when ignoring one.
    EXPECT_DOUBLE_EQ(SyntheticOperator(seed).Next(plain).extra_time_s, i.extra_time_s);
  }
  EXPECT_NEAR(core::Mean(taken), 1.55, 0.15);  // the model's assumption (synthetic_operator.h)
  EXPECT_NEAR(core::Mean(changed), 2.8, 0.4);
  EXPECT_NEAR(core::Mean(ignored), 2.8, 0.4);
}

// The robots' suggestion is the synthetic operator's own rule: through a run of failed pushes on
// every paper scene, the suggester (deciding at once, its own memory) proposes what the operator
// then decides, and the operator takes each one as suggested.
TEST(CorridorClearingTest, SuggestsWhatTheSyntheticOperatorWouldChooseAndDecidesAtOnce) {
  int taken = 0;
  for (int n = 1; n <= 10; ++n) {
    const core::Scene scene = testing::PaperScene(n);
    CorridorClearing suggester;
    SyntheticOperator op(static_cast<uint64_t>(n));
    Observation obs = Observe(scene);
    obs.time_left_s = 120.0;
    for (int k = 0; k < 8; ++k) {
      const Decision s = suggester.Next(obs);
      EXPECT_EQ(s.extra_time_s, 0.0);
      obs.suggestion = s.action;
      obs.suggestion_note = s.note;
      const Decision d = op.Next(obs);
      EXPECT_EQ(d.basis, "suggestion") << scene.name << " request " << k << ": " << s.note;
      EXPECT_EQ(d.action.is_reach(), s.action.is_reach());
      if (d.basis == "suggestion") ++taken;
      if (d.action.is_reach()) break;
      obs.last_action = d.action;
      obs.last_outcome = core::ActionOutcome::kPushFailed;
      obs.actions_so_far++;
    }
  }
  EXPECT_GT(taken, 20);
  auto made = MakeGuidance("corridor", testing::PaperScene(1), 1);
  ASSERT_TRUE(made.ok()) << made.message();
  EXPECT_EQ((*made)->Name(), "corridor");
}

TEST(NamoGuidanceTest, MovesBlockersOutOfTheSweptVolumeLastPlannedFirst) {
  // One blocker on the reach, plenty of room.
  const core::Scene scene = testing::Cylinders({{1.70, 0.0}, {1.55, -0.06}});
  NamoGuidance namo;
  const Observation obs = Observe(scene);
  const Decision d = namo.Next(obs);
  ASSERT_FALSE(d.action.is_reach()) << d.note;
  EXPECT_EQ(d.action.object, 1u);
  const geometry::Corridor reach = geometry::StraightReach(scene, scene.robot, {1.70, 0.0});
  EXPECT_GE(geometry::GapToCorridor(
                reach, core::FootprintAt(scene.objects[1],
                                         {d.action.target.x(), d.action.target.y(), 0.0})),
            0.0);
}

TEST(NamoGuidanceTest, SaysHowItFailsInThePapersClutter) {
  int failed = 0;
  for (int n = 1; n <= 10; ++n) {
    const core::Scene scene = testing::PaperScene(n);
    NamoGuidance namo;
    const Decision d = namo.Next(Observe(scene));
    if (d.action.is_reach() && d.note.starts_with("NAMO failed: ")) {
      ++failed;
      EXPECT_THAT(d.note, ::testing::HasSubstr("outside the accumulated swept volume"));
    }
  }
  EXPECT_GT(failed, 0);
}

TEST(ScriptedGuidanceTest, ReplaysAFileThenReaches) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("gf_script_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path)
      << R"({"actions": [{"object": "o1", "target": [1.6, 0.1], "decision_time_s": 3.5},
                                         {"reach": true}]})";
  const core::Scene scene = testing::EasyScene();
  auto script = ScriptedGuidance::Load(path, scene);
  ASSERT_TRUE(script.ok()) << script.message();
  const Decision first = (*script)->Next(Observe(scene));
  EXPECT_EQ(first.action.object, 1u);
  EXPECT_EQ(first.action.target, core::Vec2(1.6, 0.1));
  EXPECT_DOUBLE_EQ(first.extra_time_s, 3.5);
  EXPECT_TRUE((*script)->Next(Observe(scene)).action.is_reach());
  EXPECT_TRUE((*script)->Next(Observe(scene)).action.is_reach());
  std::ofstream(path) << R"({"actions": [{"object": "o9", "target": [1.6, 0.1]}]})";
  const auto bad = ScriptedGuidance::Load(path, scene);
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.message(),
              ::testing::HasSubstr("actions[0].object: the scene has no object \"o9\""));
  std::filesystem::remove(path);
}

TEST(GuidanceFactoryTest, KnownNamesAndAClearErrorOtherwise) {
  const core::Scene scene = testing::EasyScene();
  for (const char* name : {"none", "heuristic", "namo", "synthetic"}) {
    auto source = MakeGuidance(name, scene, 1);
    ASSERT_TRUE(source.ok()) << name;
    EXPECT_EQ((*source)->Name(), name);
  }
  const auto bad = MakeGuidance("oracle", scene, 1);
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.message(),
              ::testing::HasSubstr("unknown guidance 'oracle'; expected one of none, heuristic"));
  EXPECT_FALSE(MakeGuidance("scripted:/nonexistent.json", scene, 1).ok());
}

}  // namespace
}  // namespace gf::worker::guidance
