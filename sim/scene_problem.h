// SceneProblem: one thing wrong with a scene, located by a JSONPath-like path into the scene file
// ("$.objects[3].radius"; "$" for the whole document).
#pragma once

#include <string>
#include <vector>

namespace gf::sim {

struct SceneProblem {
  std::string path;
  std::string message;  // what is wrong and what was expected
};

using SceneProblems = std::vector<SceneProblem>;

// "path: message" lines, one per problem, each prefixed by `prefix` when it is not empty.
std::string FormatProblems(const SceneProblems& problems, const std::string& prefix);

}  // namespace gf::sim
