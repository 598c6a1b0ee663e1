#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <hardware/ros2_robot.h>
#include <idl/dds_bus.h>

namespace gf::hardware {
namespace {

using worker::grtc::Execution;
using worker::grtc::ExecutionFailure;

constexpr double kSampleInterval_s = 0.1;
constexpr double kBackOffSpeed = 0.1;
constexpr double kPoll_s = 0.02;
// A monitor rule must fail on this many consecutive ticks: one noisy motion-capture sample of an
// object near the shelf's edge does not stop the robot; three in a row (60 ms at 50 Hz) do.
constexpr int kConfirmTicks = 3;

}  // namespace

Ros2Robot::Ros2Robot(Ros2Link& link, const sim::WorldModel& model, const std::atomic<bool>& cancel)
    : link_(link), model_(model), cancel_(cancel), world_(std::make_unique<sim::World>(model)) {
  bodies_.emplace_back(kEndEffectorBody);
  for (const core::SceneObject& o : model.scene().objects) bodies_.push_back(o.name);
  link_.SetJobBodies(bodies_);
}

Ros2Robot::~Ros2Robot() {
  link_.Stop();
  link_.SetJobBodies({});
  link_.SetFault("");
}

Observed Ros2Robot::Latest() const {
  Observed o;
  const core::Scene& scene = model_.scene();
  o.robot = link_.mocap().Latest(bodies_[0]).value_or(BodySample{scene.robot}).pose;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const BodySample s =
        link_.mocap().Latest(bodies_[i + 1]).value_or(BodySample{scene.objects[i].pose});
    o.objects.push_back(s.pose);
    o.tilts_rad.push_back(s.tilt_rad);
  }
  return o;
}

void Ros2Robot::Show(const Observed& o) {
  world_->SetRobotPose(o.robot);
  for (size_t i = 0; i < o.objects.size(); ++i) world_->SetObjectPose(i, o.objects[i]);
}

