#include <algorithm>
#include <chrono>
#include <limits>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <orchestrator/answer_check.h>
#include <orchestrator/fleet.h>
#include <orchestrator/robot_listing.h>

namespace gf::orchestrator {
namespace {

constexpr double kMaxTimeLeft_s = 365.0 * 24 * 3600;

}  // namespace

core::Result<std::unique_ptr<Fleet>> Fleet::Create(std::unique_ptr<idl::Bus> bus,
                                                   analytics::FleetLog& log,
                                                   const core::Clock& clock,
                                                   const operator_queue::QueueOptions& queue,
                                                   const core::Clock* stamp_clock) {
  std::unique_ptr<Fleet> fleet(
      new Fleet(log, clock, queue, stamp_clock != nullptr ? *stamp_clock : clock));
  fleet->bus_ = std::move(bus);
  Fleet* f = fleet.get();
  idl::Bus& b = *fleet->bus_;
  b.Subscribe([f](const idl::WorkerAnnouncement& m) { f->OnAnnouncement(m); });
  b.OnWorkerLost([f](const std::string& id) { f->OnLost(id); });
  b.Subscribe([f](const idl::RobotStatus& m) { f->OnStatus(m); });
  b.Subscribe([f](const idl::GuidanceRequest& m) { f->OnRequest(m); });
  b.Subscribe([f](const idl::RequestWithdrawal& m) { f->OnWithdrawal(m); });
  b.Subscribe([f](const idl::ActionReport& m) { f->OnAction(m); });
  b.Subscribe([f](const idl::JobResult& m) { f->OnResult(m); });
  b.Subscribe([f](const idl::PoseSample& m) { f->OnPose(m); });
  if (core::Status s = b.Start(); !s.ok()) return s;
  return fleet;
}

// The bus stops first: its thread runs the handlers, which use the bus and the members declared
// after it.
Fleet::~Fleet() {
  if (bus_) bus_->Stop();
}

void Fleet::SetExperiment(int64_t experiment_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  experiment_id_ = experiment_id;
}

void Fleet::BeginShutdown() {
  std::lock_guard<std::mutex> lock(mutex_);
  shutting_down_ = true;
}

void Fleet::QueueChanged() {
  ++version_.queue;
  changed_.notify_all();
  queue_changed_.notify_all();
}

void Fleet::FleetChanged() {
  ++version_.fleet;
  changed_.notify_all();
}

void Fleet::Event(const std::string& kind, const std::string& robot, const std::string& job,
                  const std::string& detail) {
  log_.Event({clock_.NowNs(), kind, robot, job, detail});
}

void Fleet::OnAnnouncement(const idl::WorkerAnnouncement& m) {
  const std::string& robot = m.header.robot_id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (workers_.AliveAs(robot, m.backend, m.pid)) {  // an idle worker's periodic hello
      ObserveClock(robot, m.header.stamp_ns, stamp_clock_.NowNs());
      return;
    }
    // Another process speaking for a live robot. Sequence numbers start at a process's start time
    // (idl/dds_bus.cc), so a lower one is an older process - a restarted worker's old one still
    // alive, saying hello while the new one works: heard, it would take the robot's job from it.
    // The newer process is the robot until it is lost.
    if (auto newest = process_seq_.find(robot);
        newest != process_seq_.end() && workers_.JobOf(robot) && m.header.seq < newest->second) {
      refused_.Count("older_process", "an older process of '" + robot + "' (pid " +
                                          std::to_string(m.pid) + ") announced itself");
      return;
    }
    process_seq_[robot] = m.header.seq;
    const bool rejoined = workers_.Join(robot, m.backend, m.pid);
    unannounced_.Announced(robot);
    const int64_t now = clock_.NowNs();
    clocks_.Forget(robot);
    // Recorded once measured (ObserveClock); one sample is not a measure.
    (void)clocks_.Observe(robot, m.header.stamp_ns, stamp_clock_.NowNs());
    log_.WorkerJoined({experiment_id_, robot, m.backend, m.version, m.pid, now});
    if (rejoined) spdlog::info("worker {} rejoined", robot);
    view_.Forget(robot);
    FleetChanged();
  }
  spdlog::info("worker {} joined ({} backend, pid {})", robot, m.backend, m.pid);
  Event("worker_joined", robot, "", m.backend);
}

