// RunService: `guidefleet serve`, the long-running fleet for daily use. Jobs arrive as submissions
// in the database (`guidefleet submit`) and run, one per worker, as workers free up; the operator
// serves their requests through the queue. Runs until `stop`; running jobs are then cancelled and
// recorded as interrupted, and nothing recorded is lost.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include <orchestrator/fleet.h>
#include <orchestrator/ledger.h>

namespace gf::orchestrator {

struct ServiceReport {
  int64_t experiment_id = 0;
  int done = 0;
  int interrupted = 0;
};

core::Result<ServiceReport> RunService(Fleet& fleet, Ledger& ledger, const std::atomic<bool>& stop,
                                       const std::function<void(const std::string&)>& progress);

}  // namespace gf::orchestrator
