#include <algorithm>
#include <cmath>

#include <capacity/capacity_plan.h>

#include <core/random.h>

namespace gf::capacity {
namespace {

double OfferedLoad(const WorkloadSummary& w, int robots, int operators) {
  if (w.fan_out <= 0.0) return 0.0;
  return static_cast<double>(robots) / (static_cast<double>(operators) * w.fan_out);
}

}  // namespace

SimulationOptions PlanSimulation(const PlanOptions& options, int robots, int operators,
                                 operator_queue::Policy policy) {
  SimulationOptions s;
  s.robots = robots;
  s.operators = operators;
  s.policy = policy;
  s.cores = options.cores;
  s.seed =
      options.seed ^ core::StableHash(std::to_string(robots) + "/" + std::to_string(operators) +
                                      "/" + std::string(operator_queue::PolicyName(policy)));
  return s;
}

CapacityPlan PlanCapacity(const Workload& workload, const PlanOptions& options,
                          const std::function<void(const std::string&)>& progress) {
  CapacityPlan plan;
  plan.source = workload.source;
  plan.workload = Summarize(workload);
  plan.options = options;
  auto simulate = [&](int n, int m, operator_queue::Policy p) {
    ++plan.simulations;
    return Simulate(workload, PlanSimulation(options, n, m, p));
  };
  for (const int n : options.robots) {
    for (const int m : options.operators) {
      if (m > n) continue;
      for (const auto p : options.policies) {
        PlanCell cell{.robots = n,
                      .operators = m,
                      .policy = p,
                      .offered_load = OfferedLoad(plan.workload, n, m)};
        if (cell.offered_load <= options.max_load) {
          cell.simulated = true;
          cell.result = simulate(n, m, p);
        }
        plan.cells.push_back(cell);
      }
    }
    // Operators needed: the paper's idle falls as operators are added; bisect between a count
    // that misses the target and one that meets it. An overloaded count is taken to miss it
    // without being simulated (its queue only grows).
    for (const auto p : options.policies) {
      OperatorsNeeded need{.robots = n, .policy = p};
      const int top = std::min(options.max_operators, n);
      int misses = 0;  // no operator always misses
      while (misses + 1 <= top && OfferedLoad(plan.workload, n, misses + 1) > options.max_load) {
        ++misses;
      }
      if (misses == top) {
        need.overloaded = true;
        plan.needed.push_back(need);
        continue;
      }
      const SimulationResult at_top = simulate(n, top, p);
      if (at_top.paper_idle_per_run_s <= options.idle_target_s) {
        int meets = top;
        SimulationResult meets_at = at_top;
        while (meets - misses > 1) {
          const int mid = misses + (meets - misses) / 2;
          const SimulationResult r = simulate(n, mid, p);
          if (r.paper_idle_per_run_s <= options.idle_target_s) {
            meets = mid;
            meets_at = r;
          } else {
            misses = mid;
          }
        }
        need.operators = meets;
        need.at = meets_at;
      } else {
        need.at = at_top;
      }
      plan.needed.push_back(need);
    }
    if (progress) {
      progress("N = " + std::to_string(n) + ": " + std::to_string(plan.simulations) +
               " simulations so far");
    }
  }
  return plan;
}

}  // namespace gf::capacity
