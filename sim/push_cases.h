// PushCase: a short scripted push on a scene - a collision-free robot start behind one of the
// front objects and one or two constant controls (1-2 s in all) that drive into it. A fixed,
// seeded set of them is how the physics settings are compared (fidelity test, bench/physics,
// `guidefleet sim fidelity`).
#pragma once

#include <cstdint>
#include <vector>

#include <core/scene.h>
#include <sim/world.h>

namespace gf::sim {

struct PushCase {
  core::Pose2 robot_start;
  size_t target_object = 0;  // the object the robot drives at
  std::vector<ControlSegment> segments;
};

// Up to `count` pushes on `scene`, drawn from `seed`: one per object per round, front objects
// first, round after round while a round finds a free start.
// Every robot start is collision-free (checked with the scene's own geometry).
std::vector<PushCase> MakePushCases(const core::Scene& scene, size_t count, uint64_t seed);

// A push an operator would script by hand, from the scene's own robot start: turn to face into
// the shelf, slide sideways until the hand is in line with the object, then drive in until the
// palm has pushed the object `distance_m` further. All at the paper's 0.1 m/s and 0.1 rad/s.
PushCase MakeStraightPush(const core::Scene& scene, size_t object, double distance_m);

struct PushOutcome {
  std::vector<core::Pose2> final_poses;  // every object, at the end
  std::vector<core::Vec2> robot_path;    // the end-effector every 0.1 s (and at the end)
  core::Pose2 robot_end;
  Validity validity;  // the first violation met, if any
  int steps = 0;
};

// Runs a push from the scene's start state with the robot teleported to the case's start.
PushOutcome RunPush(World& world, const PushCase& push);

// The largest planar distance between corresponding object positions.
double MaxPositionError(const std::vector<core::Pose2>& a, const std::vector<core::Pose2>& b);

}  // namespace gf::sim
