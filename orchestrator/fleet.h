// Fleet: the orchestrator's side of the wire. It turns what arrives on the Bus into the fleet's
// state and what the operators and the runner ask into messages, through four parts it owns:
// - WorkerRegistry: who is alive and what each runs (worker_registry.h);
// - RequestRouter: the operator queue and its record (request_router.h);
// - RunningJobs: what was assigned and not yet finished (running_jobs.h);
// - LiveView: each robot's live picture (live_view.h);
// and records the rest (workers, state intervals, actions, events) to the FleetLog. It is the
// OperatorClient the operators use and the FleetView the terminal shows.
//
// What the experiment runner must react to comes out of NextEvent(): finished jobs and lost
// workers. Time (deadlines, expiry, every instant it records) comes from the injected Clock: a
// sample counts as arriving when it arrives, never at its sender's stamp, so hosts whose clocks
// disagree neither reorder the queue, nor move deadlines, nor skew the record. The bus and the log
// are injected too, so fleet logic runs on fakes in tests.
// Thread-safe: one lock around the parts; bus handlers, the runner and operator threads all call
// in. Nothing is published while the lock is held.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <analytics/fleet_log.h>
#include <core/clock.h>
#include <idl/bus.h>
#include <orchestrator/clock_offsets.h>
#include <orchestrator/fleet_view.h>
#include <orchestrator/job_order.h>
#include <orchestrator/live_view.h>
#include <orchestrator/operator_client.h>
#include <orchestrator/refusals.h>
#include <orchestrator/request_router.h>
#include <orchestrator/running_jobs.h>
#include <orchestrator/unannounced_senders.h>
#include <orchestrator/worker_registry.h>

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

// A job given to a robot that reported halted (an emergency stop) without having started it: the
// orchestrator assigned it before hearing of the stop. The fleet has taken it back (the worker is
// told to drop it) so that another robot, or this one once released, runs it.
struct JobReturned {
  std::string robot_id;
  std::string job_id;
  std::string reason;
};

using FleetEvent = std::variant<JobFinished, WorkerLost, JobReturned>;

class Fleet : public OperatorClient, public FleetView {
 public:
  // Subscribes to `bus` (not yet started) and starts it. `log` and `clock` must outlive the Fleet.
  // `stamp_clock`: the clock the bus stamps samples with, which the workers' clock offsets are
  // measured against; null: `clock` (a scale model's `clock` runs slower than its stamps').
  static core::Result<std::unique_ptr<Fleet>> Create(std::unique_ptr<idl::Bus> bus,
                                                     analytics::FleetLog& log,
                                                     const core::Clock& clock,
                                                     const operator_queue::QueueOptions& queue = {},
                                                     const core::Clock* stamp_clock = nullptr);
  ~Fleet() override;

  void SetExperiment(int64_t experiment_id);
  // From now on workers that leave are stopping, not lost: they are recorded as such and raise no
  // WorkerLost event.
  void BeginShutdown();

  std::vector<WorkerInfo> Workers();
  // Waits until at least `count` workers are alive: true when they are; false when `timeout_s`
  // passed or `stop` became true first (checked at least every 100 ms).
  bool WaitForWorkers(int count, double timeout_s, const std::atomic<bool>& stop);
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
  operator_queue::QueueView Queue(const operator_queue::QueueQuery& query) override;
  void MarkDrawn(const std::string& request_id, const std::string& operator_id) override;
  core::Status Defer(const std::string& request_id, const std::string& operator_id) override;
  core::Status GiveBack(const std::string& request_id, const std::string& operator_id) override;
  core::Status SetPolicy(const std::string& name) override;
  std::string policy() override;

  // FleetView
  std::vector<RobotView> Robots() override;
  RobotPage Page(const RobotQuery& query) override;
  FleetVersion WaitForChange(const FleetVersion& seen, double timeout_s) override;

  idl::BusStats bus_stats() const { return bus_->stats(); }
  // What was refused from the wire so far, by kind (orchestrator/refusals.h).
  std::map<std::string, uint64_t> refusals();
  // Finished jobs and lost workers not yet taken by NextEvent: a number that keeps growing says
  // the loop turning NextEvent (the dispatcher) falls behind the fleet.
  size_t events_waiting();

 private:
  Fleet(analytics::FleetLog& log, const core::Clock& clock,
        const operator_queue::QueueOptions& queue, const core::Clock& stamp_clock)
      : log_(log), clock_(clock), stamp_clock_(stamp_clock), router_(log, queue) {}
  void OnAnnouncement(const idl::WorkerAnnouncement& m);
  void OnLost(const std::string& robot_id);
  void OnStatus(const idl::RobotStatus& m);
  // OnStatus under the lock: records the report; returns the job taken back from a robot that
  // reports halted before starting it (the caller tells the worker to drop it).
  std::optional<JobReturned> ApplyStatus(const idl::RobotStatus& m);
  void OnRequest(const idl::GuidanceRequest& m);
  // A robot withdraws its own request (solved on its own, a stale look-ahead); refused for a
  // request it did not ask.
  void OnWithdrawal(const idl::RequestWithdrawal& m);
  void OnAction(const idl::ActionReport& m);
  // Records an accepted action report (under mutex_).
  void RecordAction(const idl::ActionReport& m);
  void OnResult(const idl::JobResult& m);
  void OnPose(const idl::PoseSample& m);
  // Bump the change counters and wake waiters (under mutex_).
  void QueueChanged();
  void FleetChanged();
  void Event(const std::string& kind, const std::string& robot, const std::string& job,
             const std::string& detail);
  // Measures `robot`'s clock from a sample it stamped (under mutex_); records a better measure.
  void ObserveClock(const std::string& robot, int64_t stamp_ns, int64_t arrival_ns);
  // Refuses the robots heard from that have not announced themselves within the grace
  // (orchestrator/unannounced_senders.h), or all of them once shutting down (under mutex_).
  void RefuseUnannounced();

  analytics::FleetLog& log_;
  const core::Clock& clock_;
  const core::Clock& stamp_clock_;  // the bus's stamps' (Create)
  std::unique_ptr<idl::Bus> bus_;
  std::mutex mutex_;
  std::condition_variable changed_;  // any change (queue or fleet)
  // Only the queue's changes: what the operators waiting for a request wake on (not for every
  // pose sample of a thousand robots).
  std::condition_variable queue_changed_;
  WorkerRegistry workers_;
  // The sequence number each robot's registered process announced itself with (OnAnnouncement).
  std::map<std::string, uint64_t> process_seq_;
  RequestRouter router_;
  RunningJobs jobs_;
  ClockOffsets clocks_;
  LiveView view_;
  Refusals refused_;
  UnannouncedSenders unannounced_;
  std::deque<FleetEvent> events_;
  int64_t experiment_id_ = 0;
  bool shutting_down_ = false;
  FleetVersion version_;
};

}  // namespace gf::orchestrator
