#include <fmt/format.h>

#include <core/format.h>
#include <worker/geometry/approach_states.h>
#include <worker/geometry/corridor.h>
#include <worker/guidance/heuristic_guidance.h>

namespace gf::worker::guidance {

namespace {
constexpr double kSameTarget_m = 0.05;
}  // namespace

std::vector<std::pair<std::string, std::string>> HeuristicGuidance::Parameters() const {
  return {{"seed", std::to_string(seed_)},
          {"window_m", core::FormatNumber(options_.window_m)},
          {"min_distance_m", core::FormatNumber(options_.min_distance_m)},
          {"draws_near", std::to_string(options_.draws_near)},
          {"draws_anywhere", std::to_string(options_.draws_anywhere)}};
}

Decision HeuristicGuidance::Next(const Observation& obs) {
  if (last_ && obs.last_outcome && *obs.last_outcome != core::ActionOutcome::kSucceeded) {
    failed_[last_->first].push_back(last_->second);
  }
  last_.reset();
  const core::Scene& scene = *obs.scene;
  const auto goal = core::GoalIndex(scene);
  if (!goal) return {core::HighLevelAction::Reach(), 0.0, "no goal object"};
  const geometry::Corridor probe =
      geometry::StraightReach(scene, obs.robot, obs.objects[*goal].position());
  const std::vector<geometry::Blocker> blockers =
      geometry::Blockers(scene, obs.objects, probe, 0.0);
  if (blockers.empty()) return {core::HighLevelAction::Reach(), 0.0, "the straight reach is clear"};
  const size_t b = blockers.front().object;
  const core::Vec2 at = obs.objects[b].position();
  const core::AxisBox interior = core::Interior(scene.shelf);
  for (int draw = 0; draw < options_.draws_near + options_.draws_anywhere; ++draw) {
    core::Vec2 target;
    if (draw < options_.draws_near) {
      target = at + core::Vec2(rng_.Uniform(-options_.window_m, options_.window_m),
                               rng_.Uniform(-options_.window_m, options_.window_m));
      if ((target - at).norm() < options_.min_distance_m) continue;
    } else {
      target = {rng_.Uniform(interior.min.x(), interior.max.x()),
                rng_.Uniform(interior.min.y(), interior.max.y())};
    }
    bool failed_before = false;
    for (const core::Vec2& f : failed_[b])
      failed_before = failed_before || (f - target).norm() < kSameTarget_m;
    if (failed_before) continue;
    if (geometry::FreePlacement(scene, obs.objects, b, target, options_.margin_m, {&probe}, 0.0) &&
        !geometry::ApproachStates(scene, b, obs.objects[b], target).empty()) {
      last_ = {b, target};
      return {core::HighLevelAction::Push(b, target), 0.0,
              fmt::format("{} blocks the straight reach {:.2f} m along; draw {}",
                          scene.objects[b].name, blockers.front().along_m, draw + 1)};
    }
  }
  return {core::HighLevelAction::Reach(), 0.0, "no free target for " + scene.objects[b].name};
}

}  // namespace gf::worker::guidance
