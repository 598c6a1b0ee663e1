#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <capacity/fleet_simulation.h>
#include <capacity/validation.h>
#include <capacity/workload.h>

#include <core/random.h>

namespace gf::capacity {
namespace {

struct ConditionRuns {
  std::vector<analytics::RunRecord> runs;
  std::vector<analytics::RequestTimesRecord> requests;
};

ConditionRuns RunsOf(const std::string& condition, const std::vector<analytics::RunRecord>& runs,
                     const std::vector<analytics::RequestTimesRecord>& requests) {
  ConditionRuns out;
  std::set<std::string> jobs;
  for (const auto& r : runs) {
    if (r.condition == condition) {
      out.runs.push_back(r);
      jobs.insert(r.job_id);
    }
  }
  for (const auto& q : requests) {
    if (jobs.count(q.job_id) != 0) out.requests.push_back(q);
  }
  return out;
}

// Inside the interval, give or take the 0.05 s that the figures are printed to (a measured idle of
// exactly 0 has the interval [0, 0]).
bool Within(double value, const core::Interval& i) {
  constexpr double kPrinted = 0.05;
  return i.low - kPrinted <= value && value <= i.high + kPrinted;
}

Prediction Predict(const Workload& workload, int robots, int runs, const ValidationOptions& o,
                   const ValidationRow& measured, const std::string& label) {
  std::vector<double> idle;
  std::vector<double> paper_idle;
  const int groups = std::max(1, (runs + robots - 1) / robots);
  for (int k = 0; k < o.replications; ++k) {
    SimulationOptions s;
    s.robots = robots;
    s.operators = o.operators;
    s.cores = o.cores;
    s.groups = groups;
    s.seed = o.seed ^ core::StableHash(label + "/" + std::to_string(k));
    const SimulationResult r = Simulate(workload, s);
    idle.push_back(r.idle_per_run_s);
    paper_idle.push_back(r.paper_idle_per_run_s);
  }
  Prediction p;
  p.idle_per_run_s = core::Mean(idle);
  p.paper_idle_per_run_s = core::Mean(paper_idle);
  p.within = Within(p.idle_per_run_s, measured.measured_interval);
  p.paper_within = Within(p.paper_idle_per_run_s, measured.measured_paper_interval);
  return p;
}

}  // namespace

core::Result<Validation> Validate(const std::vector<analytics::RunRecord>& runs,
                                  const std::vector<analytics::RequestTimesRecord>& requests,
                                  const std::vector<analytics::ConditionInfoRecord>& conditions,
                                  const ValidationOptions& options) {
  if (conditions.empty()) return core::Status::Error("no condition to validate against");
  std::vector<analytics::ConditionInfoRecord> by_robots = conditions;
  std::stable_sort(by_robots.begin(), by_robots.end(),
                   [](const auto& a, const auto& b) { return a.robots < b.robots; });
  Validation v;
  v.fit_condition =
      options.fit_condition.empty() ? by_robots.front().condition : options.fit_condition;
  v.cores = options.cores;
  v.operators = options.operators;
  v.replications = options.replications;
  const ConditionRuns fit_runs = RunsOf(v.fit_condition, runs, requests);
  auto fit = WorkloadFromRecords(fit_runs.runs, fit_runs.requests, "condition " + v.fit_condition);
  if (!fit.ok()) return fit.status();

  ValidationOptions self_options = options;
  self_options.cores = 0;  // its own runs' work times already carry the cores they shared
  for (const auto& c : by_robots) {
    const ConditionRuns measured = RunsOf(c.condition, runs, requests);
    auto own = WorkloadFromRecords(measured.runs, measured.requests, "condition " + c.condition);
    if (!own.ok()) continue;
    ValidationRow row;
    row.condition = c.condition;
    row.robots = c.robots;
    row.runs = static_cast<int>(measured.runs.size());
    std::vector<double> idle;
    std::vector<double> paper_idle;
    for (const auto& r : measured.runs) {
      idle.push_back(r.idle_time_s);
      if (r.has_time_split) paper_idle.push_back(r.paper_idle_s);
    }
    row.measured_idle_s = core::Mean(idle);
    row.measured_interval = core::MeanInterval(idle);
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    const bool split = paper_idle.size() == idle.size();
    row.measured_paper_idle_s = split ? core::Mean(paper_idle) : unknown;
    row.measured_paper_interval =
        split ? core::MeanInterval(paper_idle) : core::Interval{unknown, unknown};
    row.self = Predict(*own, c.robots, row.runs, self_options, row, "self/" + c.condition);
    row.fit = Predict(*fit, c.robots, row.runs, options, row, "fit/" + c.condition);
    v.rows.push_back(row);
  }
  if (v.rows.empty()) return core::Status::Error("no condition has finished runs to compare with");
  return v;
}

}  // namespace gf::capacity
