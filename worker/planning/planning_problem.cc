#include <algorithm>
#include <cmath>
#include <limits>

#include <core/robot_geometry.h>
#include <worker/planning/planning_problem.h>

namespace gf::worker::planning {

std::string_view GoalName(const Goal& goal) {
  if (std::holds_alternative<ReachGoal>(goal)) return "reach";
  if (std::holds_alternative<ApproachGoal>(goal)) return "approach";
  return "push";
}

double GoalDistance(const Goal& goal, core::HandKind hand, const core::Pose2& robot,
                    std::optional<size_t> goal_object,
                    const std::function<core::Vec2(size_t)>& object_at) {
  if (std::holds_alternative<ReachGoal>(goal)) {
    if (!goal_object) return std::numeric_limits<double>::infinity();
    return core::GraspDistance(hand, robot, object_at(*goal_object));
  }
  if (const auto* a = std::get_if<ApproachGoal>(&goal)) {
    double best = std::numeric_limits<double>::infinity();
    for (const core::Pose2& p : a->poses) {
      best = std::min(
          best, std::sqrt((robot.x - p.x) * (robot.x - p.x) + (robot.y - p.y) * (robot.y - p.y) +
                          (robot.yaw - p.yaw) * (robot.yaw - p.yaw)));
    }
    return std::max(0.0, best - a->tolerance);
  }
  const auto& push = std::get<PushGoal>(goal);
  return std::max(0.0, (object_at(push.object) - push.target).norm() - push.radius);
}

double GoalDistance(const sim::World& world, const Goal& goal) {
  return GoalDistance(goal, world.model().scene().hand, world.RobotPose(),
                      world.model().goal_index(),
                      [&world](size_t i) { return world.ObjectPose(i).position(); });
}

std::string_view PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExact:
      return "exact";
    case PlanStatus::kApproximate:
      return "approximate";
    case PlanStatus::kNoSolution:
      return "no_solution";
    case PlanStatus::kCancelled:
      return "cancelled";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kRejectedOnReplay:
      return "rejected_on_replay";
  }
  return "?";
}

}  // namespace gf::worker::planning
