#include <chrono>
#include <optional>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <core/clock.h>
#include <idl/message_checks.h>
#include <sim/scene_json.h>
#include <worker/grtc/grtc.h>
#include <worker/grtc/run_result_json.h>
#include <worker/guidance/corridor_clearing.h>
#include <worker/guidance/guidance_factory.h>
#include <worker/node/worker_node.h>

#ifndef GUIDEFLEET_VERSION
#define GUIDEFLEET_VERSION "unknown"
#endif

namespace gf::worker::node {
namespace {

// Maps Guided-RTC's progress to robot states, action reports and pose samples on the bus.
class JobObserver : public grtc::ProgressObserver {
 public:
  JobObserver(WorkerNode& node, const core::Scene& scene, bool remote)
      : node_(node), scene_(scene), remote_(remote) {}

  void OnProgress(const grtc::Progress& p) override {
    using core::RobotState;
    RobotState state = RobotState::kPlanning;
    if (p.phase == "guidance") state = remote_ ? RobotState::kWaiting : RobotState::kPlanning;
    if (p.phase == "speculate") state = RobotState::kSpeculating;
    if (p.phase == "execute") state = RobotState::kExecuting;
    if (p.phase == "done") state = RobotState::kDone;
    const double now = core::WallSeconds();
    if (state == state_ && p.phase == phase_ && now - last_ < 1.0) return;
    state_ = state;
    phase_ = p.phase;
    last_ = now;
    node_.PublishStatus(state, p.phase, p.used_s, p.budget_s, actions_);
  }

  void OnAction(const grtc::ActionRecord& a) override {
    // Where the executed action left things: the throttle below may have held the last sample.
    if (latest_) {
      node_.bus().Publish(*latest_);
      latest_.reset();
    }
    if (!a.action.is_reach()) ++actions_;
    idl::ActionReport report;
    report.job_id = node_.job_id();
    report.request_id = a.request_id;
    report.action_json = grtc::ActionRecordJson(a, scene_);
    node_.bus().Publish(report);
  }

  // At most 20 samples a second; the one held back last goes out with the action's report.
  void OnPose(const core::Pose2& robot, const std::vector<core::Pose2>& objects) override {
    idl::PoseSample sample;
    sample.job_id = node_.job_id();
    sample.robot_x = robot.x;
    sample.robot_y = robot.y;
    sample.robot_yaw = robot.yaw;
    for (const core::Pose2& o : objects) {
      sample.objects_xy.push_back(o.x);
      sample.objects_xy.push_back(o.y);
    }
    const double now = core::WallSeconds();
    if (now - last_pose_ < 0.05) {
      latest_ = std::move(sample);
      return;
    }
    last_pose_ = now;
    latest_.reset();
    node_.bus().Publish(sample);
  }

