#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <reports/report_tables.h>

namespace gf::reports {
namespace {

// Plain values for CSV; an unknown (NaN) value is an empty cell.
std::string Number(double v, int digits = 3) {
  return std::isnan(v) ? std::string() : fmt::format("{:.{}f}", v, digits);
}

// Builds one table a row at a time: each Add* gives a text cell and its plain values.
class Builder {
 public:
  Builder(std::string name, std::string title) {
    table_.name = std::move(name);
    table_.title = std::move(title);
  }
  Builder& Row() {
    table_.rows.emplace_back();
    table_.csv_rows.emplace_back();
    header_pass_ = table_.rows.size() == 1;
    return *this;
  }
  Builder& Text(const std::string& header, const std::string& value) {
    Cell(header, value, {header}, {value});
    return *this;
  }
  Builder& Count(const std::string& header, int value) {
    Cell(header, std::to_string(value), {header}, {std::to_string(value)});
    return *this;
  }
  Builder& Decimal(const std::string& header, double value, int digits) {
    Cell(header, fmt::format("{:.{}f}", value, digits), {header}, {Number(value)});
    return *this;
  }
  Builder& Seconds(const std::string& header, double value) {
    Cell(header + " s", fmt::format("{:.1f}", value), {header + "_s"}, {Number(value)});
    return *this;
  }
  Builder& Failures(const FailureCounts& f) {
    return Count("planning fail", f.planning)
        .Count("execution fail", f.execution)
        .Count("time-outs", f.time_outs)
        .Count("other fail", f.other);
  }
  Builder& Share(const std::string& header, double value) {
    Cell(header, fmt::format("{:.0f}%", 100.0 * value), {header}, {Number(value, 4)});
    return *this;
  }
  Builder& RateCell(const std::string& header, const Rate& r) {
    Cell(header,
         fmt::format("{:.0f}% [{:.0f}%, {:.0f}%]", 100.0 * r.rate, 100.0 * r.ci.low,
                     100.0 * r.ci.high),
         {header + "_rate", header + "_ci_low", header + "_ci_high"},
         {Number(r.rate, 4), Number(r.ci.low, 4), Number(r.ci.high, 4)});
    return *this;
  }
  // Mean (sd), or with `with_ci` mean [ci]; unit in the header.
  Builder& StatCell(const std::string& header, const Stat& s, bool with_ci = false) {
    std::string text = fmt::format("{:.1f} ({:.1f})", s.mean, s.sd);
    if (with_ci) {
      text = std::isnan(s.ci.low)
                 ? fmt::format("{:.1f} [n={}]", s.mean, s.n)
                 : fmt::format("{:.1f} [{:.1f}, {:.1f}]", s.mean, s.ci.low, s.ci.high);
    }
    Cell(header + (with_ci ? " [95% CI]" : " (sd)"), text,
         {header + "_mean", header + "_sd", header + "_ci_low", header + "_ci_high"},
         {Number(s.mean), Number(s.sd), Number(s.ci.low), Number(s.ci.high)});
    return *this;
  }
  Builder& DifferenceCell(const Difference& d, bool percent) {
    const double k = percent ? 100.0 : 1.0;
    const char* unit = percent ? " pts" : "";
    Text("metric", d.metric);
    Cell("a", fmt::format("{:.2f}", k * d.a), {"a"}, {Number(d.a, 4)});
    Cell("b", fmt::format("{:.2f}", k * d.b), {"b"}, {Number(d.b, 4)});
    Cell("a - b [95% CI]",
         std::isnan(d.ci.low) ? fmt::format("{:+.2f} [too few runs]{}", k * d.difference, unit)
                              : fmt::format("{:+.2f} [{:+.2f}, {:+.2f}]{}", k * d.difference,
                                            k * d.ci.low, k * d.ci.high, unit),
         {"difference", "ci_low", "ci_high"},
         {Number(d.difference, 4), Number(d.ci.low, 4), Number(d.ci.high, 4)});
    return *this;
  }
  Table Take() { return std::move(table_); }

 private:
  void Cell(const std::string& header, const std::string& text,
            const std::vector<std::string>& csv_headers, const std::vector<std::string>& values) {
    if (header_pass_) {
      table_.headers.push_back(header);
      table_.csv_headers.insert(table_.csv_headers.end(), csv_headers.begin(), csv_headers.end());
    }
    table_.rows.back().push_back(text);
    table_.csv_rows.back().insert(table_.csv_rows.back().end(), values.begin(), values.end());
  }
  Table table_;
  bool header_pass_ = false;
};

}  // namespace

std::vector<Table> ReportTables(const Report& r) {
  std::vector<Table> out;
  Builder conditions("conditions", "Per condition (the paper's Table II)");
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

  Builder time("time", "Where the robots' time went, per run (docs/metrics.md)");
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
        .Decimal("successes/op-hour", t.successes_per_operator_hour, 1);
  }
  out.push_back(time.Take());

  Builder guidance("guidance", "Guidance per source (the paper's Table I)");
  for (const GuidanceRow& g : r.guidance) {
    guidance.Row()
        .Text("source", g.source)
        .Count("runs", g.runs)
        .StatCell("proposed", g.proposed)
        .StatCell("successful", g.successful)
        .StatCell("guidance s", g.guidance_s);
  }
  out.push_back(guidance.Take());

  Builder scenes("scenes", "Per scene and planner (the paper's Fig. 6)");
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

  Builder backends("backends", "Per robot backend (the paper's real-robot table)");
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

  Builder robots("robots", "Per robot (where robots waited)");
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

  Builder operators("operators", "Operators");
  for (const OperatorRow& o : r.operators) {
    operators.Row()
        .Text("operator", o.operator_id)
        .Count("answered", o.answered)
        .Seconds("busy", o.busy_s)
        .Seconds("wall", o.wall_s)
        .Share("utilisation", o.utilisation)
        .Seconds("mean response", o.mean_response_s)
        .Count("switches", o.switches)
        .Seconds("per answer", o.time_per_answer_s);
  }
  out.push_back(operators.Take());

  if (r.comparison) {
    Builder compare("comparison",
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
