#include <fmt/format.h>

#include <worker/guidance/lookahead.h>

namespace gf::worker::guidance {

Observation ExpectedAfter(const Observation& now, const core::HighLevelAction& push,
                          double time_left_s) {
  Observation expected = now;
  expected.solved = nullptr;
  expected.last_action = push;  // what it assumed, even when it cannot be shown (a reach)
  if (push.is_reach() || push.object >= expected.objects.size()) return expected;
  expected.objects[push.object].x = push.target.x();
  expected.objects[push.object].y = push.target.y();
  expected.actions_so_far = now.actions_so_far + 1;
  expected.last_outcome = core::ActionOutcome::kSucceeded;
  expected.last_action = push;
  expected.time_left_s = time_left_s;
  expected.expected_after =
      fmt::format("push {} -> ({:.3f}, {:.3f}) succeeds", now.scene->objects[push.object].name,
                  push.target.x(), push.target.y());
  return expected;
}

Observation PredictedAfter(const Observation& now, const core::HighLevelAction& push,
                           const core::Pose2& robot, const std::vector<core::Pose2>& objects,
                           double time_left_s) {
  Observation predicted = ExpectedAfter(now, push, time_left_s);
  if (objects.size() != predicted.objects.size()) return predicted;
  predicted.robot = robot;
  predicted.objects = objects;
  if (!push.is_reach() && push.object < objects.size()) {
    predicted.expected_after =
        fmt::format("push {} -> ({:.3f}, {:.3f}) as planned", now.scene->objects[push.object].name,
                    push.target.x(), push.target.y());
  }
  return predicted;
}

Observation AsItStands(const Observation& now, const std::string& doing, double time_left_s) {
  Observation shown = now;
  shown.solved = nullptr;
  shown.time_left_s = time_left_s;
  shown.expected_after = doing + " fails";
  return shown;
}

std::optional<std::string> FailedExpectation(const Observation& shown, const Observation& now) {
  const core::Scene& scene = *now.scene;
  if (!shown.last_action) {  // an AsItStands
    if (shown.actions_so_far != now.actions_so_far) return "an action was done since it was asked";
    if (shown.objects.size() != now.objects.size()) return "the scene has other objects";
    return std::nullopt;
  }
  if (shown.last_action->is_reach()) return "it expected no push";
  const size_t pushed = shown.last_action->object;
  const std::string& name =
      pushed < scene.objects.size() ? scene.objects[pushed].name : std::string("?");
  if (!now.last_outcome || *now.last_outcome != core::ActionOutcome::kSucceeded) {
    return fmt::format(
        "the push of {} did not succeed ({})", name,
        now.last_outcome ? core::ActionOutcomeName(*now.last_outcome) : "no outcome");
  }
  if (shown.objects.size() != now.objects.size()) return "the scene has other objects";
  return std::nullopt;
}

std::optional<std::string> DriftedScene(const Observation& shown, const Observation& now,
                                        double object_tolerance_m) {
  if (shown.objects.size() != now.objects.size()) return "the scene has other objects";
  // The object just pushed, or none (past every index).
  const size_t pushed = shown.last_action && !shown.last_action->is_reach()
                            ? shown.last_action->object
                            : now.objects.size();
  for (size_t i = 0; i < now.objects.size(); ++i) {
    if (i == pushed) continue;
    const double m = (now.objects[i].position() - shown.objects[i].position()).norm();
    if (m > object_tolerance_m) {
      return fmt::format("{} ended {:.3f} m from where it was shown", now.scene->objects[i].name,
                         m);
    }
  }
  return std::nullopt;
}

std::optional<std::string> StaleAnswer(const Observation& shown, const Observation& now,
                                       const core::HighLevelAction& answer,
                                       double object_tolerance_m, double moved_m,
                                       double target_clearance_m) {
  if (answer.is_reach()) return std::nullopt;
  const core::Scene& scene = *now.scene;
  if (answer.object >= now.objects.size() || shown.objects.size() != now.objects.size())
    return std::nullopt;  // not a push of a known object: Guided-RTC rejects it either way
  auto moved = [&](size_t i) {
    return (now.objects[i].position() - shown.objects[i].position()).norm();
  };
  if (const double m = moved(answer.object); m > object_tolerance_m) {
    return fmt::format("{}, the object to push, ended {:.3f} m from where it was shown",
                       scene.objects[answer.object].name, m);
  }
  for (size_t i = 0; i < now.objects.size(); ++i) {
    if (i == answer.object || moved(i) <= moved_m) continue;
    const double to_target = (now.objects[i].position() - answer.target).norm();
    if (to_target < target_clearance_m) {
      return fmt::format("{} moved {:.3f} m and ended {:.3f} m from the push's target",
                         scene.objects[i].name, moved(i), to_target);
    }
  }
  return std::nullopt;
}

}  // namespace gf::worker::guidance
