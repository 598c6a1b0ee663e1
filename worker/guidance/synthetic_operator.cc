#include <cmath>
#include <tuple>

#include <core/format.h>
#include <worker/guidance/synthetic_operator.h>

namespace gf::worker::guidance {

namespace {

// The parameters (mu, sigma) of a log-normal with mean m and standard deviation s.
std::pair<double, double> LogNormal(double m, double s) {
  const double sigma = std::sqrt(std::log(1.0 + (s * s) / (m * m)));
  return {std::log(m) - 0.5 * sigma * sigma, sigma};
}

}  // namespace

SyntheticOperator::SyntheticOperator(uint64_t seed, Options options)
    : options_(options),
      seed_(seed),
      rng_(seed),
      accept_rng_(seed + 0x5eed),
      policy_(options.policy) {
  std::tie(log_mu_, log_sigma_) = LogNormal(options_.mean_decision_s, options_.sd_decision_s);
  std::tie(accept_log_mu_, accept_log_sigma_) =
      LogNormal(options_.accept_mean_s, options_.accept_sd_s);
}

std::vector<std::pair<std::string, std::string>> SyntheticOperator::Parameters() const {
  std::vector<std::pair<std::string, std::string>> p = {
      {"seed", std::to_string(seed_)},
      {"mean_decision_s", core::FormatNumber(options_.mean_decision_s)},
      {"sd_decision_s", core::FormatNumber(options_.sd_decision_s)},
      {"switching_cost_s", core::FormatNumber(options_.switching_cost_s)}};
  for (auto& kv : policy_.Parameters()) p.push_back(std::move(kv));
  p.insert(p.end(), {{"accept_mean_s", core::FormatNumber(options_.accept_mean_s)},
                     {"accept_sd_s", core::FormatNumber(options_.accept_sd_s)},
                     {"agree_m", core::FormatNumber(options_.agree_m)}});
  return p;
}

double SyntheticOperator::DrawDecisionTime() {
  return std::exp(log_mu_ + log_sigma_ * rng_.Normal());
}

Decision SyntheticOperator::Next(const Observation& obs) {
  double time = DrawDecisionTime();
  double switching = 0.0;
  if (!last_robot_.empty() && obs.robot_id != last_robot_) switching = options_.switching_cost_s;
  time += switching;
  last_robot_ = obs.robot_id;
  Decision d = policy_.Decide(obs, time);
  if (obs.suggestion) {
    Weigh(obs, d);
    if (d.basis == "suggestion")
      d.extra_time_s =
          std::exp(accept_log_mu_ + accept_log_sigma_ * accept_rng_.Normal()) + switching;
  }
  return d;
}

void SyntheticOperator::Weigh(const Observation& obs, Decision& d) {
  const core::HighLevelAction& s = *obs.suggestion;
  const core::HighLevelAction& own = d.action;
  if (s.is_reach() && own.is_reach()) {
    d.basis = "suggestion";
  } else if (!s.is_reach() && !own.is_reach() && s.object == own.object) {
    d.basis = (s.target - own.target).norm() <= options_.agree_m ? "suggestion" : "changed";
    if (d.basis == "suggestion") {
      d.action = s;
      policy_.Proposed(s);
    }
  } else {
    d.basis = "own";
  }
  if (d.basis == "suggestion") d.note = "took the suggestion; " + d.note;
}

}  // namespace gf::worker::guidance
