#include <cmath>

#include <reports/report_json.h>

namespace gf::reports {
namespace {

using nlohmann::ordered_json;

// An unknown bound (too few runs) is null.
ordered_json Bound(double v) { return std::isnan(v) ? ordered_json(nullptr) : ordered_json(v); }
ordered_json Json(const core::Interval& i) {
  return ordered_json::array({Bound(i.low), Bound(i.high)});
}

ordered_json Json(const Stat& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"sd", s.sd}, {"ci95", Json(s.ci)}};
}

ordered_json Json(const Rate& r) {
  return {{"successes", r.successes}, {"runs", r.trials}, {"rate", r.rate}, {"ci95", Json(r.ci)}};
}

ordered_json Json(const FailureCounts& f) {
  return {{"planning", f.planning},
          {"execution", f.execution},
          {"time_limit", f.time_outs},
          {"other", f.other}};
}

ordered_json Json(const Difference& d) {
  return {{"metric", d.metric},
          {"a", d.a},
          {"b", d.b},
          {"difference", d.difference},
          {"ci95", Json(d.ci)}};
}

}  // namespace

ordered_json ReportJson(const Report& r) {
  ordered_json doc;
  doc["database"] = r.database;
  doc["experiments"] = r.experiments;
  ordered_json& conditions = doc["conditions"] = ordered_json::array();
  for (const ConditionRow& c : r.conditions) {
    conditions.push_back({{"experiment", c.experiment},
                          {"condition", c.condition},
                          {"guidance", c.guidance},
                          {"planner", c.planner},
                          {"robots", c.robots},
                          {"success", Json(c.success)},
                          {"guidance_s", Json(c.guidance_s)},
                          {"planning_s", Json(c.planning_s)},
                          {"idle_s", Json(c.idle_s)},
                          {"failures", Json(c.failures)},
                          {"interrupted", c.interrupted}});
  }
  ordered_json& time = doc["time"] = ordered_json::array();
  for (const TimeRow& t : r.time) {
    time.push_back({{"experiment", t.experiment},
                    {"condition", t.condition},
                    {"options", t.options},
                    {"runs", t.runs},
                    {"planning_s", Json(t.planning_s)},
                    {"executing_s", Json(t.executing_s)},
                    {"waiting_s", Json(t.waiting_s)},
                    {"speculating_s", Json(t.speculating_s)},
                    {"idle_s", Json(t.idle_s)},
                    {"paper_idle_s", Json(t.paper_idle_s)},
                    {"operator_s", Json(t.operator_s)},
                    {"lookaheads_used", t.lookaheads_used},
                    {"lookaheads_replaced", t.lookaheads_replaced},
                    {"lookaheads_discarded", t.lookaheads_discarded},
                    {"solved_while_waiting", t.solved_while_waiting},
                    {"fan_out", t.fan_out},
                    {"wall_s", t.wall_s},
                    {"operators", t.operators},
                    {"utilisation", t.utilisation},
                    {"successes_per_operator_hour", t.successes_per_operator_hour},
                    {"successes_per_busy_hour", t.successes_per_busy_hour},
                    {"operator_busy_s", t.busy_s},
                    {"operator_on_unused_answers_s", t.unused_answers_s},
                    {"operator_on_unanswered_s", t.unanswered_s}});
  }
  ordered_json& guidance = doc["guidance"] = ordered_json::array();
  for (const GuidanceRow& g : r.guidance) {
    guidance.push_back({{"source", g.source},
                        {"runs", g.runs},
                        {"actions_proposed", Json(g.proposed)},
                        {"actions_successful", Json(g.successful)},
                        {"guidance_s", Json(g.guidance_s)}});
  }
  ordered_json& scenes = doc["scenes"] = ordered_json::array();
  for (const SceneRow& s : r.scenes) {
    scenes.push_back({{"scene", s.scene},
                      {"planner", s.planner},
                      {"condition", s.condition},
                      {"success", Json(s.success)},
                      {"planning_s", Json(s.planning_s)}});
  }
  ordered_json& backends = doc["backends"] = ordered_json::array();
  for (const BackendRow& b : r.backends) {
    ordered_json kinds = ordered_json::object();
    for (const auto& [kind, n] : b.execution_kinds) kinds[kind] = n;
    backends.push_back({{"backend", b.backend},
                        {"source", b.source},
                        {"success", Json(b.success)},
                        {"failures", Json(b.failures)},
                        {"execution_failures", kinds}});
  }
  ordered_json& robots = doc["robots"] = ordered_json::array();
  for (const RobotRow& b : r.robots) {
    robots.push_back({{"robot_id", b.robot_id},
                      {"runs", b.runs},
                      {"idle_s", b.idle_s},
                      {"requests", b.requests},
                      {"mean_wait_s", b.mean_wait_s},
                      {"longest_wait_s", b.longest_wait_s},
                      {"observed_s", b.observed_s},
                      {"shares",
                       {{"planning", b.planning_share},
                        {"executing", b.executing_share},
                        {"waiting", b.waiting_share},
                        {"speculating", b.speculating_share},
                        {"no_work", b.no_work_share}}}});
  }
  ordered_json& operators = doc["operators"] = ordered_json::array();
  for (const OperatorRow& o : r.operators) {
    operators.push_back({{"operator_id", o.operator_id},
                         {"answered", o.answered},
                         {"busy_s", o.busy_s},
                         {"unanswered_claims", o.unanswered_claims},
                         {"unanswered_s", o.unanswered_s},
                         {"wall_s", o.wall_s},
                         {"utilisation", o.utilisation},
                         {"mean_response_s", o.mean_response_s},
                         {"switches", o.switches},
                         {"time_per_answer_s", o.time_per_answer_s}});
  }
  if (r.comparison) {
    ordered_json overall = ordered_json::array(), scenes_diff = ordered_json::array();
    for (const Difference& d : r.comparison->overall) overall.push_back(Json(d));
    for (const auto& s : r.comparison->scenes) {
      scenes_diff.push_back({{"scene", s.scene},
                             {"success_rate", Json(s.success)},
                             {"planning_s", Json(s.planning_s)}});
    }
    doc["comparison"] = {{"a", r.comparison->a},
                         {"b", r.comparison->b},
                         {"overall", overall},
                         {"scenes", scenes_diff}};
  } else {
    doc["comparison"] = nullptr;
  }
  doc["waits_s"] = r.waits_s;
  ordered_json& timelines = doc["timelines"] = ordered_json::array();
  for (const Timeline& t : r.timelines) {
    ordered_json segments = ordered_json::array();
    for (const Segment& s : t.segments) {
      segments.push_back(
          {{"lane", s.lane}, {"kind", s.kind}, {"start_s", s.start_s}, {"end_s", s.end_s}});
    }
    timelines.push_back(
        {{"title", t.title}, {"length_s", t.length_s}, {"lanes", t.lanes}, {"segments", segments}});
  }
  doc["timelines_left_out"] = r.timelines_left_out;
  return doc;
}

}  // namespace gf::reports
