// StopCondition: when a planning call must stop, composed like OMPL's
// plannerOrTerminationCondition: a time budget on the wall or the planning thread's CPU clock, OR
// an external cancel flag (set by another thread, e.g. "guidance arrived"), OR an iteration limit
// (which makes a seeded run bit-reproducible). Free of OMPL types.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>

#include <core/clock.h>

namespace gf::worker::planning {

struct StopCondition {
  core::BudgetClock clock = core::BudgetClock::kWall;
  double budget_s = std::numeric_limits<double>::infinity();
  const std::atomic<bool>* cancel = nullptr;  // not owned; stop as soon as it reads true
  uint64_t max_iterations = 0;                // 0: no limit
  // Called from the planning thread about once a second of the budget clock, with the time used.
  std::function<void(double used_s)> on_progress;
};

}  // namespace gf::worker::planning
