#include <nlohmann/json.hpp>

#include <core/clock.h>
#include <orchestrator/ledger.h>
#include <sim/scene_json.h>

namespace gf::orchestrator {
namespace {

using analytics::AsInt;
using analytics::AsText;
using analytics::Row;
using analytics::Value;

}  // namespace

std::vector<JobSpec> ExpandJobs(const Experiment& x) {
  std::vector<JobSpec> jobs;
  for (size_t c = 0; c < x.conditions.size(); ++c) {
    const Condition& condition = x.conditions[c];
    for (int rep = 0; rep < x.repetitions; ++rep) {
      for (size_t i = 0; i < condition.scenes.size(); ++i) {
        JobSpec job;
        job.condition = c;
        job.repetition = rep;
        job.group = static_cast<int>(i) / condition.robots;
        job.scene_index = i;
        job.scene_name = condition.scenes[i].name;
        job.scene_json = sim::WriteSceneJson(condition.scenes[i]);
        job.id = condition.name + "/r" + std::to_string(rep) + "/g" + std::to_string(job.group) +
                 "/" + std::to_string(i) + "-" + job.scene_name;
        job.seed = x.seed + jobs.size();
        jobs.push_back(std::move(job));
      }
    }
  }
  return jobs;
}

core::Result<std::unique_ptr<Ledger>> Ledger::Open(const std::filesystem::path& db) {
  auto opened = analytics::Database::Open(db);
  if (!opened.ok()) return opened.status();
  return std::unique_ptr<Ledger>(new Ledger(std::move(opened).value()));
}

core::Result<int64_t> Ledger::Begin(const Experiment& x, std::vector<JobSpec>& jobs, bool resume) {
  analytics::Database& db = *db_;
  if (resume) {
    auto found = db.Query(
        "SELECT id FROM experiments WHERE name = ? AND status != 'finished' ORDER BY id DESC LIMIT "
        "1",
        {x.name});
    if (!found.ok()) return found.status();
    if (found->empty())
      return core::Status::Error("nothing to resume: no unfinished experiment named '" + x.name +
                                 "'");
    experiment_id_ = AsInt((*found)[0][0]);
    auto conditions =
        db.Query("SELECT id, name FROM conditions WHERE experiment_id = ?", {experiment_id_});
    if (!conditions.ok()) return conditions.status();
    for (const Row& row : *conditions) {
      for (size_t c = 0; c < x.conditions.size(); ++c) {
        if (x.conditions[c].name == AsText(row[1])) condition_ids_[c] = AsInt(row[0]);
      }
    }
    auto rows =
        db.Query("SELECT id, status, attempts FROM jobs WHERE experiment_id = ?", {experiment_id_});
    if (!rows.ok()) return rows.status();
    std::map<std::string, std::pair<std::string, int>> known;
    for (const Row& row : *rows)
      known[AsText(row[0])] = {AsText(row[1]), static_cast<int>(AsInt(row[2]))};
    for (JobSpec& job : jobs) {
      auto it = known.find(job.id);
      if (it == known.end()) {
        return core::Status::Error(
            "cannot resume: job " + job.id +
            " is not in the database; the experiment file has changed since the run began");
      }
      job.status = it->second.first == "done" ? "done" : "pending";
      job.attempts = it->second.second;
      if (it->second.first == "running") {
        db.Execute(
            "INSERT INTO job_interruptions (job_id, attempt, robot_id, reason, at_ns) "
            "SELECT id, attempts, robot_id, 'the orchestrator stopped', ? FROM jobs WHERE id = ?",
            {core::UnixTimeNs(), job.id});
      }
    }
    db.Execute("UPDATE experiments SET status = 'running' WHERE id = ?", {experiment_id_});
    return experiment_id_;
  }
  db.Begin();
  db.Execute(
      "INSERT INTO experiments (name, file, config, seed, started_ns, status) VALUES (?, ?, ?, ?, "
      "?, 'running')",
      {x.name, x.source, x.text, static_cast<int64_t>(x.seed), core::UnixTimeNs()});
  experiment_id_ = db.LastInsertId();
  for (size_t c = 0; c < x.conditions.size(); ++c) {
    const Condition& k = x.conditions[c];
    db.Execute(
        "INSERT INTO conditions (experiment_id, name, robots, guidance, planner, time_limit_s, "
        "push_time_limit_s, "
        "budget_clock, operator_kind, policy) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
        {experiment_id_, k.name, int64_t{k.robots}, k.guidance, k.planner, k.time_limit_s,
         k.push_time_limit_s, k.budget_clock, x.operator_kind, x.policy});
    condition_ids_[c] = db.LastInsertId();
  }
  for (const JobSpec& job : jobs) {
    core::Status s = db.Execute(
        "INSERT INTO jobs (id, experiment_id, condition_id, group_index, repetition, scene_name, "
        "scene_json, seed, "
        "status) VALUES (?, ?, ?, ?, ?, ?, ?, ?, 'pending')",
        {job.id, experiment_id_, condition_ids_[job.condition], int64_t{job.group},
         int64_t{job.repetition}, job.scene_name, job.scene_json, static_cast<int64_t>(job.seed)});
    if (!s.ok()) {
      db.Execute("ROLLBACK");
      return core::Status::Error(s.message() +
                                 " (job ids are unique per database: use a new --db or --resume)");
    }
  }
  if (core::Status s = db.Commit(); !s.ok()) return s;
  return experiment_id_;
}

core::Status Ledger::MarkRunning(const JobSpec& job, const std::string& robot_id) {
  return db_->Execute(
      "UPDATE jobs SET status = 'running', robot_id = ?, attempts = ?, assigned_ns = ? WHERE id = "
      "?",
      {robot_id, int64_t{job.attempts}, core::UnixTimeNs(), job.id});
}

core::Status Ledger::MarkDone(const JobSpec& job, const std::string& robot_id,
                              const std::string& result_json,
                              std::optional<double> operator_time_s) {
  const nlohmann::json r = nlohmann::json::parse(result_json, nullptr, false);
  if (!r.is_object())
    return core::Status::Error("job " + job.id + ": the result is not a JSON object");
  analytics::Database& db = *db_;
  const int64_t now = core::UnixTimeNs();
  db.Begin();
  const std::string failure =
      r.contains("failure") && r["failure"].is_string() ? r["failure"].get<std::string>() : "";
  core::Status s = db.Execute(
      "INSERT OR REPLACE INTO job_results (job_id, attempt, robot_id, success, failure, "
      "planning_time_s, "
      "guidance_time_s, idle_time_s, actions_proposed, actions_succeeded, result_json, "
      "recorded_ns) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
      {job.id, int64_t{job.attempts}, robot_id, int64_t{r.value("success", false) ? 1 : 0},
       failure.empty() ? Value(nullptr) : Value(failure), r.value("planning_time_s", 0.0),
       operator_time_s.value_or(r.value("guidance_time_s", 0.0)), r.value("idle_time_s", 0.0),
       int64_t{r.value("actions_proposed", 0)}, int64_t{r.value("actions_succeeded", 0)},
       result_json, now});
  if (r.contains("planning_calls") && r["planning_calls"].is_array()) {
    for (const auto& call : r["planning_calls"]) {
      db.Execute(
          "INSERT INTO planning_calls (job_id, robot_id, phase, planner, duration_s, result) "
          "VALUES (?, ?, ?, ?, ?, ?)",
          {job.id, robot_id, call.value("phase", std::string()), r.value("planner", std::string()),
           call.value("duration_s", 0.0), call.value("status", std::string())});
    }
  }
  db.Execute("UPDATE jobs SET status = 'done', finished_ns = ? WHERE id = ?", {now, job.id});
  if (core::Status c = db.Commit(); !c.ok()) return c;
  return s;
}

core::Status Ledger::MarkInterrupted(const JobSpec& job, const std::string& robot_id,
                                     const std::string& reason) {
  db_->Execute(
      "INSERT INTO job_interruptions (job_id, attempt, robot_id, reason, at_ns) VALUES (?, ?, ?, "
      "?, ?)",
      {job.id, int64_t{job.attempts}, robot_id, reason, core::UnixTimeNs()});
  return db_->Execute("UPDATE jobs SET status = ? WHERE id = ?", {job.status, job.id});
}

core::Status Ledger::Finish(int64_t experiment_id, const std::string& status) {
  return db_->Execute("UPDATE experiments SET status = ?, finished_ns = ? WHERE id = ?",
                      {status, core::UnixTimeNs(), experiment_id});
}

core::Status Submit(analytics::Database& db, const core::Scene& scene, const JobSettings& f,
                    uint64_t seed) {
  return db.Execute(
      "INSERT INTO submissions (submitted_ns, scene_name, scene_json, guidance, planner, "
      "time_limit_s, "
      "push_time_limit_s, budget_clock, seed, status) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, 'queued')",
      {core::UnixTimeNs(), scene.name, sim::WriteSceneJson(scene), f.guidance, f.planner, f.time_limit_s,
       f.push_time_limit_s, f.budget_clock, static_cast<int64_t>(seed)});
}

core::Result<int64_t> Ledger::BeginService(const std::string& name) {
  analytics::Database& db = *db_;
  db.Begin();
  db.Execute(
      "INSERT INTO experiments (name, file, config, seed, started_ns, status) VALUES (?, 'serve', "
      "'', 0, ?, 'running')",
      {name, core::UnixTimeNs()});
  experiment_id_ = db.LastInsertId();
  db.Execute(
      "INSERT INTO conditions (experiment_id, name, robots, guidance, planner, time_limit_s, "
      "push_time_limit_s, "
      "budget_clock, operator_kind, policy) VALUES (?, 'submitted', 1, 'various', 'various', 0, 0, "
      "'various', "
      "'synthetic', 'fifo')",
      {experiment_id_});
  condition_ids_[0] = db.LastInsertId();
  if (core::Status s = db.Commit(); !s.ok()) return s;
  return experiment_id_;
}

core::Status Ledger::TakeSubmissions(std::vector<JobSpec>& jobs,
                                     std::vector<JobSettings>& settings) {
  analytics::Database& db = *db_;
  auto rows = db.Query(
      "SELECT id, scene_name, scene_json, guidance, planner, time_limit_s, push_time_limit_s, "
      "budget_clock, seed "
      "FROM submissions WHERE status = 'queued' ORDER BY id");
  if (!rows.ok()) return rows.status();
  for (const Row& row : *rows) {
    JobSpec job;
    job.id = "serve" + std::to_string(experiment_id_) + "/" + std::to_string(AsInt(row[0])) + "-" +
             AsText(row[1]);
    job.scene_name = AsText(row[1]);
    job.scene_json = AsText(row[2]);
    job.seed = static_cast<uint64_t>(AsInt(row[8]));
    JobSettings f{AsText(row[3]), AsText(row[4]), AsText(row[7]), analytics::AsDouble(row[5]),
                  analytics::AsDouble(row[6])};
    db.Begin();
    db.Execute(
        "INSERT INTO jobs (id, experiment_id, condition_id, group_index, repetition, scene_name, "
        "scene_json, "
        "seed, status) VALUES (?, ?, ?, 0, 0, ?, ?, ?, 'pending')",
        {job.id, experiment_id_, condition_ids_[0], job.scene_name, job.scene_json,
         static_cast<int64_t>(job.seed)});
    db.Execute("UPDATE submissions SET status = 'taken', job_id = ? WHERE id = ?",
               {job.id, AsInt(row[0])});
    if (core::Status s = db.Commit(); !s.ok()) return s;
    jobs.push_back(job);
    settings.push_back(f);
  }
  return core::Status::Ok();
}

core::Result<std::vector<ConditionSummary>> Summarize(analytics::Database& db,
                                                      int64_t experiment_id) {
  auto rows = db.Query(
      "SELECT c.name, r.success, r.guidance_time_s, r.planning_time_s, r.idle_time_s FROM "
      "conditions c "
      "JOIN jobs j ON j.condition_id = c.id JOIN job_results r ON r.job_id = j.id AND r.attempt = "
      "j.attempts "
      "WHERE c.experiment_id = ? AND j.status = 'done' ORDER BY c.id, j.id",
      {experiment_id});
  if (!rows.ok()) return rows.status();
  std::vector<ConditionSummary> out;
  for (const Row& row : *rows) {
    if (out.empty() || out.back().condition != AsText(row[0])) {
      out.emplace_back();
      out.back().condition = AsText(row[0]);
    }
    ConditionSummary& s = out.back();
    ++s.runs;
    s.successes += AsInt(row[1]) != 0;
    s.guidance_s.push_back(analytics::AsDouble(row[2]));
    s.planning_s.push_back(analytics::AsDouble(row[3]));
    s.idle_s.push_back(analytics::AsDouble(row[4]));
  }
  return out;
}

}  // namespace gf::orchestrator