void Fleet::ObserveClock(const std::string& robot, int64_t stamp_ns, int64_t arrival_ns) {
  if (const std::optional<double> better = clocks_.Observe(robot, stamp_ns, arrival_ns))
    log_.WorkerClockOffset(robot, *better);
  if (clocks_.ShouldWarn(robot)) {
    const double off = clocks_.Of(robot).value_or(0.0);
    spdlog::warn(
        "worker {}'s clock is {:.1f} s {} this host's: its samples are still heard, and deadlines, "
        "the queue and the record keep this host's clock (docs/deployment.md, \"Clocks\")",
        robot, off > 0 ? off : -off, off > 0 ? "ahead of" : "behind");
  }
}

void Fleet::OnLost(const std::string& robot_id) {
  std::string job;
  size_t withdrawn = 0;
  bool stopping = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::optional<std::string> was_running = workers_.Lose(robot_id);
    if (!was_running) return;
    job = *was_running;
    stopping = shutting_down_;
    const int64_t now = clock_.NowNs();
    log_.WorkerLeft(robot_id, now);
    withdrawn = router_.WithdrawRobot(robot_id, "worker lost", now);
    if (!stopping) events_.push_back(WorkerLost{robot_id, job});
    QueueChanged();
    FleetChanged();
  }
  bus_->RetireFor(robot_id);  // answers to a worker process that is gone
  if (stopping) {
    spdlog::info("worker {} stopped", robot_id);
    Event("worker_stopped", robot_id, job, "");
  } else {
    spdlog::warn("worker {} lost{}", robot_id, job.empty() ? "" : " while running " + job);
    Event("worker_lost", robot_id, job, std::to_string(withdrawn) + " requests withdrawn");
  }
}

void Fleet::OnStatus(const idl::RobotStatus& m) {
  std::optional<JobReturned> returned;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    returned = ApplyStatus(m);
  }
  if (returned) {
    spdlog::warn("robot {} is halted and never started {}: it goes back to the jobs to run",
                 returned->robot_id, returned->job_id);
    Cancel(returned->job_id, returned->robot_id, returned->reason);
  }
}

std::optional<JobReturned> Fleet::ApplyStatus(const idl::RobotStatus& m) {
  const std::string& robot = m.header.robot_id;
  const std::optional<StatusChange> change =
      workers_.Report(robot, m.job_id, m.state, m.phase, m.used_s, m.budget_s, m.actions, m.fault);
  if (!change) {
    // Often only early: its announcement may come after it (unannounced_senders.h).
    if (!unannounced_.Hold(robot, clock_.NowNs()))
      refused_.Count("unknown_robot", "status from unknown robot '" + robot + "'");
    RefuseUnannounced();
    return std::nullopt;
  }
  ObserveClock(robot, m.header.stamp_ns, stamp_clock_.NowNs());
  if (change->fault) {
    if (!m.fault.empty()) spdlog::warn("robot {}: {}", robot, m.fault);
    Event(m.fault.empty() ? "robot_fault_cleared" : "robot_fault", robot, m.job_id,
          m.fault.empty() ? change->previous_fault : m.fault);
  }
  FleetChanged();
  const bool waits =
      m.state == core::RobotState::kWaiting || m.state == core::RobotState::kSpeculating;
  if (waits && router_.Needed(robot) > 0) QueueChanged();
  if (change->state) {
    log_.RobotStateEntered({robot, m.job_id, std::string(core::kRobotStateNames.Name(m.state)),
                            m.phase, clock_.NowNs()});
  }
  if (m.state != core::RobotState::kHalted) return std::nullopt;
  const std::optional<std::string> unstarted = workers_.UnstartedJobOf(robot);
  if (!unstarted) return std::nullopt;
  JobReturned returned{robot, *unstarted,
                       "robot " + robot + " is halted (" + m.fault + ") and had not started it"};
  workers_.ClearJob(robot);
  (void)jobs_.Finish(returned.job_id);
  Event("job_returned", robot, returned.job_id, returned.reason);
  events_.push_back(returned);
  FleetChanged();
  return returned;
}

