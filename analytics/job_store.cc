#include <algorithm>
#include <cstdint>

#include <analytics/job_store.h>

namespace gf::analytics {
namespace {

Value NullIfEmpty(const std::string& s) { return s.empty() ? Value(nullptr) : Value(s); }
int64_t Signed(uint64_t v) { return static_cast<int64_t>(v); }

}  // namespace

core::Result<std::unique_ptr<JobStore>> JobStore::Open(const std::filesystem::path& path) {
  auto db = Database::Open(path);
  if (!db.ok()) return db.status();
  return std::unique_ptr<JobStore>(new JobStore(std::move(db).value()));
}

core::Status JobStore::Begin() { return db_->Begin(); }
core::Status JobStore::Commit() { return db_->Commit(); }
void JobStore::Rollback() { (void)db_->Execute("ROLLBACK"); }

core::Result<std::optional<int64_t>> JobStore::FindUnfinishedExperiment(const std::string& name) {
  auto rows = db_->Query(
      "SELECT id FROM experiments WHERE name = ? AND status != 'finished' ORDER BY id DESC "
      "LIMIT 1",
      {name});
  if (!rows.ok()) return rows.status();
  if (rows->empty()) return std::optional<int64_t>();
  return std::optional<int64_t>(AsInt((*rows)[0][0]));
}

core::Result<int64_t> JobStore::AddExperiment(const ExperimentRecord& r) {
  core::Status s = db_->Execute(
      "INSERT INTO experiments (name, file, config, seed, started_ns, status) "
      "VALUES (?, ?, ?, ?, ?, 'running')",
      {r.name, r.file, r.config, Signed(r.seed), r.started_ns});
  if (!s.ok()) return s;
  return db_->LastInsertId();
}

core::Status JobStore::SetExperimentRunning(int64_t experiment_id) {
  return db_->Execute("UPDATE experiments SET status = 'running' WHERE id = ?", {experiment_id});
}

core::Status JobStore::FinishExperiment(int64_t experiment_id, const std::string& status,
                                        int64_t at_ns) {
  return db_->Execute("UPDATE experiments SET status = ?, finished_ns = ? WHERE id = ?",
                      {status, at_ns, experiment_id});
}

core::Result<int64_t> JobStore::AddCondition(const ConditionRecord& r) {
  core::Status s = db_->Execute(
      "INSERT INTO conditions (experiment_id, name, robots, guidance, planner, time_limit_s, "
      "push_time_limit_s, budget_clock, operator_kind, policy, physics) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
      {r.experiment_id, r.name, int64_t{r.robots}, r.guidance, r.planner, r.time_limit_s,
       r.push_time_limit_s, r.budget_clock, r.operator_kind, r.policy, r.physics});
  if (!s.ok()) return s;
  return db_->LastInsertId();
}

core::Result<std::vector<ConditionName>> JobStore::Conditions(int64_t experiment_id) {
  auto rows =
      db_->Query("SELECT id, name FROM conditions WHERE experiment_id = ?", {experiment_id});
  if (!rows.ok()) return rows.status();
  std::vector<ConditionName> out;
  for (const Row& row : *rows) out.push_back({AsInt(row[0]), AsText(row[1])});
  return out;
}

core::Status JobStore::AddJob(const JobRecord& r) {
  return db_->Execute(
      "INSERT INTO jobs (id, experiment_id, condition_id, group_index, repetition, scene_name, "
      "scene_json, seed, status) VALUES (?, ?, ?, ?, ?, ?, ?, ?, 'pending')",
      {r.id, r.experiment_id, r.condition_id, int64_t{r.group}, int64_t{r.repetition}, r.scene_name,
       r.scene_json, Signed(r.seed)});
}

core::Result<std::vector<JobState>> JobStore::JobStates(int64_t experiment_id) {
  auto rows =
      db_->Query("SELECT id, status, attempts FROM jobs WHERE experiment_id = ?", {experiment_id});
  if (!rows.ok()) return rows.status();
  std::vector<JobState> out;
  for (const Row& row : *rows) {
    out.push_back({AsText(row[0]), AsText(row[1]), static_cast<int>(AsInt(row[2]))});
  }
  return out;
}

core::Status JobStore::MarkJobRunning(const std::string& job_id, const std::string& robot_id,
                                      int attempts, int64_t at_ns) {
  return db_->Execute(
      "UPDATE jobs SET status = 'running', robot_id = ?, attempts = ?, assigned_ns = ? "
      "WHERE id = ?",
      {robot_id, int64_t{attempts}, at_ns, job_id});
}

core::Status JobStore::SaveResult(const JobResultRecord& r,
                                  const std::vector<PlanningCallRecord>& calls) {
  if (core::Status s = db_->Begin(); !s.ok()) return s;
  core::Status s = db_->Execute(
      "INSERT OR REPLACE INTO job_results (job_id, attempt, robot_id, success, failure, "
      "planning_time_s, guidance_time_s, idle_time_s, actions_proposed, actions_succeeded, "
      "result_json, recorded_ns) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
      {r.job_id, int64_t{r.attempt}, r.robot_id, int64_t{r.success ? 1 : 0}, NullIfEmpty(r.failure),
       r.planning_time_s, r.guidance_time_s, r.idle_time_s, r.actions_proposed, r.actions_succeeded,
       r.result_json, r.recorded_ns});
  for (const PlanningCallRecord& call : calls) {
    if (!s.ok()) break;
    s = db_->Execute(
        "INSERT INTO planning_calls (job_id, robot_id, phase, planner, duration_s, result) "
        "VALUES (?, ?, ?, ?, ?, ?)",
        {r.job_id, r.robot_id, call.phase, call.planner, call.duration_s, call.result});
  }
  if (s.ok()) {
    s = db_->Execute("UPDATE jobs SET status = 'done', finished_ns = ? WHERE id = ?",
                     {r.recorded_ns, r.job_id});
  }
  if (!s.ok()) {
    Rollback();
    return s;
  }
  return db_->Commit();
}

core::Status JobStore::RecordInterruption(const std::string& job_id, int attempt,
                                          const std::string& robot_id, const std::string& reason,
                                          int64_t at_ns, const std::string& status) {
  core::Status s = db_->Execute(
      "INSERT INTO job_interruptions (job_id, attempt, robot_id, reason, at_ns) "
      "VALUES (?, ?, ?, ?, ?)",
      {job_id, int64_t{attempt}, robot_id, reason, at_ns});
  if (!s.ok()) return s;
  return db_->Execute("UPDATE jobs SET status = ? WHERE id = ?", {status, job_id});
}

core::Status JobStore::RecordInterruptionOfLatestAttempt(const std::string& job_id,
                                                         const std::string& reason, int64_t at_ns) {
  return db_->Execute(
      "INSERT INTO job_interruptions (job_id, attempt, robot_id, reason, at_ns) "
      "SELECT id, attempts, robot_id, ?, ? FROM jobs WHERE id = ?",
      {reason, at_ns, job_id});
}

core::Status JobStore::WithdrawOpenRequests(const std::string& job_id, const std::string& reason,
                                            int64_t at_ns) {
  return db_->Execute(
      "UPDATE guidance_requests SET withdrawn_ns = ?, withdraw_reason = ? WHERE job_id = ? AND "
      "answered_ns IS NULL AND withdrawn_ns IS NULL",
      {at_ns, reason, job_id});
}

core::Status JobStore::EndOpenMemberships(int64_t before_ns, int64_t at_ns) {
  if (core::Status s =
          db_->Execute("UPDATE workers SET lost_ns = ? WHERE lost_ns IS NULL AND joined_ns < ?",
                       {at_ns, before_ns});
      !s.ok())
    return s;
  return db_->Execute("UPDATE robot_states SET end_ns = ? WHERE end_ns IS NULL AND start_ns < ?",
                      {at_ns, before_ns});
}

core::Status JobStore::Submit(const SubmissionRecord& r) {
  return db_->Execute(
      "INSERT INTO submissions (submitted_ns, scene_name, scene_json, guidance, planner, "
      "time_limit_s, push_time_limit_s, budget_clock, seed, physics, status) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'queued')",
      {r.submitted_ns, r.scene_name, r.scene_json, r.guidance, r.planner, r.time_limit_s,
       r.push_time_limit_s, r.budget_clock, Signed(r.seed), r.physics});
}

core::Result<std::vector<SubmissionRecord>> JobStore::QueuedSubmissions(size_t limit) {
  if (limit == 0) return std::vector<SubmissionRecord>{};
  auto rows = db_->Query(
      "SELECT id, submitted_ns, scene_name, scene_json, guidance, planner, time_limit_s, "
      "push_time_limit_s, budget_clock, seed, physics FROM submissions WHERE status = 'queued' "
      "ORDER BY id LIMIT ?",
      {static_cast<int64_t>(std::min<size_t>(limit, INT64_MAX))});
  if (!rows.ok()) return rows.status();
  std::vector<SubmissionRecord> out;
  for (const Row& row : *rows) {
    SubmissionRecord r;
    r.id = AsInt(row[0]);
    r.submitted_ns = AsInt(row[1]);
    r.scene_name = AsText(row[2]);
    r.scene_json = AsText(row[3]);
    r.guidance = AsText(row[4]);
    r.planner = AsText(row[5]);
    r.time_limit_s = AsDouble(row[6]);
    r.push_time_limit_s = AsDouble(row[7]);
    r.budget_clock = AsText(row[8]);
    r.seed = static_cast<uint64_t>(AsInt(row[9]));
    r.physics = AsText(row[10]);
    out.push_back(std::move(r));
  }
  return out;
}

core::Status JobStore::RefuseSubmission(int64_t submission_id) {
  return db_->Execute("UPDATE submissions SET status = 'refused' WHERE id = ?", {submission_id});
}

core::Status JobStore::TakeSubmission(int64_t submission_id, const JobRecord& job) {
  if (core::Status s = db_->Begin(); !s.ok()) return s;
  core::Status s = AddJob(job);
  if (s.ok()) {
    s = db_->Execute("UPDATE submissions SET status = 'taken', job_id = ? WHERE id = ?",
                     {job.id, submission_id});
  }
  if (!s.ok()) {
    Rollback();
    return s;
  }
  return db_->Commit();
}

core::Result<std::vector<ConditionResultRecord>> JobStore::ConditionResults(int64_t experiment_id) {
  auto rows = db_->Query(
      "SELECT c.name, r.success, r.guidance_time_s, r.planning_time_s, r.idle_time_s "
      "FROM conditions c JOIN jobs j ON j.condition_id = c.id "
      "JOIN job_results r ON r.job_id = j.id AND r.attempt = j.attempts "
      "WHERE c.experiment_id = ? AND j.status = 'done' ORDER BY c.id, j.id",
      {experiment_id});
  if (!rows.ok()) return rows.status();
  std::vector<ConditionResultRecord> out;
  for (const Row& row : *rows) {
    out.push_back(
        {AsText(row[0]), AsInt(row[1]) != 0, AsDouble(row[2]), AsDouble(row[3]), AsDouble(row[4])});
  }
  return out;
}

}  // namespace gf::analytics
