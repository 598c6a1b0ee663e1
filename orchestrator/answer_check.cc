#include <nlohmann/json.hpp>

#include <orchestrator/answer_check.h>

namespace gf::orchestrator {

core::Status CheckAnswer(const core::Scene& scene, const OperatorAnswer& a) {
  if (a.reach) return core::Status::Ok();
  const auto object = core::FindObject(scene, a.object);
  if (!object) return core::Status::Error("the scene has no object '" + a.object + "'");
  if (scene.objects[*object].goal) {
    return core::Status::Error("'" + a.object + "' is the goal: answer \"reach\" to go for it");
  }
  if (!core::Contains(core::Interior(scene.shelf), core::Vec2(a.x, a.y))) {
    return core::Status::Error("the target is off the shelf");
  }
  return core::Status::Ok();
}

core::Status CheckBasis(const OperatorAnswer& a) {
  if (a.basis.empty() || a.basis == "suggestion" || a.basis == "changed" || a.basis == "own")
    return core::Status::Ok();
  return core::Status::Error("basis \"" + a.basis + "\" is not one of suggestion, changed, own");
}

std::string AnswerJson(const OperatorAnswer& a) {
  nlohmann::json json =
      a.reach ? nlohmann::json{{"reach", true}}
              : nlohmann::json{{"reach", false}, {"object", a.object}, {"x", a.x}, {"y", a.y}};
  if (!a.basis.empty()) json["basis"] = a.basis;
  return json.dump();
}

}  // namespace gf::orchestrator
