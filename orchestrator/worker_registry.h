// WorkerRegistry: the workers the fleet knows, by robot id - who is alive, which job each runs and
// what it last reported. Bookkeeping only (no I/O, no time); not thread-safe: the Fleet calls it
// under its lock.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <orchestrator/fleet_view.h>

namespace gf::orchestrator {

// What a status report changed.
struct StatusChange {
  bool state = false;  // the state or the phase moved: a new recorded interval
  bool fault = false;  // the fault appeared, changed or cleared
  std::string previous_fault;
};

class WorkerRegistry {
 public:
  // A worker announced itself: alive and idle, whatever it was before. True when it was known
  // and not alive (it rejoined).
  bool Join(const std::string& robot_id, const std::string& backend, int64_t pid);
  // The worker is gone: not alive, no job. Returns the job it was running ("" for none), or
  // nullopt when it was unknown or already gone.
  std::optional<std::string> Lose(const std::string& robot_id);
  // Applies a status report of a known worker; nullopt for an unknown one. A report naming the
  // job the worker was given marks that job started.
  std::optional<StatusChange> Report(const std::string& robot_id, const std::string& job_id,
                                     core::RobotState state, const std::string& phase,
                                     double used_s, double budget_s, uint32_t actions,
                                     const std::string& fault);

  bool IsAlive(const std::string& robot_id) const;
  // Alive as this very worker process (the same backend and pid): its announcement says nothing
  // new. A worker announces itself again every few seconds while idle, so that after a cut link
  // it rejoins; that must not reset a worker the orchestrator has just given a job.
  bool AliveAs(const std::string& robot_id, const std::string& backend, int64_t pid) const;
  // The pid of the worker process `robot_id` is alive as; nullopt when it is not alive.
  std::optional<int64_t> PidOf(const std::string& robot_id) const;
  // The job `robot_id` runs ("" when idle); nullopt when it is not alive.
  std::optional<std::string> JobOf(const std::string& robot_id) const;
  // The job `robot_id` was given and has not yet reported running (nullopt when none, or when it
  // is not alive). A worker holds a job it is given while halted until the stop is released.
  std::optional<std::string> UnstartedJobOf(const std::string& robot_id) const;
  void SetJob(const std::string& robot_id, const std::string& job_id);
  void ClearJob(const std::string& robot_id);

  int AliveCount() const;
  // Alive workers without a job that can take one (not halted by an emergency stop: its worker
  // would hold the job until the stop is released), in robot id order.
  std::vector<std::string> Idle() const;
  // Every known worker, in robot id order.
  std::vector<WorkerInfo> All() const;

 private:
  std::map<std::string, WorkerInfo> workers_;
  std::set<std::string> unstarted_;  // robots given a job no report of theirs has named yet
};

}  // namespace gf::orchestrator
