// How long an experiment still has to run, for the progress line: a guess from what the fleet
// reports, never a promise.
#pragma once

#include <vector>

namespace gf::orchestrator {

struct RunningJob {
  double used_s = 0.0;    // of its budget, as the robot last reported
  double budget_s = 0.0;  // T_overall
};

// Seconds until the last job ends. Running jobs end at the latest when their budgets run out;
// jobs not started yet run `workers` at a time, each taking what finished jobs took on average
// (`elapsed_s` over `finished` jobs with `workers` busy) or, before any finished, the whole
// `time_limit_s`.
double EstimateTimeLeft(const std::vector<RunningJob>& running, int waiting, int finished,
                        int workers, double elapsed_s, double time_limit_s);

}  // namespace gf::orchestrator
