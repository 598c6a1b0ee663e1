// ScaleModel: a fleet whose robots each have `robot_cores` of their own, run on a machine with
// fewer cores than that in all (docs/benchmarks.md, "A core per robot"). Each local worker is held
// to its share of the machine (CpuCaps), and time itself is slowed by the same factor in every
// process of the run (core::SetWallTimeScale; the record on a core::ScaledClock): planning takes
// the model time it would on the robot's own cores, and the operator's decisions, the robots'
// waits, their paced execution and every recorded interval keep their proportions. The wall-clock
// figures of such a run (successes per operator-hour among them) are those of the modelled fleet.
#pragma once

#include <core/status.h>

namespace gf::orchestrator {

struct ScaleModel {
  double robot_cores = 0.0;  // each modelled robot's computer; 0: no model (robots share freely)
  double share_cores = 0.0;  // what each local worker is held to here
  double time_scale = 1.0;   // how many times slower than real time the run's clocks go
  bool on() const { return robot_cores > 0.0; }
};

// The model for `robots` robots of `robot_cores` each on a machine of `machine_cores`: each worker
// is held to min(robot_cores, machine_cores / robots), and time runs robot_cores / share slower.
// Refused for robot_cores <= 0, robots < 1, machine_cores < 1, or a time scale over 64 (a run
// would take more than 64 times as long as the modelled fleet's).
core::Result<ScaleModel> PlanScaleModel(double robot_cores, int robots, int machine_cores);

}  // namespace gf::orchestrator
