// ExperimentRunner: runs an experiment's jobs on the fleet, group by group - a group's jobs run
// together, under the one operator - and keeps the ledger. A job whose worker is lost is recorded
// as interrupted and (with rerun_on_worker_loss) run again on another worker. Stopping (the flag)
// cancels the running jobs and leaves them interrupted, to be rerun by --resume.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include <orchestrator/experiment.h>
#include <orchestrator/fleet.h>
#include <orchestrator/ledger.h>

namespace gf::orchestrator {

struct RunReport {
  int64_t experiment_id = 0;
  int jobs = 0;
  int done = 0;
  int interrupted = 0;
  bool stopped = false;
  double wall_s = 0.0;
};

class ExperimentRunner {
 public:
  using ProgressFn = std::function<void(const std::string& line)>;
  ExperimentRunner(Fleet& fleet, Ledger& ledger, ProgressFn progress)
      : fleet_(fleet), ledger_(ledger), progress_(std::move(progress)) {}

  core::Result<RunReport> Run(const Experiment& experiment, bool resume,
                              const std::atomic<bool>& stop);

 private:
  Fleet& fleet_;
  Ledger& ledger_;
  ProgressFn progress_;
};

}  // namespace gf::orchestrator
