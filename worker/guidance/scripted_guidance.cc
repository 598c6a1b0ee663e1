#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <worker/guidance/scripted_guidance.h>

namespace gf::worker::guidance {

core::Result<std::unique_ptr<ScriptedGuidance>> ScriptedGuidance::Load(
    const std::filesystem::path& file, const core::Scene& scene) {
  const std::string where = file.string();
  std::ifstream in(file);
  if (!in) return core::Status::Error(where + ": cannot read the guidance script");
  std::ostringstream text;
  text << in.rdbuf();
  const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return core::Status::Error(where + ": not valid JSON");
  const nlohmann::json* list =
      doc.is_array() ? &doc : (doc.contains("actions") ? &doc["actions"] : nullptr);
  if (list == nullptr || !list->is_array()) {
    return core::Status::Error(where + ": expected {\"actions\": [...]} or a list of actions");
  }
  std::vector<Step> steps;
  for (size_t i = 0; i < list->size(); ++i) {
    const nlohmann::json& item = (*list)[i];
    const std::string at = where + ": actions[" + std::to_string(i) + "]";
    if (!item.is_object()) return core::Status::Error(at + ": expected an object");
    Step step;
    if (item.contains("decision_time_s")) {
      if (!item["decision_time_s"].is_number() || item["decision_time_s"].get<double>() < 0.0) {
        return core::Status::Error(at +
                                   ".decision_time_s: expected a non-negative number of seconds");
      }
      step.decision_time_s = item["decision_time_s"].get<double>();
    }
    if (item.value("reach", false)) {
      steps.push_back(step);
      continue;
    }
    if (!item.contains("object") || !item["object"].is_string()) {
      return core::Status::Error(
          at + ": expected \"object\": NAME and \"target\": [x, y], or \"reach\": true");
    }
    const std::string name = item["object"].get<std::string>();
    const auto index = core::FindObject(scene, name);
    if (!index)
      return core::Status::Error(at + ".object: the scene has no object \"" + name + "\"");
    const nlohmann::json& target = item.value("target", nlohmann::json());
    if (!target.is_array() || target.size() != 2 || !target[0].is_number() ||
        !target[1].is_number()) {
      return core::Status::Error(at + ".target: expected [x, y] in metres");
    }
    step.action =
        core::HighLevelAction::Push(*index, {target[0].get<double>(), target[1].get<double>()});
    steps.push_back(step);
  }
  return std::make_unique<ScriptedGuidance>(std::move(steps), where);
}

std::vector<std::pair<std::string, std::string>> ScriptedGuidance::Parameters() const {
  return {{"file", file_}, {"steps", std::to_string(steps_.size())}};
}

Decision ScriptedGuidance::Next(const Observation&) {
  if (next_ >= steps_.size()) return {core::HighLevelAction::Reach(), 0.0, "script exhausted"};
  const Step& step = steps_[next_++];
  return {step.action, step.decision_time_s, "script step " + std::to_string(next_)};
}

}  // namespace gf::worker::guidance
