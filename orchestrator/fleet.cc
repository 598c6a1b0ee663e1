#include <chrono>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <orchestrator/fleet.h>

namespace gf::orchestrator {
namespace {

using analytics::Row;
using analytics::Value;

Value OrNull(int64_t v) { return v == 0 ? Value(nullptr) : Value(v); }

}  // namespace

core::Result<std::unique_ptr<Fleet>> Fleet::Create(const idl::DdsOptions& dds,
                                                   analytics::Recorder& recorder,
                                                   const operator_queue::QueueOptions& queue) {
  std::unique_ptr<Fleet> fleet(new Fleet(recorder, queue));
  auto bus = idl::Bus::Create(dds, "orchestrator");
  if (!bus.ok()) return bus.status();
  fleet->bus_ = std::move(bus).value();
  Fleet* f = fleet.get();
  fleet->bus_->Subscribe([f](const idl::WorkerAnnouncement& m) { f->OnAnnouncement(m); });
  fleet->bus_->OnWorkerLost([f](const std::string& id) { f->OnLost(id); });
  fleet->bus_->Subscribe([f](const idl::RobotStatus& m) { f->OnStatus(m); });
  fleet->bus_->Subscribe([f](const idl::GuidanceRequest& m) { f->OnRequest(m); });
  fleet->bus_->Subscribe([f](const idl::ActionReport& m) { f->OnAction(m); });
  fleet->bus_->Subscribe([f](const idl::JobResult& m) { f->OnResult(m); });
  fleet->bus_->Subscribe([f](const idl::PoseSample& m) { f->OnPose(m); });
  if (core::Status s = fleet->bus_->Start(); !s.ok()) return s;
  return fleet;
}

// The bus goes first: its thread runs the handlers, which use the members declared after it.
Fleet::~Fleet() { bus_.reset(); }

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
}

void Fleet::FleetChanged() {
  ++version_.fleet;
  changed_.notify_all();
}

void Fleet::RecordClaim(const std::string& request_id, const std::string& operator_id,
                        int64_t now_ns) {
  recorder_.Execute(
      "UPDATE guidance_requests SET claimed_ns = ?, operator_id = ? WHERE request_id = ?",
      {now_ns, operator_id, request_id});
}

void Fleet::RecordExpired(int64_t now_ns) {
  RecordWithdrawn(queue_.TakeExpired(), "expired: the robot's time ran out", now_ns);
}

void Fleet::Event(const std::string& kind, const std::string& robot, const std::string& job,
                  const std::string& detail) {
  recorder_.Execute(
      "INSERT INTO events (at_ns, kind, robot_id, job_id, detail) VALUES (?, ?, ?, ?, ?)",
      {idl::NowNs(), kind, robot, job, detail});
}

void Fleet::OnAnnouncement(const idl::WorkerAnnouncement& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    WorkerInfo& w = workers_[m.header.robot_id];
    const bool rejoined = w.alive == false && !w.robot_id.empty();
    w.robot_id = m.header.robot_id;
    w.backend = m.backend;
    w.pid = m.pid;
    w.alive = true;
    w.job_id.clear();
    w.state = "idle";
    recorder_.Execute(
        "INSERT INTO workers (experiment_id, robot_id, backend, version, pid, joined_ns) VALUES "
        "(?, ?, ?, ?, ?, ?)",
        {OrNull(experiment_id_), m.header.robot_id, m.backend, m.version, m.pid,
         m.header.stamp_ns});
    if (rejoined) spdlog::info("worker {} rejoined", m.header.robot_id);
    views_.erase(m.header.robot_id);
    FleetChanged();
  }
  spdlog::info("worker {} joined ({} backend, pid {})", m.header.robot_id, m.backend, m.pid);
  Event("worker_joined", m.header.robot_id, "", m.backend);
  changed_.notify_all();
}

void Fleet::OnLost(const std::string& robot_id) {
  std::string job;
  std::vector<std::string> withdrawn;
  bool stopping = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = workers_.find(robot_id);
    if (it == workers_.end() || !it->second.alive) return;
    stopping = shutting_down_;
    it->second.alive = false;
    job = it->second.job_id;
    it->second.job_id.clear();
    const int64_t now = idl::NowNs();
    withdrawn = queue_.WithdrawRobot(robot_id, "worker lost", now);
    recorder_.Execute("UPDATE workers SET lost_ns = ? WHERE robot_id = ? AND lost_ns IS NULL",
                      {now, robot_id});
    recorder_.Execute("UPDATE robot_states SET end_ns = ? WHERE robot_id = ? AND end_ns IS NULL",
                      {now, robot_id});
    RecordWithdrawn(withdrawn, "worker lost", now);
    if (!stopping) events_.push_back(WorkerLost{robot_id, job});
    QueueChanged();
    FleetChanged();
  }
  if (stopping) {
    spdlog::info("worker {} stopped", robot_id);
    Event("worker_stopped", robot_id, job, "");
  } else {
    spdlog::warn("worker {} lost{}", robot_id, job.empty() ? "" : " while running " + job);
    Event("worker_lost", robot_id, job, std::to_string(withdrawn.size()) + " requests withdrawn");
  }
  changed_.notify_all();
}