 private:
  WorkerNode& node_;
  const core::Scene& scene_;
  bool remote_;
  core::RobotState state_ = core::RobotState::kIdle;
  std::string phase_;
  double last_ = 0.0, last_pose_ = 0.0;
  std::optional<idl::PoseSample> latest_;
  uint32_t actions_ = 0;
};

// The job's status as the robot's health overrides it: a fault pauses it, an emergency stop halts.
idl::RobotStatus WithHealth(idl::RobotStatus status, const RobotHealth& health) {
  status.fault = idl::Clipped(health.fault);  // names every stale object: may be long
  if (!health.fault.empty())
    status.state = health.halted ? core::RobotState::kHalted : core::RobotState::kPaused;
  return status;
}

}  // namespace

// The bus stops first: its thread runs the handlers, which use the bus and the members declared
// after it and so destroyed before it.
WorkerNode::~WorkerNode() {
  if (health_thread_.joinable()) health_thread_.join();
  if (bus_) bus_->Stop();
}

std::string_view WorkerNode::backend() const {
  return options_.robot != nullptr ? options_.robot->Backend() : "sim";
}

core::Result<std::unique_ptr<WorkerNode>> WorkerNode::Create(const WorkerOptions& options,
                                                             std::unique_ptr<idl::Bus> bus,
                                                             const core::Clock& clock) {
  if (options.robot_id.empty()) return core::Status::Error("a worker needs a robot id");
  std::unique_ptr<WorkerNode> node(new WorkerNode(options, clock));
  node->bus_ = std::move(bus);
  node->pid_ = getpid();
  WorkerNode* self = node.get();
  const std::string me = options.robot_id;
  node->bus_->Subscribe([self, me](const idl::JobAssignment& job) {
    if (job.header.robot_id != me) return;
    if (job.worker_pid != self->pid_) {
      spdlog::info("{}: ignoring job {}: assigned to another process of this robot (pid {})", me,
                   job.job_id, job.worker_pid);
      return;
    }
    std::lock_guard<std::mutex> lock(self->mutex_);
    // A job taken back and given again is a new assignment; the same one delivered again (the
    // writer's history, after a cut link) is not.
    if (!self->seen_jobs_.insert(job.job_id + "#" + std::to_string(job.header.seq)).second) return;
    self->jobs_.push_back(job);
    self->changed_.notify_all();
  });
  node->bus_->Subscribe([self, me](const idl::JobCancel& cancel) {
    if (cancel.header.robot_id != me) return;
    std::lock_guard<std::mutex> lock(self->mutex_);
    if (cancel.job_id == self->job_id_ && cancel.header.stamp_ns >= self->job_assigned_ns_) {
      spdlog::info("{}: job {} cancelled: {}", me, cancel.job_id, cancel.reason);
      self->cancel_reason_ = cancel.reason;
      self->cancel_ = true;
      self->changed_.notify_all();
    }
    // A job not started yet (held while halted) is dropped: the orchestrator took it back. A
    // cancel older than the assignment (the writer's history, after a cut link) is not for it.
    const auto before = self->jobs_.size();
    std::erase_if(self->jobs_, [&](const idl::JobAssignment& queued) {
      return queued.job_id == cancel.job_id && cancel.header.stamp_ns >= queued.header.stamp_ns;
    });
    if (self->jobs_.size() != before)
      spdlog::info("{}: job {} dropped before it started: {}", me, cancel.job_id, cancel.reason);
  });
  node->bus_->Subscribe([self, me](const idl::GuidanceAnswer& answer) {
    if (answer.header.robot_id != me) return;
    Reply reply;
    reply.outcome = Outcome::kAnswered;
    reply.reach = answer.reach;
    reply.object = answer.object;
    reply.target = {answer.x, answer.y};
    reply.operator_id = answer.operator_id;
    reply.decision_s = answer.decision_s;
    reply.basis = answer.basis;
    self->Deliver(answer.request_id, std::move(reply));
  });
  if (core::Status s = node->bus_->Start(); !s.ok()) return s;
  return node;
}

void WorkerNode::Deliver(const std::string& request_id, Reply reply) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (outstanding_.count(request_id) == 0) return;
    outstanding_.erase(request_id);
    replies_[request_id] = std::move(reply);
    changed_.notify_all();
  }
  // Answered, so the orchestrator has the request: its history need not keep it any longer.
  bus_->Retire(request_id);
}

void WorkerNode::PublishStatus(core::RobotState state, const std::string& phase, double used_s,
                               double budget_s, uint32_t actions) {
  idl::RobotStatus status;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_status_.job_id = job_id_;
    last_status_.state = state;
    last_status_.phase = phase;
    last_status_.used_s = used_s;
    last_status_.budget_s = budget_s;
    last_status_.actions = actions;
    status = WithHealth(last_status_, health_);
  }
  bus_->Publish(status);
}

