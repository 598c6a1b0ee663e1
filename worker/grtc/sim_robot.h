// SimRobot: the simulated robot, its own "real" simulation separate from the planning copies.
// Plans are executed here; the state it ends in is what the robot observes next. Optionally the
// physics is perturbed (objects' friction and mass scaled, Gaussian noise on the observed object
// positions) to model the reality gap; unperturbed, execution reproduces the plan exactly.
// Paced (core::ExecutionPace::kRealtime), every execution and back-off takes the wall-clock time
// its simulated motion lasts, as a real robot's would; a set `cancel` ends the pacing (the rest
// runs at once).
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <core/job_kinds.h>
#include <core/random.h>
#include <sim/world.h>
#include <worker/grtc/robot_backend.h>

namespace gf::worker::grtc {

struct RealityGap {
  double friction_scale = 1.0;
  double mass_scale = 1.0;
  double pose_noise_m = 0.0;  // standard deviation of each observed object coordinate
  uint64_t seed = 1;
  bool any() const { return friction_scale != 1.0 || mass_scale != 1.0 || pose_noise_m > 0.0; }
};

// A validity rule broken in simulation as an execution failure.
ExecutionFailure FailureOf(sim::Violation violation);

class SimRobot : public RobotBackend {
 public:
  // `planning_model` must outlive the SimRobot; with a gap, the SimRobot builds its own model.
  SimRobot(const sim::WorldModel& planning_model, const RealityGap& gap,
           core::ExecutionPace pace = core::ExecutionPace::kFast,
           const std::atomic<bool>* cancel = nullptr);
  ~SimRobot() override;

  std::string_view Name() const override { return "sim"; }
  core::Status Activate() override { return core::Status::Ok(); }
  // The state (with noise on object positions if the gap has any).
  core::Result<sim::WorldState> ReadState() override;
  Execution Execute(const std::vector<sim::ControlSegment>& controls,
                    const WorldSink& on_sample) override;
  void BackOff(double distance_m) override;
  void Deactivate() override {}
  const sim::World& world() const override { return *world_; }

 private:
  std::unique_ptr<sim::WorldModel> own_model_;  // set when the physics is perturbed
  std::unique_ptr<sim::World> world_;
  // Sleeps until `simulated_s` of motion since `started_s` (wall) have passed, when paced.
  void Pace(double started_s, double simulated_s) const;

  RealityGap gap_;
  core::ExecutionPace pace_;
  const std::atomic<bool>* cancel_;
  core::Rng rng_;
};

}  // namespace gf::worker::grtc
