#include <cmath>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include <core/format.h>
#include <core/robot_geometry.h>
#include <worker/geometry/corridor.h>
#include <worker/guidance/namo_guidance.h>

namespace gf::worker::guidance {

using geometry::Blocker;
using geometry::Blockers;
using geometry::Corridor;
using geometry::StraightReach;
namespace {

// The share of the shelf interior that the sweeps cover, sampled on a 1 cm grid.
double CoveredShare(const core::Scene& scene, const std::vector<Corridor>& sweeps) {
  const core::AxisBox in = core::Interior(scene.shelf);
  int covered = 0, total = 0;
  for (double x = in.min.x() + 0.005; x < in.max.x(); x += 0.01) {
    for (double y = in.min.y() + 0.005; y < in.max.y(); y += 0.01) {
      ++total;
      const core::Circle point{{x, y}, 0.0};
      for (const Corridor& c : sweeps) {
        if (geometry::GapToCorridor(c, point) <= 0.0) {
          ++covered;
          break;
        }
      }
    }
  }
  return total ? static_cast<double>(covered) / total : 0.0;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> NamoGuidance::Parameters() const {
  return {{"search_radius_m", core::FormatNumber(options_.search_radius_m)},
          {"ring_step_m", core::FormatNumber(options_.ring_step_m)},
          {"directions", std::to_string(options_.directions)},
          {"max_objects", std::to_string(options_.max_objects)},
          {"max_replans", std::to_string(options_.max_replans)}};
}

bool NamoGuidance::Plan(const Observation& obs) {
  const core::Scene& scene = *obs.scene;
  const auto goal = core::GoalIndex(scene);
  plan_.clear();
  if (!goal) return true;
  std::vector<Corridor> volume = {StraightReach(scene, obs.robot, obs.objects[*goal].position())};
  std::vector<core::Pose2> poses = obs.objects;  // where each object will be once its push is done
  std::deque<size_t> queue;
  std::set<size_t> queued;
  for (const Blocker& b : Blockers(scene, poses, volume.front(), 0.0)) {
    queue.push_back(b.object);
    queued.insert(b.object);
  }
  std::vector<core::HighLevelAction> planned;
  int depth = 0;
  while (!queue.empty()) {
    const size_t o = queue.front();
    queue.pop_front();
    if (static_cast<int>(planned.size()) >= options_.max_objects) {
      last_failure_ = "more than " + std::to_string(options_.max_objects) + " pushes needed";
      return false;
    }
    std::vector<const Corridor*> keep_clear;
    for (const Corridor& c : volume) keep_clear.push_back(&c);
    const core::Vec2 from = poses[o].position();
    bool placed = false;
    for (double r = options_.ring_step_m * 3; r <= options_.search_radius_m && !placed;
         r += options_.ring_step_m) {
      for (int k = 0; k < options_.directions && !placed; ++k) {
        const double a = 2.0 * std::numbers::pi * k / options_.directions;
        const core::Vec2 target = from + r * core::Vec2(std::cos(a), std::sin(a));
        if (!geometry::FreePlacement(scene, poses, o, target, options_.margin_m, keep_clear,
                                     options_.margin_m))
          continue;
        // The push: the hand from behind the object straight through to the placement.
        const core::Vec2 dir = (target - from).normalized();
        const double back = core::EnclosingRadius(scene.objects[o]) + 0.025;
        const core::Pose2 start{from.x() - back * dir.x(), from.y() - back * dir.y(),
                                std::atan2(dir.y(), dir.x())};
        const double inward = core::InwardYaw(scene.shelf);
        if (std::abs(core::WrapAngle(start.yaw - inward)) > core::kRobotYawLimit) continue;
        Corridor push = StraightReach(scene, start, target - back * dir);
        planned.push_back(core::HighLevelAction::Push(o, target));
        poses[o].x = target.x();
        poses[o].y = target.y();
        for (const Blocker& b : Blockers(scene, poses, push, 0.0)) {
          if (b.object != o && queued.insert(b.object).second) {
            queue.push_back(b.object);
            ++depth;
          }
        }
        volume.push_back(std::move(push));
        placed = true;
      }
    }
    if (!placed) {
      last_failure_ = fmt::format(
          "no placement for {} outside the accumulated swept volume ({} sweeps covering {:.0f}% of "
          "the shelf) after planning {} pushes, {} objects deep",
          scene.objects[o].name, volume.size(), 100.0 * CoveredShare(scene, volume), planned.size(),
          depth);
      return false;
    }
  }
  // The last object planned is moved first.
  plan_.assign(planned.rbegin(), planned.rend());
  last_failure_.clear();
  return true;
}

Decision NamoGuidance::Next(const Observation& obs) {
  const bool failed = obs.last_outcome && *obs.last_outcome != core::ActionOutcome::kSucceeded;
  if (obs.actions_so_far == 0 || failed || plan_.empty()) {
    if (obs.actions_so_far > 0 && (failed || plan_.empty())) ++replans_;
    if (replans_ > options_.max_replans)
      return {core::HighLevelAction::Reach(), 0.0, "NAMO: too many replans"};
    if (!Plan(obs)) return {core::HighLevelAction::Reach(), 0.0, "NAMO failed: " + last_failure_};
    if (plan_.empty())
      return {core::HighLevelAction::Reach(), 0.0, "NAMO: the straight reach is clear"};
  }
  const core::HighLevelAction next = plan_.front();
  plan_.pop_front();
  return {next, 0.0, "NAMO plan, " + std::to_string(plan_.size()) + " pushes after this one"};
}

}  // namespace gf::worker::guidance
