// Validation: the capacity simulation's predictions set beside measured runs (docs/capacity.md).
// For each condition of the measured experiment (N robots, one operator), the simulation replays
// the experiment's shape - lockstep groups of N robots, as many runs as were measured - many times
// and predicts the mean idle time per run, which should fall within the 95% interval of the
// measured runs' mean. Two fits are set side by side:
//   self   the workload drawn from that condition's own runs (its work times already stretched by
//          the cores the robots shared): does the queue model alone explain the waits?
//   fit    the workload drawn from one condition (by default the one with the fewest robots),
//          with the robots' work sharing `cores` processors: can a small fleet predict a larger?
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <analytics/run_reader.h>
#include <core/statistics.h>
#include <core/status.h>

namespace gf::capacity {

struct ValidationOptions {
  std::string fit_condition;  // "": the condition with the fewest robots
  int cores = 0;              // the cores the measured robots shared (0: each its own)
  int operators = 1;
  int replications = 200;
  uint64_t seed = 1;
};

struct Prediction {
  double idle_per_run_s = 0.0;        // mean over the replications
  double paper_idle_per_run_s = 0.0;  // the same for the paper's idle
  bool within = false;                // inside the measured mean's 95% interval
  bool paper_within = false;          // the paper's idle inside its measured 95% interval
};

struct ValidationRow {
  std::string condition;
  int robots = 0;
  int runs = 0;
  double measured_idle_s = 0.0;
  core::Interval measured_interval;
  double measured_paper_idle_s = 0.0;  // NaN when the records have no time split
  core::Interval measured_paper_interval;
  Prediction self;
  Prediction fit;
};

struct Validation {
  std::string fit_condition;
  int cores = 0;
  int operators = 1;
  int replications = 0;
  std::vector<ValidationRow> rows;  // by robots
};

core::Result<Validation> Validate(const std::vector<analytics::RunRecord>& runs,
                                  const std::vector<analytics::RequestTimesRecord>& requests,
                                  const std::vector<analytics::ConditionInfoRecord>& conditions,
                                  const ValidationOptions& options);

}  // namespace gf::capacity
