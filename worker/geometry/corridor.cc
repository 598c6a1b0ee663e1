#include <algorithm>
#include <cmath>
#include <limits>

#include <core/robot_geometry.h>
#include <worker/geometry/corridor.h>

namespace gf::worker::geometry {
namespace {

constexpr double kStep = 0.01;

}  // namespace

Corridor StraightReach(const core::Scene& scene, const core::Pose2& robot, const core::Vec2& goal,
                       SweptParts parts) {
  Corridor c;
  c.from = robot;
  const core::Vec2 delta = goal - robot.position();
  const double inward = core::InwardYaw(scene.shelf);
  const double heading = delta.norm() > 1e-9 ? std::atan2(delta.y(), delta.x()) : robot.yaw;
  const double yaw = inward + std::clamp(core::WrapAngle(heading - inward), -core::kRobotYawLimit,
                                         core::kRobotYawLimit);
  c.to = {goal.x(), goal.y(), yaw};
  c.length_m = delta.norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(c.length_m / kStep)));
  const double turn = core::WrapAngle(yaw - robot.yaw);
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const core::Vec2 p = robot.position() + t * delta;
    std::vector<core::OrientedBox> footprint =
        core::RobotFootprint(scene.hand, {p.x(), p.y(), robot.yaw + t * turn});
    if (parts == SweptParts::kHand) footprint.pop_back();  // the forearm is the last part
    c.sweep.push_back(std::move(footprint));
  }
  return c;
}

double GapToCorridor(const Corridor& corridor, const core::Shape2& shape) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& parts : corridor.sweep) {
    for (const core::OrientedBox& part : parts) best = std::min(best, core::Gap(shape, part));
  }
  return best;
}

std::vector<Blocker> Blockers(const core::Scene& scene, const std::vector<core::Pose2>& poses,
                              const Corridor& corridor, double margin_m) {
  std::vector<Blocker> blockers;
  const double step = corridor.sweep.size() > 1
                          ? corridor.length_m / static_cast<double>(corridor.sweep.size() - 1)
                          : 0.0;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].goal) continue;
    const core::Shape2 shape = core::FootprintAt(scene.objects[i], poses[i]);
    for (size_t k = 0; k < corridor.sweep.size(); ++k) {
      const bool hit = std::any_of(
          corridor.sweep[k].begin(), corridor.sweep[k].end(),
          [&](const core::OrientedBox& part) { return core::Gap(shape, part) < margin_m; });
      if (hit) {
        blockers.push_back({i, step * static_cast<double>(k)});
        break;
      }
    }
  }
  std::stable_sort(blockers.begin(), blockers.end(),
                   [](const Blocker& a, const Blocker& b) { return a.along_m < b.along_m; });
  return blockers;
}

bool FreePlacement(const core::Scene& scene, const std::vector<core::Pose2>& poses, size_t object,
                   const core::Vec2& target, double margin_m,
                   const std::vector<const Corridor*>& keep_clear, double corridor_margin_m) {
  const core::Shape2 shape =
      core::FootprintAt(scene.objects[object], {target.x(), target.y(), poses[object].yaw});
  const core::AxisBox interior = core::Interior(scene.shelf);
  const core::AxisBox bounds = core::Bounds(shape);
  const core::Vec2 m(margin_m, margin_m);
  if (!core::Contains({interior.min + m, interior.max - m}, bounds)) return false;
  for (size_t j = 0; j < scene.objects.size(); ++j) {
    if (j != object && core::Gap(shape, core::FootprintAt(scene.objects[j], poses[j])) < margin_m)
      return false;
  }
  for (const Corridor* corridor : keep_clear) {
    if (GapToCorridor(*corridor, shape) < corridor_margin_m) return false;
  }
  return true;
}

}  // namespace gf::worker::geometry
