#include <analytics/run_reader.h>

namespace gf::analytics {
namespace {

// The selection every query shares: `?1` is the experiment name, `?2` the condition name; either
// may be '' (all).
constexpr const char* kSelectedJobs =
    "SELECT j.id FROM jobs j JOIN experiments e ON e.id = j.experiment_id "
    "JOIN conditions c ON c.id = j.condition_id "
    "WHERE (?1 = '' OR e.name = ?1) AND (?2 = '' OR c.name = ?2)";

Row Bind(const RunSelection& s) { return {s.experiment, s.condition}; }
int Int(const Value& v) { return static_cast<int>(AsInt(v)); }

}  // namespace

core::Result<std::vector<ExperimentName>> RunReader::Experiments(const std::string& name) {
  auto rows =
      db_.Query("SELECT id, name FROM experiments WHERE ?1 = '' OR name = ?1 ORDER BY id", {name});
  if (!rows.ok()) return rows.status();
  std::vector<ExperimentName> out;
  for (const Row& r : *rows) out.push_back({AsInt(r[0]), AsText(r[1])});
  return out;
}

core::Result<std::vector<std::string>> RunReader::ExperimentNames() {
  auto rows = db_.Query("SELECT DISTINCT name FROM experiments ORDER BY name");
  if (!rows.ok()) return rows.status();
  std::vector<std::string> out;
  for (const Row& r : *rows) out.push_back(AsText(r[0]));
  return out;
}

core::Result<std::vector<RunRecord>> RunReader::Runs(const RunSelection& s) {
  auto rows = db_.Query(
      "SELECT e.name, c.name, c.guidance, c.operator_kind, c.planner, j.scene_name, r.robot_id, "
      "r.success, r.failure, r.guidance_time_s, r.planning_time_s, r.idle_time_s, "
      "r.actions_proposed, r.actions_succeeded, "
      "COALESCE(json_extract(r.result_json, '$.backend'), 'sim'), "
      "COALESCE(json_extract(r.result_json, '$.execution_failure'), ''), "
      "j.id, COALESCE(j.assigned_ns, 0), COALESCE(j.finished_ns, 0), "
      "json_type(r.result_json, '$.time_split') IS NOT NULL, "
      "COALESCE(json_extract(r.result_json, '$.time_split.planning_s'), 0), "
      "COALESCE(json_extract(r.result_json, '$.time_split.executing_s'), 0), "
      "COALESCE(json_extract(r.result_json, '$.time_split.speculating_s'), 0), "
      "COALESCE(json_extract(r.result_json, '$.time_split.idle_s'), 0), "
      "COALESCE(json_extract(r.result_json, '$.time_split.paper_idle_s'), 0), "
      "COALESCE(json_extract(r.result_json, '$.time_split.operator_s'), 0), "
      "COALESCE(json_extract(r.result_json, '$.requests.lookaheads_used'), 0), "
      "COALESCE(json_extract(r.result_json, '$.requests.lookaheads_replaced'), 0), "
      "COALESCE(json_extract(r.result_json, '$.requests.solved_while_waiting'), 0), "
      "COALESCE(json_extract(r.result_json, '$.requests.lookaheads_discarded'), 0), "
      "TRIM(CASE WHEN json_extract(r.result_json, '$.overlap.lookahead') THEN 'lookahead ' ELSE '' "
      "END || CASE WHEN json_extract(r.result_json, '$.overlap.speculate') THEN 'speculate ' ELSE "
      "'' END || CASE WHEN json_extract(r.result_json, '$.overlap.suggest') THEN 'suggest ' ELSE "
      "'' "
      "END || CASE WHEN json_extract(r.result_json, '$.execution') = 'realtime' THEN 'realtime' "
      "ELSE '' END) "
      "FROM jobs j JOIN experiments e ON e.id = j.experiment_id "
      "JOIN conditions c ON c.id = j.condition_id "
      "JOIN job_results r ON r.job_id = j.id AND r.attempt = j.attempts "
      "WHERE j.status = 'done' AND (?1 = '' OR e.name = ?1) AND (?2 = '' OR c.name = ?2) "
      "ORDER BY e.id, c.id, j.id",
      Bind(s));
  if (!rows.ok()) return rows.status();
  std::vector<RunRecord> out;
  out.reserve(rows->size());
  for (const Row& r : *rows) {
    RunRecord run;
    run.experiment = AsText(r[0]);
    run.condition = AsText(r[1]);
    run.guidance = AsText(r[2]);
    run.operator_kind = AsText(r[3]);
    run.planner = AsText(r[4]);
    run.scene = AsText(r[5]);
    run.robot_id = AsText(r[6]);
    run.success = AsInt(r[7]) != 0;
    run.failure = AsText(r[8]);
    run.guidance_time_s = AsDouble(r[9]);
    run.planning_time_s = AsDouble(r[10]);
    run.idle_time_s = AsDouble(r[11]);
    run.actions_proposed = AsInt(r[12]);
    run.actions_succeeded = AsInt(r[13]);
    run.backend = AsText(r[14]);
    if (run.backend.empty()) run.backend = "sim";
    run.execution_failure = AsText(r[15]);
    run.job_id = AsText(r[16]);
    run.assigned_ns = AsInt(r[17]);
    run.finished_ns = AsInt(r[18]);
    run.has_time_split = AsInt(r[19]) != 0;
    run.planning_s = AsDouble(r[20]);
    run.executing_s = AsDouble(r[21]);
    run.speculating_s = AsDouble(r[22]);
    run.idle_s = AsDouble(r[23]);
    run.paper_idle_s = AsDouble(r[24]);
    run.operator_s = AsDouble(r[25]);
    run.lookaheads_used = AsInt(r[26]);
    run.lookaheads_replaced = AsInt(r[27]);
    run.solved_while_waiting = AsInt(r[28]) != 0;
    run.lookaheads_discarded = AsInt(r[29]);
    run.options = AsText(r[30]);
    out.push_back(std::move(run));
  }
  return out;
}

core::Result<std::vector<ConditionInfoRecord>> RunReader::Conditions(const RunSelection& s) {
  auto rows = db_.Query(
      "SELECT e.name, c.name, c.guidance, c.operator_kind, c.planner, c.robots, "
      "(SELECT COUNT(*) FROM jobs j WHERE j.condition_id = c.id AND j.status != 'done') "
      "FROM conditions c JOIN experiments e ON e.id = c.experiment_id "
      "WHERE (?1 = '' OR e.name = ?1) AND (?2 = '' OR c.name = ?2) ORDER BY e.id, c.id",
      Bind(s));
  if (!rows.ok()) return rows.status();
  std::vector<ConditionInfoRecord> out;
  for (const Row& r : *rows) {
    out.push_back({AsText(r[0]), AsText(r[1]), AsText(r[2]), AsText(r[3]), AsText(r[4]), Int(r[5]),
                   Int(r[6])});
  }
  return out;
}

core::Result<std::vector<RequestTimesRecord>> RunReader::Requests(const RunSelection& s) {
  auto rows =
      db_.Query(std::string("SELECT g.job_id, g.robot_id, COALESCE(g.operator_id, ''), "
                            "g.created_ns, COALESCE(g.claimed_ns, 0), COALESCE(g.answered_ns, 0), "
                            "COALESCE(g.delivered_ns, g.answered_ns, g.withdrawn_ns, 0), "
                            "g.outcome IS NOT NULL FROM guidance_requests g WHERE g.job_id IN (") +
                    kSelectedJobs + ") ORDER BY g.created_ns, g.request_id",
                Bind(s));
  if (!rows.ok()) return rows.status();
  std::vector<RequestTimesRecord> out;
  out.reserve(rows->size());
  for (const Row& r : *rows) {
    out.push_back({AsText(r[0]), AsText(r[1]), AsText(r[2]), AsInt(r[3]), AsInt(r[4]), AsInt(r[5]),
                   AsInt(r[6]), AsInt(r[7]) != 0});
  }
  return out;
}

core::Result<std::vector<UnansweredClaimTimesRecord>> RunReader::UnansweredClaims(
    const RunSelection& s) {
  auto rows = db_.Query(
      std::string("SELECT g.job_id, g.robot_id, c.operator_id, c.claimed_ns, c.released_ns, "
                  "c.why, g.answered_ns IS NOT NULL, g.outcome IS NOT NULL "
                  "FROM unanswered_claims c JOIN guidance_requests g USING (request_id) "
                  "WHERE g.job_id IN (") +
          kSelectedJobs + ") ORDER BY c.claimed_ns, c.id",
      Bind(s));
  if (!rows.ok()) return rows.status();
  std::vector<UnansweredClaimTimesRecord> out;
  out.reserve(rows->size());
  for (const Row& r : *rows) {
    out.push_back({AsText(r[0]), AsText(r[1]), AsText(r[2]), AsInt(r[3]), AsInt(r[4]), AsText(r[5]),
                   AsInt(r[6]) != 0, AsInt(r[7]) != 0});
  }
  return out;
}

core::Result<std::vector<StateIntervalRecord>> RunReader::States(const RunSelection& s,
                                                                 int64_t now_ns) {
  const Row args = {s.experiment, s.condition, now_ns};
  auto rows = db_.Query(
      std::string("SELECT s.robot_id, s.job_id, s.state, s.start_ns, COALESCE(s.end_ns, ?3) "
                  "FROM robot_states s WHERE s.job_id IN (") +
          kSelectedJobs + ") ORDER BY s.robot_id, s.start_ns",
      args);
  if (!rows.ok()) return rows.status();
  std::vector<StateIntervalRecord> out;
  out.reserve(rows->size());
  for (const Row& r : *rows) {
    out.push_back({AsText(r[0]), AsText(r[1]), AsText(r[2]), AsInt(r[3]), AsInt(r[4])});
  }
  return out;
}

core::Result<int64_t> RunReader::ExperimentWallNs(const std::string& name, int64_t now_ns) {
  auto rows = db_.Query(
      "SELECT COALESCE(SUM(COALESCE(finished_ns, ?2) - started_ns), 0) FROM experiments "
      "WHERE ?1 = '' OR name = ?1",
      {name, now_ns});
  if (!rows.ok()) return rows.status();
  return AsInt((*rows)[0][0]);
}

core::Result<std::vector<JobGroupRecord>> RunReader::JobGroups(const RunSelection& s) {
  auto rows = db_.Query(
      "SELECT j.id, e.name, e.id, c.name, j.repetition, j.group_index FROM jobs j "
      "JOIN experiments e ON e.id = j.experiment_id JOIN conditions c ON c.id = j.condition_id "
      "WHERE (?1 = '' OR e.name = ?1) AND (?2 = '' OR c.name = ?2) "
      "ORDER BY e.id, c.id, j.repetition, j.group_index, j.id",
      Bind(s));
  if (!rows.ok()) return rows.status();
  std::vector<JobGroupRecord> out;
  for (const Row& r : *rows) {
    out.push_back({AsText(r[0]), AsText(r[1]), AsInt(r[2]), AsText(r[3]), Int(r[4]), Int(r[5])});
  }
  return out;
}

}  // namespace gf::analytics