void Fleet::OnStatus(const idl::RobotStatus& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = workers_.find(m.header.robot_id);
  if (it == workers_.end()) {
    spdlog::warn("status from unknown robot '{}' ignored", m.header.robot_id);
    return;
  }
  WorkerInfo& w = it->second;
  const bool changed = w.state != m.state || w.phase != m.phase;
  if (m.fault != w.fault) {
    if (!m.fault.empty()) spdlog::warn("robot {}: {}", m.header.robot_id, m.fault);
    Event(m.fault.empty() ? "robot_fault_cleared" : "robot_fault", m.header.robot_id, m.job_id,
          m.fault.empty() ? w.fault : m.fault);
    w.fault = m.fault;
  }
  w.state = m.state;
  w.phase = m.phase;
  w.used_s = m.used_s;
  w.budget_s = m.budget_s;
  w.actions = m.actions;
  FleetChanged();
  if (!changed) return;
  recorder_.Execute("UPDATE robot_states SET end_ns = ? WHERE robot_id = ? AND end_ns IS NULL",
                    {m.header.stamp_ns, m.header.robot_id});
  recorder_.Execute(
      "INSERT INTO robot_states (robot_id, job_id, state, phase, start_ns) VALUES (?, ?, ?, ?, ?)",
      {m.header.robot_id, m.job_id, m.state, m.phase, m.header.stamp_ns});
}

void Fleet::OnRequest(const idl::GuidanceRequest& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = workers_.find(m.header.robot_id);
    if (it == workers_.end() || !it->second.alive) {
      spdlog::warn("request {} from unknown robot '{}' ignored", m.request_id, m.header.robot_id);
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
    r.created_ns = m.header.stamp_ns;
    auto order = job_orders_.find(m.job_id);
    if (order != job_orders_.end() && order->second.settings.budget_clock == "wall") {
      r.deadline_ns = r.created_ns + static_cast<int64_t>(m.time_left_s * 1e9);
    }
    if (core::Status s = queue_.Add(r); !s.ok()) {
      spdlog::warn("{}", s.message());
      return;
    }
    recorder_.Execute(
        "INSERT OR IGNORE INTO guidance_requests (request_id, job_id, robot_id, time_left_s, "
        "actions_so_far, created_ns) "
        "VALUES (?, ?, ?, ?, ?, ?)",
        {m.request_id, m.job_id, m.header.robot_id, m.time_left_s, int64_t{m.actions_so_far},
         m.header.stamp_ns});
    QueueChanged();
  }
}

void Fleet::OnAction(const idl::ActionReport& m) {
  const nlohmann::json action = nlohmann::json::parse(m.action_json, nullptr, false);
  const std::string outcome =
      action.is_object() && action.contains("outcome") && action["outcome"].is_string()
          ? action["outcome"].get<std::string>()
          : "";
  const double planning = action.is_object() ? action.value("planning_time_s", 0.0) : 0.0;
  recorder_.Execute(
      "INSERT INTO actions (job_id, robot_id, request_id, action_json, outcome, planning_time_s, "
      "recorded_ns) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)",
      {m.job_id, m.header.robot_id, m.request_id.empty() ? Value(nullptr) : Value(m.request_id),
       m.action_json, outcome.empty() ? Value(nullptr) : Value(outcome), planning,
       m.header.stamp_ns});
  if (!m.request_id.empty()) {
    recorder_.Execute(
        "UPDATE guidance_requests SET resolved_ns = ?, outcome = ? WHERE request_id = ?",
        {m.header.stamp_ns, outcome.empty() ? std::string("reach") : outcome, m.request_id});
  }
  std::lock_guard<std::mutex> lock(mutex_);
  views_[m.header.robot_id].last_action_json = m.action_json;
  FleetChanged();
}

