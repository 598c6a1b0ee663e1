// The vocabulary of one low-level planning call: what the plan must achieve (Goal), how the
// planner is configured (PlannerSettings), and what comes back (PlanResult). Free of OMPL types, so
// that grtc/ and guidance/ can use it.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <core/job_kinds.h>
#include <core/pose2.h>
#include <sim/world.h>

namespace gf::worker::planning {

// The paper's goal tolerances.
inline constexpr double kApproachTolerance =
    0.06;                                   // robot (x, y, yaw) distance to an approaching state
inline constexpr double kPushRadius = 0.1;  // object centre to target centroid: d/2

// The goal object in the gripper: core::GraspDistance == 0.
struct ReachGoal {};

// The robot near any of the approaching states: sqrt(dx^2 + dy^2 + dyaw^2) <= tolerance.
struct ApproachGoal {
  std::vector<core::Pose2> poses;
  double tolerance = kApproachTolerance;
};

// `object`'s centre within `radius` of `target`. `pusher` is where the robot starts the push; goal
// samples put the robot there shifted by the object's displacement.
struct PushGoal {
  size_t object = 0;
  core::Vec2 target{0.0, 0.0};
  double radius = kPushRadius;
  core::Pose2 pusher;
};

using Goal = std::variant<ReachGoal, ApproachGoal, PushGoal>;

std::string_view GoalName(const Goal& goal);  // "reach", "approach", "push"

// How far a state is from satisfying `goal` (0 when satisfied), given the robot's hand and pose,
// the goal object's index and each object's centre (`object_at(i)`), whatever holds the state.
double GoalDistance(const Goal& goal, core::HandKind hand, const core::Pose2& robot,
                    std::optional<size_t> goal_object,
                    const std::function<core::Vec2(size_t)>& object_at);

// The same for `world`'s current state.
double GoalDistance(const sim::World& world, const Goal& goal);

using core::PlannerKind;  // core/job_kinds.h, with its names (core::kPlannerNames)
inline std::string_view PlannerName(PlannerKind kind) { return core::kPlannerNames.Name(kind); }
inline std::optional<PlannerKind> ParsePlanner(std::string_view name) {
  return core::kPlannerNames.Parse(name);
}

struct PlannerSettings {
  PlannerKind kind = PlannerKind::kRrt;
  double max_speed = 0.1;       // |vx|, |vy| bound, m/s (paper: 0.1 approach and push, 0.05 reach)
  double max_turn_rate = 0.1;   // |wz| bound, rad/s
  double control_step_s = 1.0;  // controls last a whole number of these steps
  unsigned min_steps = 1;
  unsigned max_steps = 1;           // paper: every control held for exactly 1 s
  double goal_bias = 0.1;           // paper: 0.1 reach, 0.6 approach, 0.5 push
  double kpiece_cell = 0.05;        // KPIECE projection cell size on robot x, y, yaw
  bool accept_approximate = false;  // report the closest approach when no exact solution is found
  uint64_t seed = 1;
};

struct Plan {
  std::vector<sim::ControlSegment> controls;
  sim::WorldState end;  // where the plan leaves the world
};

enum class PlanStatus {
  kExact,             // a plan that reaches the goal, confirmed by replay
  kApproximate,       // the closest the planner got (only with accept_approximate), confirmed valid
  kNoSolution,        // the budget ran out
  kCancelled,         // stopped by the cancel flag
  kInvalidStart,      // the start state breaks a validity rule
  kRejectedOnReplay,  // the planner's solution failed its replay (never reported as a success)
};

std::string_view PlanStatusName(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kNoSolution;
  Plan plan;                   // set for kExact and kApproximate
  double goal_distance = 0.0;  // of the plan's end (kApproximate) or of the closest state reached
  double wall_s = 0.0;
  double cpu_s = 0.0;
  uint64_t iterations = 0;
  sim::PropagationCounts counts;  // the search's propagations and the rules that rejected them
  std::string problem;            // why, for kInvalidStart and kRejectedOnReplay

  bool has_plan() const {
    return status == PlanStatus::kExact || status == PlanStatus::kApproximate;
  }
};

}  // namespace gf::worker::planning
