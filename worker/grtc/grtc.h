// Guided-RTC, Algorithm 1 of the paper: ask a guidance source for high-level actions; for each
// push, plan to the approaching states (one multi-goal call), then plan the push from the state
// reached, each call within T_pushing; a failure moves on to the next action; success executes both
// on the robot (RobotBackend: its own simulation, or a real robot) and backs off. Choosing the goal
// ends guidance: the reach is planned with what is left of T_overall and executed.
//
// While the robot waits for someone (GuidanceSource::WaitsForSomeone, an operator), two options
// overlap its work with the operator's (docs/planning.md): `lookahead` asks for the next action as
// soon as a push is decided, on the scene expected after it (guidance/lookahead.h), and
// `speculate` plans the final reach while each request is open (speculative_reach.h); an exact
// reach found that way withdraws the request ("solved on its own") and is executed at once.
//
// `reach_first_s` > 0 plans the reach from the start state for that long before asking a source
// that guides (every source but none) for anything: an exact reach is executed at once, so a scene
// that needs no pushing costs no guidance; otherwise the run goes on as Algorithm 1 with what is
// left of T_overall. The call is the run's first planning call, phase "reach_first". With
// `lookahead` too, the first action is asked for as that try begins, on the scene as it stands
// (guidance/lookahead.h AsItStands): the operator decides while the robot tries, and a reach found
// withdraws the request as solved on its own.
//
// Time: the guidance source's decision time (measured, plus a simulated operator's thinking time)
// and every planning call count against T_overall on the run's budget clock. With threads > 1 the
// approaching states are split over that many threads, each with its own simulation; the first
// to plan approach and push wins, the action is charged the longest thread's time, and the run is
// no longer bit-reproducible (which thread wins depends on timing).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <core/clock.h>
#include <core/high_level_action.h>
#include <sim/world.h>
#include <worker/grtc/robot_backend.h>
#include <worker/grtc/sim_robot.h>
#include <worker/guidance/guidance_source.h>
#include <worker/planning/planning_problem.h>

namespace gf::worker::grtc {

struct GrtcOptions {
  planning::PlannerKind planner = planning::PlannerKind::kRrt;
  double time_limit_s = 300.0;      // T_overall
  double push_time_limit_s = 10.0;  // T_pushing, for each approach and each push call
  core::BudgetClock clock = core::BudgetClock::kWall;
  uint64_t seed = 1;
  int threads = 1;
  double control_step_s = 1.0;
  unsigned min_control_steps = 1;
  unsigned max_control_steps = 1;
  double push_speed = 0.1;    // control bound for approach and push (m/s, rad/s)
  double reach_speed = 0.05;  // control bound for the final reach
  double approach_goal_bias = 0.6;
  double push_goal_bias = 0.5;
  double reach_goal_bias = 0.1;
  double backoff_m = 0.15;
  uint64_t max_iterations_per_call = 0;  // > 0: iteration-limited calls (bit-reproducible runs)
  RealityGap reality_gap;                // for the simulated robot made when `robot` is null
  core::ExecutionPace execution = core::ExecutionPace::kFast;  // of that simulated robot
  // Not owned: the robot to drive (a real one, say); null: a SimRobot of the planning model.
  RobotBackend* robot = nullptr;
  const std::atomic<bool>* cancel = nullptr;  // not owned: set to end the run early (kCancelled)
  bool lookahead = false;      // ask for the next action while planning and executing this one
  bool speculate = false;      // plan the reach while waiting for an answer
  double reach_first_s = 0.0;  // > 0: try the reach this long before any guidance (see above)
};

enum class RunFailure {
  kNone,
  kPlanning,   // the reach planner found no plan that puts the goal in the gripper
  kExecution,  // a plan was found but executing it broke a rule or missed the goal
  kTimeLimit,  // T_overall ran out before the reach could be planned
  kCancelled,  // stopped from outside (options.cancel)
};
// "none", "planning", "execution", "time_limit", "cancelled".
std::string_view RunFailureName(RunFailure failure);

struct ActionRecord {
  core::HighLevelAction action;
  std::string source;                          // the guidance source's name
  std::string note;                            // the source's reason
  std::optional<core::ActionOutcome> outcome;  // none for the final "reach"
  double decision_time_s = 0.0;                // guidance time of this action
  double planning_time_s = 0.0;                // approach + push (or reach) planning, budget clock
  std::string approach_kind;                   // which approaching state was reached, when one was
  std::string request_id;                      // the operator request it answered, if any
  std::string basis;  // "suggestion", "changed", "own" (Decision::basis), or empty
};

struct PlanningCall {
  std::string phase;        // "approach", "push", "reach"
  std::string status;       // the planner's status ("exact", "no_solution", ...)
  double duration_s = 0.0;  // budget clock
  sim::PropagationCounts counts;
};

struct PhaseTimes {
  double guidance_s = 0.0;
  double approach_s = 0.0;
  double push_s = 0.0;
  double reach_s = 0.0;
};

struct RunResult {
  std::string scene;
  std::string planner;
  std::string guidance;
  std::vector<std::pair<std::string, std::string>> guidance_parameters;
  uint64_t seed = 0;
  core::BudgetClock clock = core::BudgetClock::kWall;
  double time_limit_s = 0.0;
  double push_time_limit_s = 0.0;
  // The world it ran in: the scene's hand (core::kHandNames) and the physics settings
  // (sim::PhysicsSettings::Describe) its planners simulated with.
  std::string hand;
  std::string physics;

