// Fidelity: how closely a candidate PhysicsSettings reproduces the authors' settings on a fixed,
// seeded set of pushes (push_cases.h), judged by every object's final position.
//
// Pushes into clutter are chaotic: on some, the authors' model itself moves objects by several
// millimetres when only its timestep is halved. Such a push's outcome is not determined to 1 cm
// by the reference, so no candidate can be held to it. A push is "well-conditioned" when the
// reference at timestep 0.001 and at 0.0005 agree within kConditionedTolerance; the fidelity
// claim is made on those, and the worst error over all pushes is reported beside it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <core/scene.h>
#include <sim/physics_settings.h>

namespace gf::sim {

inline constexpr double kConditionedTolerance = 0.0025;  // metres
// The fidelity target: a candidate's objects within this of the reference's (metres).
inline constexpr double kFidelityTolerance = 0.01;

struct FidelityCase {
  std::string scene;
  size_t target_object = 0;
  double reference_self_error_m = 0.0;  // authors' dt 0.001 vs dt 0.0005
  double candidate_error_m = 0.0;       // candidate vs authors' dt 0.001
  double largest_motion_m = 0.0;        // how far the push moved any object (reference)
  bool well_conditioned() const { return reference_self_error_m <= kConditionedTolerance; }
};

struct FidelityReport {
  std::vector<FidelityCase> cases;
  size_t well_conditioned = 0;
  size_t well_conditioned_within_tolerance = 0;  // of those, within kFidelityTolerance
  double worst_conditioned_error_m = 0.0;
  double worst_error_m = 0.0;
  double reference_seconds = 0.0;  // wall time of the reference runs (dt 0.001)
  double candidate_seconds = 0.0;
};

// Runs `pushes_per_scene` pushes on every scene under the authors' settings (at dt 0.001 and
// 0.0005) and under `candidate`. Scenes must be valid.
FidelityReport CompareToAuthors(const std::vector<core::Scene>& scenes,
                                const PhysicsSettings& candidate, size_t pushes_per_scene,
                                uint64_t seed);

}  // namespace gf::sim
