#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <analytics/run_reader.h>
#include <core/clock.h>
#include <core/natural_order.h>
#include <reports/report.h>

namespace gf::reports {
namespace {

using Request = analytics::RequestTimesRecord;
using UnansweredClaim = analytics::UnansweredClaimTimesRecord;
using State = analytics::StateIntervalRecord;

constexpr double kNs = 1e-9;

// An answered request's operator time: from its claim (or its answer, if never claimed) to its
// answer, in seconds.
double BusySeconds(const Request& q) {
  const int64_t claimed = q.claimed_ns != 0 ? q.claimed_ns : q.answered_ns;
  return static_cast<double>(q.answered_ns - claimed) * kNs;
}

// An unanswered claim's operator time: from the claim to its end, in seconds.
double HeldSeconds(const UnansweredClaim& c) {
  return static_cast<double>(std::max<int64_t>(0, c.released_ns - c.claimed_ns)) * kNs;
}

// One field of each run, as numbers.
template <typename Field>
std::vector<double> Column(const std::vector<const Run*>& runs, Field Run::*field) {
  std::vector<double> v;
  v.reserve(runs.size());
  for (const Run* r : runs) v.push_back(static_cast<double>(r->*field));
  return v;
}

int Successes(const std::vector<const Run*>& runs) {
  int n = 0;
  for (const Run* r : runs) n += r->success;
  return n;
}

std::string Source(const std::string& guidance, const std::string& operator_kind) {
  return guidance == "operator" ? "operator:" + operator_kind : guidance;
}

core::Result<std::vector<Run>> LoadRuns(analytics::RunReader& reader,
                                        const analytics::RunSelection& selection) {
  auto records = reader.Runs(selection);
  if (!records.ok()) return records.status();
  std::vector<Run> runs;
  runs.reserve(records->size());
  for (const analytics::RunRecord& r : *records) {
    Run run;
    run.experiment = r.experiment;
    run.condition = r.condition;
    run.guidance = Source(r.guidance, r.operator_kind);
    run.planner = r.planner;
    run.scene = r.scene;
    run.robot_id = r.robot_id;
    run.success = r.success;
    run.failure = r.failure;
    run.guidance_s = r.guidance_time_s;
    run.planning_s = r.planning_time_s;
    run.idle_s = r.idle_time_s;
    run.proposed = static_cast<int>(r.actions_proposed);
    run.job_id = r.job_id;
    run.assigned_ns = r.assigned_ns;
    run.finished_ns = r.finished_ns;
    run.has_time_split = r.has_time_split;
    run.planning_only_s = r.planning_s;
    run.executing_s = r.executing_s;
    run.speculating_s = r.speculating_s;
    run.no_work_s = r.idle_s;
    run.paper_idle_s = r.paper_idle_s;
    run.operator_s = r.operator_s;
    run.lookaheads_used = static_cast<int>(r.lookaheads_used);
    run.lookaheads_replaced = static_cast<int>(r.lookaheads_replaced);
    run.lookaheads_discarded = static_cast<int>(r.lookaheads_discarded);
    run.solved_while_waiting = r.solved_while_waiting;
    run.options = r.options;
    run.successful = static_cast<int>(r.actions_succeeded);
    run.backend = r.backend;
    run.execution_failure = r.execution_failure;
    runs.push_back(std::move(run));
  }
  return runs;
}

void AddBackends(const std::vector<Run>& runs, Report& report) {
  std::map<std::pair<std::string, std::string>, std::vector<const Run*>> groups;
  for (const Run& run : runs) groups[{run.backend, run.guidance}].push_back(&run);
  for (const auto& [key, group] : groups) {
    BackendRow row;
    row.backend = key.first;
    row.source = key.second;
    row.success = Proportion(Successes(group), static_cast<int>(group.size()));
    for (const Run* run : group) {
      if (run->success) continue;
      row.failures.Add(run->failure);
      if (run->failure == "execution")
        ++row.execution_kinds[run->execution_failure.empty() ? "unknown" : run->execution_failure];
    }
    report.backends.push_back(std::move(row));
  }
}

core::Status AddConditions(analytics::RunReader& reader, const analytics::RunSelection& selection,
                           const std::vector<Run>& runs, Report& report) {
  auto records = reader.Conditions(selection);
  if (!records.ok()) return records.status();
  // Repeated runs of one experiment pool into one row per (experiment, condition).
  std::map<std::pair<std::string, std::string>, size_t> index;
  for (const analytics::ConditionInfoRecord& r : *records) {
    const auto key = std::make_pair(r.experiment, r.condition);
    auto [it, fresh] = index.emplace(key, report.conditions.size());
    if (fresh) {
      ConditionRow c;
      c.experiment = key.first;
      c.condition = key.second;
      c.guidance = Source(r.guidance, r.operator_kind);
      c.planner = r.planner;
      c.robots = r.robots;
      report.conditions.push_back(std::move(c));
    }
    report.conditions[it->second].interrupted += r.unfinished_jobs;
  }
  std::vector<int> successes(report.conditions.size(), 0);
  for (const Run& run : runs) {
    auto it = index.find({run.experiment, run.condition});
    if (it == index.end()) continue;
    ConditionRow& c = report.conditions[it->second];
    successes[it->second] += run.success;
    c.guidance_values.push_back(run.guidance_s);
    c.planning_values.push_back(run.planning_s);
    c.idle_values.push_back(run.idle_s);
    c.proposed_values.push_back(run.proposed);
    c.successful_values.push_back(run.successful);
    if (run.success) continue;
    c.failures.Add(run.failure);
  }
  for (size_t i = 0; i < report.conditions.size(); ++i) {
    ConditionRow& c = report.conditions[i];
    c.success = Proportion(successes[i], static_cast<int>(c.planning_values.size()));
    c.guidance_s = Describe(c.guidance_values);
    c.planning_s = Describe(c.planning_values);
    c.idle_s = Describe(c.idle_values);
  }
  return core::Status::Ok();
}

void AddTimeSplit(const std::vector<Run>& runs, const std::vector<Request>& requests,
                  const std::vector<UnansweredClaim>& claims, Report& report) {
  std::map<std::pair<std::string, std::string>, std::vector<const Run*>> by_condition;
  std::map<std::string, std::pair<std::string, std::string>> condition_of;  // job -> condition
  for (const Run& run : runs) {
    if (!run.has_time_split) continue;
    by_condition[{run.experiment, run.condition}].push_back(&run);
    condition_of[run.job_id] = {run.experiment, run.condition};
  }
  std::map<std::pair<std::string, std::string>, std::pair<double, std::set<std::string>>> busy;
  // Per condition: the operators' time on answers no robot used, and on requests never answered.
  std::map<std::pair<std::string, std::string>, std::pair<double, double>> unused;
  for (const Request& q : requests) {
    auto c = condition_of.find(q.job_id);
    if (c == condition_of.end() || q.answered_ns == 0 || q.operator_id.empty()) continue;
    busy[c->second].first += BusySeconds(q);
    busy[c->second].second.insert(q.operator_id);
    if (!q.used) unused[c->second].first += BusySeconds(q);
  }
  for (const UnansweredClaim& held : claims) {
    auto c = condition_of.find(held.job_id);
    if (c == condition_of.end()) continue;
    busy[c->second].first += HeldSeconds(held);
    busy[c->second].second.insert(held.operator_id);
    // A claim given back on a request answered later is part of that answer's cost.
    if (!held.request_answered) {
      unused[c->second].second += HeldSeconds(held);
    } else if (!held.request_used) {
      unused[c->second].first += HeldSeconds(held);
    }
  }
  for (const ConditionRow& c : report.conditions) {
    auto it = by_condition.find({c.experiment, c.condition});
    if (it == by_condition.end()) continue;
    const std::vector<const Run*>& list = it->second;
    TimeRow t;
    t.experiment = c.experiment;
    t.condition = c.condition;
    t.runs = static_cast<int>(list.size());
    t.options = list.front()->options.empty() ? "-" : list.front()->options;
    for (const Run* r : list) {
      if (r->options != list.front()->options) t.options = "mixed";
    }
    t.planning_s = Describe(Column(list, &Run::planning_only_s));
    t.executing_s = Describe(Column(list, &Run::executing_s));
    t.waiting_s = Describe(Column(list, &Run::idle_s));
    t.speculating_s = Describe(Column(list, &Run::speculating_s));
    t.idle_s = Describe(Column(list, &Run::no_work_s));
    t.paper_idle_s = Describe(Column(list, &Run::paper_idle_s));
    t.operator_s = Describe(Column(list, &Run::operator_s));
    double neglect = 0.0, interaction = 0.0;
    int64_t first = 0, last = 0;
    for (const Run* r : list) {
      t.lookaheads_used += r->lookaheads_used;
      t.lookaheads_replaced += r->lookaheads_replaced;
      t.lookaheads_discarded += r->lookaheads_discarded;
      t.solved_while_waiting += r->solved_while_waiting;
      neglect += r->planning_only_s + r->executing_s;
      interaction += r->operator_s;
      if (r->assigned_ns != 0 && (first == 0 || r->assigned_ns < first)) first = r->assigned_ns;
      last = std::max(last, r->finished_ns);
    }
    t.fan_out = interaction > 0.0 ? (neglect + interaction) / interaction : 0.0;
    t.wall_s = last > first && first != 0 ? static_cast<double>(last - first) * kNs : 0.0;
    const auto& [busy_s, operators] = busy[{c.experiment, c.condition}];
    t.operators = static_cast<int>(operators.size());
    const auto& [unused_answers_s, unanswered_s] = unused[{c.experiment, c.condition}];
    t.busy_s = busy_s / t.runs;
    t.unused_answers_s = unused_answers_s / t.runs;
    t.unanswered_s = unanswered_s / t.runs;
    if (t.operators > 0 && t.wall_s > 0.0) {
      const double operator_hours = t.wall_s * t.operators / 3600.0;
      t.utilisation = busy_s / (t.wall_s * t.operators);
      t.successes_per_operator_hour = Successes(list) / operator_hours;
      if (busy_s > 0.0) t.successes_per_busy_hour = Successes(list) / (busy_s / 3600.0);
    }
    report.time.push_back(std::move(t));
  }
}

void AddGuidanceAndScenes(const std::vector<Run>& runs, Report& report) {
  std::map<std::string, std::vector<const Run*>> by_source;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const Run*>> by_scene;
  for (const Run& run : runs) {
    by_source[run.guidance].push_back(&run);
    by_scene[{run.scene, run.planner, run.condition}].push_back(&run);
  }
  for (const auto& [source, group] : by_source) {
    report.guidance.push_back(
        {source, static_cast<int>(group.size()), Describe(Column(group, &Run::proposed)),
         Describe(Column(group, &Run::successful)), Describe(Column(group, &Run::guidance_s))});
  }
  for (const auto& [key, group] : by_scene) {
    report.scenes.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key),
                             Proportion(Successes(group), static_cast<int>(group.size())),
                             Describe(Column(group, &Run::planning_s))});
  }
  // Scenes in natural order (paper-s2 before paper-s10), then planner, then condition.
  std::sort(report.scenes.begin(), report.scenes.end(), [](const SceneRow& a, const SceneRow& b) {
    if (a.scene != b.scene) return core::NaturalLess(a.scene, b.scene);
    return std::tie(a.planner, a.condition) < std::tie(b.planner, b.condition);
  });
}