void Fleet::OnPose(const idl::PoseSample& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto job = job_robot_.find(m.job_id);
  if (job == job_robot_.end() || job->second != m.header.robot_id) return;  // stale
  RobotView& v = views_[m.header.robot_id];
  v.robot_x = m.robot_x;
  v.robot_y = m.robot_y;
  v.robot_yaw = m.robot_yaw;
  v.objects_xy = m.objects_xy;
  v.pose_ns = m.header.stamp_ns;
  FleetChanged();
}

void Fleet::OnResult(const idl::JobResult& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = workers_.find(m.header.robot_id);
    if (it != workers_.end()) it->second.job_id.clear();
    auto job = job_robot_.find(m.job_id);
    if (job == job_robot_.end() || job->second != m.header.robot_id) {
      spdlog::warn("result for job '{}' from '{}', which was not running it, ignored", m.job_id,
                   m.header.robot_id);
      return;
    }
    job_robot_.erase(job);
    job_orders_.erase(m.job_id);
    // A request still open when its job ends (the robot's time ran out while it waited) is
    // withdrawn, in the queue and in the record.
    const int64_t now = idl::NowNs();
    RecordWithdrawn(queue_.WithdrawRobot(m.header.robot_id, "job finished", now), "job finished",
                    now);
    events_.push_back(
        JobFinished{m.job_id, m.header.robot_id, m.result_json, operator_time_s_[m.job_id]});
    operator_time_s_.erase(m.job_id);
    QueueChanged();
    FleetChanged();
  }
}

void Fleet::RecordWithdrawn(const std::vector<std::string>& request_ids, const std::string& reason,
                            int64_t now_ns) {
  for (const std::string& id : request_ids) {
    recorder_.Execute(
        "UPDATE guidance_requests SET withdrawn_ns = ?, withdraw_reason = ? WHERE request_id = ?",
        {now_ns, reason, id});
  }
}

std::vector<WorkerInfo> Fleet::Workers() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<WorkerInfo> out;
  for (const auto& [id, w] : workers_) out.push_back(w);
  return out;
}

bool Fleet::WaitForWorkers(int count, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    int alive = 0;
    for (const auto& [id, w] : workers_) alive += w.alive;
    return alive >= count;
  });
}

std::vector<std::string> Fleet::IdleWorkers() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> idle;
  for (const auto& [id, w] : workers_) {
    if (w.alive && w.job_id.empty()) idle.push_back(id);
  }
  return idle;
}

core::Status Fleet::Assign(const JobOrder& job, const std::string& robot_id) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = workers_.find(robot_id);
    if (it == workers_.end() || !it->second.alive)
      return core::Status::Error("no live worker " + robot_id);
    if (!it->second.job_id.empty())
      return core::Status::Error(robot_id + " is busy with " + it->second.job_id);
    it->second.job_id = job.job_id;
    job_orders_[job.job_id] = job;
    job_robot_[job.job_id] = robot_id;
    RobotView& v = views_[robot_id];
    v = RobotView{};
    v.scene_json = job.scene_json;
    FleetChanged();
  }
  idl::JobAssignment m;
  m.header.robot_id = robot_id;
  m.job_id = job.job_id;
  m.scene_json = job.scene_json;
  m.planner = job.settings.planner;
  m.guidance = job.settings.guidance;
  m.budget_clock = job.settings.budget_clock;
  m.time_limit_s = job.settings.time_limit_s;
  m.push_time_limit_s = job.settings.push_time_limit_s;
  m.seed = job.seed;
  m.max_iterations = job.max_iterations;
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
  std::unique_lock<std::mutex> lock(mutex_);
  std::optional<operator_queue::Request> head;
  changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    head = queue_.Head(idl::NowNs());
    return head.has_value();
  });
  RecordExpired(idl::NowNs());
  if (head) {
    recorder_.Execute(
        "UPDATE guidance_requests SET shown_ns = COALESCE(shown_ns, ?) WHERE request_id = ?",
        {idl::NowNs(), head->request_id});
  }
  (void)operator_id;
  return head;
}

core::Status Fleet::Claim(const std::string& request_id, const std::string& operator_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int64_t now = idl::NowNs();
  auto claimed = queue_.Claim(request_id, operator_id, now);
  RecordExpired(now);
  if (!claimed.ok()) return claimed.status();
  RecordClaim(request_id, operator_id, now);
  QueueChanged();
  return core::Status::Ok();
}

