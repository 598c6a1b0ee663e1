// The look-ahead's rules (lookahead.h) and RemoteGuidance over a scripted channel (our own seam):
// which answers stand, which requests are withdrawn and why, and how waiting is accounted.
#include <atomic>
#include <chrono>
#include <map>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <worker/guidance/lookahead.h>
#include <worker/guidance/observation_json.h>
#include <worker/guidance/remote_guidance.h>
#include <worker/guidance/scripted_guidance.h>

#include "worker_scenes.h"

namespace gf::worker::guidance {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

Observation Observe(const core::Scene& scene) {
  Observation obs;
  obs.robot_id = "r1";
  obs.scene = &scene;
  obs.robot = scene.robot;
  for (const auto& o : scene.objects) obs.objects.push_back(o.pose);
  obs.time_left_s = 300.0;
  return obs;
}

// The scene after `push` as it really turned out: `push`'s object at `ended`, one neighbour nudged.
Observation After(const Observation& before, const core::HighLevelAction& push, core::Vec2 ended,
                  core::ActionOutcome outcome) {
  Observation now = before;
  now.objects[push.object].x = ended.x();
  now.objects[push.object].y = ended.y();
  now.actions_so_far = before.actions_so_far + 1;
  now.last_outcome = outcome;
  now.last_action = push;
  return now;
}

const core::Scene& Scene() {
  // goal, o1 (pushed first), o2 (pushed next), o3 (a neighbour)
  static const core::Scene scene =
      testing::Cylinders({{1.70, 0.0}, {1.55, 0.0}, {1.60, 0.12}, {1.45, -0.15}});
  return scene;
}

TEST(LookaheadTest, TheExpectedSceneHasThePushedObjectAtItsTargetAndSaysSo) {
  const Observation now = Observe(Scene());
  const auto push = core::HighLevelAction::Push(1, {1.55, 0.25});
  const Observation shown = ExpectedAfter(now, push, 250.0);
  EXPECT_DOUBLE_EQ(shown.objects[1].x, 1.55);
  EXPECT_DOUBLE_EQ(shown.objects[1].y, 0.25);
  EXPECT_DOUBLE_EQ(shown.objects[2].y, now.objects[2].y);
  EXPECT_EQ(shown.actions_so_far, 1u);
  EXPECT_EQ(shown.last_outcome, core::ActionOutcome::kSucceeded);
  EXPECT_EQ(shown.time_left_s, 250.0);
  EXPECT_EQ(shown.expected_after, "push o1 -> (1.550, 0.250) succeeds");
  // It travels to the operators with what it expects.
  auto parsed = ObservationFromJson(ObservationToJson(shown));
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  EXPECT_EQ(parsed->observation.expected_after, shown.expected_after);
  ASSERT_TRUE(parsed->observation.last_action.has_value());
  EXPECT_EQ(parsed->observation.last_action->object, 1u);
}

TEST(LookaheadTest, AFailedPushMakesTheLookAheadMootWhateverItsAnswer) {
  const Observation now = Observe(Scene());
  const auto push = core::HighLevelAction::Push(1, {1.55, 0.25});
  const Observation shown = ExpectedAfter(now, push, 250.0);
  EXPECT_FALSE(
      FailedExpectation(shown, After(now, push, {1.56, 0.22}, core::ActionOutcome::kSucceeded)));
  const auto failed =
      FailedExpectation(shown, After(now, push, {1.55, 0.05}, core::ActionOutcome::kPushFailed));
  ASSERT_TRUE(failed);
  EXPECT_EQ(*failed, "the push of o1 did not succeed (push_failed)");
}

TEST(LookaheadTest, AnAnswerStandsUnlessItsObjectMovedOrSomethingMovedIntoItsTarget) {
  const Observation now = Observe(Scene());
  const auto push = core::HighLevelAction::Push(1, {1.55, 0.25});
  const Observation shown = ExpectedAfter(now, push, 250.0);
  const auto next = core::HighLevelAction::Push(2, {1.70, 0.25});
  // The first push ended 7 cm from its target's centre, far from the next target: it stands.
  Observation real = After(now, push, {1.55, 0.18}, core::ActionOutcome::kSucceeded);
  EXPECT_FALSE(StaleAnswer(shown, real, next));
  EXPECT_FALSE(StaleAnswer(shown, real, core::HighLevelAction::Reach()));
  // The object the answer pushes was nudged 6 cm: no more than a push promises, it stands; 12 cm
  // is more: stale.
  Observation nudged = real;
  nudged.objects[2].x -= 0.06;
  EXPECT_FALSE(StaleAnswer(shown, nudged, next));
  nudged.objects[2].x -= 0.06;
  const auto moved = StaleAnswer(shown, nudged, next);
  ASSERT_TRUE(moved);
  EXPECT_EQ(*moved, "o2, the object to push, ended 0.120 m from where it was shown");
  // A neighbour moved 20 cm and ended in the next push's target: stale.
  Observation crowded = real;
  crowded.objects[3] = {1.68, 0.20, 0.0};
  const auto in_target = StaleAnswer(shown, crowded, next);
  ASSERT_TRUE(in_target);
  EXPECT_THAT(*in_target, StartsWith("o3 moved"));
  EXPECT_THAT(*in_target, HasSubstr("from the push's target"));
  // A neighbour moved as far, but away from the target: it stands.
  Observation moved_away = real;
  moved_away.objects[3] = {1.45, -0.35, 0.0};
  EXPECT_FALSE(StaleAnswer(shown, moved_away, next));
}

// An unanswered look-ahead is asked again when an object other than the one pushed ended more than
// a push promises from where it was shown; the pushed object may land anywhere in its region.
TEST(LookaheadTest, AnUnansweredLookAheadIsAskedAgainWhenTheSceneDrifted) {
  const Observation now = Observe(Scene());
  const auto push = core::HighLevelAction::Push(1, {1.55, 0.25});
  const Observation shown = ExpectedAfter(now, push, 250.0);
  Observation real = After(now, push, {1.49, 0.17}, core::ActionOutcome::kSucceeded);
  EXPECT_FALSE(DriftedScene(shown, real));  // o1 10 cm from its target's centre: as expected
  real.objects[2].y += 0.09;
  EXPECT_FALSE(DriftedScene(shown, real));  // o2 nudged 9 cm: within what a push promises
  real.objects[2].y += 0.03;
  const auto drifted = DriftedScene(shown, real);
  ASSERT_TRUE(drifted);
  EXPECT_EQ(*drifted, "o2 ended 0.120 m from where it was shown");
}

// A channel whose operators answer as scripted: by request number (1, 2, ...), at once or after a
// delay; requests without a script stay unanswered until Wait's `not_needed` or timeout.
class ScriptedChannel : public GuidanceChannel {
 public:
  static Reply Ending(Outcome outcome) {
    Reply r;
    r.outcome = outcome;
    return r;
  }
  struct Script {
    Reply reply;
    double delay_s = 0.0;
  };
  std::map<int, Script> scripts;
  std::vector<Observation> sent;
  std::vector<std::pair<std::string, std::string>> withdrawn;  // id, reason