void WorkerNode::WatchHealth() {
  while (!stop_->load()) {
    const RobotHealth health = options_.robot->Health();
    idl::RobotStatus status;
    bool changed = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (health != health_) {
        changed = true;
        health_ = health;
        if (health.halted && !job_id_.empty()) {
          spdlog::warn("{}: {}: job {} stopped", options_.robot_id, health.fault, job_id_);
          cancel_reason_ = health.fault;
          cancel_ = true;
          changed_.notify_all();
        }
        status = WithHealth(last_status_, health);
      }
    }
    if (changed) bus_->Publish(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

std::string WorkerNode::Send(const guidance::Observation& observation,
                             const std::string& observation_json) {
  idl::GuidanceRequest request;
  request.request_id = options_.robot_id + "/" + job_id_ + "/" + std::to_string(++requests_);
  request.job_id = job_id_;
  request.observation_json = observation_json;
  request.time_left_s = observation.time_left_s;
  request.actions_so_far = static_cast<uint32_t>(observation.actions_so_far);
  request.last_outcome = observation.last_outcome
                             ? std::string(core::ActionOutcomeName(*observation.last_outcome))
                             : "";
  request.ahead = !observation.expected_after.empty();
  request.replaces = observation.replaces_request;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outstanding_.insert(request.request_id);
  }
  bus_->Publish(request);
  return request.request_id;
}

guidance::GuidanceChannel::Reply WorkerNode::Wait(const std::string& request_id, double timeout_s,
                                                  const std::atomic<bool>* not_needed) {
  // `timeout_s` is on WallSeconds() (model time in a scale model): its real length is longer.
  const auto deadline = std::chrono::steady_clock::now() + core::RealDuration(timeout_s);
  std::unique_lock<std::mutex> lock(mutex_);
  Reply reply;
  while (true) {
    if (auto it = replies_.find(request_id); it != replies_.end()) {
      reply = it->second;
      replies_.erase(it);
      break;
    }
    if (cancel_ || (stop_ != nullptr && stop_->load())) {
      reply.outcome = Outcome::kCancelled;
      break;
    }
    if (not_needed != nullptr && not_needed->load()) {
      reply.outcome = Outcome::kNotNeeded;
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      reply.outcome = Outcome::kTimedOut;
      break;
    }
    // `not_needed` is set from a planner's thread, which cannot wake us: look every 20 ms.
    changed_.wait_for(lock, std::chrono::milliseconds(not_needed != nullptr ? 20 : 100));
  }
  return reply;
}

void WorkerNode::Withdraw(const std::string& request_id, const std::string& reason) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outstanding_.erase(request_id);
    replies_.erase(request_id);
  }
  idl::RequestWithdrawal withdrawal;
  withdrawal.request_id = request_id;
  withdrawal.reason = reason;
  bus_->Publish(withdrawal);
  bus_->Retire(request_id);  // the request and its withdrawal: still delivered, not kept
}

