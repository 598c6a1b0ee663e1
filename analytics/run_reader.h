// RunReader: what the reports read from the database (docs/schema.md), as typed records with named
// fields - finished runs, conditions, request lifecycles, robot state intervals, experiments and
// their job groups. All the reports' SQL is here; reports/ computes the figures from the records.
//
// A selection picks experiments by name and conditions by name; an empty name selects all. Reads
// only; not thread-safe (one Database connection).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <analytics/database.h>
#include <core/status.h>

namespace gf::analytics {

struct RunSelection {
  std::string experiment;  // "" : every experiment
  std::string condition;   // "" : every condition
};

struct ExperimentName {
  int64_t id = 0;
  std::string name;
};

// A finished job's latest attempt, with its experiment and condition.
struct RunRecord {
  std::string experiment;
  std::string condition;
  std::string guidance;       // the condition's guidance
  std::string operator_kind;  // the experiment's operator (synthetic, human)
  std::string planner;
  std::string scene;
  std::string robot_id;
  bool success = false;
  std::string failure;
  double guidance_time_s = 0.0;
  double planning_time_s = 0.0;
  double idle_time_s = 0.0;
  int64_t actions_proposed = 0;
  int64_t actions_succeeded = 0;
  std::string backend;            // from the result record; "sim" when it has none
  std::string execution_failure;  // from the result record; empty when it has none
  std::string job_id;
  int64_t assigned_ns = 0;  // when the job was last assigned, and when it finished
  int64_t finished_ns = 0;
  // The result record's `time_split` and `requests` (docs/metrics.md); NaN (`has_time_split`
  // false) for records written before they existed.
  bool has_time_split = false;
  double planning_s = 0.0, executing_s = 0.0, speculating_s = 0.0, idle_s = 0.0;
  double paper_idle_s = 0.0, operator_s = 0.0;
  int64_t lookaheads_used = 0, lookaheads_replaced = 0, lookaheads_discarded = 0;
  bool solved_while_waiting = false;
  // The options it ran with (the record's `overlap` and `execution`), e.g. "lookahead speculate
  // suggest realtime"; empty for none, or for records written before they existed.
  std::string options;
};

struct ConditionInfoRecord {
  std::string experiment;
  std::string condition;
  std::string guidance;
  std::string operator_kind;
  std::string planner;
  int robots = 0;
  int unfinished_jobs = 0;  // jobs not done (interrupted, or never run)
};

// One guidance request's instants; 0 where it has none (yet).
struct RequestTimesRecord {
  std::string job_id;
  std::string robot_id;
  std::string operator_id;  // "" when nobody claimed it
  int64_t created_ns = 0;
  int64_t claimed_ns = 0;
  int64_t answered_ns = 0;
  int64_t ended_ns = 0;  // delivered, else answered, else withdrawn
  bool used = false;     // its robot acted on the answer and reported the outcome
};

// A claim that ended without an answer (unanswered_claims), with its request's job and robot
// and what became of the request.
struct UnansweredClaimTimesRecord {
  std::string job_id;
  std::string robot_id;
  std::string operator_id;
  int64_t claimed_ns = 0;
  int64_t released_ns = 0;
  std::string why;
  bool request_answered = false;  // someone answered it later
  bool request_used = false;      // and its robot acted on the answer
};

// A robot's recorded state from start to end (an open interval ends at the reader's `now_ns`).
struct StateIntervalRecord {
  std::string robot_id;
  std::string job_id;
  std::string state;
  int64_t start_ns = 0;
  int64_t end_ns = 0;
};

// A job with the group it ran in (experiment, condition, repetition, group).
struct JobGroupRecord {
  std::string job_id;
  std::string experiment;
  int64_t experiment_id = 0;
  std::string condition;
  int repetition = 0;
  int group = 0;
};

class RunReader {
 public:
  // `db` must outlive the reader.
  explicit RunReader(Database& db) : db_(db) {}

  // Experiments named `name` ("" : all), in id order.
  core::Result<std::vector<ExperimentName>> Experiments(const std::string& name);
  // Every experiment name in the database, sorted.
  core::Result<std::vector<std::string>> ExperimentNames();
  // Finished runs, by experiment, condition and job id.
  core::Result<std::vector<RunRecord>> Runs(const RunSelection& s);
  core::Result<std::vector<ConditionInfoRecord>> Conditions(const RunSelection& s);
  // Requests of the selected jobs, by creation.
  core::Result<std::vector<RequestTimesRecord>> Requests(const RunSelection& s);
  // Claims on the selected jobs' requests that ended unanswered, by claim.
  core::Result<std::vector<UnansweredClaimTimesRecord>> UnansweredClaims(const RunSelection& s);
  // State intervals of the selected jobs, by robot and start.
  core::Result<std::vector<StateIntervalRecord>> States(const RunSelection& s, int64_t now_ns);
  // The summed wall time of the experiments named `name` ("" : all); running ones up to `now_ns`.
  core::Result<int64_t> ExperimentWallNs(const std::string& name, int64_t now_ns);
  // The selected jobs with their groups, by experiment, condition, repetition, group and id.
  core::Result<std::vector<JobGroupRecord>> JobGroups(const RunSelection& s);

 private:
  Database& db_;
};

}  // namespace gf::analytics
