#include "load_robot.h"

#include <cmath>
#include <utility>

#include <unistd.h>

#include <core/clock.h>

namespace gf::bench {
namespace {

constexpr double kHelloEvery_s = 2.0;   // as worker/node/worker_node.cc
constexpr double kStatusEvery_s = 1.0;  // a status within a long phase, as the worker's observer
constexpr double kPoseEvery_s = 0.05;   // 20 pose samples a second while executing

}  // namespace

LoadRobot::LoadRobot(std::string robot_id, std::unique_ptr<idl::Bus> bus, EventLoop& loop,
                     const std::vector<RunTrace>& traces, uint64_t seed, LoadCounters& counters)
    : id_(std::move(robot_id)),
      bus_(std::move(bus)),
      loop_(loop),
      traces_(traces),
      rng_(seed),
      counters_(counters) {}

template <typename M>
void LoadRobot::Send(M message) {
  if (!bus_->Publish(std::move(message)).ok()) ++counters_.publish_errors;
}

core::Status LoadRobot::Start() {
  bus_->Subscribe([this](const idl::JobAssignment& m) {
    if (m.header.robot_id == id_) loop_.Post([this, m] { OnJob(m); });
  });
  bus_->Subscribe([this](const idl::GuidanceAnswer& m) {
    if (m.header.robot_id == id_) loop_.Post([this, m] { OnAnswer(m); });
  });
  bus_->Subscribe([this](const idl::JobCancel& m) {
    if (m.header.robot_id == id_) loop_.Post([this, m] { OnCancel(m); });
  });
  if (core::Status s = bus_->Start(); !s.ok()) return s;
  loop_.Post([this] {
    PublishStatus(core::RobotState::kIdle, "");
    Hello();
  });
  return core::Status::Ok();
}

void LoadRobot::Hello() {
  if (stopped_) return;
  if (job_id_.empty()) {
    idl::WorkerAnnouncement hello;
    hello.backend = "sim";
    hello.version = "fleet-load";
    hello.pid = getpid();
    Send(std::move(hello));
    ++counters_.hellos;
  }
  loop_.After(kHelloEvery_s, [this] { Hello(); });
}

void LoadRobot::PublishStatus(core::RobotState state, const std::string& phase) {
  idl::RobotStatus status;
  status.job_id = job_id_;
  status.state = state;
  status.phase = phase;
  status.used_s = used_s_;
  status.budget_s = budget_s_;
  status.actions = actions_;
  Send(std::move(status));
  ++counters_.statuses;
}

void LoadRobot::OnJob(const idl::JobAssignment& job) {
  if (stopped_ || job.job_id == job_id_) return;  // a repeat of the job it runs
  const nlohmann::json scene = nlohmann::json::parse(job.scene_json, nullptr, false);
  if (!scene.is_object() || !scene.contains("objects") || !scene.contains("robot")) return;
  ++counters_.jobs;
  ++generation_;
  job_id_ = job.job_id;
  trace_ = &traces_[rng_.Below(traces_.size())];
  segment_ = 0;
  used_s_ = 0.0;
  budget_s_ = job.time_limit_s;
  actions_ = requests_ = 0;
  open_request_.clear();
  last_answer_ = nullptr;
  objects_xy_.clear();
  nlohmann::json objects = nlohmann::json::array();
  for (const nlohmann::json& o : scene["objects"]) {
    objects.push_back({{"name", o.value("name", "")},
                       {"x", o.value("x", 0.0)},
                       {"y", o.value("y", 0.0)},
                       {"yaw", o.value("yaw", 0.0)}});
    objects_xy_.push_back(o.value("x", 0.0));
    objects_xy_.push_back(o.value("y", 0.0));
  }
  robot_x_ = scene["robot"].value("x", 0.0);
  robot_y_ = scene["robot"].value("y", 0.0);
  robot_yaw_ = scene["robot"].value("yaw", 0.0);
  observation_ = {{"robot_id", id_},
                  {"scene", scene},
                  {"robot", {{"x", robot_x_}, {"y", robot_y_}, {"yaw", robot_yaw_}}},
                  {"objects", objects}};
  BeginSegment();
}

void LoadRobot::BeginSegment() {
  if (stopped_ || trace_ == nullptr) return;
  if (segment_ >= trace_->segments.size()) return EndJob(true);
  const TraceSegment& s = trace_->segments[segment_];
  const uint64_t generation = ++generation_;
  if (s.state == core::RobotState::kDone) return EndJob(true);
  if (s.state == core::RobotState::kWaiting) return Ask();
  PublishStatus(s.state, s.phase);
  if (s.state == core::RobotState::kExecuting) PublishPose();
  const double step = s.state == core::RobotState::kExecuting ? kPoseEvery_s : kStatusEvery_s;
  loop_.After(std::min(step, s.seconds),
              [this, generation, until = s.seconds] { Tick(generation, until); });
}

// Within a segment: poses (executing) or a status once a second (planning), then the next segment.
void LoadRobot::Tick(uint64_t generation, double until_s) {
  if (stopped_ || generation != generation_) return;
  const TraceSegment& s = trace_->segments[segment_];
  const bool executing = s.state == core::RobotState::kExecuting;
  const double step = executing ? kPoseEvery_s : kStatusEvery_s;
  const double done_s = std::min(step, until_s);
  if (s.state == core::RobotState::kPlanning) used_s_ += done_s;
  const double left_s = until_s - done_s;
  if (left_s <= 1e-9) {
    if (executing && !last_answer_.is_null()) ReportAction();
    ++segment_;
    return BeginSegment();
  }
  if (executing) {
    robot_x_ += 0.002 * std::cos(robot_yaw_);
    robot_y_ += 0.002 * std::sin(robot_yaw_);
    PublishPose();
  } else {
    PublishStatus(s.state, s.phase);
  }
  loop_.After(std::min(step, left_s), [this, generation, left_s] { Tick(generation, left_s); });
}

void LoadRobot::PublishPose() {
  idl::PoseSample pose;
  pose.job_id = job_id_;
  pose.robot_x = robot_x_;
  pose.robot_y = robot_y_;
  pose.robot_yaw = robot_yaw_;
  pose.objects_xy = objects_xy_;
  Send(std::move(pose));
  ++counters_.poses;
}

void LoadRobot::Ask() {
  PublishStatus(core::RobotState::kWaiting, "guidance");
  idl::GuidanceRequest request;
  request.request_id = id_ + "/" + job_id_ + "/" + std::to_string(++requests_);
  request.job_id = job_id_;
  request.time_left_s = std::max(0.0, budget_s_ - used_s_);
  request.actions_so_far = actions_;
  observation_["actions_so_far"] = actions_;
  observation_["time_left_s"] = request.time_left_s;
  request.observation_json = observation_.dump();
  open_request_ = request.request_id;
  counters_.published.emplace_back(request.request_id, core::UnixTimeNs());
  Send(std::move(request));
  ++counters_.requests;
}

void LoadRobot::OnAnswer(const idl::GuidanceAnswer& answer) {
  if (stopped_ || answer.request_id != open_request_) return;  // not the one it waits for
  ++counters_.answers;
  bus_->Retire(answer.request_id);  // as the worker: answered, so no longer kept
  open_request_.clear();
  answered_request_ = answer.request_id;
  if (answer.reach) {
    last_answer_ = {{"action", "reach"}, {"source", "operator"}};
  } else {
    last_answer_ = {{"action", "push"},
                    {"object", answer.object},
                    {"x", answer.x},
                    {"y", answer.y},
                    {"source", "operator"},
                    {"outcome", "succeeded"},
                    {"decision_time_s", answer.decision_s}};
  }
  last_answer_["request_id"] = answer.request_id;
  ++segment_;
  BeginSegment();
}

void LoadRobot::ReportAction() {
  idl::ActionReport report;
  report.job_id = job_id_;
  report.request_id = answered_request_;
  report.action_json = last_answer_.dump();
  if (last_answer_.value("action", "") == "push") ++actions_;
  last_answer_ = nullptr;
  Send(std::move(report));
  ++counters_.actions;
}

void LoadRobot::OnCancel(const idl::JobCancel& cancel) {
  if (cancel.job_id != job_id_ || job_id_.empty()) return;
  ++counters_.cancels;
  EndJob(false);
}

void LoadRobot::EndJob(bool publish_result) {
  ++generation_;
  if (publish_result && trace_ != nullptr) {
    PublishStatus(core::RobotState::kDone, "done");
    idl::JobResult result;
    result.job_id = job_id_;
    result.result_json = trace_->result_json;
    Send(std::move(result));
    ++counters_.results;
  }
  bus_->RetireFor(id_);  // as the worker: the job's requests are over
  job_id_.clear();
  trace_ = nullptr;
  used_s_ = budget_s_ = 0.0;
  actions_ = 0;
  PublishStatus(core::RobotState::kIdle, "");
}

}  // namespace gf::bench