void Fleet::OnRequest(const idl::GuidanceRequest& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!workers_.IsAlive(m.header.robot_id)) {
    refused_.Count("unknown_robot",
                   "request " + m.request_id + " from unknown robot '" + m.header.robot_id + "'");
    return;
  }
  if (!jobs_.RunBy(m.job_id, m.header.robot_id)) {
    refused_.Count("not_its_job", "request " + m.request_id + " for job '" + m.job_id +
                                      "', which " + m.header.robot_id + " is not running");
    return;
  }
  operator_queue::Request r;
  r.request_id = m.request_id;
  r.robot_id = m.header.robot_id;
  r.job_id = m.job_id;
  r.observation_json = m.observation_json;
  r.time_left_s = m.time_left_s;
  r.actions_so_far = m.actions_so_far;
  r.last_outcome = m.last_outcome;
  r.ahead = m.ahead;
  // The orchestrator's clock, not the sender's stamp: neither a request's place in the queue nor
  // its deadline may depend on the hosts' clocks agreeing.
  r.created_ns = clock_.NowNs();
  const JobOrder* order = jobs_.Find(m.job_id);
  if (order != nullptr && order->settings.budget_clock == core::BudgetClock::kWall) {
    // The time left comes from the wire: bounded (no budget is longer than a year) and added
    // without overflow.
    const double left_s = std::clamp(m.time_left_s, 0.0, kMaxTimeLeft_s);
    if (__builtin_add_overflow(r.created_ns, static_cast<int64_t>(left_s * 1e9), &r.deadline_ns))
      r.deadline_ns = std::numeric_limits<int64_t>::max();
  }
  // A request that replaces this robot's look-ahead in the same job takes its place (the robot
  // waits since then, or was to be served by then); any other `replaces` is ignored.
  if (!m.replaces.empty()) {
    const std::optional<operator_queue::Request> replaced = router_.Find(m.replaces);
    if (replaced && replaced->robot_id == r.robot_id && replaced->job_id == r.job_id &&
        replaced->place_ns() < r.created_ns) {
      r.replaced_created_ns = replaced->place_ns();
    }
  }
  if (core::Status s = router_.Add(r); !s.ok()) {
    spdlog::warn("{}", s.message());
    return;
  }
  QueueChanged();
}

void Fleet::OnWithdrawal(const idl::RequestWithdrawal& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::optional<operator_queue::Request> request = router_.Find(m.request_id);
    if (!request || request->robot_id != m.header.robot_id) {
      refused_.Count("not_its_request", "withdrawal of request '" + m.request_id + "' by '" +
                                            m.header.robot_id + "', which did not ask it");
      return;
    }
    if (router_.Withdraw(m.request_id, m.reason, clock_.NowNs())) QueueChanged();
  }
  bus_->Retire(m.request_id);  // an answer that crossed the withdrawal
}

void Fleet::OnAction(const idl::ActionReport& m) {
  bool acted_on = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!jobs_.RunsOrRan(m.job_id, m.header.robot_id)) {
      refused_.Count("not_its_job", "action report for job '" + m.job_id + "' from '" +
                                        m.header.robot_id + "', which did not run it");
      return;
    }
    RecordAction(m);
    const std::optional<operator_queue::Request> request = router_.Find(m.request_id);
    acted_on = request && request->robot_id == m.header.robot_id;
  }
  // The robot acted on the answer to its own request, so it has it.
  if (acted_on) bus_->Retire(m.request_id);
}

void Fleet::RecordAction(const idl::ActionReport& m) {
  const nlohmann::json action = nlohmann::json::parse(m.action_json, nullptr, false);
  const std::string outcome =
      action.is_object() && action.contains("outcome") && action["outcome"].is_string()
          ? action["outcome"].get<std::string>()
          : "";
  const nlohmann::json planning_field = action.is_object() && action.contains("planning_time_s")
                                            ? action["planning_time_s"]
                                            : nlohmann::json();
  const double planning = planning_field.is_number() ? planning_field.get<double>() : 0.0;
  log_.Action({m.job_id, m.header.robot_id, m.request_id, m.action_json, outcome, planning,
               clock_.NowNs()});
  view_.SetLastAction(m.header.robot_id, m.action_json);
  FleetChanged();
}

void Fleet::OnPose(const idl::PoseSample& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!jobs_.RunBy(m.job_id, m.header.robot_id)) return;  // stale (or forged): dropped quietly
  view_.SetPoses(m.header.robot_id, m.robot_x, m.robot_y, m.robot_yaw, m.objects_xy,
                 clock_.NowNs());
  FleetChanged();
}

