// Dispatcher: runs jobs on the fleet's idle workers and keeps the ledger of what becomes of them -
// the loop that both the experiment runner and the service turn. Add jobs; Step() assigns pending
// ones to idle workers and handles one fleet event (a finished job is recorded as done; a job whose
// worker is lost is recorded as interrupted and, with `rerun_on_loss`, queued again at the front;
// a job a halted robot never started is queued again at the front, whatever `rerun_on_loss`).
// Not thread-safe: its owner turns it.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <string>

#include <orchestrator/fleet.h>
#include <orchestrator/ledger.h>

namespace gf::orchestrator {

struct Dispatch {
  JobSpec job;
  JobOrder order;
};

class Dispatcher {
 public:
  using ProgressFn = std::function<void(const std::string& line)>;
  Dispatcher(Fleet& fleet, Ledger& ledger, bool rerun_on_loss, ProgressFn progress)
      : fleet_(fleet),
        ledger_(ledger),
        rerun_on_loss_(rerun_on_loss),
        progress_(std::move(progress)) {}

  void Add(Dispatch d) { pending_.push_back(std::move(d)); }
  void Step(double timeout_s);
  // Cancels every running job and records it as interrupted for `reason`.
  void CancelAll(const std::string& reason);

  bool idle() const { return pending_.empty() && running_.empty(); }
  size_t pending() const { return pending_.size(); }
  int done() const { return done_; }
  int interrupted() const { return interrupted_; }

 private:
  Fleet& fleet_;
  Ledger& ledger_;
  bool rerun_on_loss_;
  ProgressFn progress_;
  std::deque<Dispatch> pending_;
  std::map<std::string, Dispatch> running_;  // robot -> what it runs
  int done_ = 0;
  int interrupted_ = 0;
};

}  // namespace gf::orchestrator
