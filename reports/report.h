// Report: what happened in the runs recorded in a guidefleet database, for fleet managers and
// researchers (docs/metrics.md defines every figure). BuildReport reads it from the database;
// report_json/text/csv/html write it. Times are seconds.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <analytics/database.h>
#include <core/statistics.h>
#include <core/status.h>

namespace gf::reports {

struct Stat {  // a sample: its size, mean, sample sd and the 95% interval of the mean
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;
  core::Interval ci;
};
Stat Describe(const std::vector<double>& values);

struct Rate {  // a proportion with its 95% Wilson interval
  int successes = 0;
  int trials = 0;
  double rate = 0.0;
  core::Interval ci;
};
Rate Proportion(int successes, int trials);

// One finished run (a job's last attempt) as the report sees it.
struct Run {
  std::string experiment;
  std::string condition;
  std::string guidance;  // the condition's; "operator:synthetic" / "operator:human" for operators
  std::string planner;
  std::string scene;
  std::string robot_id;
  bool success = false;
  std::string failure;  // planning, execution, time_limit, cancelled; empty on success
  double guidance_s = 0.0;
  double planning_s = 0.0;
  double idle_s = 0.0;
  int proposed = 0;
  int successful = 0;
  std::string backend;            // "sim", "ros2" (runs recorded before backends: "sim")
  std::string execution_failure;  // missed_goal, hit_shelf, ...; empty unless failure = execution
  std::string job_id;
  int64_t assigned_ns = 0, finished_ns = 0;
  // The record's time split (analytics::RunRecord); only when has_time_split.
  bool has_time_split = false;
  double planning_only_s = 0.0, executing_s = 0.0, speculating_s = 0.0, no_work_s = 0.0;
  double paper_idle_s = 0.0, operator_s = 0.0;
  int lookaheads_used = 0, lookaheads_replaced = 0, lookaheads_discarded = 0;
  bool solved_while_waiting = false;
  std::string options;  // analytics::RunRecord::options
};

// How the failed runs of a group failed: planning, execution, time-out, anything else.
struct FailureCounts {
  int planning = 0, execution = 0, time_outs = 0, other = 0;
  // Counts one failed run's failure ("planning", "execution", "time_limit", or other).
  void Add(const std::string& failure);
};

struct ConditionRow {
  std::string experiment;
  std::string condition;
  std::string guidance;
  std::string planner;
  int robots = 0;
  Rate success;
  Stat guidance_s, planning_s, idle_s;
  FailureCounts failures;
  int interrupted = 0;  // jobs that never finished (their worker died, the run was stopped)
  std::vector<double> guidance_values, planning_values, idle_values;  // for comparisons
  std::vector<double> proposed_values, successful_values;
};

// Where a condition's robots spent their runs and what that asked of the operators
// (docs/metrics.md), over the runs whose records split their time.
struct TimeRow {
  std::string experiment;
  std::string condition;
  int runs = 0;
  // What its runs ran with ("lookahead speculate suggest realtime", "-" for none; "mixed" when
  // they differ).
  std::string options;
  // Per run: planning (every planning call, budget clock), executing, waiting for an answer, of
  // it speculating (planning the reach meanwhile) and idle (nothing to compute), the paper's
  // planner idle time (waiting while no operator was on the request) and the operators' time on
  // its answers.
  Stat planning_s, executing_s, waiting_s, speculating_s, idle_s, paper_idle_s, operator_s;
  int lookaheads_used = 0, lookaheads_replaced = 0, lookaheads_discarded = 0;
  int solved_while_waiting = 0;
  // (neglect time + interaction time) / interaction time (Olsen & Wood 2004): neglect = planning
  // + executing, interaction = the operators' time; 0 when no operator time was spent.
  double fan_out = 0.0;
  double wall_s = 0.0;       // from its first job's assignment to its last job's end
  int operators = 0;         // operators who answered its requests
  double utilisation = 0.0;  // their time (claims answered or not) over wall_s x operators
  double successes_per_operator_hour = 0.0;
  // Successes over the hours the operators spent on its requests (busy, not present): what an
  // hour of operator attention bought, which the robots' cores do not stretch as they do wall_s.
  double successes_per_busy_hour = 0.0;
  // The operators' time on its requests (answered or not), and of it the time on requests whose
  // answer no robot acted on: answered and then dropped (a stale look-ahead, one whose push
  // failed, one left when the run ended) or never answered (claims given back, then withdrawn).
  // Per run, in seconds.
  double busy_s = 0.0, unused_answers_s = 0.0, unanswered_s = 0.0;
};

struct GuidanceRow {  // Table I, per guidance source
  std::string source;
  int runs = 0;
  Stat proposed, successful, guidance_s;
};

struct SceneRow {  // Fig. 6, per scene, planner and condition
  std::string scene;
  std::string planner;
  std::string condition;
  Rate success;
  Stat planning_s;
};

// The paper's real-robot table, per robot backend and guidance source: how runs ended.
struct BackendRow {
  std::string backend;
  std::string source;
  Rate success;
  FailureCounts failures;
  // Execution failures by kind ("hit_shelf", "missed_goal", ...), by kind name.
  std::map<std::string, int> execution_kinds;
};

struct RobotRow {
  std::string robot_id;
  int runs = 0;
  double idle_s = 0.0;  // summed planner idle time of its runs
  int requests = 0;
  double mean_wait_s = 0.0, longest_wait_s = 0.0;
  // Shares of its observed time (from its first state to its last): planning, executing, waiting
  // for the operator, and without work (idle, or between jobs).
  double observed_s = 0.0;
  double planning_share = 0.0, executing_share = 0.0, waiting_share = 0.0, speculating_share = 0.0,
         no_work_share = 0.0;
};

struct OperatorRow {
  std::string operator_id;
  int answered = 0;
  // Claim to answer, summed, and the claims that ended unanswered (given back, put off, lapsed,
  // or the request withdrawn while held): the operator's time on them too.
  double busy_s = 0.0;
  int unanswered_claims = 0;
  double unanswered_s = 0.0;  // of busy_s
  double wall_s = 0.0;        // the selected experiments' wall time
  double utilisation = 0.0;
  double mean_response_s = 0.0;    // request to answer
  int switches = 0;                // consecutive answers to different robots
  double time_per_answer_s = 0.0;  // busy_s / answered: an answer's cost, unanswered thought in
};

struct Difference {  // a - b with its 95% interval
  std::string metric;
  double a = 0.0, b = 0.0, difference = 0.0;
  core::Interval ci;
};

struct Comparison {
  std::string a, b;  // condition names
  std::vector<Difference> overall;
  struct PerScene {
    std::string scene;
    Difference success, planning_s;
  };
  std::vector<PerScene> scenes;
};

struct Segment {     // part of a timeline, seconds from the group's start
  std::string lane;  // robot id, or "operator"
  std::string kind;  // planning, executing, waiting, idle; for the operator: the robot served
  double start_s = 0.0, end_s = 0.0;
};

struct Timeline {
  std::string title;  // experiment / condition / repetition / group
  double length_s = 0.0;
  std::vector<std::string> lanes;
  std::vector<Segment> segments;
};

struct Report {
  std::string database;
  std::vector<std::string> experiments;  // "name #id"
  std::vector<ConditionRow> conditions;
  std::vector<TimeRow> time;
  std::vector<GuidanceRow> guidance;
  std::vector<SceneRow> scenes;
  std::vector<BackendRow> backends;
  std::vector<RobotRow> robots;
  std::vector<OperatorRow> operators;
  std::optional<Comparison> comparison;
  std::vector<double> waits_s;  // every answered or withdrawn request's wait
  std::vector<Timeline> timelines;
  int timelines_left_out = 0;
};

struct ReportQuery {
  std::string experiment;  // a name: every run of it; empty: every experiment
  std::string condition;   // empty: every condition
  std::string compare_a, compare_b;
  int max_timelines = 8;
  // Now on the record's clock, where intervals still open end (a live report); 0: the system
  // clock's now (a scale model's record runs slower than it).
  int64_t now_ns = 0;
};

// Refused with the reason when the database cannot be read or a named experiment, condition or
// compared condition has no runs.
core::Result<Report> BuildReport(analytics::Database& db, const ReportQuery& query);

}  // namespace gf::reports