void WorkerNode::RunJob(const idl::JobAssignment& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_id_ = job.job_id;
    job_assigned_ns_ = job.header.stamp_ns;
  }
  cancel_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cancel_reason_.clear();
  }
  spdlog::info("{}: job {} ({} guidance, {})", options_.robot_id, job.job_id,
               core::kJobGuidanceNames.Name(job.guidance), core::kPlannerNames.Name(job.planner));
  auto publish = [&](const std::string& result_json) {
    idl::JobResult result;
    result.job_id = job.job_id;
    result.result_json = result_json;
    bus_->Publish(result);
  };
  auto refuse = [&](const std::string& why) {
    spdlog::error("{}: job {}: {}", options_.robot_id, job.job_id, why);
    publish(nlohmann::json{{"success", false}, {"failure", "invalid_job"}, {"failure_detail", why}}
                .dump());
  };
  [&] {
    sim::SceneParse parse = sim::ParseSceneJson(job.scene_json);
    if (!parse.scene)
      return refuse("the job's scene is invalid: " + sim::FormatProblems(parse.problems, "scene"));
    const core::Scene& scene = *parse.scene;
    auto model = sim::WorldModel::Create(scene, sim::PhysicsSettings::Of(job.physics));
    if (!model.ok()) return refuse(model.message());
    std::unique_ptr<guidance::GuidanceSource> source;
    std::unique_ptr<guidance::GuidanceSource> suggester;  // outlives `source`, which uses it
    const bool remote = job.guidance == core::JobGuidance::kOperator;
    if (remote) {
      guidance::GuidanceChannel& channel = *this;
      if (job.suggest) suggester = std::make_unique<guidance::CorridorClearing>();
      source = std::make_unique<guidance::RemoteGuidance>(channel, job.budget_clock,
                                                          suggester.get(), job.fallback_after_s);
    } else {
      auto made = guidance::MakeGuidance(std::string(core::kJobGuidanceNames.Name(job.guidance)),
                                         scene, job.seed);
      if (!made.ok()) return refuse(made.message());
      source = std::move(made).value();
    }
    grtc::GrtcOptions o;
    o.planner = job.planner;
    o.time_limit_s = job.time_limit_s;
    o.push_time_limit_s = job.push_time_limit_s;
    o.clock = job.budget_clock;
    o.seed = job.seed;
    o.max_iterations_per_call = job.max_iterations;
    o.lookahead = job.lookahead || options_.lookahead;
    o.speculate = job.speculate || options_.speculate;
    o.reach_first_s = job.reach_first_s;
    o.execution = job.execution;
    o.cancel = &cancel_;
    std::unique_ptr<grtc::RobotBackend> robot;
    if (options_.robot != nullptr) {
      auto made = options_.robot->ForJob(**model, cancel_);
      if (!made.ok()) return refuse(made.message());
      robot = std::move(made).value();
      o.robot = robot.get();
    }
    JobObserver observer(*this, scene, remote);
    grtc::RunResult result = grtc::RunGrtc(**model, *source, o, &observer);
    result.suggest = suggester != nullptr;
    result.time_scale = core::WallTimeScale();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (result.failure == grtc::RunFailure::kCancelled && !cancel_reason_.empty() &&
          result.failure_detail.find(cancel_reason_) == std::string::npos)
        result.failure_detail = cancel_reason_ + " (" + result.failure_detail + ")";
    }
    spdlog::info("{}: job {}: {}", options_.robot_id, job.job_id,
                 result.success ? "success" : std::string(grtc::RunFailureName(result.failure)));
    publish(grtc::RunResultJson(result, scene));
  }();
  // The job's requests are over, answered or not: none stays in the writers' history for an
  // orchestrator that matches later (a restarted one would refuse them as not its job).
  bus_->RetireFor(options_.robot_id);
  std::lock_guard<std::mutex> lock(mutex_);
  job_id_.clear();
  outstanding_.clear();
  replies_.clear();
}

void WorkerNode::Run(const std::atomic<bool>& stop) {
  stop_ = &stop;
  idl::WorkerAnnouncement hello;
  hello.backend = std::string(backend());
  hello.version = GUIDEFLEET_VERSION;
  hello.pid = pid_;
  bus_->Publish(hello);
  PublishStatus(core::RobotState::kIdle, "", 0.0, 0.0, 0);
  if (options_.robot != nullptr) health_thread_ = std::thread([this] { WatchHealth(); });
  // While idle, the worker says hello again every few seconds: an orchestrator that lost it (a cut
  // link, its liveliness lapsed) takes it back; one that knows it ignores the repeat. While
  // halted it says so again too, jobs queued or not: a status sent before the orchestrator had
  // matched the worker is lost, and an orchestrator that missed the stop would take the robot for
  // idle and give it jobs (which wait for the release).
  constexpr auto kHelloAgain = std::chrono::seconds(2);
  auto said_hello = std::chrono::steady_clock::now();
  while (!stop) {
    idl::JobAssignment job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait_for(lock, std::chrono::milliseconds(100),
                        [&] { return (!jobs_.empty() && !health_.halted) || stop.load(); });
      if ((jobs_.empty() || health_.halted) &&
          std::chrono::steady_clock::now() - said_hello >= kHelloAgain) {
        std::optional<idl::RobotStatus> halted;
        if (health_.halted) halted = WithHealth(last_status_, health_);
        lock.unlock();
        bus_->Publish(hello);
        if (halted) bus_->Publish(*halted);
        said_hello = std::chrono::steady_clock::now();
        continue;
      }
      if (jobs_.empty() || health_.halted) continue;
      job = jobs_.front();
      jobs_.pop_front();
    }
    RunJob(job);
    PublishStatus(core::RobotState::kIdle, "", 0.0, 0.0, 0);
    said_hello = std::chrono::steady_clock::now() - kHelloAgain;  // at once: it may have been lost
  }
  if (health_thread_.joinable()) health_thread_.join();
}

}  // namespace gf::worker::node
