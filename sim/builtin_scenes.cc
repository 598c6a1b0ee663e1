#include <sim/builtin_scenes.h>
#include <sim/scene_json.h>

namespace gf::sim {

core::Result<core::Scene> LoadSceneSpec(const std::string& spec) {
  if (!spec.starts_with(kBuiltinPrefix)) return LoadScene(spec);
  const std::string_view name = std::string_view(spec).substr(kBuiltinPrefix.size());
  std::string known;
  for (const BuiltinScene& scene : BuiltinScenes()) {
    if (scene.name == name) {
      SceneParse parse = ParseSceneJson(scene.json);
      if (!parse.scene) return core::Status::Error(FormatProblems(parse.problems, spec));
      return std::move(*parse.scene);
    }
    known += std::string(known.empty() ? "" : ", ") + std::string(scene.name);
  }
  return core::Status::Error(spec + ": no such built-in scene; built-in scenes are " + known);
}

}  // namespace gf::sim
