// Executor: the robot's own "real" simulation, separate from the planning copies. Plans are
// executed here; the state it ends in is what the robot observes next. Optionally the physics is
// perturbed (objects' friction and mass scaled, Gaussian noise on the observed object positions) to
// model the reality gap; unperturbed, execution reproduces the plan exactly.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <core/random.h>
#include <sim/world.h>

namespace gf::worker::grtc {

struct RealityGap {
  double friction_scale = 1.0;
  double mass_scale = 1.0;
  double pose_noise_m = 0.0;  // standard deviation of each observed object coordinate
  uint64_t seed = 1;
  bool any() const { return friction_scale != 1.0 || mass_scale != 1.0 || pose_noise_m > 0.0; }
};

struct Execution {
  sim::Validity validity;              // the first violation, if any (execution stops there)
  std::vector<core::Vec2> robot_path;  // end-effector positions, every 0.1 s
};

class Executor {
 public:
  // `planning_model` must outlive the Executor; with a gap, the Executor builds its own model.
  Executor(const sim::WorldModel& planning_model, const RealityGap& gap);
  ~Executor();

  // Executes `controls`; `on_sample`, if set, sees the world every 0.1 s of simulated time.
  Execution Run(const std::vector<sim::ControlSegment>& controls,
                const std::function<void(const sim::World&)>& on_sample = {});
  // Moves the hand straight back along its axis by up to `distance_m` at 0.1 m/s, stopping before
  // any step that would break a validity rule.
  void BackOff(double distance_m);
  // The state as the robot observes it (with noise on object positions if the gap has any).
  sim::WorldState Observe();
  const sim::World& world() const { return *world_; }

 private:
  std::unique_ptr<sim::WorldModel> own_model_;  // set when the physics is perturbed
  std::unique_ptr<sim::World> world_;
  RealityGap gap_;
  core::Rng rng_;
};

}  // namespace gf::worker::grtc
