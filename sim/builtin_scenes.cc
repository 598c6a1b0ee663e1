#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sim/builtin_scenes.h>
#include <sim/scene_json.h>

namespace gf::sim {

std::vector<std::string> BuiltinSceneSpecs(std::string_view set) {
  std::vector<std::string> specs;
  for (const BuiltinScene& scene : BuiltinScenes()) {
    if (scene.set == set) specs.push_back(std::string(kBuiltinPrefix) + std::string(scene.name));
  }
  return specs;
}

std::vector<std::string> BuiltinSceneSets() {
  std::vector<std::string> sets;
  for (const BuiltinScene& scene : BuiltinScenes()) {
    if (std::find(sets.begin(), sets.end(), scene.set) == sets.end()) sets.emplace_back(scene.set);
  }
  return sets;
}

core::Result<core::Scene> LoadSceneSpec(const std::string& spec) {
  if (!spec.starts_with(kBuiltinPrefix)) return LoadScene(spec);
  const std::string_view name = std::string_view(spec).substr(kBuiltinPrefix.size());
  std::vector<std::string_view> known;
  for (const BuiltinScene& scene : BuiltinScenes()) {
    if (scene.name == name) {
      SceneParse parse = ParseSceneJson(scene.json);
      if (!parse.scene) return core::Status::Error(FormatProblems(parse.problems, spec));
      return std::move(*parse.scene);
    }
    known.push_back(scene.name);
  }
  return core::Status::Error(fmt::format("{}: no such built-in scene; built-in scenes are {}", spec,
                                         fmt::join(known, ", ")));
}

}  // namespace gf::sim
