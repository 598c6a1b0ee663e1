// SpeculativeReach: while the robot waits for its operator, the final reach planned from where the
// robot stands, on a thread of its own, so that the wait is spent computing. Only an exact plan
// counts: the moment one is found, `found` reads true (the guidance source withdraws its request,
// Observation::solved). Stop() cancels the search (an answer arrived), joins the thread and returns
// the exact plan if there is one. The destructor stops it too.
//
// Time: the search runs inside the wait, which already counts against T_overall, so its own time is
// not charged again; it is recorded as speculation time (wall clock, docs/metrics.md).
#pragma once

#include <atomic>
#include <optional>
#include <thread>

#include <sim/world.h>
#include <worker/planning/planning_problem.h>

namespace gf::worker::grtc {

class SpeculativeReach {
 public:
  // Starts at once. `budget_s` bounds the search on the wall clock; `call_seed` seeds it
  // (KinodynamicPlanner::Solve). `model` must outlive this.
  SpeculativeReach(const sim::WorldModel& model, const planning::PlannerSettings& settings,
                   const sim::WorldState& from, double budget_s, uint64_t call_seed);
  ~SpeculativeReach();
  SpeculativeReach(const SpeculativeReach&) = delete;
  SpeculativeReach& operator=(const SpeculativeReach&) = delete;

  // True from the moment an exact reach is found; safe to read from any thread.
  const std::atomic<bool>& found() const { return found_; }
  // Cancels the search and waits for it; the planner's result (an exact plan when found(), else
  // whatever status the cancelled search ended with). Call once.
  planning::PlanResult Stop();
  // Wall seconds from the start to Stop().
  double wall_s() const { return wall_s_; }

 private:
  std::atomic<bool> found_{false};
  std::atomic<bool> cancel_{false};
  planning::PlanResult result_;
  double started_s_ = 0.0;
  double wall_s_ = 0.0;
  std::thread thread_;
};

}  // namespace gf::worker::grtc