core::Status Fleet::Answer(const std::string& request_id, const std::string& operator_id,
                           const OperatorAnswer& a) {
  std::string robot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto request = queue_.Find(request_id);
    if (!request) return core::Status::Error("no request " + request_id);
    if (!a.reach) {
      auto order = job_orders_.find(request->job_id);
      if (order == job_orders_.end())
        return core::Status::Error("request " + request_id + ": its job is not running");
      const core::Scene& scene = order->second.scene;
      const auto object = core::FindObject(scene, a.object);
      if (!object) return core::Status::Error("the scene has no object '" + a.object + "'");
      if (scene.objects[*object].goal) {
        return core::Status::Error("'" + a.object + "' is the goal: answer \"reach\" to go for it");
      }
      const core::AxisBox in = core::Interior(scene.shelf);
      if (!(a.x >= in.min.x() && a.x <= in.max.x() && a.y >= in.min.y() && a.y <= in.max.y())) {
        return core::Status::Error("the target is off the shelf");
      }
    }
    const int64_t now = idl::NowNs();
    // A valid answer to a request nobody holds takes it on the way (one step for scripts); one
    // this operator holds renews the claim; another's claim makes Answer refuse below.
    const bool held = request->state == operator_queue::RequestState::kClaimed &&
                      request->operator_id == operator_id;
    if (queue_.Claim(request_id, operator_id, now).ok() && !held) {
      RecordClaim(request_id, operator_id, now);
    }
    auto answered = queue_.Answer(request_id, operator_id, now);
    RecordExpired(now);
    if (!answered.ok()) return answered.status();
    robot = answered->robot_id;
    operator_time_s_[answered->job_id] += static_cast<double>(now - answered->claimed_ns) * 1e-9;
    nlohmann::json json =
        a.reach ? nlohmann::json{{"reach", true}}
                : nlohmann::json{{"reach", false}, {"object", a.object}, {"x", a.x}, {"y", a.y}};
    recorder_.Execute(
        "UPDATE guidance_requests SET answered_ns = ?, answer_json = ? WHERE request_id = ?",
        {now, json.dump(), request_id});
    QueueChanged();
  }
  // Delivered when it is sent: the robot may act on it before Publish returns.
  recorder_.Execute("UPDATE guidance_requests SET delivered_ns = ? WHERE request_id = ?",
                    {idl::NowNs(), request_id});
  idl::GuidanceAnswer m;
  m.header.robot_id = robot;
  m.request_id = request_id;
  m.reach = a.reach;
  m.object = a.object;
  m.x = a.x;
  m.y = a.y;
  m.operator_id = operator_id;
  return bus_->Publish(m);
}

bool Fleet::IsOpen(const std::string& request_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto r = queue_.Find(request_id);
  return r && r->open();
}

std::vector<operator_queue::Request> Fleet::OpenRequests() {
  std::lock_guard<std::mutex> lock(mutex_);
  const int64_t now = idl::NowNs();
  std::vector<operator_queue::Request> open = queue_.Open(now);
  RecordExpired(now);
  return open;
}

std::vector<operator_queue::Request> Fleet::RecentlyClosed() {
  constexpr int64_t kWindow_ns = 30'000'000'000;
  std::lock_guard<std::mutex> lock(mutex_);
  const int64_t now = idl::NowNs();
  std::vector<operator_queue::Request> closed = queue_.RecentlyClosed(now, kWindow_ns);
  RecordExpired(now);
  return closed;
}

void Fleet::MarkDrawn(const std::string& request_id, const std::string& operator_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int64_t now = idl::NowNs();
  // Not a change of the queue's order: drawing must not make the pages draw again.
  queue_.MarkShown(request_id, now);
  recorder_.Execute(
      "UPDATE guidance_requests SET drawn_ns = COALESCE(drawn_ns, ?), "
      "shown_ns = COALESCE(shown_ns, ?) WHERE request_id = ?",
      {now, now, request_id});
  (void)operator_id;
}

core::Status Fleet::Defer(const std::string& request_id, const std::string& operator_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int64_t now = idl::NowNs();
  core::Status s = queue_.Defer(request_id, operator_id, now);
  RecordExpired(now);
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
    queue_.SetPolicy(*policy);
    QueueChanged();
  }
  Event("queue_policy", "", "", name);
  return core::Status::Ok();
}

std::string Fleet::policy() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::string(operator_queue::PolicyName(queue_.policy()));
}

std::vector<RobotView> Fleet::Robots() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<RobotView> out;
  for (const auto& [id, w] : workers_) {
    auto v = views_.find(id);
    RobotView view = v == views_.end() ? RobotView{} : v->second;
    view.worker = w;
    if (w.job_id.empty()) view.scene_json.clear();
    out.push_back(std::move(view));
  }
  return out;
}

FleetVersion Fleet::WaitForChange(const FleetVersion& seen, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                    [&] { return !(version_ == seen); });
  return version_;
}

}  // namespace gf::orchestrator