void Fleet::OnResult(const idl::JobResult& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Only the result of the job the robot runs frees it: a forged or stale one leaves it busy.
    if (workers_.JobOf(m.header.robot_id) == m.job_id) workers_.ClearJob(m.header.robot_id);
    if (!jobs_.RunBy(m.job_id, m.header.robot_id)) {
      refused_.Count("not_its_job", "result for job '" + m.job_id + "' from '" + m.header.robot_id +
                                        "', which was not running it");
      return;
    }
    const double operator_time_s = jobs_.Finish(m.job_id);
    // A request still open when its job ends (the robot's time ran out while it waited) is
    // withdrawn, in the queue and in the record.
    router_.WithdrawRobot(m.header.robot_id, "job finished", clock_.NowNs());
    events_.push_back(JobFinished{m.job_id, m.header.robot_id, m.result_json, operator_time_s});
    QueueChanged();
    FleetChanged();
  }
  // The job's answers, acted on or not (none of the robot's next job can be written yet: it must
  // first be assigned, plan and ask).
  bus_->RetireFor(m.header.robot_id);
}

void Fleet::RefuseUnannounced() {
  // Once the fleet is shutting down, no announcement is awaited any more.
  const int64_t now = shutting_down_ ? std::numeric_limits<int64_t>::max() / 2 : clock_.NowNs();
  for (const std::string& robot : unannounced_.Expired(now))
    refused_.Count("unknown_robot",
                   "status from robot '" + robot + "', which has not announced itself within " +
                       std::to_string(UnannouncedSenders::kGraceNs / 1'000'000'000) + " s");
}

std::map<std::string, uint64_t> Fleet::refusals() {
  std::lock_guard<std::mutex> lock(mutex_);
  RefuseUnannounced();
  return refused_.counts();
}

size_t Fleet::events_waiting() {
  std::lock_guard<std::mutex> lock(mutex_);
  return events_.size();
}

std::vector<WorkerInfo> Fleet::Workers() {
  std::lock_guard<std::mutex> lock(mutex_);
  return workers_.All();
}

bool Fleet::WaitForWorkers(int count, double timeout_s, const std::atomic<bool>& stop) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::unique_lock<std::mutex> lock(mutex_);
  while (workers_.AliveCount() < count) {
    if (stop || std::chrono::steady_clock::now() >= deadline) return false;
    changed_.wait_for(lock, std::chrono::milliseconds(100));
  }
  return true;
}

std::vector<std::string> Fleet::IdleWorkers() {
  std::lock_guard<std::mutex> lock(mutex_);
  return workers_.Idle();
}

core::Status Fleet::Assign(const JobOrder& job, const std::string& robot_id) {
  int64_t worker_pid = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::optional<std::string> running = workers_.JobOf(robot_id);
    if (!running) return core::Status::Error("no live worker " + robot_id);
    if (!running->empty()) return core::Status::Error(robot_id + " is busy with " + *running);
    worker_pid = workers_.PidOf(robot_id).value_or(0);
    workers_.SetJob(robot_id, job.job_id);
    jobs_.Start(job, robot_id);
    view_.StartJob(robot_id, job.scene_json);
    FleetChanged();
  }
  idl::JobAssignment m;
  m.header.robot_id = robot_id;
  m.job_id = job.job_id;
  m.scene_json = job.scene_json;
  m.planner = job.settings.planner;
  m.guidance = job.settings.guidance;
  m.budget_clock = job.settings.budget_clock;
  m.physics = job.settings.physics;
  m.time_limit_s = job.settings.time_limit_s;
  m.push_time_limit_s = job.settings.push_time_limit_s;
  m.seed = job.seed;
  m.max_iterations = job.max_iterations;
  m.lookahead = job.settings.lookahead;
  m.speculate = job.settings.speculate;
  m.suggest = job.settings.suggest;
  m.fallback_after_s = job.settings.fallback_after_s;
  m.reach_first_s = job.settings.reach_first_s;
  m.execution = job.settings.execution;
  m.worker_pid = worker_pid;
  return bus_->Publish(m);
}

void Fleet::Cancel(const std::string& job_id, const std::string& robot_id,
                   const std::string& reason) {
  idl::JobCancel m;
  m.header.robot_id = robot_id;
  m.job_id = job_id;
  m.reason = reason;
  bus_->Publish(m);
}

std::optional<FleetEvent> Fleet::NextEvent(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                         [&] { return !events_.empty(); })) {
    return std::nullopt;
  }
  FleetEvent e = events_.front();
  events_.pop_front();
  return e;
}