void AddRobots(const std::vector<Run>& runs, const std::vector<Request>& requests,
               const std::vector<State>& states, Report& report) {
  std::map<std::string, RobotRow> robots;
  for (const Run& run : runs) {
    RobotRow& r = robots[run.robot_id];
    ++r.runs;
    r.idle_s += run.idle_s;
  }
  std::map<std::string, std::pair<double, int>> waits;  // robot -> summed wait, ended requests
  for (const Request& q : requests) {
    RobotRow& r = robots[q.robot_id];
    ++r.requests;
    if (q.ended_ns == 0) continue;  // still open
    const double wait = static_cast<double>(q.ended_ns - q.created_ns) * kNs;
    waits[q.robot_id].first += wait;
    ++waits[q.robot_id].second;
    r.longest_wait_s = std::max(r.longest_wait_s, wait);
    report.waits_s.push_back(wait);
  }
  std::map<std::string, std::pair<int64_t, int64_t>> window;  // robot -> first start, last end
  std::map<std::string, std::map<std::string, double>> in_state;
  for (const State& s : states) {
    auto [it, fresh] = window.emplace(s.robot_id, std::make_pair(s.start_ns, s.end_ns));
    if (!fresh) {
      it->second.first = std::min(it->second.first, s.start_ns);
      it->second.second = std::max(it->second.second, s.end_ns);
    }
    in_state[s.robot_id][s.state] += static_cast<double>(s.end_ns - s.start_ns) * kNs;
  }
  for (auto& [id, r] : robots) {
    r.robot_id = id;
    const auto [sum, ended] = waits[id];
    r.mean_wait_s = ended > 0 ? sum / ended : 0.0;
    auto w = window.find(id);
    if (w == window.end() || w->second.second <= w->second.first) continue;
    r.observed_s = static_cast<double>(w->second.second - w->second.first) * kNs;
    auto& t = in_state[id];
    r.planning_share = t["planning"] / r.observed_s;
    r.executing_share = t["executing"] / r.observed_s;
    r.waiting_share = t["waiting"] / r.observed_s;
    r.speculating_share = t["speculating"] / r.observed_s;
    r.no_work_share = std::max(
        0.0, 1.0 - r.planning_share - r.executing_share - r.waiting_share - r.speculating_share);
  }
  for (auto& [id, r] : robots) report.robots.push_back(r);
}

