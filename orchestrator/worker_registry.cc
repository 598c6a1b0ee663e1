#include <orchestrator/worker_registry.h>

namespace gf::orchestrator {

bool WorkerRegistry::Join(const std::string& robot_id, const std::string& backend, int64_t pid) {
  WorkerInfo& w = workers_[robot_id];
  const bool rejoined = !w.alive && !w.robot_id.empty();
  w.robot_id = robot_id;
  w.backend = backend;
  w.pid = pid;
  w.alive = true;
  w.job_id.clear();
  unstarted_.erase(robot_id);
  w.state = core::RobotState::kIdle;
  return rejoined;
}

bool WorkerRegistry::AliveAs(const std::string& robot_id, const std::string& backend,
                             int64_t pid) const {
  auto it = workers_.find(robot_id);
  return it != workers_.end() && it->second.alive && it->second.backend == backend &&
         it->second.pid == pid;
}

std::optional<std::string> WorkerRegistry::Lose(const std::string& robot_id) {
  auto it = workers_.find(robot_id);
  if (it == workers_.end() || !it->second.alive) return std::nullopt;
  it->second.alive = false;
  std::string job = std::move(it->second.job_id);
  it->second.job_id.clear();
  unstarted_.erase(robot_id);
  return job;
}

std::optional<StatusChange> WorkerRegistry::Report(const std::string& robot_id,
                                                   const std::string& job_id,
                                                   core::RobotState state, const std::string& phase,
                                                   double used_s, double budget_s, uint32_t actions,
                                                   const std::string& fault) {
  auto it = workers_.find(robot_id);
  if (it == workers_.end()) return std::nullopt;
  WorkerInfo& w = it->second;
  StatusChange change;
  change.state = w.state != state || w.phase != phase;
  change.fault = w.fault != fault;
  change.previous_fault = w.fault;
  w.state = state;
  w.phase = phase;
  w.used_s = used_s;
  w.budget_s = budget_s;
  w.actions = actions;
  w.fault = fault;
  if (!w.job_id.empty() && job_id == w.job_id) unstarted_.erase(robot_id);
  return change;
}

bool WorkerRegistry::IsAlive(const std::string& robot_id) const {
  auto it = workers_.find(robot_id);
  return it != workers_.end() && it->second.alive;
}

std::optional<int64_t> WorkerRegistry::PidOf(const std::string& robot_id) const {
  auto it = workers_.find(robot_id);
  if (it == workers_.end() || !it->second.alive) return std::nullopt;
  return it->second.pid;
}

std::optional<std::string> WorkerRegistry::JobOf(const std::string& robot_id) const {
  auto it = workers_.find(robot_id);
  if (it == workers_.end() || !it->second.alive) return std::nullopt;
  return it->second.job_id;
}

std::optional<std::string> WorkerRegistry::UnstartedJobOf(const std::string& robot_id) const {
  const std::optional<std::string> job = JobOf(robot_id);
  if (!job || job->empty() || unstarted_.count(robot_id) == 0) return std::nullopt;
  return job;
}

void WorkerRegistry::SetJob(const std::string& robot_id, const std::string& job_id) {
  auto it = workers_.find(robot_id);
  if (it == workers_.end()) return;
  it->second.job_id = job_id;
  if (job_id.empty())
    unstarted_.erase(robot_id);
  else
    unstarted_.insert(robot_id);
}

void WorkerRegistry::ClearJob(const std::string& robot_id) { SetJob(robot_id, ""); }

int WorkerRegistry::AliveCount() const {
  int alive = 0;
  for (const auto& [id, w] : workers_) alive += w.alive;
  return alive;
}

std::vector<std::string> WorkerRegistry::Idle() const {
  std::vector<std::string> idle;
  for (const auto& [id, w] : workers_) {
    if (w.alive && w.job_id.empty() && w.state != core::RobotState::kHalted) idle.push_back(id);
  }
  return idle;
}

std::vector<WorkerInfo> WorkerRegistry::All() const {
  std::vector<WorkerInfo> out;
  for (const auto& [id, w] : workers_) out.push_back(w);
  return out;
}

}  // namespace gf::orchestrator
