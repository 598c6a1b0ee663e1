// WorkerNode: one robot on the fleet's DDS domain (`guidefleet worker`). It announces itself, takes
// the jobs assigned to its robot id, runs Guided-RTC with each job's guidance - asking the
// operators through the orchestrator when the guidance is "operator" - and publishes every state
// change, its poses while executing, each action's outcome and the job's result. One job at a time.
// With a RobotProvider (a real robot), it also watches the robot's health: a fault (stale motion
// capture) shows as state "paused" with the fault; an emergency stop as "halted", cancels the
// running job and holds back new ones until it is released.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include <core/clock.h>
#include <idl/bus.h>
#include <worker/guidance/remote_guidance.h>
#include <worker/node/robot_provider.h>

namespace gf::worker::node {

struct WorkerOptions {
  std::string robot_id;
  // Not owned, outlives the node: where each job's robot comes from; null: simulated robots.
  RobotProvider* robot = nullptr;
  // On for every job this worker runs, whatever its assignment says (`guidefleet worker
  // --lookahead --speculate`; docs/planning.md).
  bool lookahead = false;
  bool speculate = false;
};

class WorkerNode : private guidance::GuidanceChannel {
 public:
  // Subscribes to `bus` (not yet started; speaking as the robot) and starts it. `clock` (the time
  // stamps' clock) must outlive the node.
  static core::Result<std::unique_ptr<WorkerNode>> Create(const WorkerOptions& options,
                                                          std::unique_ptr<idl::Bus> bus,
                                                          const core::Clock& clock);
  ~WorkerNode() override;

  // Serves jobs until `stop` reads true (checked at least every 100 ms).
  void Run(const std::atomic<bool>& stop);

  // For the GRTC observer.
  void PublishStatus(core::RobotState state, const std::string& phase, double used_s,
                     double budget_s, uint32_t actions);
  idl::Bus& bus() { return *bus_; }
  const std::string& job_id() const { return job_id_; }

 private:
  WorkerNode(WorkerOptions options, const core::Clock& clock)
      : options_(std::move(options)), clock_(clock) {}
  std::string Send(const guidance::Observation& observation,
                   const std::string& observation_json) override;
  Reply Wait(const std::string& request_id, double timeout_s,
             const std::atomic<bool>* not_needed) override;
  void Withdraw(const std::string& request_id, const std::string& reason) override;
  void RunJob(const idl::JobAssignment& job);
  // Polls the provider's health until stop_; publishes changes and cancels on an emergency stop.
  void WatchHealth();
  std::string_view backend() const;
  // Keeps `reply` for Wait() if `request_id` is one of this job's outstanding requests; drops it
  // otherwise (stale, withdrawn or not ours).
  void Deliver(const std::string& request_id, Reply reply);

  WorkerOptions options_;
  const core::Clock& clock_;
  std::unique_ptr<idl::Bus> bus_;
  int64_t pid_ = 0;  // this process's, as announced: it takes only jobs assigned to it
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<idl::JobAssignment> jobs_;
  std::set<std::string> seen_jobs_;  // "job#seq" of every assignment taken
  std::string job_id_;               // the job running now (only the job thread writes it)
  int64_t job_assigned_ns_ = 0;      // its assignment's stamp: an older cancel is not for it
  std::atomic<bool> cancel_{false};
  std::string cancel_reason_;  // why cancel_ was set (the orchestrator's reason, an e-stop)
  const std::atomic<bool>* stop_ = nullptr;
  std::set<std::string> outstanding_;  // requests sent and neither answered nor withdrawn
  std::map<std::string, Reply> replies_;
  uint64_t requests_ = 0;
  idl::RobotStatus last_status_;  // as the job last reported it, before health overrides it
  RobotHealth health_;
  std::thread health_thread_;
};

}  // namespace gf::worker::node
