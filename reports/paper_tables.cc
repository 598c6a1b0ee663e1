#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include <core/statistics.h>
#include <reports/paper_figures.h>
#include <reports/paper_tables.h>
#include <reports/table_builder.h>

namespace gf::reports {
namespace {

// Guided by an operator ("operator:synthetic", "operator:human").
bool IsOperator(const ConditionRow& c) { return c.guidance.starts_with("operator"); }

// The paper's method a one-robot condition ran, or none.
std::optional<std::string_view> PaperMethod(const ConditionRow& c) {
  if (c.robots != 1) return std::nullopt;
  if (IsOperator(c)) return "GRTC-HITL";
  if (c.guidance == "heuristic") return "GRTC-Heuristic";
  if (c.guidance == "namo") return "GRTC-NAMO";
  if (c.guidance == "none" && c.planner == "rrt") return "RRT";
  if (c.guidance == "none" && c.planner == "kpiece") return "KPIECE";
  return std::nullopt;
}

// Who guided: the paper's person, our synthetic operator, or a person at our terminal.
std::string Ours(const ConditionRow& c) {
  std::string who;
  if (c.guidance == "operator:synthetic") who = ", the synthetic operator";
  if (c.guidance == "operator:human") who = ", a person";
  return fmt::format("ours: {}/{}{}", c.experiment, c.condition, who);
}

// A sample the paper describes by its mean, sd and size; its interval from Student's t.
Stat PaperStat(const paper::MeanSd& m, int n) {
  Stat s{n, m.mean, m.sd, {NAN, NAN}};
  if (n > 1) {
    const double half = core::StudentT975(n - 1) * m.sd / std::sqrt(static_cast<double>(n));
    s.ci = {m.mean - half, m.mean + half};
  }
  return s;
}

const TimeRow* TimeOf(const Report& r, const ConditionRow& c) {
  for (const TimeRow& t : r.time) {
    if (t.experiment == c.experiment && t.condition == c.condition) return &t;
  }
  return nullptr;
}

Table Fig6(const Report& r) {
  TableBuilder t("paper_fig6",
                 "Fig. 6: success, one robot a run (the paper's: its scenes S1-S10, 10 runs each)");
  for (const paper::Success& p : paper::kFig6) {
    t.Row()
        .Text("method", "paper: " + std::string(p.method))
        .Count("runs", p.runs)
        .RateCell("success", Proportion(p.successes, p.runs))
        .StatOrDash("planning s", Stat{});
    for (const ConditionRow& c : r.conditions) {
      if (PaperMethod(c) != p.method) continue;
      t.Row()
          .Text("method", Ours(c))
          .Count("runs", c.success.trials)
          .RateCell("success", c.success)
          .StatOrDash("planning s", c.planning_s);
    }
  }
  return t.Take();
}

Table Table1(const Report& r) {
  TableBuilder t("paper_table1", "Table I: guidance per run");
  for (const paper::Guidance& p : paper::kTable1) {
    // GRTC-HITL: a person guided each scene once (10 sessions); the heuristic ran 100 times.
    const int n = p.method == "GRTC-HITL" ? 10 : 100;
    t.Row()
        .Text("method", "paper: " + std::string(p.method))
        .Count("runs", n)
        .StatOrDash("proposed", PaperStat(p.proposed, n))
        .StatOrDash("successful", PaperStat(p.successful, n))
        .StatOrDash("guidance s", PaperStat(p.guidance_s, n));
    for (const ConditionRow& c : r.conditions) {
      if (PaperMethod(c) != p.method) continue;
      t.Row()
          .Text("method", Ours(c))
          .Count("runs", c.success.trials)
          .StatOrDash("proposed", Describe(c.proposed_values))
          .StatOrDash("successful", Describe(c.successful_values))
          .StatOrDash("guidance s", c.guidance_s);
    }
  }
  return t.Take();
}

Table Table2(const Report& r) {
  TableBuilder t("paper_table2",
                 "Table II: one operator, four robots at once (parallel) or one at a time");
  auto add = [&](const std::string& setting, const paper::Parallel& p, int robots) {
    t.Row()
        .Text("setting", "paper: " + setting)
        .Count("runs", p.runs)
        .RateCell("success", Proportion(p.successes, p.runs))
        .StatOrDash("guidance", PaperStat(p.guidance_s, p.runs))
        .StatOrDash("planning", PaperStat(p.planning_s, p.runs))
        .StatOrDash("planner idle", PaperStat(p.idle_s, p.runs));
    for (const ConditionRow& c : r.conditions) {
      if (!IsOperator(c) || c.robots != robots) continue;
      const TimeRow* time = TimeOf(r, c);
      t.Row()
          .Text("setting", Ours(c))
          .Count("runs", c.success.trials)
          .RateCell("success", c.success)
          .StatOrDash("guidance", c.guidance_s)
          .StatOrDash("planning", c.planning_s)
          .StatOrDash("planner idle", time != nullptr ? time->paper_idle_s : Stat{});
    }
  };
  add("parallel", paper::kTable2Parallel, paper::kTable2Robots);
  add("individual", paper::kTable2Individual, 1);
  return t.Take();
}

// The paper: "GRTC-HITL had a lower mean planning time than every baseline in every scene".
Table PerScene(const Report& r) {
  std::map<std::string, std::string_view> method_of;  // condition name -> paper method
  for (const ConditionRow& c : r.conditions) {
    if (auto m = PaperMethod(c)) method_of[c.condition] = *m;
  }
  struct Sum {
    double seconds = 0.0;
    int runs = 0;
  };
  std::map<std::string, std::map<std::string_view, Sum>> scenes;  // scene -> method -> time
  for (const SceneRow& s : r.scenes) {
    auto m = method_of.find(s.condition);
    if (m == method_of.end()) continue;
    Sum& sum = scenes[s.scene][m->second];
    sum.seconds += s.planning_s.mean * s.planning_s.n;
    sum.runs += s.planning_s.n;
  }
  TableBuilder t("paper_fig6_scenes",
                 "Fig. 6 per scene: is GRTC-HITL's mean planning time below every baseline's? "
                 "(the paper: in every scene)");
  int faster = 0, compared = 0;
  for (const auto& [scene, methods] : scenes) {
    auto hitl = methods.find("GRTC-HITL");
    std::string best;
    double best_s = INFINITY;
    for (const auto& [method, sum] : methods) {
      if (method == "GRTC-HITL" || sum.runs == 0) continue;
      if (sum.seconds / sum.runs < best_s) {
        best_s = sum.seconds / sum.runs;
        best = std::string(method);
      }
    }
    if (hitl == methods.end() || hitl->second.runs == 0 || best.empty()) continue;
    const double hitl_s = hitl->second.seconds / hitl->second.runs;
    ++compared;
    faster += hitl_s < best_s;
    t.Row()
        .Text("scene", scene)
        .Seconds("GRTC-HITL", hitl_s)
        .Text("fastest baseline", best)
        .Seconds("its", best_s)
        .Text("lower", hitl_s < best_s ? "yes" : "no");
  }
  if (compared > 0) {
    t.Row()
        .Text("scene", "all")
        .Text("GRTC-HITL s", "")
        .Text("fastest baseline", "")
        .Text("its s", "")
        .Text("lower", fmt::format("in {} of {} scenes", faster, compared));
  }
  return t.Take();
}

Table Notes() {
  TableBuilder t("paper_notes", "Where the figures differ for reasons we know");
  auto note = [&](const std::string& figure, const std::string& text) {
    t.Row().Text("figure", figure).Text("note", text);
  };
  note("all",
       "the paper's GRTC-HITL is a person; ours is the synthetic operator "
       "(worker/guidance/synthetic_operator.h), a model of one, unless the row says a person");
  note("all",
       "the paper: T_overall 300 s of wall clock on an i7-4790, 10 runs a scene; ours: each "
       "run's own limit and budget clock (docs/benchmarks.md), on this machine");
  note("Fig. 6",
       "the baselines' success rests on the robot's hand: with the prototype's footprint ours "
       "are near the paper's, with the compact hand 3-7x stronger (docs/benchmarks.md, issue 15)");
  note("Table I",
       "our heuristic proposes a target only if the push can be approached and never near one "
       "that failed (docs/planning.md), so it proposes far fewer actions than Algorithm 3");
  note("Table II",
       "planner idle: the paper's definition, waiting while no operator was on the request "
       "(docs/metrics.md); 0 for one robot a run by definition");
  return t.Take();
}

}  // namespace

std::vector<Table> PaperTables(const Report& report) {
  return {Fig6(report), PerScene(report), Table1(report), Table2(report), Notes()};
}

}  // namespace gf::reports
