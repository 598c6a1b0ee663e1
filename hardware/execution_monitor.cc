#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <core/geometry2d.h>
#include <core/robot_geometry.h>
#include <hardware/execution_monitor.h>
#include <sim/world.h>

namespace gf::hardware {

core::Pose2 PredictedPath::At(double t) const {
  if (t_s.empty()) return {};
  if (t <= t_s.front()) return robot.front();
  if (t >= t_s.back()) return robot.back();
  const size_t k = static_cast<size_t>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
  const double a = (t - t_s[k - 1]) / (t_s[k] - t_s[k - 1]);
  const core::Pose2& p = robot[k - 1];
  const core::Pose2& q = robot[k];
  return {p.x + a * (q.x - p.x), p.y + a * (q.y - p.y), p.yaw + a * core::WrapAngle(q.yaw - p.yaw)};
}

ExecutionMonitor::ExecutionMonitor(const core::Scene& scene, MonitorLimits limits,
                                   PredictedPath predicted)
    : scene_(scene),
      limits_(limits),
      predicted_(std::move(predicted)),
      walls_(core::Walls(scene.shelf)) {
  for (const core::Pose2& pose : predicted_.robot) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const core::OrientedBox& part : core::RobotFootprint(scene_.hand, pose)) {
      for (const core::Wall& wall : walls_)
        clearance = std::min(clearance, core::Gap(part, wall.box));
    }
    predicted_clearance_m_.push_back(clearance);
  }
}

Verdict ExecutionMonitor::CheckWalls(const core::Pose2& robot, double threshold_m) const {
  const std::vector<core::OrientedBox> parts = core::RobotFootprint(scene_.hand, robot);
  for (size_t p = 0; p < parts.size(); ++p) {
    for (const core::Wall& wall : walls_) {
      const double gap = core::Gap(parts[p], wall.box);
      if (gap < threshold_m) {
        return {worker::grtc::ExecutionFailure::kHitShelf,
                gap <= 0.0
                    ? fmt::format("the {} hit the {} wall", core::Hand(scene_.hand).parts[p].name,
                                  core::SideName(wall.side))
                    : fmt::format("the {} came within {:.1f} mm of the {} wall (limit "
                                  "{:.1f} mm)",
                                  core::Hand(scene_.hand).parts[p].name, gap * 1e3,
                                  core::SideName(wall.side), threshold_m * 1e3)};
      }
    }
  }
  return {};
}

Verdict ExecutionMonitor::CheckSafety(const Observed& o) const {
  if (Verdict v = CheckWalls(o.robot, limits_.wall_margin_m); !v.ok()) return v;
  return CheckObjects(o);
}

Verdict ExecutionMonitor::CheckObjects(const Observed& o) const {
  const core::AxisBox interior = core::Interior(scene_.shelf);
  for (size_t i = 0; i < o.objects.size() && i < scene_.objects.size(); ++i) {
    const core::Pose2& p = o.objects[i];
    if (!core::Contains(interior, p.position())) {
      return {worker::grtc::ExecutionFailure::kObjectOffShelf,
              fmt::format("object {} left the shelf, at ({:.3f}, {:.3f})", scene_.objects[i].name,
                          p.x, p.y)};
    }
    if (i < o.tilts_rad.size() && o.tilts_rad[i] > sim::kMaxTilt) {
      return {worker::grtc::ExecutionFailure::kObjectToppled,
              fmt::format("object {} tilted {:.2f} rad (limit {:.2f})", scene_.objects[i].name,
                          o.tilts_rad[i], sim::kMaxTilt)};
    }
  }
  return {};
}

Verdict ExecutionMonitor::Check(double t_s, const Observed& o) const {
  if (predicted_.t_s.empty()) return CheckSafety(o);
  // The plan's clearance around t: the smaller of the two samples t lies between.
  const auto& t = predicted_.t_s;
  const size_t k = std::min<size_t>(
      static_cast<size_t>(std::upper_bound(t.begin(), t.end(), t_s) - t.begin()), t.size() - 1);
  const double planned =
      std::min(predicted_clearance_m_[k], predicted_clearance_m_[k == 0 ? 0 : k - 1]);
  if (Verdict v = CheckWalls(o.robot, std::min(limits_.wall_margin_m, planned - kClearanceSlack_m));
      !v.ok())
    return v;
  if (Verdict v = CheckObjects(o); !v.ok()) return v;
  const core::Pose2 expected = predicted_.At(t_s);
  const double off = std::hypot(o.robot.x - expected.x, o.robot.y - expected.y);
  if (off > limits_.deviation_m) {
    return {worker::grtc::ExecutionFailure::kDeviation,
            fmt::format("the end-effector is {:.3f} m from the plan's path at t = {:.1f} s "
                        "(tolerance {:.3f} m)",
                        off, t_s, limits_.deviation_m)};
  }
  return {};
}

}  // namespace gf::hardware
