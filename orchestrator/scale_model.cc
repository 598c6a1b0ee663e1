#include <algorithm>

#include <fmt/format.h>

#include <orchestrator/scale_model.h>

namespace gf::orchestrator {

core::Result<ScaleModel> PlanScaleModel(double robot_cores, int robots, int machine_cores) {
  if (!(robot_cores > 0.0))
    return core::Status::Error(
        fmt::format("robot_cores = {:g}: a robot has more than 0 cores", robot_cores));
  if (robots < 1) return core::Status::Error("a scale model needs at least one robot");
  if (machine_cores < 1) return core::Status::Error("this machine reports no online core");
  ScaleModel m;
  m.robot_cores = robot_cores;
  m.share_cores = std::min(robot_cores, static_cast<double>(machine_cores) / robots);
  m.time_scale = robot_cores / m.share_cores;
  if (m.time_scale > 64.0) {
    return core::Status::Error(fmt::format(
        "{} robots of {:g} cores on {} cores would run {:.0f} times slower than the fleet they "
        "model (at most 64)",
        robots, robot_cores, machine_cores, m.time_scale));
  }
  return m;
}

}  // namespace gf::orchestrator
