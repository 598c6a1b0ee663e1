#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include <core/format.h>
#include <core/robot_geometry.h>
#include <worker/geometry/approach_states.h>
#include <worker/geometry/corridor.h>
#include <worker/guidance/corridor_clearing.h>

namespace gf::worker::guidance {

using geometry::Blocker;
using geometry::FreePlacement;
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kSameTarget_m = 0.05;
constexpr double kPushStep_m = 0.01;
constexpr double kMinPush_m = 0.06;
constexpr double kPlacementMargin_m = 0.003;

// Whether pushing `object` to `target` has an approaching state (clear of the shelf and, if
// `free`, of every other object).
bool Approachable(const core::Scene& scene, const std::vector<core::Pose2>& poses, size_t object,
                  const core::Vec2& target, bool free) {
  for (const geometry::ApproachState& state :
       geometry::ApproachStates(scene, object, poses[object], target)) {
    if (!free) return true;
    bool clear = true;
    for (const core::OrientedBox& part : core::RobotFootprint(scene.hand, state.pose)) {
      for (size_t j = 0; j < scene.objects.size() && clear; ++j) {
        if (j != object && core::Gap(part, core::FootprintAt(scene.objects[j], poses[j])) < 0.0)
          clear = false;
      }
    }
    if (clear) return true;
  }
  return false;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> CorridorClearing::Parameters() const {
  return {{"clearance_m", core::FormatNumber(options_.clearance_m)},
          {"corridor_margin_m", core::FormatNumber(options_.corridor_margin_m)},
          {"tries_per_object", std::to_string(options_.tries_per_object)},
          {"max_push_m", core::FormatNumber(options_.max_push_m)},
          {"reach_budget_fraction", core::FormatNumber(options_.reach_budget_fraction)}};
}

void CorridorClearing::Proposed(const core::HighLevelAction& action) {
  if (action.is_reach()) return;
  last_object_ = action.object;
  last_target_ = action.target;
}

Decision CorridorClearing::Decide(const Observation& obs, double decision_time_s) {
  // Learn from the previous action's outcome: the observation says which push it was (with
  // look-ahead requests, the last one decided may be a later one); older observations do not,
  // and then it is the last one decided.
  // A run's first request (no action done yet) starts afresh: what failed in the robot's earlier
  // runs, on other scenes, says nothing about this one.
  if (obs.actions_so_far == 0) {
    failures_.clear();
    failed_targets_.clear();
    last_object_.reset();
    last_target_.reset();
  }
  std::optional<core::HighLevelAction> previous = obs.last_action;
  if (!previous && last_object_ && last_target_)
    previous = core::HighLevelAction::Push(*last_object_, *last_target_);
  if (previous && !previous->is_reach() && obs.last_outcome &&
      *obs.last_outcome != core::ActionOutcome::kSucceeded) {
    ++failures_[previous->object];
    failed_targets_[previous->object].push_back(previous->target);
  }
  last_object_.reset();
  last_target_.reset();

  const core::Scene& scene = *obs.scene;
  const auto goal = core::GoalIndex(scene);
  if (!goal) return {core::HighLevelAction::Reach(), decision_time_s, "no goal object"};
  if (obs.time_left_s > last_time_left_s_) run_budget_s_ = obs.time_left_s;
  last_time_left_s_ = obs.time_left_s;
  const double left_after = obs.time_left_s - decision_time_s;
  if (left_after < options_.reach_budget_fraction * run_budget_s_) {
    return {core::HighLevelAction::Reach(), decision_time_s,
            fmt::format("{:.0f} s of {:.0f} s left: reaching for the goal now",
                        std::max(left_after, 0.0), run_budget_s_)};
  }
  const geometry::Corridor corridor = geometry::StraightReach(
      scene, obs.robot, obs.objects[*goal].position(), geometry::SweptParts::kHand);
  const std::vector<Blocker> blockers =
      Blockers(scene, obs.objects, corridor, options_.corridor_margin_m);
  if (blockers.empty())
    return {core::HighLevelAction::Reach(), decision_time_s, "the corridor to the goal is clear"};

  const core::Vec2 along = (corridor.to.position() - corridor.from.position()).normalized();
  // First only pushes whose approaching state the gripper can take without touching another object,
  // as an operator would pick them; failing that, any push with an approaching state.
  for (const bool need_free_approach : {true, false}) {
    for (const Blocker& blocker : blockers) {
      const size_t b = blocker.object;
      if (failures_[b] >= options_.tries_per_object) continue;
      const core::Vec2 at = obs.objects[b].position();
      double best_push = std::numeric_limits<double>::infinity();
      core::Vec2 best(0.0, 0.0);
      for (double angle : {90.0, -90.0, 60.0, -60.0, 45.0, -45.0}) {
        const double a = angle * kDegree;
        const core::Vec2 dir(std::cos(a) * along.x() - std::sin(a) * along.y(),
                             std::sin(a) * along.x() + std::cos(a) * along.y());
        for (double push = kMinPush_m; push <= options_.max_push_m && push < best_push;
             push += kPushStep_m) {
          const core::Vec2 target = at + push * dir;
          bool tried = false;
          for (const core::Vec2& f : failed_targets_[b])
            tried = tried || (f - target).norm() < kSameTarget_m;
          if (tried) continue;
          if (!FreePlacement(scene, obs.objects, b, target, kPlacementMargin_m, {&corridor},
                             options_.clearance_m)) {
            continue;
          }
          if (!Approachable(scene, obs.objects, b, target, need_free_approach))
            break;  // farther is no better
          best_push = push;
          best = target;
          break;
        }
      }
      if (std::isfinite(best_push)) {
        last_object_ = b;
        last_target_ = best;
        return {core::HighLevelAction::Push(b, best), decision_time_s,
                fmt::format("{} blocks the corridor {:.2f} m along; pushing it {:.2f} m aside",
                            scene.objects[b].name, blocker.along_m, best_push)};
      }
    }
  }
  return {core::HighLevelAction::Reach(), decision_time_s, "no blocker left to try; reaching"};
}

}  // namespace gf::worker::guidance