core::Status AddOperators(analytics::RunReader& reader, const analytics::RunSelection& selection,
                          const std::vector<Request>& requests,
                          const std::vector<UnansweredClaim>& claims, int64_t now_ns,
                          Report& report) {
  auto wall = reader.ExperimentWallNs(selection.experiment, now_ns);
  if (!wall.ok()) return wall.status();
  const double wall_s = static_cast<double>(*wall) * kNs;
  std::map<std::string, std::vector<const Request*>> answered;
  for (const Request& q : requests) {
    if (q.answered_ns != 0 && !q.operator_id.empty()) answered[q.operator_id].push_back(&q);
  }
  std::map<std::string, std::pair<int, double>> unanswered;  // operator -> claims, seconds
  for (const UnansweredClaim& c : claims) {
    auto& [count, seconds] = unanswered[c.operator_id];
    ++count;
    seconds += HeldSeconds(c);
    answered[c.operator_id];  // an operator who only gave requests back is listed too
  }
  for (auto& [id, list] : answered) {
    std::sort(list.begin(), list.end(),
              [](const Request* a, const Request* b) { return a->answered_ns < b->answered_ns; });
    OperatorRow o;
    o.operator_id = id;
    o.answered = static_cast<int>(list.size());
    o.wall_s = wall_s;
    double response = 0.0;
    for (size_t i = 0; i < list.size(); ++i) {
      const Request& q = *list[i];
      o.busy_s += BusySeconds(q);
      response += static_cast<double>(q.answered_ns - q.created_ns) * kNs;
      if (i > 0 && list[i - 1]->robot_id != q.robot_id) ++o.switches;
    }
    if (auto u = unanswered.find(id); u != unanswered.end()) {
      o.unanswered_claims = u->second.first;
      o.unanswered_s = u->second.second;
      o.busy_s += o.unanswered_s;
    }
    o.utilisation = wall_s > 0.0 ? o.busy_s / wall_s : 0.0;
    if (o.answered > 0) {
      o.mean_response_s = response / o.answered;
      o.time_per_answer_s = o.busy_s / o.answered;
    }
    report.operators.push_back(o);
  }
  return core::Status::Ok();
}

