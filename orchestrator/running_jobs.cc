#include <orchestrator/running_jobs.h>

namespace gf::orchestrator {

void RunningJobs::Start(const JobOrder& order, const std::string& robot_id) {
  jobs_[order.job_id] = Running{order, robot_id, 0.0};
}

const JobOrder* RunningJobs::Find(const std::string& job_id) const {
  auto it = jobs_.find(job_id);
  return it == jobs_.end() ? nullptr : &it->second.order;
}

bool RunningJobs::RunBy(const std::string& job_id, const std::string& robot_id) const {
  auto it = jobs_.find(job_id);
  return it != jobs_.end() && it->second.robot_id == robot_id;
}

bool RunningJobs::RunsOrRan(const std::string& job_id, const std::string& robot_id) const {
  if (RunBy(job_id, robot_id)) return true;
  for (const auto& [job, robot] : finished_) {
    if (job == job_id && robot == robot_id) return true;
  }
  return false;
}

void RunningJobs::AddOperatorTime(const std::string& job_id, double seconds) {
  auto it = jobs_.find(job_id);
  if (it != jobs_.end()) it->second.operator_time_s += seconds;
}

double RunningJobs::Finish(const std::string& job_id) {
  auto it = jobs_.find(job_id);
  if (it == jobs_.end()) return 0.0;
  const double seconds = it->second.operator_time_s;
  finished_.emplace_back(job_id, it->second.robot_id);
  if (finished_.size() > kRecentlyFinished) finished_.pop_front();
  jobs_.erase(it);
  return seconds;
}

}  // namespace gf::orchestrator
