// CorridorClearing: a guidance source that clears the straight reach to the goal, one blocker at a
// time, deciding at once. It is the synthetic operator's policy without the person's timing
// (synthetic_operator.h wraps it), and the robot's suggestion for an operator: what a trained
// operator following that policy would choose, staged for them to accept or change.
//
// Policy. Find the objects that block the straight corridor from the gripper to the goal (the
// robot's swept footprint, corridor.h), first met first. When there are none, reach. Otherwise push
// the first blocker sideways, off the corridor, into free space inside the shelf: for directions at
// 90, 60 and 45 degrees either side of the corridor's (deeper first), the shortest push that leaves
// the object `clearance_m` clear of the corridor, touching nothing, wholly on the shelf; the
// shortest such push wins. After a failed action, the next best target for that object (targets
// within 5 cm of a failed one are not proposed again); after `tries_per_object` failures, the next
// blocker; when every blocker has failed that often, reach. A run's first request (no action done
// yet) forgets the failures of the robot's earlier runs. And like a person watching the robot's
// clock, reach once less than `reach_budget_fraction` of the run's budget would be left after
// deciding, cleared or not: the reach planner pushes through what remains, and a run still
// clearing when its time runs out has certainly failed. The budget is the time left it saw at the
// run's first request (a request with more time left than the last one starts a new run).
//
// One instance per robot: it learns from that robot's outcomes (Observation::last_action and
// last_outcome, or else the push it proposed last).
#pragma once

#include <map>
#include <optional>

#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

class CorridorClearing : public GuidanceSource {
 public:
  struct Options {
    double clearance_m = 0.04;        // between the pushed object and the corridor
    double corridor_margin_m = 0.03;  // an object closer than this to the sweep blocks it
    int tries_per_object = 2;
    double max_push_m = 0.35;
    double reach_budget_fraction = 0.5;  // with less of the budget left, go for the goal
  };

  explicit CorridorClearing(Options options) : options_(options) {}
  CorridorClearing() : CorridorClearing(Options{}) {}

  std::string Name() const override { return "corridor"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override;
  // Decides at once (no extra time).
  Decision Next(const Observation& observation) override { return Decide(observation, 0.0); }

  // The policy's decision on `observation` by someone who will take `decision_time_s` to make it
  // (the time rule looks at the budget left after deciding); the Decision carries that time.
  Decision Decide(const Observation& observation, double decision_time_s);
  // A decision taken from elsewhere (an operator took a suggestion that differs from this
  // policy's target by a little): the next outcome is that push's.
  void Proposed(const core::HighLevelAction& action);

 private:
  Options options_;
  double run_budget_s_ = 0.0;  // the time left at this run's first request
  double last_time_left_s_ = 0.0;
  std::optional<size_t> last_object_;
  std::optional<core::Vec2> last_target_;
  std::map<size_t, int> failures_;
  std::map<size_t, std::vector<core::Vec2>> failed_targets_;
};

}  // namespace gf::worker::guidance
