#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <capacity/workload.h>

#include <core/random.h>
#include <core/statistics.h>

namespace gf::capacity {
namespace {

constexpr double kNsPerS = 1e9;

double Seconds(int64_t from_ns, int64_t to_ns) {
  return std::max(0.0, static_cast<double>(to_ns - from_ns) / kNsPerS);
}

double LogNormal(core::Rng& rng, double mean, double sd) {
  const double sigma2 = std::log(1.0 + (sd * sd) / (mean * mean));
  const double mu = std::log(mean) - sigma2 / 2.0;
  return std::exp(mu + std::sqrt(sigma2) * rng.Normal());
}

int Poisson(core::Rng& rng, double mean) {
  const double limit = std::exp(-mean);
  int k = 0;
  for (double p = rng.Uniform01(); p > limit; p *= rng.Uniform01()) ++k;
  return k;
}

double Exponential(core::Rng& rng, double mean) { return -mean * std::log1p(-rng.Uniform01()); }

}  // namespace

WorkloadSummary Summarize(const Workload& w) {
  WorkloadSummary s;
  s.runs = static_cast<int>(w.runs.size());
  if (w.runs.empty()) return s;
  double work = 0.0;
  int requests = 0;
  int successes = 0;
  for (const RunScript& r : w.runs) {
    work += std::accumulate(r.work_s.begin(), r.work_s.end(), 0.0);
    requests += static_cast<int>(r.work_s.size()) - 1;
    successes += r.success ? 1 : 0;
  }
  const double n = static_cast<double>(w.runs.size());
  s.requests_per_run = requests / n;
  s.work_per_run_s = work / n;
  s.success_rate = successes / n;
  s.interaction_s = core::Mean(w.decision_s) + core::Mean(w.pickup_s);
  s.neglect_s = requests > 0 ? work / requests : work / n;
  s.fan_out = s.interaction_s > 0.0 ? (s.neglect_s + s.interaction_s) / s.interaction_s : 0.0;
  return s;
}

core::Result<Workload> WorkloadFromRecords(
    const std::vector<analytics::RunRecord>& runs,
    const std::vector<analytics::RequestTimesRecord>& requests, std::string source) {
  std::map<std::string, std::vector<const analytics::RequestTimesRecord*>> by_job;
  for (const auto& q : requests) by_job[q.job_id].push_back(&q);

  Workload w;
  w.source = std::move(source);
  for (const auto& run : runs) {
    if (run.assigned_ns <= 0 || run.finished_ns <= run.assigned_ns) continue;
    RunScript script;
    script.success = run.success;
    int64_t resumed_ns = run.assigned_ns;
    std::vector<const analytics::RequestTimesRecord*> asked = by_job[run.job_id];
    std::sort(asked.begin(), asked.end(),
              [](const auto* a, const auto* b) { return a->created_ns < b->created_ns; });
    for (const auto* q : asked) {
      // Only the run's latest attempt, which the record describes.
      if (q->created_ns < run.assigned_ns || q->created_ns > run.finished_ns) continue;
      if (q->answered_ns == 0 || q->claimed_ns == 0) {
        ++w.unanswered_requests;
        continue;
      }
      script.work_s.push_back(Seconds(resumed_ns, q->created_ns));
      resumed_ns = std::max(q->created_ns, q->ended_ns != 0 ? q->ended_ns : q->answered_ns);
    }
    script.work_s.push_back(Seconds(resumed_ns, run.finished_ns));
    w.runs.push_back(std::move(script));
  }
  if (w.runs.empty()) {
    return core::Status::Error(w.source + ": no finished run to draw a workload from");
  }

  // Operator times, per operator in the order they claimed.
  std::map<std::string, std::vector<const analytics::RequestTimesRecord*>> by_operator;
  for (const auto& q : requests) {
    if (q.answered_ns != 0 && q.claimed_ns != 0 && !q.operator_id.empty()) {
      by_operator[q.operator_id].push_back(&q);
    }
  }
  for (auto& [op, answered] : by_operator) {
    std::sort(answered.begin(), answered.end(),
              [](const auto* a, const auto* b) { return a->claimed_ns < b->claimed_ns; });
    int64_t free_ns = 0;
    for (const auto* q : answered) {
      w.decision_s.push_back(Seconds(q->claimed_ns, q->answered_ns));
      w.pickup_s.push_back(Seconds(std::max(q->created_ns, free_ns), q->claimed_ns));
      free_ns = q->answered_ns;
    }
  }
  if (w.decision_s.empty()) {
    return core::Status::Error(w.source + ": no answered request to draw operator times from");
  }
  return w;
}

Workload StatedWorkload(uint64_t seed, int runs) {
  constexpr double kActions = 4.9;
  constexpr double kPlanningS = 122.8;
  constexpr double kSuccess = 0.7;
  core::Rng rng(seed);
  Workload w;
  w.source =
      "stated model (the paper's individual runs: 4.9 actions, 122.8 s planning, 2.8 s a "
      "decision, 70% success)";
  for (int i = 0; i < runs; ++i) {
    RunScript script;
    const int asks = 1 + Poisson(rng, kActions - 1.0);
    for (int k = 0; k <= asks; ++k)
      script.work_s.push_back(Exponential(rng, kPlanningS / (kActions + 1.0)));
    script.success = rng.Uniform01() < kSuccess;
    w.runs.push_back(std::move(script));
    for (int k = 0; k < asks; ++k) {
      w.decision_s.push_back(LogNormal(rng, 2.8, 2.0));
      w.pickup_s.push_back(0.5);
    }
  }
  return w;
}

}  // namespace gf::capacity
