// FleetSimulation: a discrete-event simulation of N robots and M operators on a virtual clock,
// driving the real operator queue (operator_queue::OperatorQueue) and its policies
// (docs/capacity.md). Pure and deterministic: the same workload, options and seed give the same
// result, on one thread, with no I/O.
//
// Robots follow run scripts drawn (with replacement) from the workload: work, ask, wait for the
// answer, work, ... end. Operators serve the queue: a free operator, when a request is waiting,
// picks up after a drawn pickup time, takes the queue's head under the policy at that instant,
// decides for a drawn decision time and answers; the robot resumes at the answer. Operators never
// defer, and claims never lapse (a person answers what they take).
//
// Robots' work either runs on each robot's own computer (`cores` 0, real robots) or shares `cores`
// processors (simulated robots on one machine: k robots working at once each progress at
// min(1, cores / k) - processor sharing).
//
// Two shapes of fleet:
//   open      a fleet in service: each robot starts its first run at a random instant within one
//             mean run length L and its next run as soon as one ends. After a warm-up of
//             `warmup_runs` x L, the runs that start within a window of max(3, measured_runs / N)
//             x L are measured, to their end; a robot whose run ends after the window starts no
//             other (so an overloaded queue stops growing), which lightens the load on the last
//             measured runs. Utilisation and successes per hour are over the window.
//   lockstep  `groups` rounds; in each, all N robots start a run together and the next round starts
//             when all have ended: the experiment runner's groups (experiments.md).
#pragma once

#include <cstdint>

#include <capacity/workload.h>

#include <operator_queue/policy.h>

namespace gf::capacity {

struct SimulationOptions {
  int robots = 4;
  int operators = 1;
  operator_queue::Policy policy = operator_queue::Policy::kFifo;
  int cores = 0;             // 0: every robot computes on its own
  double warmup_runs = 2.0;  // open fleets: run lengths before measuring
  int measured_runs = 600;   // open fleets: about this many runs are measured
  int groups = 0;            // > 0: lockstep rounds instead of an open fleet
  uint64_t seed = 1;
};

struct SimulationResult {
  int runs = 0;
  int successes = 0;
  int requests = 0;
  double idle_per_run_s = 0.0;        // waiting for an answer (request to answer), per run
  double paper_idle_per_run_s = 0.0;  // the same minus the operator's decision on it (the paper's)
  double wait_p50_s = 0.0;            // request to answer
  double wait_p90_s = 0.0;
  double wait_max_s = 0.0;   // the longest any measured request waited
  double utilisation = 0.0;  // operators' claim-to-answer time / (elapsed x operators)
  double elapsed_s = 0.0;    // the window (open), or first run started to last ended (lockstep)
  double successes_per_hour = 0.0;
  int longest_queue = 0;  // requests waiting unclaimed at once
};

// Refuses nothing: `workload` must have runs and operator times (WorkloadFromRecords and
// StatedWorkload guarantee it); robots and operators at least 1.
SimulationResult Simulate(const Workload& workload, const SimulationOptions& options);

}  // namespace gf::capacity