core::Status AddTimelines(analytics::RunReader& reader, const analytics::RunSelection& selection,
                          const std::vector<Request>& requests,
                          const std::vector<UnansweredClaim>& claims,
                          const std::vector<State>& states, int max_timelines, Report& report) {
  auto jobs = reader.JobGroups(selection);
  if (!jobs.ok()) return jobs.status();
  std::vector<std::string> titles;
  std::map<std::string, size_t> group_of;  // job id -> group
  std::string last_key;
  for (const analytics::JobGroupRecord& j : *jobs) {
    const std::string key =
        fmt::format("{}/{}/{}/{}", j.experiment_id, j.condition, j.repetition, j.group);
    if (key != last_key) {
      titles.push_back(fmt::format("{} #{} / {} / repetition {} / group {}", j.experiment,
                                   j.experiment_id, j.condition, j.repetition, j.group));
      last_key = key;
    }
    group_of[j.job_id] = titles.size() - 1;
  }
  // One pass over states, requests and unanswered claims, bucketed by group.
  std::vector<std::vector<const State*>> group_states(titles.size());
  std::vector<std::vector<const Request*>> group_requests(titles.size());
  std::vector<std::vector<const UnansweredClaim*>> group_claims(titles.size());
  for (const UnansweredClaim& c : claims) {
    if (auto g = group_of.find(c.job_id); g != group_of.end())
      group_claims[g->second].push_back(&c);
  }
  for (const State& st : states) {
    if (auto g = group_of.find(st.job_id); g != group_of.end())
      group_states[g->second].push_back(&st);
  }
  for (const Request& q : requests) {
    if (q.answered_ns == 0) continue;
    if (auto g = group_of.find(q.job_id); g != group_of.end())
      group_requests[g->second].push_back(&q);
  }
  auto claimed = [](const Request* q) {
    return q->claimed_ns != 0 ? q->claimed_ns : q->answered_ns;
  };
  for (size_t g = 0; g < titles.size(); ++g) {
    if (group_states[g].empty() && group_requests[g].empty() && group_claims[g].empty())
      continue;  // nothing recorded
    if (static_cast<int>(report.timelines.size()) >= max_timelines) {
      ++report.timelines_left_out;
      continue;
    }
    int64_t start = INT64_MAX, end = INT64_MIN;
    std::set<std::string> lanes;
    for (const State* st : group_states[g]) {
      start = std::min(start, st->start_ns);
      end = std::max(end, st->end_ns);
      lanes.insert(st->robot_id);
    }
    for (const Request* q : group_requests[g]) {
      start = std::min(start, claimed(q));
      end = std::max(end, q->answered_ns);
    }
    for (const UnansweredClaim* c : group_claims[g]) {
      start = std::min(start, c->claimed_ns);
      end = std::max(end, c->released_ns);
    }
    auto at = [&](int64_t ns) { return static_cast<double>(ns - start) * kNs; };
    Timeline t;
    t.title = titles[g];
    t.length_s = at(end);
    t.lanes.assign(lanes.begin(), lanes.end());
    for (const State* st : group_states[g]) {
      if (st->state == "planning" || st->state == "executing" || st->state == "waiting" ||
          st->state == "speculating")
        t.segments.push_back({st->robot_id, st->state, at(st->start_ns), at(st->end_ns)});
    }
    for (const Request* q : group_requests[g]) {
      t.segments.push_back({"operator", q->robot_id, at(claimed(q)), at(q->answered_ns)});
    }
    // The operator's focus on a request it let go unanswered was focus all the same.
    for (const UnansweredClaim* c : group_claims[g]) {
      t.segments.push_back({"operator", c->robot_id, at(c->claimed_ns), at(c->released_ns)});
    }
    report.timelines.push_back(std::move(t));
  }
  return core::Status::Ok();
}

