// SyntheticOperator: a stand-in for a trained human operator, for scripted experiments and tests.
// It sees only an Observation (what the operator terminal shows), never the planner's internals.
//
// Policy. Find the objects that block the straight corridor from the gripper to the goal (the
// robot's swept footprint, corridor.h), first met first. When there are none, reach. Otherwise push
// the first blocker sideways, off the corridor, into free space inside the shelf: for directions at
// 90, 60 and 45 degrees either side of the corridor's (deeper first), the shortest push that leaves
// the object `clearance_m` clear of the corridor, touching nothing, wholly on the shelf; the
// shortest such push wins. After a failed action, the next best target for that object (targets
// within 5 cm of a failed one are not proposed again); after `tries_per_object` failures, the next
// blocker; when every blocker has failed that often, reach. A run's first request (no action done
// yet) forgets the failures of the robot's earlier runs. And like a person watching the
// robot's clock, reach once less than `reach_budget_fraction` of the run's budget would be left
// after deciding, cleared or not: the reach planner pushes through what remains, and a run still
// clearing when its time runs out has certainly failed. The budget is the time left it saw at the
// run's first request (a request with more time left than the last one starts a new run).
//
// Timing. Each decision takes a seeded, log-normally distributed time, mean `mean_decision_s` and
// standard deviation `sd_decision_s`: calibrated to the paper (13.6 s of guidance over 4.9 proposed
// actions: about 2.8 s an action, with a spread like a person's). Serving a different robot than
// the last one adds `switching_cost_s`. All parameters are recorded with every result.
//
// Suggestions. When a request carries a suggested action (Observation::suggestion), the operator
// still decides by its own policy, then compares: the same action (a reach, or a push of the same
// object to a target within `agree_m`) is taken as suggested ("suggestion") in a seeded log-normal
// time of mean `accept_mean_s`, sd `accept_sd_s`, drawn from a stream of its own; a push of the
// suggested object elsewhere is "changed", anything else "own", both in the full decision time.
// These times are a model of a person, not measurements: the paper gives only the 2.8 s a full
// decision takes; 1.2 s to confirm a staged action (look at the scene, see the suggestion is
// right, press Enter) is our assumption, and so is the full time for an edited one.
#pragma once

#include <map>

#include <core/random.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

class SyntheticOperator : public GuidanceSource {
 public:
  struct Options {
    double mean_decision_s = 2.8;
    double sd_decision_s = 2.0;
    double switching_cost_s = 0.0;
    double clearance_m = 0.04;        // between the pushed object and the corridor
    double corridor_margin_m = 0.03;  // an object closer than this to the sweep blocks it
    int tries_per_object = 2;
    double max_push_m = 0.35;
    double reach_budget_fraction = 0.5;  // with less of the budget left, go for the goal
    double accept_mean_s = 1.2;          // taking a suggestion that agrees
    double accept_sd_s = 0.6;
    double agree_m = 0.05;  // suggested and own targets this close agree
  };

  SyntheticOperator(uint64_t seed, Options options);
  explicit SyntheticOperator(uint64_t seed) : SyntheticOperator(seed, Options{}) {}

  std::string Name() const override { return "synthetic"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override;
  Decision Next(const Observation& observation) override;

  // The decision time alone (also used by the fleet's operator model).
  double DrawDecisionTime();

 private:
  // The policy's decision on `observation`, taking `time` (s).
  Decision Decide(const Observation& observation, double time);
  // Compares `d` with the observation's suggestion and sets its basis; an agreeing suggestion
  // becomes the action (Next draws the time taking it takes).
  void Weigh(const Observation& observation, Decision& d);

  Options options_;
  uint64_t seed_;
  core::Rng rng_;
  core::Rng accept_rng_;  // the accept times' own stream: the decision times stay as without
  double log_mu_, log_sigma_;
  double accept_log_mu_, accept_log_sigma_;
  std::string last_robot_;
  double run_budget_s_ = 0.0;  // the time left at this run's first request
  double last_time_left_s_ = 0.0;
  std::optional<size_t> last_object_;
  std::optional<core::Vec2> last_target_;
  std::map<size_t, int> failures_;
  std::map<size_t, std::vector<core::Vec2>> failed_targets_;
};

}  // namespace gf::worker::guidance
