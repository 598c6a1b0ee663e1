// RunService: `guidefleet serve`, the long-running fleet for daily use. Jobs arrive as submissions
// in the database (`guidefleet submit`) and run, one per worker, as workers free up; the operator
// serves their requests through the queue. Runs until `stop`; running jobs are then cancelled and
// recorded as interrupted, and nothing recorded is lost. It takes submissions as workers can use
// them (the idle workers, and kJobsAhead more), so a backlog of any length waits in the database,
// not in memory.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include <orchestrator/fleet.h>
#include <orchestrator/ledger.h>

namespace gf::orchestrator {

struct ServiceReport {
  int64_t experiment_id = 0;
  int done = 0;
  int interrupted = 0;
};

// What every served job does, on top of what it was submitted with (`guidefleet serve --lookahead
// --speculate --suggest --fallback-after S --reach-first S --execution realtime`; JobSettings).
struct ServedJobOptions {
  bool lookahead = false;
  bool speculate = false;
  bool suggest = false;
  double fallback_after_s = 0.0;  // > 0: with suggest, follow the suggestion after this long
  double reach_first_s = 0.0;     // > 0: every job tries the reach this long before asking
  std::optional<core::ExecutionPace> execution;  // none: as submitted (fast)
};

// Jobs taken beyond the idle workers: what finishes within a poll (half a second) at a thousand
// robots, taken before it is needed.
inline constexpr size_t kJobsAhead = 64;

core::Result<ServiceReport> RunService(Fleet& fleet, Ledger& ledger, const std::atomic<bool>& stop,
                                       const std::function<void(const std::string&)>& progress,
                                       const ServedJobOptions& overlap = {});

}  // namespace gf::orchestrator
