#include <cstdint>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <orchestrator/ledger.h>
#include <sim/scene_json.h>

namespace gf::orchestrator {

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

core::Result<std::unique_ptr<Ledger>> Ledger::Open(const std::filesystem::path& db,
                                                   const core::Clock& clock) {
  auto store = analytics::JobStore::Open(db);
  if (!store.ok()) return store.status();
  return std::unique_ptr<Ledger>(new Ledger(std::move(store).value(), clock));
}

core::Result<int64_t> Ledger::Begin(const Experiment& x, std::vector<JobSpec>& jobs, bool resume) {
  analytics::JobStore& store = *store_;
  if (resume) {
    auto found = store.FindUnfinishedExperiment(x.name);
    if (!found.ok()) return found.status();
    if (!found->has_value())
      return core::Status::Error("nothing to resume: no unfinished experiment named '" + x.name +
                                 "'");
    experiment_id_ = **found;
    auto conditions = store.Conditions(experiment_id_);
    if (!conditions.ok()) return conditions.status();
    for (const analytics::ConditionName& row : *conditions) {
      for (size_t c = 0; c < x.conditions.size(); ++c) {
        if (x.conditions[c].name == row.name) condition_ids_[c] = row.id;
      }
    }
    auto states = store.JobStates(experiment_id_);
    if (!states.ok()) return states.status();
    std::map<std::string, analytics::JobState> known;
    for (const analytics::JobState& state : *states) known[state.id] = state;
    for (JobSpec& job : jobs) {
      auto it = known.find(job.id);
      if (it == known.end()) {
        return core::Status::Error(
            "cannot resume: job " + job.id +
            " is not in the database; the experiment file has changed since the run began");
      }
      job.status = it->second.status == "done" ? "done" : "pending";
      job.attempts = it->second.attempts;
      if (it->second.status == "running") {
        (void)store.RecordInterruptionOfLatestAttempt(job.id, "the orchestrator stopped",
                                                      clock_.NowNs());
        interrupted_.push_back(job.id);
      }
    }
    // What this orchestrator's fleet recorded began after the ledger opened.
    (void)store.EndOpenMemberships(opened_ns_, clock_.NowNs());
    if (core::Status s = store.SetExperimentRunning(experiment_id_); !s.ok()) return s;
    return experiment_id_;
  }
  if (core::Status s = store.Begin(); !s.ok()) return s;
  auto experiment = store.AddExperiment({x.name, x.source, x.text, x.seed, clock_.NowNs()});
  if (!experiment.ok()) {
    store.Rollback();
    return experiment.status();
  }
  experiment_id_ = *experiment;
  for (size_t c = 0; c < x.conditions.size(); ++c) {
    const Condition& k = x.conditions[c];
    auto condition = store.AddCondition(
        {experiment_id_, k.name, k.robots, std::string(core::kJobGuidanceNames.Name(k.guidance)),
         std::string(core::kPlannerNames.Name(k.planner)), k.time_limit_s, k.push_time_limit_s,
         std::string(core::kBudgetClockNames.Name(k.budget_clock)),
         std::string(core::kOperatorKindNames.Name(x.operator_kind)), x.policy,
         std::string(core::kPhysicsNames.Name(k.physics))});
    if (!condition.ok()) {
      store.Rollback();
      return condition.status();
    }
    condition_ids_[c] = *condition;
  }
  for (const JobSpec& job : jobs) {
    core::Status s = store.AddJob({job.id, experiment_id_, condition_ids_[job.condition], job.group,
                                   job.repetition, job.scene_name, job.scene_json, job.seed});
    if (!s.ok()) {
      store.Rollback();
      return core::Status::Error(s.message() +
                                 " (job ids are unique per database: use a new --db or --resume)");
    }
  }
  if (core::Status s = store.Commit(); !s.ok()) return s;
  return experiment_id_;
}

core::Status Ledger::MarkRunning(const JobSpec& job, const std::string& robot_id) {
  return store_->MarkJobRunning(job.id, robot_id, job.attempts, clock_.NowNs());
}

namespace {

struct ResultRows {
  analytics::JobResultRecord result;
  std::vector<analytics::PlanningCallRecord> calls;
};

// A field of a result that is not what a worker writes.
class MalformedField : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A count field of `r`, 0 when absent: an integer within int's range (a JSON float such as 1e300
// would not convert), else MalformedField.
int Count(const nlohmann::json& r, const char* key) {
  const auto it = r.find(key);
  if (it == r.end()) return 0;
  if (!it->is_number_integer()) throw MalformedField(std::string(key) + " is not a whole number");
  const int64_t n = it->get<int64_t>();
  if (n < 0 || n > std::numeric_limits<int>::max())
    throw MalformedField(std::string(key) + " is out of range");
  return static_cast<int>(n);
}

// What a robot's result record (an object) puts in the database; throws
// nlohmann::json::exception when a field has the wrong type, MalformedField when a count is not
// one.
ResultRows ReadResult(const JobSpec& job, const std::string& robot_id, const nlohmann::json& r,
                      const std::string& result_json, std::optional<double> operator_time_s,
                      int64_t now_ns) {
  ResultRows rows;
  analytics::JobResultRecord& record = rows.result;
  record.job_id = job.id;
  record.attempt = job.attempts;
  record.robot_id = robot_id;
  record.success = r.value("success", false);
  record.failure =
      r.contains("failure") && r["failure"].is_string() ? r["failure"].get<std::string>() : "";
  record.planning_time_s = r.value("planning_time_s", 0.0);
  record.guidance_time_s = operator_time_s.value_or(r.value("guidance_time_s", 0.0));
  record.idle_time_s = r.value("idle_time_s", 0.0);
  record.actions_proposed = Count(r, "actions_proposed");
  record.actions_succeeded = Count(r, "actions_succeeded");
  record.result_json = result_json;
  record.recorded_ns = now_ns;
  if (r.contains("planning_calls") && r["planning_calls"].is_array()) {
    const std::string planner = r.value("planner", std::string());
    for (const auto& call : r["planning_calls"]) {
      rows.calls.push_back({call.value("phase", std::string()), planner,
                            call.value("duration_s", 0.0), call.value("status", std::string())});
    }
  }
  return rows;
}

}  // namespace

core::Status Ledger::MarkDone(const JobSpec& job, const std::string& robot_id,
                              const std::string& result_json,
                              std::optional<double> operator_time_s) {
  const nlohmann::json r = nlohmann::json::parse(result_json, nullptr, false);
  if (!r.is_object())
    return core::Status::Error("job " + job.id + ": the result is not a JSON object");
  try {
    const ResultRows rows =
        ReadResult(job, robot_id, r, result_json, operator_time_s, clock_.NowNs());
    return store_->SaveResult(rows.result, rows.calls);
  } catch (const std::exception& e) {  // nlohmann::json::exception or MalformedField
    return core::Status::Error("job " + job.id + ": malformed result: " + e.what());
  }
}

core::Status Ledger::MarkInterrupted(const JobSpec& job, const std::string& robot_id,
                                     const std::string& reason) {
  return store_->RecordInterruption(job.id, job.attempts, robot_id, reason, clock_.NowNs(),
                                    job.status);
}

core::Status Ledger::Finish(int64_t experiment_id, const std::string& status) {
  // The interrupted jobs' requests nobody answered: the robot may have asked the resumed run
  // again (its request is kept for a late reader) and been answered; what is still open now was
  // left by the stopped orchestrator.
  for (const std::string& job_id : interrupted_)
    (void)store_->WithdrawOpenRequests(job_id, "the orchestrator stopped", clock_.NowNs());
  interrupted_.clear();
  return store_->FinishExperiment(experiment_id, status, clock_.NowNs());
}

core::Status Submit(analytics::JobStore& store, const core::Scene& scene, const JobSettings& f,
                    uint64_t seed, const core::Clock& clock) {
  analytics::SubmissionRecord r;
  r.submitted_ns = clock.NowNs();
  r.scene_name = scene.name;
  r.scene_json = sim::WriteSceneJson(scene);
  r.guidance = core::kJobGuidanceNames.Name(f.guidance);
  r.planner = core::kPlannerNames.Name(f.planner);
  r.time_limit_s = f.time_limit_s;
  r.push_time_limit_s = f.push_time_limit_s;
  r.budget_clock = core::kBudgetClockNames.Name(f.budget_clock);
  r.physics = core::kPhysicsNames.Name(f.physics);
  r.seed = seed;
  return store.Submit(r);
}

core::Result<int64_t> Ledger::BeginService(const std::string& name) {
  analytics::JobStore& store = *store_;
  if (core::Status s = store.Begin(); !s.ok()) return s;
  auto experiment = store.AddExperiment({name, "serve", "", 0, clock_.NowNs()});
  if (!experiment.ok()) {
    store.Rollback();
    return experiment.status();
  }
  experiment_id_ = *experiment;
  auto condition = store.AddCondition({experiment_id_, "submitted", 1, "various", "various", 0.0,
                                       0.0, "various", "synthetic", "fifo", "various"});
  if (!condition.ok()) {
    store.Rollback();
    return condition.status();
  }
  condition_ids_[0] = *condition;
  if (core::Status s = store.Commit(); !s.ok()) return s;
  return experiment_id_;
}

core::Status Ledger::TakeSubmissions(std::vector<JobSpec>& jobs, std::vector<JobSettings>& settings,
                                     size_t limit) {
  auto queued = store_->QueuedSubmissions(limit);
  if (!queued.ok()) return queued.status();
  for (const analytics::SubmissionRecord& submission : *queued) {
    // Submissions are written by `guidefleet submit` with known names; one that is not (an older
    // or foreign writer) is refused, once, saying why.
    const auto guidance = core::kJobGuidanceNames.Parse(submission.guidance);
    const auto planner = core::kPlannerNames.Parse(submission.planner);
    const auto clock = core::kBudgetClockNames.Parse(submission.budget_clock);
    const auto physics = core::kPhysicsNames.Parse(submission.physics);
    if (!guidance || !planner || !clock || !physics) {
      spdlog::warn(
          "submission {} refused: unknown guidance, planner, budget clock or physics "
          "('{}', '{}', '{}', '{}')",
          submission.id, submission.guidance, submission.planner, submission.budget_clock,
          submission.physics);
      if (core::Status s = store_->RefuseSubmission(submission.id); !s.ok()) return s;
      continue;
    }
    JobSpec job;
    job.id = "serve" + std::to_string(experiment_id_) + "/" + std::to_string(submission.id) + "-" +
             submission.scene_name;
    job.scene_name = submission.scene_name;
    job.scene_json = submission.scene_json;
    job.seed = submission.seed;
    if (core::Status s =
            store_->TakeSubmission(submission.id, {job.id, experiment_id_, condition_ids_[0], 0, 0,
                                                   job.scene_name, job.scene_json, job.seed});
        !s.ok()) {
      return s;
    }
    jobs.push_back(job);
    settings.push_back({*guidance, *planner, *clock, *physics, submission.time_limit_s,
                        submission.push_time_limit_s});
  }
  return core::Status::Ok();
}

core::Result<std::vector<ConditionSummary>> Summarize(analytics::JobStore& store,
                                                      int64_t experiment_id) {
  auto rows = store.ConditionResults(experiment_id);
  if (!rows.ok()) return rows.status();
  std::vector<ConditionSummary> out;
  for (const analytics::ConditionResultRecord& row : *rows) {
    if (out.empty() || out.back().condition != row.condition) {
      out.emplace_back();
      out.back().condition = row.condition;
    }
    ConditionSummary& s = out.back();
    ++s.runs;
    s.successes += row.success;
    s.guidance_s.push_back(row.guidance_time_s);
    s.planning_s.push_back(row.planning_time_s);
    s.idle_s.push_back(row.idle_time_s);
  }
  return out;
}

}  // namespace gf::orchestrator
