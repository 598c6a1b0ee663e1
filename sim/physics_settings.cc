#include <fmt/format.h>

#include <sim/physics_settings.h>

namespace gf::sim {

PhysicsSettings PhysicsSettings::Fast() {
  PhysicsSettings s;
  // 1/160 s: every duration the planner uses (0.05, 0.1, 0.25, 0.5, 1, 1.5 s) is a whole number
  // of steps, and it stays well under half the contacts' 0.02 s time constant.
  s.timestep_s = 0.00625;
  s.sphere_proxies = true;
  s.solver_iterations = 20;
  return s;
}

PhysicsSettings PhysicsSettings::Authors() { return PhysicsSettings{}; }

PhysicsSettings PhysicsSettings::Of(core::PhysicsKind kind) {
  return kind == core::PhysicsKind::kAuthors ? Authors() : Fast();
}

std::string PhysicsSettings::Describe() const {
  const char* solver_name = solver == Solver::kNewton ? "Newton"
                            : solver == Solver::kCG   ? "CG"
                                                      : "PGS";
  return fmt::format("dt {:g} s, {}, {} x{} tol {:g}", timestep_s,
                     sphere_proxies ? "sphere proxies" : "exact cylinder contacts", solver_name,
                     solver_iterations, solver_tolerance);
}

}  // namespace gf::sim