std::optional<operator_queue::Request> Fleet::NextRequest(const std::string& operator_id,
                                                          double timeout_s) {
  (void)operator_id;
  std::unique_lock<std::mutex> lock(mutex_);
  std::optional<operator_queue::Request> head;
  queue_changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    head = router_.Head(clock_.NowNs());
    return head.has_value();
  });
  return head;
}

core::Status Fleet::Claim(const std::string& request_id, const std::string& operator_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  core::Status s = router_.Claim(request_id, operator_id, clock_.NowNs());
  if (s.ok()) QueueChanged();
  return s;
}

core::Status Fleet::Answer(const std::string& request_id, const std::string& operator_id,
                           const OperatorAnswer& a) {
  std::string robot;
  double decision_s = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto request = router_.Find(request_id);
    if (!request) return core::Status::Error("no request " + request_id);
    if (core::Status s = CheckBasis(a); !s.ok()) return s;
    if (!a.reach) {
      const JobOrder* order = jobs_.Find(request->job_id);
      if (order == nullptr)
        return core::Status::Error("request " + request_id + ": its job is not running");
      if (core::Status s = CheckAnswer(order->scene, a); !s.ok()) return s;
    }
    const int64_t now = clock_.NowNs();
    auto answered = router_.Answer(request_id, operator_id, AnswerJson(a), now);
    if (!answered.ok()) return answered.status();
    robot = answered->robot_id;
    decision_s = static_cast<double>(now - answered->claimed_ns) * 1e-9;
    jobs_.AddOperatorTime(answered->job_id, decision_s);
    QueueChanged();
  }
  // Delivered when it is sent: the robot may act on it before Publish returns.
  log_.RequestDelivered(request_id, clock_.NowNs());
  idl::GuidanceAnswer m;
  m.header.robot_id = robot;
  m.request_id = request_id;
  m.reach = a.reach;
  m.object = a.object;
  m.x = a.x;
  m.y = a.y;
  m.operator_id = operator_id;
  m.decision_s = decision_s;
  m.basis = a.basis;
  return bus_->Publish(m);
}

bool Fleet::IsOpen(const std::string& request_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  return router_.IsOpen(request_id);  // polled by thinking synthetic operators: copies nothing
}

operator_queue::QueueView Fleet::Queue(const operator_queue::QueueQuery& query) {
  std::lock_guard<std::mutex> lock(mutex_);
  return router_.View(clock_.NowNs(), query);
}

void Fleet::MarkDrawn(const std::string& request_id, const std::string& operator_id) {
  (void)operator_id;
  std::lock_guard<std::mutex> lock(mutex_);
  // Not a change of the queue's order: drawing must not make the pages draw again.
  router_.MarkDrawn(request_id, clock_.NowNs());
}

core::Status Fleet::Defer(const std::string& request_id, const std::string& operator_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  core::Status s = router_.Defer(request_id, operator_id, clock_.NowNs());
  if (s.ok()) QueueChanged();
  return s;
}

core::Status Fleet::GiveBack(const std::string& request_id, const std::string& operator_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  core::Status s = router_.GiveBack(request_id, operator_id, clock_.NowNs());
  if (s.ok()) QueueChanged();
  return s;
}

core::Status Fleet::SetPolicy(const std::string& name) {
  const auto policy = operator_queue::ParsePolicy(name);
  if (!policy) {
    return core::Status::Error("unknown queue policy '" + name +
                               "'; expected one of: " + operator_queue::PolicyNames());
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    router_.SetPolicy(*policy);
    QueueChanged();
  }
  Event("queue_policy", "", "", name);
  return core::Status::Ok();
}

std::string Fleet::policy() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::string(operator_queue::PolicyName(router_.policy()));
}

std::vector<RobotView> Fleet::Robots() {
  std::lock_guard<std::mutex> lock(mutex_);
  return view_.Robots(workers_.All());
}

RobotPage Fleet::Page(const RobotQuery& query) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::vector<WorkerInfo> workers = workers_.All();
  const ListedPage listed = ListPage(workers, query);
  std::vector<WorkerInfo> part;
  for (size_t i : listed.robots) part.push_back(workers[i]);
  return {listed.summary, listed.matching, listed.first, view_.Robots(part)};
}

FleetVersion Fleet::WaitForChange(const FleetVersion& seen, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                    [&] { return !(version_ == seen); });
  return version_;
}

}  // namespace gf::orchestrator
