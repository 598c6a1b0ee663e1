// The choices a fleet job runs with, as enums with one table of names each (core/enum_names.h):
// its low-level planner, its physics, where its high-level actions come from, and who the operator
// is.
#pragma once

#include <core/enum_names.h>

namespace gf::core {

// The kinodynamic planner (OMPL control RRT or KPIECE1).
enum class PlannerKind { kRrt, kKpiece };
inline constexpr EnumNames<PlannerKind, 2> kPlannerNames{
    {{{PlannerKind::kRrt, "rrt"}, {PlannerKind::kKpiece, "kpiece"}}}};

// The physics settings its planners simulate with (sim::PhysicsSettings::Of): ours, or the
// authors' prototype's (docs/physics.md).
enum class PhysicsKind { kFast, kAuthors };
inline constexpr EnumNames<PhysicsKind, 2> kPhysicsNames{
    {{{PhysicsKind::kFast, "fast"}, {PhysicsKind::kAuthors, "authors"}}}};

// Where a fleet job's high-level actions come from: the operators through the queue, the paper's
// heuristic, NAMO, or none (plain kinodynamic planning).
enum class JobGuidance { kOperator, kHeuristic, kNamo, kNone };
inline constexpr EnumNames<JobGuidance, 4> kJobGuidanceNames{
    {{{JobGuidance::kOperator, "operator"},
      {JobGuidance::kHeuristic, "heuristic"},
      {JobGuidance::kNamo, "namo"},
      {JobGuidance::kNone, "none"}}}};

// How a simulated robot carries out its plans: as fast as the simulation runs, or paced to the
// wall clock so that a push takes the time a real one would (worker/grtc/sim_robot.h).
enum class ExecutionPace { kFast, kRealtime };
inline constexpr EnumNames<ExecutionPace, 2> kExecutionPaceNames{
    {{{ExecutionPace::kFast, "fast"}, {ExecutionPace::kRealtime, "realtime"}}}};

// Who answers the queue: the synthetic operator (a program) or people at the terminal.
enum class OperatorKind { kSynthetic, kHuman };
inline constexpr EnumNames<OperatorKind, 2> kOperatorKindNames{
    {{{OperatorKind::kSynthetic, "synthetic"}, {OperatorKind::kHuman, "human"}}}};

}  // namespace gf::core
