// Small scenes for the worker tests, on the paper's shelf and robot start.
#pragma once

#include <vector>

#include <core/scene.h>

namespace gf::worker::testing {

// Cylinders of radius 0.03 m and 10 kg at `poses`; the first is the goal.
core::Scene Cylinders(const std::vector<core::Vec2>& positions);

// The easy three-object scene: the goal at the back (1.70, 0.0), three others in front of it.
core::Scene EasyScene();

// The paper's scene S`n` from the source tree.
core::Scene PaperScene(int n);

}  // namespace gf::worker::testing