core::Status Ros2Robot::WaitUntil(const std::function<std::string(const Observed&)>& ready) {
  std::string shown;
  while (true) {
    const std::optional<Execution> stop = Interrupted();
    if (stop && stop->failure == ExecutionFailure::kEmergencyStop)
      return core::Status::Error(stop->detail);
    std::string fault = stop ? stop->detail : ready(Latest());
    if (fault.empty()) {
      if (!shown.empty()) link_.SetFault("");
      return core::Status::Ok();
    }
    if (fault != shown) {
      link_.SetFault(fault);
      shown = fault;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

core::Status Ros2Robot::Activate() {
  link_.Stop();
  static std::atomic<uint64_t> requests{0};
  const std::string request =
      fmt::format("{}/{}-{}", link_.options().ns, core::UnixTimeNs(), ++requests);
  const double tolerance = link_.options().setup_tolerance_m;
  const core::Scene& scene = model_.scene();
  double asked = -1e9;
  core::Status s = WaitUntil([&](const Observed& o) -> std::string {
    std::vector<std::string> off;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      if (std::hypot(o.objects[i].x - scene.objects[i].pose.x,
                     o.objects[i].y - scene.objects[i].pose.y) > tolerance)
        off.push_back(scene.objects[i].name);
    }
    if (off.empty()) return "";
    // Again every second: a cell that joined late, or missed it, still hears the request.
    if (core::WallSeconds() - asked >= 1.0) {
      link_.RequestSetup(request, scene);
      asked = core::WallSeconds();
    }
    return fmt::format(
        "waiting for the shelf to be set up as {}: {} not within {:g} m of the start", scene.name,
        fmt::join(off, ", "), tolerance);
  });
  if (!s.ok()) return s;
  Show(Latest());
  return core::Status::Ok();
}

core::Result<sim::WorldState> Ros2Robot::ReadState() {
  if (core::Status s = WaitUntil([](const Observed&) { return std::string(); }); !s.ok()) return s;
  Show(Latest());
  return world_->GetState();
}

PredictedPath Ros2Robot::Predict(const std::vector<sim::ControlSegment>& controls) const {
  sim::World predictor(model_);
  predictor.SetState(world_->GetState());
  PredictedPath path;
  double t = 0.0;
  path.t_s.push_back(t);
  path.robot.push_back(predictor.RobotPose());
  for (const sim::ControlSegment& segment : controls) {
    for (double left = segment.duration_s; left > 1e-9; left -= kSampleInterval_s) {
      const double step = std::min(kSampleInterval_s, left);
      predictor.Propagate(segment.control, step);  // a violation predicted: keep predicting
      t += step;
      path.t_s.push_back(t);
      path.robot.push_back(predictor.RobotPose());
    }
  }
  return path;
}

std::optional<Execution> Ros2Robot::Interrupted() const {
  if (link_.halted())
    return Execution{ExecutionFailure::kEmergencyStop, link_.topics().estop_fault(), {}};
  if (cancel_) return Execution{ExecutionFailure::kEmergencyStop, "cancelled", {}};
  const Freshness fresh =
      link_.mocap().Check(bodies_, core::WallSeconds(), link_.options().mocap_timeout_s);
  if (!fresh.ok()) return Execution{ExecutionFailure::kMotionCaptureLost, fresh.Describe(), {}};
  return std::nullopt;
}

Execution Ros2Robot::Execute(const std::vector<sim::ControlSegment>& controls,
                             const worker::grtc::WorldSink& on_sample) {
  const ExecutionMonitor monitor(model_.scene(), link_.options().monitor, Predict(controls));
  Execution out;
  out.robot_path.push_back(world_->RobotPose().position());
  double total = 0.0;
  for (const sim::ControlSegment& s : controls) total += s.duration_s;
  const double tick = 1.0 / link_.options().command_rate_hz;
  const double start = core::WallSeconds();
  double next_sample = kSampleInterval_s;
  size_t segment = 0;
  double segment_end = controls.empty() ? 0.0 : controls[0].duration_s;
  int failing = 0;  // consecutive ticks the monitor objected
  for (uint64_t k = 0;; ++k) {
    const double t = core::WallSeconds() - start;
    if (t >= total) break;
    std::optional<Execution> stop = Interrupted();
    const Observed observed = Latest();
    if (!stop) {
      const Verdict verdict = monitor.Check(t, observed);
      failing = verdict.ok() ? 0 : failing + 1;
      if (failing >= kConfirmTicks) stop = Execution{verdict.failure, verdict.detail, {}};
    }
    if (stop) {
      link_.Stop();
      Show(observed);
      stop->robot_path = std::move(out.robot_path);
      stop->robot_path.push_back(observed.robot.position());
      if (stop->failure == ExecutionFailure::kMotionCaptureLost) link_.SetFault(stop->detail);
      return *stop;
    }
    while (t >= segment_end && segment + 1 < controls.size())
      segment_end += controls[++segment].duration_s;
    link_.Command(controls[segment].control);
    if (t >= next_sample) {
      Show(observed);
      out.robot_path.push_back(observed.robot.position());
      if (on_sample) on_sample(*world_);
      next_sample += kSampleInterval_s;
    }
    core::SleepUntil(start + static_cast<double>(k + 1) * tick);
  }
  link_.Stop();
  Settle();
  const Observed settled = Latest();
  Show(settled);
  out.robot_path.push_back(settled.robot.position());
  if (on_sample) on_sample(*world_);
  // Something may have gone wrong while it settled (an object rolling off the shelf).
  for (int k = 0; k < kConfirmTicks; ++k) {
    const Verdict v = monitor.CheckSafety(k == 0 ? settled : Latest());
    if (v.ok()) return out;
    out.failure = v.failure;
    out.detail = v.detail;
    std::this_thread::sleep_for(std::chrono::duration<double>(kPoll_s));
  }
  return out;
}

void Ros2Robot::Settle() {
  const double until = core::WallSeconds() + link_.options().settle_s;
  while (core::WallSeconds() < until && !link_.halted() && !cancel_)
    std::this_thread::sleep_for(std::chrono::duration<double>(kPoll_s));
}

void Ros2Robot::BackOff(double distance_m) {
  const core::Pose2 ee = world_->RobotPose();
  const sim::RobotControl back{-kBackOffSpeed * std::cos(ee.yaw), -kBackOffSpeed * std::sin(ee.yaw),
                               0.0};
  // Monitored like any plan: it stops at the first problem, which the next state read will see.
  const Execution e = Execute({{back, distance_m / kBackOffSpeed}}, {});
  if (!e.ok()) spdlog::warn("{}: backing off stopped: {}", link_.options().ns, e.detail);
}

void Ros2Robot::Deactivate() { link_.Stop(); }

}  // namespace gf::hardware
