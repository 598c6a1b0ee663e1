// OMPL goal regions for the three goal kinds (internal to worker/planning/). Each is sampleable, so
// the planners can bias their growth towards it, with our own seeded Rng.
#pragma once

#include <ompl/base/goals/GoalSampleableRegion.h>

#include <worker/planning/planning_problem.h>
#include <worker/planning/world_state_space.h>

namespace gf::worker::planning {

class WorldGoal : public ompl::base::GoalSampleableRegion {
 public:
  WorldGoal(const ompl::base::SpaceInformationPtr& si, const WorldStateSpace* space,
            planning::Goal goal, uint64_t seed);

  // 0 when satisfied, otherwise how far (metres, yaw weighted as in the goal's own test).
  double distanceGoal(const ompl::base::State* state) const override;
  void sampleGoal(ompl::base::State* state) const override;
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  const WorldStateSpace* space_;
  planning::Goal goal_;  // qualified: inside the class, Goal names OMPL's base class
  mutable core::Rng rng_;
};

}  // namespace gf::worker::planning
