#include <cmath>

#include <core/check.h>
#include <worker/grtc/executor.h>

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

Executor::Executor(const sim::WorldModel& planning_model, const RealityGap& gap)
    : gap_(gap), rng_(gap.seed) {
  if (gap.friction_scale != 1.0 || gap.mass_scale != 1.0) {
    auto model =
        sim::WorldModel::Create(Perturbed(planning_model.scene(), gap), planning_model.settings());
    GF_CHECK(model.ok(), model.message());
    own_model_ = std::move(model).value();
  }
  world_ = std::make_unique<sim::World>(own_model_ ? *own_model_ : planning_model);
}

Executor::~Executor() = default;

Execution Executor::Run(const std::vector<sim::ControlSegment>& controls,
                        const std::function<void(const sim::World&)>& on_sample) {
  Execution out;
  out.robot_path.push_back(world_->RobotPose().position());
  const double dt = world_->model().settings().timestep_s;
  const int chunk = std::max(1, static_cast<int>(std::lround(kSampleInterval_s / dt)));
  for (const sim::ControlSegment& segment : controls) {
    int remaining = static_cast<int>(std::lround(segment.duration_s / dt));
    while (remaining > 0) {
      const int steps = std::min(chunk, remaining);
      const sim::PropagateResult r = world_->Propagate(segment.control, steps * dt);
      remaining -= steps;
      out.robot_path.push_back(world_->RobotPose().position());
      if (on_sample) on_sample(*world_);
      if (!r.validity.ok()) {
        out.validity = r.validity;
        return out;
      }
    }
  }
  return out;
}

void Executor::BackOff(double distance_m) {
  const double dt = world_->model().settings().timestep_s;
  const core::Pose2 ee = world_->RobotPose();
  const sim::RobotControl back{-kBackOffSpeed * std::cos(ee.yaw), -kBackOffSpeed * std::sin(ee.yaw),
                               0.0};
  const int chunks = static_cast<int>(std::lround(distance_m / kBackOffSpeed / kSampleInterval_s));
  const int steps = std::max(1, static_cast<int>(std::lround(kSampleInterval_s / dt)));
  for (int k = 0; k < chunks; ++k) {
    const sim::WorldState before = world_->GetState();
    if (!world_->Propagate(back, steps * dt).validity.ok()) {
      world_->SetState(before);
      return;
    }
  }
}

sim::WorldState Executor::Observe() {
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
