#include <algorithm>
#include <cmath>

#include <capacity/capacity_text.h>
#include <fmt/format.h>

namespace gf::capacity {
namespace {

using Rows = std::vector<std::vector<std::string>>;

// Columns padded to their widest cell, two spaces apart, indented by two.
std::string Aligned(const Rows& rows) {
  std::vector<size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()));
    for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line = " ";
    for (size_t i = 0; i < row.size(); ++i)
      line += " " + row[i] + std::string(width[i] - row[i].size() + 1, ' ');
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

std::string Percent(double share) { return fmt::format("{:.0f}%", 100.0 * share); }

std::string Needed(const OperatorsNeeded& n, int max_operators) {
  if (n.overloaded) return fmt::format("> {} (overloaded)", max_operators);
  if (n.operators == 0) {
    return fmt::format("> {} ({:.0f} s)", max_operators, n.at.paper_idle_per_run_s);
  }
  return fmt::format("{} ({:.1f} s, {} busy)", n.operators, n.at.paper_idle_per_run_s,
                     Percent(n.at.utilisation));
}

std::string Interval(const core::Interval& i) {
  if (std::isnan(i.low)) return "[?]";
  return fmt::format("[{:.1f}, {:.1f}]", i.low, i.high);
}

}  // namespace

std::string PlanText(const CapacityPlan& plan) {
  const WorkloadSummary& w = plan.workload;
  const PlanOptions& o = plan.options;
  std::string out = fmt::format("Capacity plan from {}\n", plan.source);
  out += fmt::format(
      "  workload: {} runs; {:.1f} requests and {:.1f} s of robot work a run; success {}\n", w.runs,
      w.requests_per_run, w.work_per_run_s, Percent(w.success_rate));
  out += fmt::format(
      "  Olsen & Wood: neglect {:.1f} s, interaction {:.1f} s a request: fan-out {:.1f} robots per "
      "operator\n",
      w.neglect_s, w.interaction_s, w.fan_out);
  out += fmt::format("  robots' work: {}; seed {}; {} simulations\n",
                     o.cores > 0 ? fmt::format("sharing {} cores", o.cores)
                                 : std::string("each robot on its own computer"),
                     o.seed, plan.simulations);

  out += fmt::format(
      "\nOperators needed for the paper's idle time to be at most {:.1f} s per run "
      "(its idle, how busy the operators are at that count)\n",
      o.idle_target_s);
  Rows needed{{"robots"}};
  for (const auto p : o.policies) needed[0].emplace_back(operator_queue::PolicyName(p));
  for (const int n : o.robots) {
    std::vector<std::string> row{std::to_string(n)};
    for (const auto p : o.policies) {
      const auto it = std::find_if(plan.needed.begin(), plan.needed.end(),
                                   [&](const auto& x) { return x.robots == n && x.policy == p; });
      row.push_back(it == plan.needed.end() ? "" : Needed(*it, o.max_operators));
    }
    needed.push_back(row);
  }
  out += Aligned(needed);

  for (const auto p : o.policies) {
    out += fmt::format("\nPer fleet (policy {}; idle and paper idle per run, waits per request)\n",
                       operator_queue::PolicyName(p));
    Rows grid{{"robots", "operators", "load", "idle s", "paper idle s", "wait p50 s", "wait p90 s",
               "wait max s", "utilisation", "successes/h", "runs"}};
    for (const auto& c : plan.cells) {
      if (c.policy != p) continue;
      if (!c.simulated) {
        grid.push_back({std::to_string(c.robots), std::to_string(c.operators),
                        fmt::format("{:.2f}", c.offered_load), "overloaded"});
        continue;
      }
      const SimulationResult& r = c.result;
      grid.push_back({std::to_string(c.robots), std::to_string(c.operators),
                      fmt::format("{:.2f}", c.offered_load),
                      fmt::format("{:.1f}", r.idle_per_run_s),
                      fmt::format("{:.1f}", r.paper_idle_per_run_s),
                      fmt::format("{:.1f}", r.wait_p50_s), fmt::format("{:.1f}", r.wait_p90_s),
                      fmt::format("{:.1f}", r.wait_max_s), Percent(r.utilisation),
                      fmt::format("{:.1f}", r.successes_per_hour), std::to_string(r.runs)});
    }
    out += Aligned(grid);
  }
  return out;
}

std::string PlanCsv(const CapacityPlan& plan) {
  std::string out =
      "robots,operators,policy,offered_load,simulated,runs,requests,idle_per_run_s,"
      "paper_idle_per_run_s,wait_p50_s,wait_p90_s,wait_max_s,utilisation,successes_per_hour,"
      "longest_queue\n";
  for (const auto& c : plan.cells) {
    const SimulationResult& r = c.result;
    out += fmt::format(
        "{},{},{},{:.4f},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.4f},{:.3f},{}\n", c.robots,
        c.operators, operator_queue::PolicyName(c.policy), c.offered_load, c.simulated ? 1 : 0,
        r.runs, r.requests, r.idle_per_run_s, r.paper_idle_per_run_s, r.wait_p50_s, r.wait_p90_s,
        r.wait_max_s, r.utilisation, r.successes_per_hour, r.longest_queue);
  }
  return out;
}

std::string ValidationText(const Validation& v) {
  std::string out = fmt::format(
      "Validation: predicted idle time per run against the measured runs ({} operator{}, {} "
      "replications of each condition's groups)\n",
      v.operators, v.operators == 1 ? "" : "s", v.replications);
  out += fmt::format(
      "  self: drawn from the condition's own runs; fit: drawn from condition {}, the robots' work "
      "{}\n",
      v.fit_condition,
      v.cores > 0 ? fmt::format("sharing {} cores", v.cores) : std::string("on their own cores"));
  Rows rows{{"condition", "robots", "runs", "idle s: measured [95%]", "self", "fit",
             "paper idle s: measured [95%]", "self", "fit"}};
  int within_self = 0;
  int within_fit = 0;
  auto predicted = [](double value, bool within) {
    return fmt::format("{:.1f} {}", value, within ? "in" : "OUT");
  };
  for (const auto& r : v.rows) {
    within_self += r.self.within ? 1 : 0;
    within_fit += r.fit.within ? 1 : 0;
    rows.push_back({r.condition, std::to_string(r.robots), std::to_string(r.runs),
                    fmt::format("{:.1f} {}", r.measured_idle_s, Interval(r.measured_interval)),
                    predicted(r.self.idle_per_run_s, r.self.within),
                    predicted(r.fit.idle_per_run_s, r.fit.within),
                    std::isnan(r.measured_paper_idle_s)
                        ? std::string("?")
                        : fmt::format("{:.1f} {}", r.measured_paper_idle_s,
                                      Interval(r.measured_paper_interval)),
                    predicted(r.self.paper_idle_per_run_s, r.self.paper_within),
                    predicted(r.fit.paper_idle_per_run_s, r.fit.paper_within)});
  }
  out += Aligned(rows);
  out += fmt::format(
      "  idle per run within the measured 95% interval (\"in\"): self {} of {}, fit {} of {}\n",
      within_self, v.rows.size(), within_fit, v.rows.size());
  return out;
}

}  // namespace gf::capacity
