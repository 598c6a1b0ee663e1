// Fleet: the orchestrator's view of the robots and its side of the wire. It keeps the worker
// registry (announcements, liveliness), routes every guidance request into the operator queue and
// delivers answers (it is the OperatorClient), keeps the live picture of every robot (it is the
// FleetView), assigns jobs, and records what happens - workers, robot state intervals, every
// request's lifecycle, actions - through the Recorder.
//
// What the experiment runner needs to react to comes out of NextEvent(): finished jobs and lost
// workers. Thread-safe: bus handlers, the runner and operator threads all call in.
#pragma once

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <analytics/recorder.h>
#include <core/scene.h>
#include <idl/transport.h>
#include <operator_queue/operator_queue.h>
#include <orchestrator/fleet_view.h>
#include <orchestrator/job_order.h>
#include <orchestrator/operator_client.h>

namespace gf::orchestrator {

struct JobFinished {
  std::string job_id;
  std::string robot_id;
  std::string result_json;
  double operator_time_s = 0.0;  // operators' time on this job's requests: claim to answer, summed
};

struct WorkerLost {
  std::string robot_id;
  std::string job_id;  // the job it was running, if any
};

using FleetEvent = std::variant<JobFinished, WorkerLost>;

class Fleet : public OperatorClient, public FleetView {
 public:
  // `recorder` must outlive the Fleet.
  static core::Result<std::unique_ptr<Fleet>> Create(
      const idl::DdsOptions& dds, analytics::Recorder& recorder,
      const operator_queue::QueueOptions& queue = {});
  ~Fleet() override;

  void SetExperiment(int64_t experiment_id);
  // From now on workers that leave are stopping, not lost: they are recorded as such and raise no
  // WorkerLost event.
  void BeginShutdown();

  std::vector<WorkerInfo> Workers();
  // Waits until at least `count` workers are alive; false on timeout.
  bool WaitForWorkers(int count, double timeout_s);
  // Idle, alive workers, in robot id order.
  std::vector<std::string> IdleWorkers();

  core::Status Assign(const JobOrder& job, const std::string& robot_id);
  void Cancel(const std::string& job_id, const std::string& robot_id, const std::string& reason);
  std::optional<FleetEvent> NextEvent(double timeout_s);

  // OperatorClient
  std::optional<operator_queue::Request> NextRequest(const std::string& operator_id,
                                                     double timeout_s) override;
  core::Status Claim(const std::string& request_id, const std::string& operator_id) override;
  core::Status Answer(const std::string& request_id, const std::string& operator_id,
                      const OperatorAnswer& answer) override;
  bool IsOpen(const std::string& request_id) override;
  std::vector<operator_queue::Request> OpenRequests() override;
  std::vector<operator_queue::Request> RecentlyClosed() override;
  void MarkDrawn(const std::string& request_id, const std::string& operator_id) override;
  core::Status Defer(const std::string& request_id, const std::string& operator_id) override;
  core::Status SetPolicy(const std::string& name) override;
  std::string policy() override;

  // FleetView
  std::vector<RobotView> Robots() override;
  FleetVersion WaitForChange(const FleetVersion& seen, double timeout_s) override;

  idl::BusStats bus_stats() const { return bus_->stats(); }

 private:
  Fleet(analytics::Recorder& recorder, const operator_queue::QueueOptions& queue)
      : recorder_(recorder), queue_(queue) {}
  void OnAnnouncement(const idl::WorkerAnnouncement& m);
  void OnLost(const std::string& robot_id);
  void OnStatus(const idl::RobotStatus& m);
  void OnRequest(const idl::GuidanceRequest& m);
  void OnAction(const idl::ActionReport& m);
  void OnResult(const idl::JobResult& m);
  void OnPose(const idl::PoseSample& m);
  void RecordClaim(const std::string& request_id, const std::string& operator_id, int64_t now_ns);
  // Records the requests the queue expired (under mutex_).
  void RecordExpired(int64_t now_ns);
  // Bumps the change counters and wakes waiters (under mutex_).
  void QueueChanged();
  void FleetChanged();
  // Marks requests the queue withdrew as withdrawn in the record.
  void RecordWithdrawn(const std::vector<std::string>& request_ids, const std::string& reason,
                       int64_t now_ns);
  void Event(const std::string& kind, const std::string& robot, const std::string& job,
             const std::string& detail);

  analytics::Recorder& recorder_;
  std::unique_ptr<idl::Bus> bus_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, WorkerInfo> workers_;
  std::map<std::string, std::string> job_robot_;   // job id -> robot running it
  std::map<std::string, JobOrder> job_orders_;     // job id -> what it runs
  std::map<std::string, RobotView> views_;         // robot id -> its live picture
  std::map<std::string, double> operator_time_s_;  // job id -> claim-to-answer time so far
  operator_queue::OperatorQueue queue_;
  std::deque<FleetEvent> events_;
  int64_t experiment_id_ = 0;
  bool shutting_down_ = false;
  FleetVersion version_;
};

}  // namespace gf::orchestrator
