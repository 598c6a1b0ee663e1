#include <nlohmann/json.hpp>

#include <sim/scene_json.h>
#include <worker/guidance/observation_json.h>

namespace gf::worker::guidance {
namespace {

using nlohmann::json;

json Pose(const core::Pose2& p) { return {{"x", p.x}, {"y", p.y}, {"yaw", p.yaw}}; }
core::Pose2 Pose(const json& j) {
  return {j.at("x").get<double>(), j.at("y").get<double>(), j.at("yaw").get<double>()};
}

std::optional<core::ActionOutcome> ParseOutcome(const std::string& name) {
  for (core::ActionOutcome o :
       {core::ActionOutcome::kSucceeded, core::ActionOutcome::kRejected,
        core::ActionOutcome::kNoApproach, core::ActionOutcome::kApproachFailed,
        core::ActionOutcome::kPushFailed, core::ActionOutcome::kExecutionMissed,
        core::ActionOutcome::kExecutionInvalid}) {
    if (core::ActionOutcomeName(o) == name) return o;
  }
  return std::nullopt;
}

}  // namespace

std::string ObservationToJson(const Observation& obs) {
  json objects = json::array();
  for (size_t i = 0; i < obs.objects.size(); ++i) {
    json o = Pose(obs.objects[i]);
    o["name"] = obs.scene->objects[i].name;
    objects.push_back(o);
  }
  json doc;
  doc["robot_id"] = obs.robot_id;
  doc["scene"] = json::parse(sim::WriteSceneJson(*obs.scene));
  doc["robot"] = Pose(obs.robot);
  doc["objects"] = objects;
  doc["actions_so_far"] = obs.actions_so_far;
  doc["last_outcome"] =
      obs.last_outcome ? json(std::string(core::ActionOutcomeName(*obs.last_outcome))) : json();
  if (obs.last_action && !obs.last_action->is_reach() &&
      obs.last_action->object < obs.scene->objects.size()) {
    doc["last_action"] = {{"object", obs.scene->objects[obs.last_action->object].name},
                          {"x", obs.last_action->target.x()},
                          {"y", obs.last_action->target.y()}};
  }
  doc["time_left_s"] = obs.time_left_s;
  if (!obs.expected_after.empty()) doc["expected_after"] = obs.expected_after;
  if (!obs.replaces.empty()) doc["replaces"] = obs.replaces;
  if (obs.suggestion) {
    json suggestion = {{"action", obs.suggestion->is_reach() ? "reach" : "push"},
                       {"note", obs.suggestion_note}};
    if (!obs.suggestion->is_reach() && obs.suggestion->object < obs.scene->objects.size()) {
      suggestion["object"] = obs.scene->objects[obs.suggestion->object].name;
      suggestion["x"] = obs.suggestion->target.x();
      suggestion["y"] = obs.suggestion->target.y();
    }
    doc["suggestion"] = suggestion;
  }
  return doc.dump();
}

core::Result<ParsedObservation> ObservationFromJson(const std::string& text) {
  const json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object())
    return core::Status::Error("observation: not a JSON object");
  try {
    sim::SceneParse parse = sim::ParseSceneJson(doc.at("scene").dump());
    if (!parse.scene)
      return core::Status::Error("observation: " + sim::FormatProblems(parse.problems, "scene"));
    ParsedObservation out;
    out.scene = std::make_unique<core::Scene>(std::move(*parse.scene));
    Observation& obs = out.observation;
    obs.scene = out.scene.get();
    obs.robot_id = doc.value("robot_id", "robot");
    obs.robot = Pose(doc.at("robot"));
    const json& objects = doc.at("objects");
    if (!objects.is_array() || objects.size() != out.scene->objects.size()) {
      return core::Status::Error("observation: expected one pose per scene object");
    }
    for (const json& o : objects) obs.objects.push_back(Pose(o));
    // A count: a JSON float (1e300) would not convert to one.
    if (doc.contains("actions_so_far")) {
      if (!doc["actions_so_far"].is_number_unsigned())
        return core::Status::Error("observation: actions_so_far is not a count");
      obs.actions_so_far = doc["actions_so_far"].get<size_t>();
    }
    if (doc.contains("last_outcome") && doc["last_outcome"].is_string()) {
      obs.last_outcome = ParseOutcome(doc["last_outcome"].get<std::string>());
    }
    if (doc.contains("last_action") && doc["last_action"].is_object()) {
      const json& a = doc["last_action"];
      const auto index = core::FindObject(*out.scene, a.at("object").get<std::string>());
      if (!index) return core::Status::Error("observation: last_action names an unknown object");
      obs.last_action =
          core::HighLevelAction::Push(*index, {a.at("x").get<double>(), a.at("y").get<double>()});
    }
    obs.time_left_s = doc.value("time_left_s", 0.0);
    obs.expected_after = doc.value("expected_after", "");
    obs.replaces = doc.value("replaces", "");
    if (doc.contains("suggestion") && doc["suggestion"].is_object()) {
      const json& s = doc["suggestion"];
      obs.suggestion_note = s.value("note", "");
      if (s.value("action", "") == "reach") {
        obs.suggestion = core::HighLevelAction::Reach();
      } else {
        const auto index = core::FindObject(*out.scene, s.at("object").get<std::string>());
        if (!index) return core::Status::Error("observation: suggestion names an unknown object");
        obs.suggestion =
            core::HighLevelAction::Push(*index, {s.at("x").get<double>(), s.at("y").get<double>()});
      }
    }
    return out;
  } catch (const json::exception& e) {
    return core::Status::Error(std::string("observation: ") + e.what());
  }
}

}  // namespace gf::worker::guidance
