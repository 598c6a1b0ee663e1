// OMPL adapters (internal to worker/planning/): the state space whose states are whole World
// states, the propagator that steps a World, seeded samplers and the KPIECE projection.
//
// A state holds a sim::WorldState (positions, velocities, warm start: exact replay) and whether
// reaching it kept every validity rule. Distances, samples and projections look at the robot's
// planar pose and, when a push is planned, at the pushed object's position; the other objects ride
// along as physics leaves them.
#pragma once

#include <optional>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/StatePropagator.h>

#include <core/random.h>
#include <sim/world.h>

namespace gf::worker::planning {

class WorldStateSpace : public ompl::base::StateSpace {
 public:
  class StateType : public ompl::base::State {
   public:
    sim::WorldState world;
    bool valid = true;
  };

  // Weight of yaw against metres in distances (10 cm per radian).
  static constexpr double kYawWeight = 0.1;
  // Robot samples also cover this much in front of the open side.
  static constexpr double kRoomInFront = 0.15;

  // `reference` fills the objects of sampled states. `tracked_object`, when set, enters distances
  // and samples with weight 1.
  WorldStateSpace(const sim::WorldModel& model, sim::WorldState reference,
                  std::optional<size_t> tracked_object, uint64_t seed);

  const sim::WorldModel& model() const { return model_; }
  const sim::WorldState& reference() const { return reference_; }
  std::optional<size_t> tracked_object() const { return tracked_; }
  uint64_t seed() const { return seed_; }
  const core::AxisBox& robot_bounds() const { return robot_bounds_; }
  double yaw_low() const { return yaw_low_; }
  double yaw_high() const { return yaw_high_; }

  core::Pose2 Robot(const ompl::base::State* state) const;
  core::Vec2 ObjectPosition(const ompl::base::State* state, size_t object) const;
  void SetRobot(ompl::base::State* state, const core::Pose2& pose) const;
  void SetObjectPosition(ompl::base::State* state, size_t object, const core::Vec2& p) const;

  unsigned int getDimension() const override;
  double getMaximumExtent() const override;
  double getMeasure() const override;
  void enforceBounds(ompl::base::State*) const override {}
  bool satisfiesBounds(const ompl::base::State* state) const override;  // always true
  void copyState(ompl::base::State* destination, const ompl::base::State* source) const override;
  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  bool equalStates(const ompl::base::State* a, const ompl::base::State* b) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
  ompl::base::State* allocState() const override;
  void freeState(ompl::base::State* state) const override;
  void registerProjections() override;
  // The distance is a pseudo-metric on whole states (states that differ only in untracked objects
  // are at distance 0), which OMPL's generic sanity checks would reject.
  void sanityChecks() const override {}

 private:
  const sim::WorldModel& model_;
  sim::WorldState reference_;
  std::optional<size_t> tracked_;
  uint64_t seed_;
  core::AxisBox interior_;
  core::AxisBox robot_bounds_;  // where the end-effector is sampled
  double yaw_low_, yaw_high_;
};

// Uniform samples of the robot's pose (and the tracked object's position) within the shelf.
class WorldStateSampler : public ompl::base::StateSampler {
 public:
  WorldStateSampler(const WorldStateSpace* space, uint64_t seed);
  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                         double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                      double std_dev) override;

 private:
  const WorldStateSpace* space_;
  core::Rng rng_;
};

// Uniform controls within the control space's bounds and uniform step counts, from our own Rng.
class SeededControlSampler : public ompl::control::ControlSampler {
 public:
  SeededControlSampler(const ompl::control::ControlSpace* space, uint64_t seed);
  void sample(ompl::control::Control* control) override;
  unsigned int sampleStepCount(unsigned int min_steps, unsigned int max_steps) override;

 private:
  core::Rng rng_;
};

// Steps a World: restore the source state, hold the control, record the result and its validity.
class WorldPropagator : public ompl::control::StatePropagator {
 public:
  WorldPropagator(const ompl::control::SpaceInformationPtr& si, sim::World& world);
  void propagate(const ompl::base::State* from, const ompl::control::Control* control,
                 double duration, ompl::base::State* result) const override;
  bool canPropagateBackward() const override { return false; }
  const sim::PropagationCounts& counts() const { return counts_; }

 private:
  sim::World& world_;
  mutable sim::PropagationCounts counts_;
};

// KPIECE's projection: the robot's x, y and yaw.
class RobotProjection : public ompl::base::ProjectionEvaluator {
 public:
  RobotProjection(const WorldStateSpace* space, double cell_size);
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override;
  void project(const ompl::base::State* state,
               Eigen::Ref<Eigen::VectorXd> projection) const override;

 private:
  const WorldStateSpace* space_;
  double cell_size_;
};

}  // namespace gf::worker::planning
