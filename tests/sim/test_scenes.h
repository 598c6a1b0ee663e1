// Scenes for the sim tests: the paper's (from the source tree) and small constructed ones.
#pragma once

#include <string>

#include <core/scene.h>

namespace gf::sim::testing {

std::string ReadFile(const std::string& path);
std::string PaperScenePath(int number);  // 1..10
core::Scene PaperScene(int number);

// The paper's shelf and robot start with the given objects (cylinders r 0.03, 10 kg; the first is
// the goal): a scene the tests can reason about by hand.
core::Scene ShelfWith(const std::vector<core::Pose2>& cylinders);

}  // namespace gf::sim::testing
