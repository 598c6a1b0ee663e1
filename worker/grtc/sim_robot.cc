#include <chrono>
#include <cmath>
#include <thread>

#include <core/check.h>
#include <core/clock.h>
#include <worker/grtc/sim_robot.h>

namespace gf::worker::grtc {
namespace {

constexpr double kSampleInterval_s = 0.1;
constexpr double kBackOffSpeed = 0.1;

core::Scene Perturbed(const core::Scene& scene, const RealityGap& gap) {
  core::Scene out = scene;
  for (core::SceneObject& o : out.objects) {
    o.mass *= gap.mass_scale;
    o.friction = o.surface_friction() * gap.friction_scale;
  }
  return out;
}

}  // namespace

std::string_view ExecutionFailureName(ExecutionFailure failure) {
  switch (failure) {
    case ExecutionFailure::kNone:
      return "none";
    case ExecutionFailure::kHitShelf:
      return "hit_shelf";
    case ExecutionFailure::kObjectOffShelf:
      return "object_off_shelf";
    case ExecutionFailure::kObjectToppled:
      return "object_toppled";
    case ExecutionFailure::kUnstable:
      return "unstable";
    case ExecutionFailure::kDeviation:
      return "deviation";
    case ExecutionFailure::kMotionCaptureLost:
      return "motion_capture_lost";
    case ExecutionFailure::kEmergencyStop:
      return "emergency_stop";
  }
  return "none";
}

bool IsSafetyViolation(ExecutionFailure failure) {
  return failure == ExecutionFailure::kHitShelf || failure == ExecutionFailure::kObjectOffShelf ||
         failure == ExecutionFailure::kObjectToppled || failure == ExecutionFailure::kUnstable;
}

ExecutionFailure FailureOf(sim::Violation violation) {
  switch (violation) {
    case sim::Violation::kNone:
      return ExecutionFailure::kNone;
    case sim::Violation::kObjectOffShelf:
      return ExecutionFailure::kObjectOffShelf;
    case sim::Violation::kRobotTouchesShelf:
    case sim::Violation::kShelfForce:
      return ExecutionFailure::kHitShelf;
    case sim::Violation::kObjectTilted:
      return ExecutionFailure::kObjectToppled;
    case sim::Violation::kUnstable:
      return ExecutionFailure::kUnstable;
  }
  return ExecutionFailure::kUnstable;
}

SimRobot::SimRobot(const sim::WorldModel& planning_model, const RealityGap& gap,
                   core::ExecutionPace pace, const std::atomic<bool>* cancel)
    : gap_(gap), pace_(pace), cancel_(cancel), rng_(gap.seed) {
  if (gap.friction_scale != 1.0 || gap.mass_scale != 1.0) {
    auto model =
        sim::WorldModel::Create(Perturbed(planning_model.scene(), gap), planning_model.settings());
    GF_CHECK(model.ok(), model.message());
    own_model_ = std::move(model).value();
  }
  world_ = std::make_unique<sim::World>(own_model_ ? *own_model_ : planning_model);
}

SimRobot::~SimRobot() = default;

void SimRobot::Pace(double started_s, double simulated_s) const {
  if (pace_ != core::ExecutionPace::kRealtime) return;
  while (core::WallSeconds() - started_s < simulated_s) {
    if (cancel_ != nullptr && cancel_->load()) return;
    const double left = simulated_s - (core::WallSeconds() - started_s);
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left, 0.05)));
  }
}

Execution SimRobot::Execute(const std::vector<sim::ControlSegment>& controls,
                            const WorldSink& on_sample) {
  Execution out;
  out.robot_path.push_back(world_->RobotPose().position());
  const double dt = world_->model().settings().timestep_s;
  const int chunk = std::max(1, static_cast<int>(std::lround(kSampleInterval_s / dt)));
  const double started = core::WallSeconds();
  double simulated = 0.0;
  for (const sim::ControlSegment& segment : controls) {
    int remaining = static_cast<int>(std::lround(segment.duration_s / dt));
    while (remaining > 0) {
      const int steps = std::min(chunk, remaining);
      const sim::PropagateResult r = world_->Propagate(segment.control, steps * dt);
      remaining -= steps;
      simulated += steps * dt;
      Pace(started, simulated);
      out.robot_path.push_back(world_->RobotPose().position());
      if (on_sample) on_sample(*world_);
      if (!r.validity.ok()) {
        out.failure = FailureOf(r.validity.violation);
        out.detail = r.validity.Describe(world_->model().scene());
        return out;
      }
    }
  }
  return out;
}

void SimRobot::BackOff(double distance_m) {
  const double dt = world_->model().settings().timestep_s;
  const core::Pose2 ee = world_->RobotPose();
  const sim::RobotControl back{-kBackOffSpeed * std::cos(ee.yaw), -kBackOffSpeed * std::sin(ee.yaw),
                               0.0};
  const int chunks = static_cast<int>(std::lround(distance_m / kBackOffSpeed / kSampleInterval_s));
  const int steps = std::max(1, static_cast<int>(std::lround(kSampleInterval_s / dt)));
  const double started = core::WallSeconds();
  for (int k = 0; k < chunks; ++k) {
    const sim::WorldState before = world_->GetState();
    if (!world_->Propagate(back, steps * dt).validity.ok()) {
      world_->SetState(before);
      return;
    }
    Pace(started, (k + 1) * steps * dt);
  }
}

core::Result<sim::WorldState> SimRobot::ReadState() {
  sim::WorldState state = world_->GetState();
  if (gap_.pose_noise_m <= 0.0) return state;
  for (size_t i = 0; i < world_->model().object_count(); ++i) {
    const int q = world_->model().object_qpos(i);
    state.qpos[q] += gap_.pose_noise_m * rng_.Normal();
    state.qpos[q + 1] += gap_.pose_noise_m * rng_.Normal();
  }
  return state;
}

}  // namespace gf::worker::grtc
