// KinodynamicPlanner: OMPL's control-based RRT or KPIECE1 with the MuJoCo World as the state
// propagator. One planner per thread: it owns its World (its own mjData) on the shared,
// read-only WorldModel, which must outlive it.
//
// Solve(start, goal, stop) plans from `start` until the goal is reached or `stop` says so. Every
// solution is replayed from `start` in a fresh World before it is reported: a plan that misses its
// goal or breaks a validity rule on replay comes back as kRejectedOnReplay, never as a success.
// Every random choice (OMPL's planner, our state, control and goal samplers) is seeded from
// settings.seed and the call's own `call_seed`, so an iteration-limited call is bit-reproducible.
// Outcomes are statuses, never exceptions.
#pragma once

#include <memory>

#include <worker/planning/planning_problem.h>
#include <worker/planning/stop_condition.h>

namespace gf::worker::planning {

class KinodynamicPlanner {
 public:
  KinodynamicPlanner(const sim::WorldModel& model, PlannerSettings settings);
  ~KinodynamicPlanner();
  KinodynamicPlanner(const KinodynamicPlanner&) = delete;
  KinodynamicPlanner& operator=(const KinodynamicPlanner&) = delete;

  const PlannerSettings& settings() const { return settings_; }

  PlanResult Solve(const sim::WorldState& start, const Goal& goal, const StopCondition& stop,
                   uint64_t call_seed = 0);

 private:
  const sim::WorldModel& model_;
  PlannerSettings settings_;
  std::unique_ptr<sim::World> world_;  // the propagator's simulation
};

// Replays `plan` from `start` in a fresh World of `model`. Returns an empty string when every step
// stays valid and, if `require_goal`, the end satisfies `goal`; otherwise what went wrong.
std::string ReplayProblem(const sim::WorldModel& model, const sim::WorldState& start,
                          const Plan& plan, const Goal& goal, bool require_goal);

}  // namespace gf::worker::planning
