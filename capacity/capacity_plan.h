// CapacityPlan: how many operators a fleet needs (docs/capacity.md). Simulates (fleet_simulation.h)
// every fleet size N of a grid against every operator count M and policy, as an open fleet in
// service, and finds per N and policy the fewest operators that keep each robot's idle time per
// run at or under a target. The target is on the paper's planner idle time (waiting while no
// operator works on the robot's request, Table II: 0 for a robot guided alone), since the
// operator's own decision on a request is a wait no number of operators removes. Deterministic:
// each simulation's seed is derived from the plan's seed and its (N, M, policy), so a figure does
// not depend on the rest of the grid.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <capacity/fleet_simulation.h>
#include <capacity/workload.h>

#include <operator_queue/policy.h>

namespace gf::capacity {

struct PlanOptions {
  std::vector<int> robots = {1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1000};
  std::vector<int> operators = {1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 25, 30, 40, 50};
  std::vector<operator_queue::Policy> policies = {
      operator_queue::Policy::kFifo, operator_queue::Policy::kLeastSlack,
      operator_queue::Policy::kShortestService, operator_queue::Policy::kRobotRoundRobin};
  double idle_target_s = 14.8;  // the paper's idle per run; 14.8 s: its parallel guidance
  int max_operators = 50;       // the search for "operators needed" stops here
  int cores = 0;
  uint64_t seed = 1;
  // Grid cells whose offered load N / (M x fan-out) is above this are reported as overloaded, not
  // simulated (their queues only grow).
  double max_load = 2.0;
};

struct PlanCell {
  int robots = 0;
  int operators = 0;
  operator_queue::Policy policy = operator_queue::Policy::kFifo;
  double offered_load = 0.0;  // N / (M x fan-out): the operators' share of time asked for
  bool simulated = false;
  SimulationResult result{};
};

struct OperatorsNeeded {
  int robots = 0;
  operator_queue::Policy policy = operator_queue::Policy::kFifo;
  int operators = 0;        // 0: more than max_operators
  bool overloaded = false;  // even max_operators would be overloaded: not simulated
  SimulationResult at{};    // the simulation at that many operators (else at max_operators)
};

struct CapacityPlan {
  std::string source;
  WorkloadSummary workload;
  PlanOptions options;
  std::vector<PlanCell> cells;          // by robots, operators, policy; only M <= N
  std::vector<OperatorsNeeded> needed;  // by robots, policy
  int simulations = 0;
};

// The open fleet the plan simulates for (N, M, policy), measured over about 600 runs.
SimulationOptions PlanSimulation(const PlanOptions& options, int robots, int operators,
                                 operator_queue::Policy policy);

// `progress` hears one line per fleet size.
CapacityPlan PlanCapacity(const Workload& workload, const PlanOptions& options,
                          const std::function<void(const std::string&)>& progress = {});

}  // namespace gf::capacity