  std::string Send(const Observation& observation, const std::string& json) override {
    sent.push_back(observation);
    EXPECT_TRUE(ObservationFromJson(json).ok());
    return "r1/j/" + std::to_string(sent.size());
  }
  Reply Wait(const std::string& id, double timeout_s,
             const std::atomic<bool>* not_needed) override {
    const int n = std::stoi(id.substr(id.rfind('/') + 1));
    const auto started = std::chrono::steady_clock::now();
    auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    };
    auto it = scripts.find(n);
    while (true) {
      if (it != scripts.end() && elapsed() >= it->second.delay_s) return it->second.reply;
      if (not_needed != nullptr && not_needed->load()) return Ending(Outcome::kNotNeeded);
      if (elapsed() >= timeout_s) return Ending(Outcome::kTimedOut);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  void Withdraw(const std::string& id, const std::string& reason) override {
    withdrawn.emplace_back(id, reason);
  }
};

GuidanceChannel::Reply Push(const std::string& object, core::Vec2 target, double decision_s) {
  GuidanceChannel::Reply r;
  r.outcome = GuidanceChannel::Outcome::kAnswered;
  r.reach = false;
  r.object = object;
  r.target = target;
  r.operator_id = "op";
  r.decision_s = decision_s;
  return r;
}

GuidanceChannel::Reply Reach(double decision_s) {
  GuidanceChannel::Reply r = Push("", {0.0, 0.0}, decision_s);
  r.reach = true;
  return r;
}

// The robot's first request on `now`, answered as its channel scripts it, and the look-ahead it
// then asks on the scene expected after that action; returns the first decision.
Decision FirstActionAndItsLookAhead(RemoteGuidance& remote, const Observation& now) {
  const Decision first = remote.Next(now);
  remote.LookAhead(ExpectedAfter(now, first.action, 250.0));
  return first;
}

TEST(RemoteGuidanceTest, ALookAheadAnswerThatStandsIsUsedWithoutWaitingForIt) {
  ScriptedChannel channel;
  channel.scripts[1] = {Push("o1", {1.55, 0.25}, 0.05), 0.05};
  channel.scripts[2] = {Reach(0.04), 0.0};
  RemoteGuidance remote(channel, core::BudgetClock::kCpu);
  const Observation now = Observe(Scene());
  const Decision first = remote.Next(now);
  ASSERT_FALSE(first.action.is_reach());
  EXPECT_EQ(first.request_id, "r1/j/1");
  EXPECT_GE(first.extra_time_s, 0.05);  // the CPU clock counts the wait
  remote.LookAhead(ExpectedAfter(now, first.action, 250.0));
  ASSERT_EQ(channel.sent.size(), 2u);
  EXPECT_EQ(channel.sent[1].expected_after, "push o1 -> (1.550, 0.250) succeeds");

  const Decision second =
      remote.Next(After(now, first.action, {1.56, 0.21}, core::ActionOutcome::kSucceeded));
  EXPECT_TRUE(second.action.is_reach());
  EXPECT_EQ(second.request_id, "r1/j/2");
  EXPECT_THAT(second.note, HasSubstr("(look-ahead)"));
  EXPECT_EQ(channel.sent.size(), 2u);  // nothing asked again
  EXPECT_TRUE(channel.withdrawn.empty());
  const WaitAccount w = remote.Waiting();
  EXPECT_EQ(w.requests, 2);
  EXPECT_EQ(w.lookaheads_used, 1);
  EXPECT_NEAR(w.operator_s, 0.09, 1e-12);
  // The first wait was the operator's own time on it (0.05 s) and a little more: the paper's
  // idle is what is left.
  EXPECT_GE(w.waiting_s, 0.05);
  EXPECT_NEAR(w.paper_idle_s, w.waiting_s - 0.05, 0.02);
}

TEST(RemoteGuidanceTest, AFailedPushWithdrawsTheLookAheadAndAsksOnTheRealScene) {
  ScriptedChannel channel;
  channel.scripts[1] = {Push("o1", {1.55, 0.25}, 0.0), 0.0};
  channel.scripts[3] = {Reach(0.0), 0.0};
  RemoteGuidance remote(channel, core::BudgetClock::kWall);
  const Observation now = Observe(Scene());
  const Decision first = FirstActionAndItsLookAhead(remote, now);
  const Decision second =
      remote.Next(After(now, first.action, {1.55, 0.02}, core::ActionOutcome::kApproachFailed));
  ASSERT_EQ(channel.withdrawn.size(), 1u);
  EXPECT_EQ(channel.withdrawn[0].first, "r1/j/2");
  EXPECT_EQ(channel.withdrawn[0].second,
            "replaced by a request on the real scene: the push of o1 did not succeed "
            "(approach_failed)");
  ASSERT_EQ(channel.sent.size(), 3u);
  EXPECT_TRUE(channel.sent[2].expected_after.empty());
  EXPECT_EQ(channel.sent[2].last_outcome, core::ActionOutcome::kApproachFailed);
  EXPECT_THAT(channel.sent[2].replaces, HasSubstr("look-ahead r1/j/2 was withdrawn"));
  EXPECT_EQ(second.request_id, "r1/j/3");
  EXPECT_EQ(remote.Waiting().lookaheads_replaced, 1);
}

TEST(RemoteGuidanceTest, AStaleAnswerIsNotExecutedAndTheRobotAsksAgain) {
  ScriptedChannel channel;
  channel.scripts[1] = {Push("o1", {1.55, 0.25}, 0.0), 0.0};
  channel.scripts[2] = {Push("o2", {1.70, 0.25}, 0.0), 0.0};
  channel.scripts[3] = {Push("o2", {1.75, 0.28}, 0.0), 0.0};
  RemoteGuidance remote(channel, core::BudgetClock::kWall);
  const Observation now = Observe(Scene());
  const Decision first = FirstActionAndItsLookAhead(remote, now);
  Observation real = After(now, first.action, {1.56, 0.21}, core::ActionOutcome::kSucceeded);
  real.objects[2].y += 0.12;  // the push shoved o2, the look-ahead's object
  const Decision second = remote.Next(real);
  EXPECT_EQ(second.request_id, "r1/j/3");
  EXPECT_DOUBLE_EQ(second.action.target.x(), 1.75);
  EXPECT_TRUE(channel.withdrawn.empty());  // it was answered: nothing to withdraw
  ASSERT_EQ(channel.sent.size(), 3u);
  EXPECT_THAT(channel.sent[2].replaces,
              HasSubstr("the answer to look-ahead r1/j/2 was not used: o2, the object to push"));
  EXPECT_EQ(channel.sent[2].replaces_request, "r1/j/2");  // it takes the look-ahead's place
  EXPECT_EQ(remote.Waiting().lookaheads_discarded, 1);
}

// Unanswered when the robot needs it, on a scene that drifted from what it showed: withdrawn and
// asked again on the real scene at once, in its place, instead of answered on the wrong one.
TEST(RemoteGuidanceTest, AnUnansweredLookAheadOnADriftedSceneIsAskedAgainInItsPlace) {
  ScriptedChannel channel;
  channel.scripts[1] = {Push("o1", {1.55, 0.25}, 0.0), 0.0};
  channel.scripts[3] = {Reach(0.0), 0.0};
  RemoteGuidance remote(channel, core::BudgetClock::kWall);
  const Observation now = Observe(Scene());
  const Decision first = FirstActionAndItsLookAhead(remote, now);
  Observation real = After(now, first.action, {1.56, 0.21}, core::ActionOutcome::kSucceeded);
  real.objects[2].y += 0.12;  // the push shoved o2
  const Decision second = remote.Next(real);
  ASSERT_EQ(channel.withdrawn.size(), 1u);
  EXPECT_EQ(channel.withdrawn[0].first, "r1/j/2");
  EXPECT_EQ(channel.withdrawn[0].second,
            "replaced by a request on the real scene: o2 ended 0.120 m from where it was shown");
  ASSERT_EQ(channel.sent.size(), 3u);
  EXPECT_TRUE(channel.sent[2].expected_after.empty());
  EXPECT_EQ(channel.sent[2].replaces_request, "r1/j/2");
  EXPECT_TRUE(second.action.is_reach());
  EXPECT_EQ(remote.Waiting().lookaheads_replaced, 1);
  // The same look-ahead on a scene that did not drift is waited for as before.
  ScriptedChannel steady;
  steady.scripts[1] = {Push("o1", {1.55, 0.25}, 0.0), 0.0};
  steady.scripts[2] = {Reach(0.0), 0.05};
  RemoteGuidance patient(steady, core::BudgetClock::kWall);
  const Decision one = FirstActionAndItsLookAhead(patient, now);
  const Decision two =
      patient.Next(After(now, one.action, {1.56, 0.21}, core::ActionOutcome::kSucceeded));
  EXPECT_EQ(two.request_id, "r1/j/2");
  EXPECT_TRUE(steady.withdrawn.empty());
  EXPECT_EQ(patient.Waiting().lookaheads_used, 1);
}

TEST(RemoteGuidanceTest, ThePlannedPushKeepsAQuestionAndReasksAnAnswerThatWillNotStand) {
  ScriptedChannel channel;
  channel.scripts[1] = {Push("o1", {1.55, 0.25}, 0.0), 0.0};
  channel.scripts[3] = {Reach(0.0), 0.0};
  RemoteGuidance remote(channel, core::BudgetClock::kWall);
  const Observation now = Observe(Scene());
  const Decision first = FirstActionAndItsLookAhead(remote, now);
  std::vector<core::Pose2> planned = now.objects;
  planned[1] = {1.55, 0.16, 0.0};  // 9 cm short of the target's centre
  planned[2] = {1.60, 0.24, 0.0};  // o2 shoved 12 cm
  // Unanswered: the question stays, however far the plan says things move.
  remote.LookAhead(PredictedAfter(now, first.action, now.robot, planned, 240.0));
  EXPECT_EQ(channel.sent.size(), 2u);
  EXPECT_TRUE(channel.withdrawn.empty());
  // Now the operator answers it: push o2, which the plan moves 12 cm. A second prediction (the
  // same) finds the answer will not stand and asks again on the planned scene, before the robot
  // needs it.
  channel.scripts[2] = {Push("o2", {1.70, 0.25}, 0.0), 0.0};
  remote.LookAhead(PredictedAfter(now, first.action, now.robot, planned, 240.0));
  ASSERT_EQ(channel.sent.size(), 3u);
  EXPECT_EQ(channel.sent[2].expected_after, "push o1 -> (1.550, 0.250) as planned");
  EXPECT_EQ(channel.sent[2].replaces_request, "r1/j/2");
  EXPECT_THAT(channel.sent[2].replaces,
              HasSubstr("the answer to look-ahead r1/j/2 was not used: o2, the object to push"));
  Observation real = After(now, first.action, {1.55, 0.16}, core::ActionOutcome::kSucceeded);
  real.objects[2] = planned[2];
  const Decision second = remote.Next(real);
  EXPECT_TRUE(second.action.is_reach());
  EXPECT_EQ(second.request_id, "r1/j/3");
  EXPECT_EQ(remote.Waiting().lookaheads_used, 1);
  EXPECT_EQ(remote.Waiting().lookaheads_discarded, 1);
  EXPECT_EQ(remote.Waiting().lookaheads_replaced, 0);
}

TEST(RemoteGuidanceTest, ARobotThatSolvedTheReachWithdrawsItsRequestWithTheReason) {
  ScriptedChannel channel;  // nobody answers
  RemoteGuidance remote(channel, core::BudgetClock::kWall);
  Observation now = Observe(Scene());
  std::atomic<bool> solved{false};
  now.solved = &solved;
  std::thread planner([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    solved = true;
  });
  const Decision d = remote.Next(now);
  planner.join();
  EXPECT_EQ(d.note, kSolvedOnItsOwn);
  ASSERT_EQ(channel.withdrawn.size(), 1u);
  EXPECT_EQ(channel.withdrawn[0],
            std::make_pair(std::string("r1/j/1"), std::string(kSolvedOnItsOwn)));
  EXPECT_EQ(remote.Waiting().withdrawn_solved, 1);
  // No operator was on it: all of the wait is the paper's idle time.
  EXPECT_NEAR(remote.Waiting().paper_idle_s, remote.Waiting().waiting_s, 1e-12);
}

TEST(RemoteGuidanceTest, RequestsCarryTheSuggestionAndTheAnswerSaysItWasTaken) {
  ScriptedChannel channel;
  GuidanceChannel::Reply taken = Push("o1", {1.55, 0.25}, 0.0);
  taken.basis = "suggestion";
  channel.scripts[1] = {taken, 0.0};
  ScriptedGuidance suggester({{core::HighLevelAction::Push(1, {1.55, 0.25}), 0.0}});
  RemoteGuidance remote(channel, core::BudgetClock::kWall, &suggester);
  const Decision d = remote.Next(Observe(Scene()));
  ASSERT_EQ(channel.sent.size(), 1u);
  ASSERT_TRUE(channel.sent[0].suggestion.has_value());
  EXPECT_EQ(channel.sent[0].suggestion->object, 1u);
  EXPECT_EQ(d.basis, "suggestion");
  EXPECT_THAT(d.note, HasSubstr("[suggestion]"));
  EXPECT_EQ(remote.Waiting().suggestions_taken, 1);
  EXPECT_EQ(remote.Parameters().front().second, "scripted");
}

TEST(RemoteGuidanceTest, WithAFallbackTheRobotFollowsItsSuggestionWhenNoAnswerComes) {
  ScriptedChannel channel;  // nobody answers
  ScriptedGuidance suggester({{core::HighLevelAction::Push(2, {1.70, 0.25}), 0.0}});
  RemoteGuidance remote(channel, core::BudgetClock::kCpu, &suggester, /*fallback_after_s=*/0.05);
  const Decision d = remote.Next(Observe(Scene()));
  EXPECT_EQ(d.source, "fallback");  // never the operator's
  EXPECT_TRUE(d.basis.empty());
  ASSERT_FALSE(d.action.is_reach());
  EXPECT_EQ(d.action.object, 2u);
  EXPECT_GE(d.extra_time_s, 0.05);  // the wait counts
  ASSERT_EQ(channel.withdrawn.size(), 1u);
  EXPECT_EQ(channel.withdrawn[0].second, "no answer in 0.05 s: the robot follows its suggestion");
  EXPECT_EQ(remote.Waiting().fallbacks, 1);
}

TEST(RemoteGuidanceTest, AnUnusedLookAheadIsWithdrawnWhenTheRunEndsOrTheRobotSolvedItsReach) {
  ScriptedChannel channel;
  channel.scripts[1] = {Push("o1", {1.55, 0.25}, 0.0), 0.0};
  channel.scripts[3] = {Push("o1", {1.55, 0.25}, 0.0), 0.0};
  RemoteGuidance remote(channel, core::BudgetClock::kWall);
  const Observation now = Observe(Scene());
  remote.LookAhead(ExpectedAfter(now, remote.Next(now).action, 250.0));
  remote.RunEnded();
  ASSERT_EQ(channel.withdrawn.size(), 1u);
  EXPECT_EQ(channel.withdrawn[0].second, "the robot's run ended");
  EXPECT_EQ(remote.Waiting().withdrawn_solved, 0);
  // A robot that found its reach first withdraws it as solved on its own, and then has nothing
  // left to withdraw when its run ends.
  remote.LookAhead(ExpectedAfter(now, remote.Next(now).action, 250.0));
  remote.SolvedOnItsOwn();
  ASSERT_EQ(channel.withdrawn.size(), 2u);
  EXPECT_EQ(channel.withdrawn[1].second, kSolvedOnItsOwn);
  EXPECT_EQ(remote.Waiting().withdrawn_solved, 1);
  remote.RunEnded();
  EXPECT_EQ(channel.withdrawn.size(), 2u);
}

TEST(LookaheadTest, ALookAheadOnTheSceneAsItStandsHoldsUntilAnActionIsDone) {
  const Observation now = Observe(Scene());
  const Observation shown = AsItStands(now, "its first try at the reach (10 s)", 290.0);
  EXPECT_EQ(shown.expected_after, "its first try at the reach (10 s) fails");
  EXPECT_EQ(shown.time_left_s, 290.0);
  EXPECT_EQ(shown.actions_so_far, 0u);
  EXPECT_FALSE(shown.last_action.has_value());
  EXPECT_FALSE(FailedExpectation(shown, now));
  EXPECT_FALSE(DriftedScene(shown, now));
  const auto push = core::HighLevelAction::Push(1, {1.55, 0.25});
  const auto done =
      FailedExpectation(shown, After(now, push, {1.55, 0.25}, core::ActionOutcome::kSucceeded));
  ASSERT_TRUE(done);
  EXPECT_EQ(*done, "an action was done since it was asked");
}

TEST(RemoteGuidanceTest, AnAnswerToALookAheadAsItStandsIsUsedWhenTheRobotComesToNeedIt) {
  ScriptedChannel channel;
  channel.scripts[1] = {Push("o2", {1.70, 0.25}, 2.0), 0.0};  // answered before it is needed
  RemoteGuidance remote(channel, core::BudgetClock::kWall);
  const Observation now = Observe(Scene());
  remote.LookAhead(AsItStands(now, "its first try at the reach (10 s)", 290.0));
  ASSERT_EQ(channel.sent.size(), 1u);
  EXPECT_EQ(channel.sent[0].expected_after, "its first try at the reach (10 s) fails");
  const Decision d = remote.Next(now);
  EXPECT_EQ(channel.sent.size(), 1u);  // nothing asked again
  ASSERT_FALSE(d.action.is_reach());
  EXPECT_EQ(d.action.object, 2u);
  EXPECT_THAT(d.note, HasSubstr("(look-ahead)"));
  EXPECT_EQ(remote.Waiting().lookaheads_used, 1);
  EXPECT_EQ(remote.Waiting().operator_s, 2.0);
}

}  // namespace
}  // namespace gf::worker::guidance
