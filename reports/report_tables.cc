#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <reports/report_tables.h>
#include <reports/table_builder.h>

namespace gf::reports {

std::vector<Table> ReportTables(const Report& r) {
  std::vector<Table> out;
  TableBuilder conditions("conditions", "Per condition (the paper's Table II)");
  for (const ConditionRow& c : r.conditions) {
    conditions.Row()
        .Text("experiment", c.experiment)
        .Text("condition", c.condition)
        .Text("guidance", c.guidance)
        .Text("planner", c.planner)
        .Count("runs", c.success.trials)
        .RateCell("success", c.success)
        .StatCell("guidance s", c.guidance_s)
        .StatCell("planning s", c.planning_s)
        .StatCell("idle s", c.idle_s)
        .Failures(c.failures)
        .Count("interrupted", c.interrupted);
  }
  out.push_back(conditions.Take());

  TableBuilder time("time", "Where the robots' time went, per run (docs/metrics.md)");
  for (const TimeRow& t : r.time) {
    time.Row()
        .Text("experiment", t.experiment)
        .Text("condition", t.condition)
        .Text("options", t.options)
        .Count("runs", t.runs)
        .StatCell("planning s", t.planning_s)
        .StatCell("executing s", t.executing_s)
        .StatCell("waiting s", t.waiting_s)
        .StatCell("speculating s", t.speculating_s)
        .StatCell("idle s", t.idle_s)
        .StatCell("paper idle s", t.paper_idle_s)
        .StatCell("operator s", t.operator_s)
        .Count("look-aheads used", t.lookaheads_used)
        .Count("withdrawn", t.lookaheads_replaced)
        .Count("discarded", t.lookaheads_discarded)
        .Count("solved waiting", t.solved_while_waiting)
        .Decimal("fan-out", t.fan_out, 1)
        .Count("operators", t.operators)
        .Share("utilisation", t.utilisation)
        .Decimal("successes/op-hour", t.successes_per_operator_hour, 1)
        .Decimal("successes/busy op-hour", t.successes_per_busy_hour, 1)
        .Decimal("operator busy s", t.busy_s, 1)
        .Decimal("on unused answers s", t.unused_answers_s, 1)
        .Decimal("on unanswered s", t.unanswered_s, 1);
  }
  out.push_back(time.Take());

  TableBuilder guidance("guidance", "Guidance per source (the paper's Table I)");
  for (const GuidanceRow& g : r.guidance) {
    guidance.Row()
        .Text("source", g.source)
        .Count("runs", g.runs)
        .StatCell("proposed", g.proposed)
        .StatCell("successful", g.successful)
        .StatCell("guidance s", g.guidance_s);
  }
  out.push_back(guidance.Take());

  TableBuilder scenes("scenes", "Per scene and planner (the paper's Fig. 6)");
  for (const SceneRow& s : r.scenes) {
    scenes.Row()
        .Text("scene", s.scene)
        .Text("planner", s.planner)
        .Text("condition", s.condition)
        .Count("runs", s.success.trials)
        .RateCell("success", s.success)
        .StatCell("planning s", s.planning_s, true);
  }
  out.push_back(scenes.Take());

  TableBuilder backends("backends", "Per robot backend (the paper's real-robot table)");
  for (const BackendRow& b : r.backends) {
    std::vector<std::string> kinds;
    for (const auto& [kind, n] : b.execution_kinds) kinds.push_back(fmt::format("{} {}", kind, n));
    backends.Row()
        .Text("backend", b.backend)
        .Text("source", b.source)
        .Count("runs", b.success.trials)
        .Count("successes", b.success.successes)
        .RateCell("success", b.success)
        .Failures(b.failures)
        .Text("execution failures by kind",
              kinds.empty() ? "-" : fmt::format("{}", fmt::join(kinds, ", ")));
  }
  out.push_back(backends.Take());

  TableBuilder robots("robots", "Per robot (where robots waited)");
  for (const RobotRow& b : r.robots) {
    robots.Row()
        .Text("robot", b.robot_id)
        .Count("runs", b.runs)
        .Seconds("idle", b.idle_s)
        .Count("requests", b.requests)
        .Seconds("mean wait", b.mean_wait_s)
        .Seconds("longest wait", b.longest_wait_s)
        .Seconds("observed", b.observed_s)
        .Share("planning", b.planning_share)
        .Share("executing", b.executing_share)
        .Share("waiting", b.waiting_share)
        .Share("speculating", b.speculating_share)
        .Share("no work", b.no_work_share);
  }
  out.push_back(robots.Take());

  TableBuilder operators("operators", "Operators");
  for (const OperatorRow& o : r.operators) {
    operators.Row()
        .Text("operator", o.operator_id)
        .Count("answered", o.answered)
        .Seconds("busy", o.busy_s)
        .Count("unanswered claims", o.unanswered_claims)
        .Seconds("of it unanswered", o.unanswered_s)
        .Seconds("wall", o.wall_s)
        .Share("utilisation", o.utilisation)
        .Seconds("mean response", o.mean_response_s)
        .Count("switches", o.switches)
        .Seconds("per answer", o.time_per_answer_s);
  }
  out.push_back(operators.Take());

  if (r.comparison) {
    TableBuilder compare("comparison",
                         "Difference " + r.comparison->a + " - " + r.comparison->b + " (95% CI)");
    for (const Difference& d : r.comparison->overall) {
      compare.Row().Text("scene", "all").DifferenceCell(d, d.metric == "success_rate");
    }
    for (const auto& s : r.comparison->scenes) {
      compare.Row().Text("scene", s.scene).DifferenceCell(s.success, true);
      compare.Row().Text("scene", s.scene).DifferenceCell(s.planning_s, false);
    }
    out.push_back(compare.Take());
  }
  return out;
}

}  // namespace gf::reports
