#include <core/high_level_action.h>
#include <operator_queue/policy.h>
#include <terminal/snapshot.h>

namespace gf::terminal {
namespace {

using nlohmann::json;

double Ms(int64_t ns) { return static_cast<double>(ns) * 1e-6; }

// PageMemory's keys: "o REQUEST" for an observation, "s ROBOT JOB" for a scene.
constexpr char kSceneKey[] = "s ";

// A document embedded as text; null when empty or unreadable.
json Embedded(const std::string& text) {
  if (text.empty()) return nullptr;
  json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  return doc.is_discarded() ? json(nullptr) : doc;
}

// Puts `text` as `field` of `out` unless the page holds it under `key`: an absent field means
// "as you have it", null means "none".
void Once(json& out, const char* field, const std::string& key, const std::string& text,
          const std::set<std::string>* held, std::set<std::string>* now_held) {
  if (text.empty()) {
    out[field] = nullptr;
    return;
  }
  if (now_held != nullptr) now_held->insert(key);
  if (held != nullptr && held->count(key) != 0) return;
  out[field] = Embedded(text);
}

json RequestJson(const operator_queue::Request& r, int64_t now_ns) {
  return {
      {"request_id", r.request_id},
      {"robot_id", r.robot_id},
      {"job_id", r.job_id},
      {"state", std::string(operator_queue::RequestStateName(r.state))},
      {"operator", r.operator_id},
      {"deferred", r.deferred},
      {"ahead", r.ahead},
      {"created_ms", Ms(r.created_ns)},
      {"waiting_s", static_cast<double>(now_ns - r.created_ns) * 1e-9},
      {"time_left_s", r.slack_s(now_ns)},
      {"budget_runs_while_waiting", r.deadline_ns != 0},
      {"actions_so_far", r.actions_so_far},
      {"last_outcome", r.last_outcome},
  };
}

json RobotJson(const orchestrator::RobotView& v) {
  const orchestrator::WorkerInfo& w = v.worker;
  json robot = {
      {"robot_id", w.robot_id},
      {"backend", w.backend},
      {"alive", w.alive},
      {"job_id", w.job_id},
      {"state", std::string(core::kRobotStateNames.Name(w.state))},
      {"phase", w.phase},
      {"used_s", w.used_s},
      {"budget_s", w.budget_s},
      {"actions", w.actions},
      {"fault", w.fault},
      {"last_action", Embedded(v.last_action_json)},
  };
  if (v.pose_ns != 0) {
    json objects = json::array();
    for (size_t i = 0; i + 1 < v.objects_xy.size(); i += 2)
      objects.push_back({v.objects_xy[i], v.objects_xy[i + 1]});
    robot["pose"] = {{"robot", {{"x", v.robot_x}, {"y", v.robot_y}, {"yaw", v.robot_yaw}}},
                     {"objects", objects},
                     {"at_ms", Ms(v.pose_ns)}};
  } else {
    robot["pose"] = nullptr;
  }
  return robot;
}

json QueueCountsJson(const operator_queue::QueueCounts& c) {
  return {{"open", c.open},
          {"claimable", c.claimable},
          {"claimed", c.claimed},
          {"deferred", c.deferred},
          {"ahead", c.ahead}};
}

json SummaryJson(const orchestrator::FleetSummary& s) {
  json by_state = json::object();
  for (const auto& [state, n] : s.by_state)
    by_state[std::string(core::kRobotStateNames.Name(state))] = n;
  return {{"robots", s.robots},
          {"lost", s.lost},
          {"faulted", s.faulted},
          {"waiting", s.waiting},
          {"by_state", by_state}};
}

}  // namespace

json Snapshot(const SnapshotParts& parts, PageMemory* memory) {
  const std::set<std::string>* held = memory != nullptr ? &memory->held_ : nullptr;
  std::set<std::string> now_held;
  std::set<std::string>* now = memory != nullptr ? &now_held : nullptr;
  json policies = json::array();
  for (auto p :
       {operator_queue::Policy::kFifo, operator_queue::Policy::kLeastSlack,
        operator_queue::Policy::kShortestService, operator_queue::Policy::kRobotRoundRobin}) {
    policies.push_back(std::string(operator_queue::PolicyName(p)));
  }
  json out = {{"type", "snapshot"},
              {"now_ms", Ms(parts.now_ns)},
              {"policy", parts.policy},
              {"policies", policies},
              {"target_diameter_m", core::kTargetDiameter},
              {"queue", QueueCountsJson(parts.queue.counts)},
              {"requests", json::array()},
              {"arrived", parts.queue.arrived},
              {"closed", json::array()}};
  for (const auto& r : parts.queue.requests) {
    json row = RequestJson(r, parts.now_ns);
    Once(row, "observation", "o " + r.request_id, r.observation_json, held, now);
    out["requests"].push_back(std::move(row));
  }
  for (const auto& r : parts.queue.closed) {
    out["closed"].push_back({{"request_id", r.request_id},
                             {"robot_id", r.robot_id},
                             {"state", std::string(operator_queue::RequestStateName(r.state))},
                             {"operator", r.operator_id},
                             {"reason", r.end_reason},
                             {"ended_ms", Ms(r.ended_ns)}});
  }
  if (const orchestrator::RobotPage* robots = parts.robots; robots != nullptr) {
    out["fleet"] = SummaryJson(robots->summary);
    out["view"] = {
        {"show", std::string(orchestrator::kRobotShowNames.Name(parts.robot_query.show))},
        {"robot", parts.robot_query.id_contains},
        {"first", robots->first},
        {"count", parts.robot_query.count},
        {"matching", robots->matching}};
    out["robots"] = json::array();
    for (const auto& v : robots->robots) {
      json tile = RobotJson(v);
      Once(tile, "scene", kSceneKey + v.worker.robot_id + " " + v.worker.job_id, v.scene_json, held,
           now);
      out["robots"].push_back(std::move(tile));
    }
  } else if (held != nullptr) {
    // The page keeps its tiles, and with them their scenes.
    for (const std::string& key : *held)
      if (key.starts_with(kSceneKey)) now_held.insert(key);
  }
  if (memory != nullptr) memory->held_ = std::move(now_held);
  return out;
}

}  // namespace gf::terminal
