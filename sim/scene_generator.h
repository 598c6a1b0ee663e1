// GenerateScene: the paper's randomizer. The goal object goes at the back of the shelf (its centre
// 3-13 cm from the back wall), then the other objects are placed one at a time at uniformly drawn
// collision-free poses in the back part of the shelf (the deepest `depth_m`), leaving the front to
// the robot. Uniform rejection sampling packs them like the paper's scenes (nearest pair 6-9 cm
// centre to centre for 3 cm cylinders). Positions are rounded to 0.01 mm and yaws to 1e-5 rad
// before they are checked, so the written file is exactly what was checked. The same options
// always give the same scene, on every platform (core::Rng).
#pragma once

#include <cstdint>

#include <core/scene.h>
#include <core/status.h>

namespace gf::sim {

// The paper's shelf and robot start (reference-numbers.md).
core::Shelf PaperShelf();
core::Pose2 PaperRobotStart();

struct GeneratorOptions {
  uint64_t seed = 1;
  int objects = 10;  // including the goal
  int boxes = 0;     // how many of the non-goal objects are boxes
  double depth_m = 0.35;
  double goal_min_from_back_m = 0.03;
  double goal_max_from_back_m = 0.13;
  double cylinder_radius_m = 0.03;
  double box_min_side_m = 0.04;
  double box_max_side_m = 0.08;
  double height_m = 0.10;
  double mass_kg = 10.0;
  double min_gap_m = 0.001;  // between objects, and between an object and a wall
  core::Shelf shelf = PaperShelf();
  core::Pose2 robot = PaperRobotStart();
};

// A valid scene (CheckScene passes), or an error saying why the objects would not fit.
core::Result<core::Scene> GenerateScene(const GeneratorOptions& options);

}  // namespace gf::sim
