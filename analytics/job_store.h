// JobStore: the experiments' ledger in the database (docs/schema.md) - experiments, conditions,
// jobs, their results and interruptions, and the submissions waiting for `guidefleet serve` - as
// typed records with named fields. All the SQL about jobs is here; orchestrator/ledger.h keeps the
// rules (what resuming means, which attempt counts, how a result is read).
//
// One connection of its own: not thread-safe (its owner, the experiment runner, turns it). Writes
// that belong together (a job's result and its status) are one transaction.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <analytics/database.h>
#include <core/status.h>

namespace gf::analytics {

struct ExperimentRecord {
  std::string name;
  std::string file;    // the experiment file, "built-in" or "serve"
  std::string config;  // the file's text as given
  uint64_t seed = 0;
  int64_t started_ns = 0;
};

struct ConditionRecord {
  int64_t experiment_id = 0;
  std::string name;
  int robots = 1;
  std::string guidance;
  std::string planner;
  double time_limit_s = 0.0;
  double push_time_limit_s = 0.0;
  std::string budget_clock;
  std::string operator_kind;
  std::string policy;
  std::string physics = "fast";
};

struct ConditionName {
  int64_t id = 0;
  std::string name;
};

struct JobRecord {
  std::string id;
  int64_t experiment_id = 0;
  int64_t condition_id = 0;
  int group = 0;
  int repetition = 0;
  std::string scene_name;
  std::string scene_json;
  uint64_t seed = 0;
};

struct JobState {
  std::string id;
  std::string status;  // pending, running, done, interrupted
  int attempts = 0;
};

struct JobResultRecord {
  std::string job_id;
  int attempt = 0;
  std::string robot_id;
  bool success = false;
  std::string failure;  // empty on success
  double planning_time_s = 0.0;
  double guidance_time_s = 0.0;
  double idle_time_s = 0.0;
  int64_t actions_proposed = 0;
  int64_t actions_succeeded = 0;
  std::string result_json;
  int64_t recorded_ns = 0;
};

struct PlanningCallRecord {
  std::string phase;  // approach, push, reach
  std::string planner;
  double duration_s = 0.0;
  std::string result;
};

struct SubmissionRecord {
  int64_t id = 0;  // assigned by the database
  int64_t submitted_ns = 0;
  std::string scene_name;
  std::string scene_json;
  std::string guidance;
  std::string planner;
  double time_limit_s = 0.0;
  double push_time_limit_s = 0.0;
  std::string budget_clock;
  uint64_t seed = 0;
  std::string physics = "fast";
};

// One finished job's figures for the paper's Table II, with its condition's name.
struct ConditionResultRecord {
  std::string condition;
  bool success = false;
  double guidance_time_s = 0.0;
  double planning_time_s = 0.0;
  double idle_time_s = 0.0;
};

class JobStore {
 public:
  static core::Result<std::unique_ptr<JobStore>> Open(const std::filesystem::path& path);

  // Groups the writes until Commit (or Rollback) into one transaction.
  core::Status Begin();
  core::Status Commit();
  void Rollback();

  // The newest experiment of this name that did not finish; nullopt when there is none.
  core::Result<std::optional<int64_t>> FindUnfinishedExperiment(const std::string& name);
  // A new experiment, "running"; returns its id.
  core::Result<int64_t> AddExperiment(const ExperimentRecord& r);
  core::Status SetExperimentRunning(int64_t experiment_id);
  core::Status FinishExperiment(int64_t experiment_id, const std::string& status, int64_t at_ns);

  core::Result<int64_t> AddCondition(const ConditionRecord& r);
  core::Result<std::vector<ConditionName>> Conditions(int64_t experiment_id);

  // A new job, "pending"; refused when its id is taken.
  core::Status AddJob(const JobRecord& r);
  core::Result<std::vector<JobState>> JobStates(int64_t experiment_id);
  core::Status MarkJobRunning(const std::string& job_id, const std::string& robot_id, int attempts,
                              int64_t at_ns);
  // The result of an attempt (replacing an earlier record of the same attempt), its planning
  // calls, and the job marked done, in one transaction.
  core::Status SaveResult(const JobResultRecord& r, const std::vector<PlanningCallRecord>& calls);
  // Records why `attempt` of the job was interrupted and sets its status.
  core::Status RecordInterruption(const std::string& job_id, int attempt,
                                  const std::string& robot_id, const std::string& reason,
                                  int64_t at_ns, const std::string& status);
  // The same for the job's latest attempt, on the robot the database says ran it.
  core::Status RecordInterruptionOfLatestAttempt(const std::string& job_id,
                                                 const std::string& reason, int64_t at_ns);
  // What an orchestrator that stopped without closing its record left open, closed at `at_ns`
  // by the run that resumed it: the job's requests neither answered nor withdrawn are withdrawn
  // with `reason`.
  core::Status WithdrawOpenRequests(const std::string& job_id, const std::string& reason,
                                    int64_t at_ns);
  // Every worker membership and robot state interval begun before `before_ns` and still open ends
  // at `at_ns` (the workers that are still alive join the resumed run again).
  core::Status EndOpenMemberships(int64_t before_ns, int64_t at_ns);

  core::Status Submit(const SubmissionRecord& r);
  // The first `limit` queued submissions, oldest first.
  core::Result<std::vector<SubmissionRecord>> QueuedSubmissions(size_t limit);
  // The submission will not run (status "refused").
  core::Status RefuseSubmission(int64_t submission_id);
  // The submission becomes `job` (added pending), in one transaction.
  core::Status TakeSubmission(int64_t submission_id, const JobRecord& job);

  // Every done job's result (its latest attempt) in the experiment, by condition, in order.
  core::Result<std::vector<ConditionResultRecord>> ConditionResults(int64_t experiment_id);

 private:
  explicit JobStore(std::unique_ptr<Database> db) : db_(std::move(db)) {}
  std::unique_ptr<Database> db_;
};

}  // namespace gf::analytics