Difference Diff(const std::string& metric, const std::vector<double>& a,
                const std::vector<double>& b) {
  const double ma = core::Mean(a), mb = core::Mean(b);
  return {metric, ma, mb, ma - mb, core::MeanDifferenceInterval(a, b)};
}

Difference RateDiff(const std::vector<const Run*>& a, const std::vector<const Run*>& b) {
  const int sa = Successes(a), sb = Successes(b);
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
  const double pa = na ? static_cast<double>(sa) / na : 0.0;
  const double pb = nb ? static_cast<double>(sb) / nb : 0.0;
  return {"success_rate", pa, pb, pa - pb, core::ProportionDifferenceInterval(sa, na, sb, nb)};
}

std::vector<const Run*> WithTimeSplit(const std::vector<const Run*>& runs) {
  std::vector<const Run*> split;
  for (const Run* r : runs) {
    if (r->has_time_split) split.push_back(r);
  }
  return split;
}

core::Result<Comparison> Compare(const std::vector<Run>& runs, const std::string& a_name,
                                 const std::string& b_name) {
  std::vector<const Run*> a, b;
  for (const Run& r : runs) {
    if (r.condition == a_name) a.push_back(&r);
    if (r.condition == b_name) b.push_back(&r);
  }
  for (const auto& [name, list] : {std::pair{a_name, &a}, std::pair{b_name, &b}}) {
    if (list->empty())
      return core::Status::Error("--compare: condition '" + name + "' has no finished runs");
  }
  Comparison c;
  c.a = a_name;
  c.b = b_name;
  c.overall = {
      RateDiff(a, b),
      Diff("guidance_s", Column(a, &Run::guidance_s), Column(b, &Run::guidance_s)),
      Diff("planning_s", Column(a, &Run::planning_s), Column(b, &Run::planning_s)),
      Diff("idle_s", Column(a, &Run::idle_s), Column(b, &Run::idle_s)),
      Diff("actions_proposed", Column(a, &Run::proposed), Column(b, &Run::proposed)),
      Diff("actions_successful", Column(a, &Run::successful), Column(b, &Run::successful))};
  // Where the robots' time went, over the runs whose records split it (both sides need some): the
  // paper's idle time (waiting while the operator served others) and the idle time with nothing
  // to compute (docs/metrics.md).
  const std::vector<const Run*> split_a = WithTimeSplit(a), split_b = WithTimeSplit(b);
  if (!split_a.empty() && !split_b.empty()) {
    c.overall.push_back(Diff("paper_idle_s", Column(split_a, &Run::paper_idle_s),
                             Column(split_b, &Run::paper_idle_s)));
    c.overall.push_back(
        Diff("no_work_s", Column(split_a, &Run::no_work_s), Column(split_b, &Run::no_work_s)));
    c.overall.push_back(Diff("speculating_s", Column(split_a, &Run::speculating_s),
                             Column(split_b, &Run::speculating_s)));
  }
  std::map<std::string, std::pair<std::vector<const Run*>, std::vector<const Run*>>> scenes;
  for (const Run* r : a) scenes[r->scene].first.push_back(r);
  for (const Run* r : b) scenes[r->scene].second.push_back(r);
  for (const auto& [scene, pair] : scenes) {
    if (pair.first.empty() || pair.second.empty()) continue;
    c.scenes.push_back({scene, RateDiff(pair.first, pair.second),
                        Diff("planning_s", Column(pair.first, &Run::planning_s),
                             Column(pair.second, &Run::planning_s))});
  }
  return c;
}

}  // namespace