  bool success = false;
  RunFailure failure = RunFailure::kNone;
  std::string failure_detail;
  // For execution failures: "missed_goal" or an ExecutionFailureName ("hit_shelf", ...).
  std::string execution_failure;
  std::string backend;             // "sim", "ros2"
  std::string execution = "fast";  // a simulated robot's pace (core::kExecutionPaceNames)
  double planning_time_s = 0.0;    // overall: guidance + every planning call, budget clock
  double guidance_time_s = 0.0;
  PhaseTimes phases;
  double wall_time_s = 0.0;
  double idle_time_s = 0.0;  // waiting for an operator's answer (wall clock): waiting.waiting_s
  // > 1 in a scale model (core::SetWallTimeScale): every wall-clock figure is model time, this many
  // times shorter than the real time it took.
  double time_scale = 1.0;
  bool lookahead = false;  // the options it ran with
  bool speculate = false;
  bool suggest = false;        // its requests carried suggestions (set by whoever made the source)
  double reach_first_s = 0.0;  // the reach tried first for up to this long; 0: not tried
  bool solved_first = false;   // that reach was exact and was executed
  guidance::WaitAccount waiting;      // how its requests went (guidance_source.h)
  double executing_s = 0.0;           // carrying out plans and backing off (wall clock)
  double speculating_s = 0.0;         // planning the reach while waiting (wall clock)
  int speculations = 0;               // waits with a speculative reach
  bool solved_while_waiting = false;  // the speculative reach was found and executed
  std::vector<ActionRecord> actions;  // every proposed action, the final reach last
  std::vector<PlanningCall> planning_calls;
  sim::PropagationCounts counts;  // over every planning call
  int actions_proposed = 0;       // pushes proposed
  int actions_succeeded = 0;
  std::string reach_status;  // the reach planner's status ("exact", "approximate", ...)

  core::Pose2 final_robot;
  std::vector<core::Pose2> final_objects;
  std::vector<core::Vec2> robot_path;  // executed end-effector path
};

// What a run reports as it goes, for live progress.
struct Progress {
  std::string phase;  // "guidance", "approach", "push", "execute", "reach", "done"
  std::string message;
  double used_s = 0.0;
  double budget_s = 0.0;
};

class ProgressObserver {
 public:
  virtual ~ProgressObserver() = default;
  virtual void OnProgress(const Progress& progress) = 0;
  // After each decided action, with its outcome (none for the final reach).
  virtual void OnAction(const ActionRecord&) {}
  // While plans execute, about ten times a second of simulated time.
  virtual void OnPose(const core::Pose2& /*robot*/, const std::vector<core::Pose2>& /*objects*/) {}
};

// One robot, one scene: Algorithm 1 from the scene's start state. `model` is the planning model
// (shared with the executor unless the reality gap perturbs physics).
RunResult RunGrtc(const sim::WorldModel& model, guidance::GuidanceSource& source,
                  const GrtcOptions& options, ProgressObserver* observer = nullptr);

}  // namespace gf::worker::grtc
