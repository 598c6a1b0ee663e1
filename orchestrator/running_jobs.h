// RunningJobs: the jobs the fleet has assigned and not yet seen end - which robot runs each, the
// order it runs (its scene, to check answers against) and the operators' time on its requests so
// far. Bookkeeping only; not thread-safe: the Fleet calls it under its lock.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <utility>

#include <orchestrator/job_order.h>

namespace gf::orchestrator {

class RunningJobs {
 public:
  void Start(const JobOrder& order, const std::string& robot_id);
  // The order of a running job; null when it is not running.
  const JobOrder* Find(const std::string& job_id) const;
  // Whether `robot_id` is the one running `job_id`.
  bool RunBy(const std::string& job_id, const std::string& robot_id) const;
  // Whether it runs it, or was among the last kRecentlyFinished jobs to finish on it: a report
  // sent before the job's result may arrive after it (topics are not ordered with each other).
  bool RunsOrRan(const std::string& job_id, const std::string& robot_id) const;
  static constexpr size_t kRecentlyFinished = 256;
  // Adds an operator's claim-to-answer time to a running job.
  void AddOperatorTime(const std::string& job_id, double seconds);
  // Ends a running job; returns the operators' time on it.
  double Finish(const std::string& job_id);

 private:
  struct Running {
    JobOrder order;
    std::string robot_id;
    double operator_time_s = 0.0;
  };
  std::map<std::string, Running> jobs_;
  std::deque<std::pair<std::string, std::string>> finished_;  // (job, robot), newest last
};

}  // namespace gf::orchestrator