Stat Describe(const std::vector<double>& values) {
  return {static_cast<int>(values.size()), core::Mean(values), core::SampleStdDev(values),
          core::MeanInterval(values)};
}

void FailureCounts::Add(const std::string& failure) {
  if (failure == "planning") {
    ++planning;
  } else if (failure == "execution") {
    ++execution;
  } else if (failure == "time_limit") {
    ++time_outs;
  } else {
    ++other;
  }
}

Rate Proportion(int successes, int trials) {
  return {successes, trials, trials > 0 ? static_cast<double>(successes) / trials : 0.0,
          core::WilsonInterval(successes, trials)};
}

core::Result<Report> BuildReport(analytics::Database& db, const ReportQuery& query) {
  analytics::RunReader reader(db);
  const analytics::RunSelection selection{query.experiment, query.condition};
  Report report;
  auto experiments = reader.Experiments(query.experiment);
  if (!experiments.ok()) return experiments.status();
  if (experiments->empty()) {
    auto names = reader.ExperimentNames();
    const std::string known = names.ok() ? fmt::format("{}", fmt::join(*names, ", ")) : "";
    if (query.experiment.empty()) return core::Status::Error("the database has no experiments yet");
    return core::Status::Error("no experiment named '" + query.experiment + "'" +
                               (known.empty() ? "" : "; the database has: " + known));
  }
  for (const analytics::ExperimentName& e : *experiments)
    report.experiments.push_back(e.name + " #" + std::to_string(e.id));
  const int64_t now = query.now_ns != 0 ? query.now_ns : core::UnixTimeNs();
  auto runs = LoadRuns(reader, selection);
  if (!runs.ok()) return runs.status();
  if (core::Status s = AddConditions(reader, selection, *runs, report); !s.ok()) return s;
  if (!query.condition.empty() && report.conditions.empty()) {
    return core::Status::Error("no condition named '" + query.condition +
                               "' in the selected experiments");
  }
  AddGuidanceAndScenes(*runs, report);
  AddBackends(*runs, report);
  auto requests = reader.Requests(selection);
  if (!requests.ok()) return requests.status();
  auto claims = reader.UnansweredClaims(selection);
  if (!claims.ok()) return claims.status();
  auto states = reader.States(selection, now);
  if (!states.ok()) return states.status();
  AddRobots(*runs, *requests, *states, report);
  AddTimeSplit(*runs, *requests, *claims, report);
  if (core::Status s = AddOperators(reader, selection, *requests, *claims, now, report); !s.ok())
    return s;
  if (core::Status s =
          AddTimelines(reader, selection, *requests, *claims, *states, query.max_timelines, report);
      !s.ok()) {
    return s;
  }
  if (!query.compare_a.empty()) {
    auto c = Compare(*runs, query.compare_a, query.compare_b);
    if (!c.ok()) return c.status();
    report.comparison = std::move(c).value();
  }
  return report;
}

}  // namespace gf::reports
