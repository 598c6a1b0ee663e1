#include <core/high_level_action.h>
#include <operator_queue/policy.h>
#include <terminal/snapshot.h>

namespace gf::terminal {
namespace {

using nlohmann::json;

double Ms(int64_t ns) { return static_cast<double>(ns) * 1e-6; }

// A document embedded as text; null when empty or unreadable.
json Embedded(const std::string& text) {
  if (text.empty()) return nullptr;
  json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  return doc.is_discarded() ? json(nullptr) : doc;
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
      {"observation", Embedded(r.observation_json)},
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
      {"scene", Embedded(v.scene_json)},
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

}  // namespace

json Snapshot(const std::vector<operator_queue::Request>& open,
              const std::vector<operator_queue::Request>& closed,
              const std::vector<orchestrator::RobotView>& robots, const std::string& policy,
              int64_t now_ns) {
  json policies = json::array();
  for (auto p :
       {operator_queue::Policy::kFifo, operator_queue::Policy::kLeastSlack,
        operator_queue::Policy::kShortestService, operator_queue::Policy::kRobotRoundRobin}) {
    policies.push_back(std::string(operator_queue::PolicyName(p)));
  }
  json out = {{"type", "snapshot"},
              {"now_ms", Ms(now_ns)},
              {"policy", policy},
              {"policies", policies},
              {"target_diameter_m", core::kTargetDiameter},
              {"requests", json::array()},
              {"closed", json::array()},
              {"robots", json::array()}};
  for (const auto& r : open) out["requests"].push_back(RequestJson(r, now_ns));
  for (const auto& r : closed) {
    out["closed"].push_back({{"request_id", r.request_id},
                             {"robot_id", r.robot_id},
                             {"state", std::string(operator_queue::RequestStateName(r.state))},
                             {"operator", r.operator_id},
                             {"reason", r.end_reason},
                             {"ended_ms", Ms(r.ended_ns)}});
  }
  for (const auto& v : robots) out["robots"].push_back(RobotJson(v));
  return out;
}

}  // namespace gf::terminal
