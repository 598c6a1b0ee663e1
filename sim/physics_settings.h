// PhysicsSettings: how the MuJoCo world is stepped. Two presets (core::PhysicsKind names them):
//   Fast()    - the project's default for planning: a 6.25 ms timestep and sphere proxies for
//               object-object and object-wall contacts (docs/physics.md measures it);
//   Authors() - the authors' prototype: timestep 0.001 s, MuJoCo's general convex collider for
//               every cylinder contact. The fidelity test holds Fast() to Authors().
// Objects are always free-jointed: they rest on the surface under gravity and can tilt and fall.
#pragma once

#include <string>

#include <core/job_kinds.h>

namespace gf::sim {

enum class Solver { kNewton, kCG, kPGS };

struct PhysicsSettings {
  double timestep_s = 0.001;
  // Cylinders meet walls and other objects through a sphere of the same radius in the robot's
  // plane (exact for upright cylinders, analytic and cheap) instead of MuJoCo's general convex
  // collider. Contacts with the robot and the surface always use the true cylinder.
  bool sphere_proxies = false;
  Solver solver = Solver::kNewton;
  int solver_iterations = 100;
  double solver_tolerance = 1e-8;

  static PhysicsSettings Fast();
  static PhysicsSettings Authors();
  static PhysicsSettings Of(core::PhysicsKind kind);

  // One line, e.g. "dt 0.00625 s, sphere proxies, Newton x20 tol 1e-08".
  std::string Describe() const;
};

}  // namespace gf::sim
