#include <algorithm>
#include <chrono>

#include <core/check.h>
#include <sim/fidelity.h>
#include <sim/push_cases.h>

namespace gf::sim {
namespace {

std::unique_ptr<WorldModel> Build(const core::Scene& scene, const PhysicsSettings& settings) {
  auto model = WorldModel::Create(scene, settings);
  GF_CHECK(model.ok(), model.message());
  return std::move(model).value();
}

// A sideways nudge of the robot's start, small beside the 1 cm tolerance.
constexpr double kNudge_m = 0.0005;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

FidelityReport CompareToAuthors(const std::vector<core::Scene>& scenes,
                                const PhysicsSettings& candidate, size_t pushes_per_scene,
                                uint64_t seed) {
  PhysicsSettings half_step = PhysicsSettings::Authors();
  half_step.timestep_s = 0.5 * half_step.timestep_s;
  FidelityReport report;
  for (size_t s = 0; s < scenes.size(); ++s) {
    const core::Scene& scene = scenes[s];
    const auto reference_model = Build(scene, PhysicsSettings::Authors());
    const auto half_model = Build(scene, half_step);
    const auto candidate_model = Build(scene, candidate);
    World reference(*reference_model), half(*half_model), fast(*candidate_model);
    std::vector<core::Pose2> start;
    for (const core::SceneObject& o : scene.objects) start.push_back(o.pose);
    for (const PushCase& push : MakePushCases(scene, pushes_per_scene, seed + s)) {
      FidelityCase c;
      c.scene = scene.name;
      c.target_object = push.target_object;
      auto t0 = std::chrono::steady_clock::now();
      const PushOutcome ref = RunPush(reference, push);
      report.reference_seconds += Seconds(t0);
      PushCase nudged = push;
      nudged.robot_start.y += kNudge_m;
      c.reference_self_error_m =
          std::max(MaxPositionError(ref.final_poses, RunPush(half, push).final_poses),
                   MaxPositionError(ref.final_poses, RunPush(reference, nudged).final_poses));
      t0 = std::chrono::steady_clock::now();
      const PushOutcome out = RunPush(fast, push);
      report.candidate_seconds += Seconds(t0);
      c.candidate_error_m = MaxPositionError(ref.final_poses, out.final_poses);
      c.largest_motion_m = MaxPositionError(ref.final_poses, start);
      report.worst_error_m = std::max(report.worst_error_m, c.candidate_error_m);
      if (c.well_conditioned()) {
        ++report.well_conditioned;
        report.well_conditioned_within_tolerance += c.candidate_error_m <= kFidelityTolerance;
        report.worst_conditioned_error_m =
            std::max(report.worst_conditioned_error_m, c.candidate_error_m);
      }
      report.cases.push_back(c);
    }
  }
  return report;
}

}  // namespace gf::sim
