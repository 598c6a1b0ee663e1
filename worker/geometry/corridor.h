// The straight reach and what stands in its way: geometry shared by the heuristic, the synthetic
// operator and NAMO. The corridor is the robot's footprint (palm, fingers and forearm) swept from
// its current end-effector pose to one that holds the goal object, in 1 cm steps; the hand turns
// gradually to face the goal (within its yaw limit).
#pragma once

#include <optional>
#include <vector>

#include <core/scene.h>

namespace gf::worker::geometry {

struct Corridor {
  core::Pose2 from;
  core::Pose2 to;
  std::vector<std::vector<core::OrientedBox>> sweep;  // the robot's parts at each step
  double length_m = 0.0;
};

// What sweeps the corridor: the whole robot, or only the hand (palm and fingers), leaving out the
// forearm, which pushes what it meets aside as it follows the hand in.
enum class SweptParts { kWholeRobot, kHand };

Corridor StraightReach(const core::Scene& scene, const core::Pose2& robot, const core::Vec2& goal,
                       SweptParts parts = SweptParts::kWholeRobot);

// The smallest gap between `shape` and the corridor (negative: they overlap).
double GapToCorridor(const Corridor& corridor, const core::Shape2& shape);

struct Blocker {
  size_t object;
  double along_m;  // how far along the corridor the sweep first meets it
};

// Objects other than the goal that the sweep meets (closer than `margin_m`), first met first.
std::vector<Blocker> Blockers(const core::Scene& scene, const std::vector<core::Pose2>& poses,
                              const Corridor& corridor, double margin_m);

// Whether `object` may be placed at `target` (keeping its yaw): wholly on the shelf at least
// `margin_m` from the walls, at least `margin_m` from every other object, and at least
// `corridor_margin_m` from each of `keep_clear` (swept volumes that must stay free).
bool FreePlacement(const core::Scene& scene, const std::vector<core::Pose2>& poses, size_t object,
                   const core::Vec2& target, double margin_m,
                   const std::vector<const Corridor*>& keep_clear, double corridor_margin_m);

}  // namespace gf::worker::geometry
