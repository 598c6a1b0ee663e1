// SyntheticOperator: a stand-in for a trained human operator, for scripted experiments and tests.
// It sees only an Observation (what the operator terminal shows), never the planner's internals.
//
// Policy: CorridorClearing (corridor_clearing.h), the straight reach cleared one blocker at a time,
// with a time rule that reaches once half of the run's budget is gone. This class adds the
// person's timing, and how the person weighs a suggestion.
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
// decision takes. Confirming a staged action is one look and one key: the Keystroke-Level Model's
// mental act (1.35 s) and keystroke (0.2 s) (Card, Moran & Newell 1980), 1.55 s; that it applies
// here, and the full time for an edited one, are our assumptions.
#pragma once

#include <core/random.h>
#include <worker/guidance/corridor_clearing.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

class SyntheticOperator : public GuidanceSource {
 public:
  struct Options {
    double mean_decision_s = 2.8;
    double sd_decision_s = 2.0;
    double switching_cost_s = 0.0;
    CorridorClearing::Options policy;  // what it chooses
    double accept_mean_s = 1.55;       // taking a suggestion that agrees (KLM: M + K)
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
  CorridorClearing policy_;
};

}  // namespace gf::worker::guidance
