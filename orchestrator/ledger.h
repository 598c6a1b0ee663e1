// Ledger: the experiment's jobs and their fate, kept in the database so that a crashed run can be
// resumed (`guidefleet run EXP --resume`) without repeating completed jobs. A job is done exactly
// when its result is committed, in the same transaction as its status. The rules live here (what
// resuming means, which figures a result gives); the SQL is the JobStore's (analytics/). Not
// thread-safe: the experiment runner owns it.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <analytics/job_store.h>
#include <core/clock.h>
#include <orchestrator/experiment.h>
#include <orchestrator/job_order.h>

namespace gf::orchestrator {

struct JobSpec {
  std::string id;  // "<condition>/r<repetition>/g<group>/<index>-<scene>"
  size_t condition = 0;
  int group = 0;
  int repetition = 0;
  size_t scene_index = 0;  // into the condition's scenes
  std::string scene_name;
  std::string scene_json;
  uint64_t seed = 0;
  std::string status = "pending";  // pending, running, done, interrupted
  int attempts = 0;
};

// Every job of the experiment: each condition's scenes, per repetition, dealt in order into groups
// of `robots` that run together. Job k (over the whole experiment) gets seed `experiment.seed + k`.
std::vector<JobSpec> ExpandJobs(const Experiment& experiment);

// Queues a job for a running `guidefleet serve` (the submission is picked up within a second).
core::Status Submit(analytics::JobStore& store, const core::Scene& scene,
                    const JobSettings& settings, uint64_t seed,
                    const core::Clock& clock = core::SystemClock());

class Ledger {
 public:
  // `clock` stamps what the ledger records and must outlive it.
  static core::Result<std::unique_ptr<Ledger>> Open(const std::filesystem::path& db,
                                                    const core::Clock& clock = core::SystemClock());

  // A new experiment with its conditions and jobs; or, resuming, the newest unfinished experiment
  // of this name, its jobs' statuses loaded into `jobs` (running ones count as interrupted; worker
  // memberships and robot states the stopped orchestrator left open end now, and the interrupted
  // jobs' requests still open when the run finishes are withdrawn "the orchestrator stopped").
  core::Result<int64_t> Begin(const Experiment& experiment, std::vector<JobSpec>& jobs,
                              bool resume);
  core::Status MarkRunning(const JobSpec& job, const std::string& robot_id);
  // Records the result (job_results, planning_calls) and marks the job done, in one transaction.
  // `operator_time_s`, when set, is the job's guidance time (the operators' claim-to-answer time);
  // otherwise the result's own guidance time is kept (automatic guidance sources).
  core::Status MarkDone(const JobSpec& job, const std::string& robot_id,
                        const std::string& result_json, std::optional<double> operator_time_s);
  core::Status MarkInterrupted(const JobSpec& job, const std::string& robot_id,
                               const std::string& reason);
  core::Status Finish(int64_t experiment_id, const std::string& status);

  // `guidefleet serve`: one experiment row for the session, and jobs taken from `submissions`.
  core::Result<int64_t> BeginService(const std::string& name);
  // Takes the first `limit` queued submissions (oldest first), turning each into a pending job of
  // the service; `settings` gets what the workers need to run them. The others stay queued, in the
  // database, until asked for.
  core::Status TakeSubmissions(std::vector<JobSpec>& jobs, std::vector<JobSettings>& settings,
                               size_t limit);

  analytics::JobStore& store() { return *store_; }

 private:
  Ledger(std::unique_ptr<analytics::JobStore> store, const core::Clock& clock)
      : store_(std::move(store)), clock_(clock), opened_ns_(clock.NowNs()) {}
  std::unique_ptr<analytics::JobStore> store_;
  const core::Clock& clock_;
  // When it opened: a resumed run closes what was left open before (Begin).
  int64_t opened_ns_;
  // Resuming: the jobs the stopped orchestrator was running (their open requests close at Finish).
  std::vector<std::string> interrupted_;
  std::map<size_t, int64_t> condition_ids_;
  int64_t experiment_id_ = 0;
};

// The paper's Table II rows for one experiment, per condition.
struct ConditionSummary {
  std::string condition;
  int runs = 0;
  int successes = 0;
  std::vector<double> guidance_s, planning_s, idle_s;
};

core::Result<std::vector<ConditionSummary>> Summarize(analytics::JobStore& store,
                                                      int64_t experiment_id);

}  // namespace gf::orchestrator
