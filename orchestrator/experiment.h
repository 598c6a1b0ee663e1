// Experiment files (TOML; docs/experiments.md): what to run, under which conditions, with which
// operator. Relative scene paths resolve against the experiment file; `builtin:paper-sN` names a
// compiled-in scene. Every error names the file, the line and the key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <core/clock.h>
#include <core/job_kinds.h>
#include <core/scene.h>
#include <core/status.h>
#include <orchestrator/robot_spec.h>

namespace gf::orchestrator {

// The most synthetic operators one orchestrator runs (each is a thread; a 1000-robot fleet in
// service needs about 140 of the paper's operators, docs/capacity.md).
inline constexpr int kMaxSyntheticOperators = 256;

struct Condition {
  std::string name;
  std::vector<std::string> scene_specs;  // resolved files or builtin:NAME, sorted naturally
  std::vector<core::Scene> scenes;       // loaded and checked
  int robots = 1;                        // how many run at once under the one operator
  core::JobGuidance guidance = core::JobGuidance::kOperator;
  core::PlannerKind planner = core::PlannerKind::kRrt;  // inherits the experiment's
  double time_limit_s = 0.0;
  double push_time_limit_s = 0.0;
  core::BudgetClock budget_clock = core::BudgetClock::kWall;  // inherits the experiment's
  core::PhysicsKind physics = core::PhysicsKind::kFast;       // inherits the experiment's
  bool lookahead = false;         // inherits the experiment's (JobSettings)
  bool speculate = false;         // inherits the experiment's
  bool suggest = false;           // inherits the experiment's
  double fallback_after_s = 0.0;  // inherits the experiment's; needs suggest
  double reach_first_s = 0.0;     // inherits the experiment's (JobSettings)
  core::ExecutionPace execution = core::ExecutionPace::kFast;  // inherits the experiment's
};

struct Experiment {
  std::string name;
  std::string source;  // the file, or "built-in"
  std::string text;    // the TOML as given, recorded with the results
  uint64_t seed = 1;
  double time_limit_s = 300.0;
  double push_time_limit_s = 10.0;
  core::PlannerKind planner = core::PlannerKind::kRrt;
  core::BudgetClock budget_clock = core::BudgetClock::kWall;
  core::PhysicsKind physics = core::PhysicsKind::kFast;
  bool lookahead = false;
  bool speculate = false;
  bool suggest = false;
  double fallback_after_s = 0.0;  // 0: off
  double reach_first_s = 0.0;     // 0: off
  core::ExecutionPace execution = core::ExecutionPace::kFast;
  int repetitions = 1;
  uint64_t max_iterations = 0;
  bool rerun_on_worker_loss = true;
  // > 0: a scale model of a fleet whose robots have this many cores each (scale_model.h); 0: the
  // local workers share this machine freely.
  double robot_cores = 0.0;
  core::OperatorKind operator_kind = core::OperatorKind::kSynthetic;
  std::string policy = "fifo";
  double operator_switching_cost_s = 0.0;
  int operator_count = 1;  // synthetic operators sharing the queue (1 ... kMaxSyntheticOperators)
  std::vector<Condition> conditions;
  std::vector<RobotSpec> robots;  // [[robot]]: robots that are not plain simulated ones
  int MaxRobots() const;          // the most robots a condition runs at once
};

core::Result<Experiment> ParseExperiment(const std::string& text, const std::string& origin,
                                         const std::filesystem::path& base_dir);
core::Result<Experiment> LoadExperiment(const std::filesystem::path& file);

// `guidefleet run` with no file: four simulated robots on four paper scenes, guided in parallel by
// the synthetic operator through the operator queue.
Experiment DefaultExperiment();
extern const char* const kDefaultExperimentToml;

}  // namespace gf::orchestrator
