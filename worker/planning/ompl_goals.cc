#include <algorithm>
#include <cmath>
#include <numbers>

#include <worker/planning/ompl_goals.h>

namespace gf::worker::planning {
namespace ob = ompl::base;

WorldGoal::WorldGoal(const ob::SpaceInformationPtr& si, const WorldStateSpace* space,
                     planning::Goal goal, uint64_t seed)
    : ob::GoalSampleableRegion(si), space_(space), goal_(std::move(goal)), rng_(seed ^ 0x90a1ULL) {
  // OMPL tests distanceGoal < threshold; ours is exactly 0 inside the goal.
  setThreshold(1e-9);
}

double WorldGoal::distanceGoal(const ob::State* state) const {
  return GoalDistance(goal_, space_->model().scene().hand, space_->Robot(state),
                      space_->model().goal_index(),
                      [this, state](size_t i) { return space_->ObjectPosition(state, i); });
}

void WorldGoal::sampleGoal(ob::State* state) const {
  state->as<WorldStateSpace::StateType>()->world = space_->reference();
  if (std::holds_alternative<ReachGoal>(goal_)) {
    // The end-effector on the goal object's (starting) centre, facing any allowed way.
    const auto g = space_->model().goal_index();
    const core::Vec2 p = g ? space_->ObjectPosition(state, *g) : core::Vec2(0.0, 0.0);
    space_->SetRobot(state, {p.x(), p.y(), rng_.Uniform(space_->yaw_low(), space_->yaw_high())});
    return;
  }
  if (const auto* a = std::get_if<ApproachGoal>(&goal_)) {
    const core::Pose2& pose = a->poses[rng_.Below(a->poses.size())];
    const double r = a->tolerance / std::sqrt(3.0);
    space_->SetRobot(state, {pose.x + rng_.Uniform(-r, r), pose.y + rng_.Uniform(-r, r),
                             pose.yaw + rng_.Uniform(-r, r)});
    return;
  }
  // The object in the target region, the robot where it would be had it pushed it straight there.
  const auto& p = std::get<PushGoal>(goal_);
  const double angle = rng_.Uniform(-std::numbers::pi, std::numbers::pi);
  const double radius = p.radius * std::sqrt(rng_.Uniform01());
  const core::Vec2 at = p.target + radius * core::Vec2(std::cos(angle), std::sin(angle));
  const core::Vec2 moved = at - space_->ObjectPosition(state, p.object);
  space_->SetObjectPosition(state, p.object, at);
  space_->SetRobot(state, {p.pusher.x + moved.x(), p.pusher.y + moved.y(), p.pusher.yaw});
}

}  // namespace gf::worker::planning
