// CheckScene: the semantic rules a parsed scene must satisfy (docs/scene-format.md): sane shelf
// dimensions, exactly one goal, unique names, objects inside the shelf interior and apart from
// each other and from the walls, and a robot start that touches nothing and faces into the shelf.
// Structural problems (missing or mistyped fields) are the parser's job (scene_json.h).
#pragma once

#include <core/scene.h>
#include <sim/scene_problem.h>

namespace gf::sim {

// Overlaps shallower than this (metres) are treated as touching, not as a problem.
inline constexpr double kOverlapTolerance = 1e-6;

// Every semantic problem of `scene`; empty when it is valid. Objects are named by their place in
// the file ("$.objects[3]"), shelf and robot fields by theirs.
SceneProblems CheckScene(const core::Scene& scene);

}  // namespace gf::sim
