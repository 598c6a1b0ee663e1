// What the orchestrator hands a worker: one job and the settings it runs with.
#pragma once

#include <cstdint>
#include <string>

#include <core/clock.h>
#include <core/job_kinds.h>
#include <core/scene.h>

namespace gf::orchestrator {

// How a job runs, whoever ordered it (an experiment's condition or a `guidefleet submit`).
struct JobSettings {
  core::JobGuidance guidance = core::JobGuidance::kOperator;
  core::PlannerKind planner = core::PlannerKind::kRrt;
  core::BudgetClock budget_clock = core::BudgetClock::kWall;
  core::PhysicsKind physics = core::PhysicsKind::kFast;
  double time_limit_s = 0.0;
  double push_time_limit_s = 0.0;
  // What the robot does while its operator decides (worker/grtc/grtc.h): ask ahead, and plan
  // the reach while it waits.
  bool lookahead = false;
  bool speculate = false;
  bool suggest = false;  // every request carries the paper's heuristic's action as a suggestion
  double fallback_after_s = 0.0;  // > 0 (with suggest): follow it after waiting this long
  double reach_first_s = 0.0;     // > 0: try the reach this long before asking (grtc.h)
  // A simulated robot's pace; execution never counts against T_overall (it is recorded apart).
  core::ExecutionPace execution = core::ExecutionPace::kFast;
};

// One job for one worker (Fleet::Assign puts it on the wire).
struct JobOrder {
  std::string job_id;
  core::Scene scene;
  std::string scene_json;
  JobSettings settings;
  uint64_t seed = 0;
  uint64_t max_iterations = 0;  // 0: limited by time only
};

}  // namespace gf::orchestrator
