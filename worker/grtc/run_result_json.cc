#include <algorithm>

#include <nlohmann/json.hpp>

#include <worker/grtc/run_result_json.h>

namespace gf::worker::grtc {
namespace {

// {"propagations": N, "rejected": {"object_off_shelf": n, ...}}: every rule, zeros included.
nlohmann::ordered_json CountsJson(const sim::PropagationCounts& counts) {
  nlohmann::ordered_json rejected = nlohmann::ordered_json::object();
  for (const auto& [violation, name] : sim::kViolationNames.entries()) {
    if (violation != sim::Violation::kNone)
      rejected[std::string(name)] = counts.Rejected(violation);
  }
  return {{"propagations", counts.propagations}, {"rejected", rejected}};
}

}  // namespace

std::string ActionRecordJson(const ActionRecord& a, const core::Scene& scene) {
  nlohmann::ordered_json item;
  if (a.action.is_reach()) {
    item["action"] = "reach";
  } else {
    item["action"] = "push";
    item["object"] =
        a.action.object < scene.objects.size() ? scene.objects[a.action.object].name : "?";
    item["x"] = a.action.target.x();
    item["y"] = a.action.target.y();
  }
  item["source"] = a.source;
  item["outcome"] = a.outcome
                        ? nlohmann::ordered_json(std::string(core::ActionOutcomeName(*a.outcome)))
                        : nullptr;
  item["decision_time_s"] = a.decision_time_s;
  item["planning_time_s"] = a.planning_time_s;
  if (!a.approach_kind.empty()) item["approach"] = a.approach_kind;
  if (!a.request_id.empty()) item["request_id"] = a.request_id;
  if (!a.basis.empty()) item["basis"] = a.basis;
  item["note"] = a.note;
  return item.dump();
}

std::string RunResultJson(const RunResult& r, const core::Scene& scene, int indent) {
  using nlohmann::ordered_json;
  ordered_json doc;
  doc["scene"] = r.scene;
  doc["planner"] = r.planner;
  doc["guidance"] = r.guidance;
  doc["success"] = r.success;
  doc["failure"] = r.success ? nullptr : ordered_json(std::string(RunFailureName(r.failure)));
  doc["failure_detail"] = r.failure_detail;
  doc["execution_failure"] =
      r.execution_failure.empty() ? nullptr : ordered_json(r.execution_failure);
  doc["backend"] = r.backend;
  doc["execution"] = r.execution;
  doc["planning_time_s"] = r.planning_time_s;
  doc["guidance_time_s"] = r.guidance_time_s;
  doc["phases"] = {{"guidance_s", r.phases.guidance_s},
                   {"approach_s", r.phases.approach_s},
                   {"push_s", r.phases.push_s},
                   {"reach_s", r.phases.reach_s}};
  doc["wall_time_s"] = r.wall_time_s;
  doc["idle_time_s"] = r.idle_time_s;
  if (r.time_scale > 1.0) doc["time_scale"] = r.time_scale;
  // Where the robot's time went, and how its requests went (docs/metrics.md).
  const guidance::WaitAccount& w = r.waiting;
  doc["overlap"] = {{"lookahead", r.lookahead}, {"speculate", r.speculate}, {"suggest", r.suggest}};
  doc["reach_first"] = {{"limit_s", r.reach_first_s}, {"solved", r.solved_first}};
  doc["time_split"] = {{"planning_s", r.planning_time_s - r.guidance_time_s},
                       {"executing_s", r.executing_s},
                       {"waiting_s", w.waiting_s},
                       {"speculating_s", r.speculating_s},
                       {"idle_s", std::max(0.0, w.waiting_s - r.speculating_s)},
                       {"paper_idle_s", w.paper_idle_s},
                       {"operator_s", w.operator_s}};
  doc["requests"] = {{"asked", w.requests},
                     {"lookaheads_used", w.lookaheads_used},
                     {"lookaheads_replaced", w.lookaheads_replaced},
                     {"lookaheads_discarded", w.lookaheads_discarded},
                     {"withdrawn_solved", w.withdrawn_solved},
                     {"suggestions_taken", w.suggestions_taken},
                     {"suggestions_changed", w.suggestions_changed},
                     {"suggestions_ignored", w.suggestions_ignored},
                     {"fallbacks", w.fallbacks},
                     {"speculations", r.speculations},
                     {"solved_while_waiting", r.solved_while_waiting}};
  doc["actions_proposed"] = r.actions_proposed;
  doc["actions_succeeded"] = r.actions_succeeded;
  doc["reach_status"] = r.reach_status;
  doc["seed"] = r.seed;
  doc["budget_clock"] = std::string(core::kBudgetClockNames.Name(r.clock));
  doc["time_limit_s"] = r.time_limit_s;
  doc["push_time_limit_s"] = r.push_time_limit_s;
  doc["hand"] = r.hand;
  doc["physics"] = r.physics;
  doc["propagation"] = CountsJson(r.counts);
  ordered_json params = ordered_json::object();
  for (const auto& [key, value] : r.guidance_parameters) params[key] = value;
  doc["guidance_parameters"] = params;
  ordered_json actions = ordered_json::array();
  for (const ActionRecord& a : r.actions)
    actions.push_back(ordered_json::parse(ActionRecordJson(a, scene)));
  doc["actions"] = actions;
  ordered_json calls = ordered_json::array();
  for (const PlanningCall& c : r.planning_calls) {
    calls.push_back({{"phase", c.phase},
                     {"status", c.status},
                     {"duration_s", c.duration_s},
                     {"propagation", CountsJson(c.counts)}});
  }
  doc["planning_calls"] = calls;
  ordered_json objects = ordered_json::array();
  for (size_t i = 0; i < r.final_objects.size(); ++i) {
    objects.push_back({{"name", scene.objects[i].name},
                       {"x", r.final_objects[i].x},
                       {"y", r.final_objects[i].y},
                       {"yaw", r.final_objects[i].yaw}});
  }
  doc["final_state"] = {
      {"robot", {{"x", r.final_robot.x}, {"y", r.final_robot.y}, {"yaw", r.final_robot.yaw}}},
      {"objects", objects}};
  return doc.dump(indent);
}

}  // namespace gf::worker::grtc
