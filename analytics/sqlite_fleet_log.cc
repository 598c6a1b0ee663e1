#include <analytics/sqlite_fleet_log.h>

namespace gf::analytics {
namespace {

Value NullIfZero(int64_t v) { return v == 0 ? Value(nullptr) : Value(v); }
Value NullIfEmpty(const std::string& s) { return s.empty() ? Value(nullptr) : Value(s); }

}  // namespace

void SqliteFleetLog::WorkerJoined(const WorkerJoinedRecord& r) {
  recorder_.Execute(
      "INSERT INTO workers (experiment_id, robot_id, backend, version, pid, joined_ns) VALUES "
      "(?, ?, ?, ?, ?, ?)",
      {NullIfZero(r.experiment_id), r.robot_id, r.backend, r.version, r.pid, r.joined_ns});
}

void SqliteFleetLog::WorkerClockOffset(const std::string& robot_id, double clock_offset_s) {
  recorder_.Execute("UPDATE workers SET clock_offset_s = ? WHERE robot_id = ? AND lost_ns IS NULL",
                    {clock_offset_s, robot_id});
}

void SqliteFleetLog::WorkerLeft(const std::string& robot_id, int64_t at_ns) {
  recorder_.Execute("UPDATE workers SET lost_ns = ? WHERE robot_id = ? AND lost_ns IS NULL",
                    {at_ns, robot_id});
  recorder_.Execute("UPDATE robot_states SET end_ns = ? WHERE robot_id = ? AND end_ns IS NULL",
                    {at_ns, robot_id});
}

void SqliteFleetLog::RobotStateEntered(const RobotStateRecord& r) {
  recorder_.Execute("UPDATE robot_states SET end_ns = ? WHERE robot_id = ? AND end_ns IS NULL",
                    {r.start_ns, r.robot_id});
  recorder_.Execute(
      "INSERT INTO robot_states (robot_id, job_id, state, phase, start_ns) VALUES (?, ?, ?, ?, ?)",
      {r.robot_id, r.job_id, r.state, r.phase, r.start_ns});
}

void SqliteFleetLog::RequestCreated(const RequestCreatedRecord& r) {
  recorder_.Execute(
      "INSERT OR IGNORE INTO guidance_requests (request_id, job_id, robot_id, time_left_s, "
      "actions_so_far, created_ns) VALUES (?, ?, ?, ?, ?, ?)",
      {r.request_id, r.job_id, r.robot_id, r.time_left_s, r.actions_so_far, r.created_ns});
}

void SqliteFleetLog::RequestShown(const std::string& request_id, int64_t at_ns) {
  recorder_.Execute(
      "UPDATE guidance_requests SET shown_ns = COALESCE(shown_ns, ?) WHERE request_id = ?",
      {at_ns, request_id});
}

void SqliteFleetLog::RequestDrawn(const std::string& request_id, int64_t at_ns) {
  recorder_.Execute(
      "UPDATE guidance_requests SET drawn_ns = COALESCE(drawn_ns, ?), "
      "shown_ns = COALESCE(shown_ns, ?) WHERE request_id = ?",
      {at_ns, at_ns, request_id});
}

void SqliteFleetLog::RequestClaimed(const std::string& request_id, const std::string& operator_id,
                                    int64_t at_ns) {
  recorder_.Execute(
      "UPDATE guidance_requests SET claimed_ns = ?, operator_id = ? WHERE request_id = ?",
      {at_ns, operator_id, request_id});
}

void SqliteFleetLog::ClaimUnanswered(const UnansweredClaimRecord& r) {
  recorder_.Execute(
      "INSERT INTO unanswered_claims (request_id, operator_id, claimed_ns, released_ns, why) "
      "VALUES (?, ?, ?, ?, ?)",
      {r.request_id, r.operator_id, r.claimed_ns, r.released_ns, r.why});
}

void SqliteFleetLog::RequestAnswered(const std::string& request_id, const std::string& answer_json,
                                     int64_t at_ns) {
  recorder_.Execute(
      "UPDATE guidance_requests SET answered_ns = ?, answer_json = ? WHERE request_id = ?",
      {at_ns, answer_json, request_id});
}

void SqliteFleetLog::RequestDelivered(const std::string& request_id, int64_t at_ns) {
  recorder_.Execute("UPDATE guidance_requests SET delivered_ns = ? WHERE request_id = ?",
                    {at_ns, request_id});
}

void SqliteFleetLog::RequestWithdrawn(const std::string& request_id, const std::string& reason,
                                      int64_t at_ns) {
  recorder_.Execute(
      "UPDATE guidance_requests SET withdrawn_ns = ?, withdraw_reason = ? WHERE request_id = ?",
      {at_ns, reason, request_id});
}

void SqliteFleetLog::Action(const ActionRecord& r) {
  recorder_.Execute(
      "INSERT INTO actions (job_id, robot_id, request_id, action_json, outcome, planning_time_s, "
      "recorded_ns) VALUES (?, ?, ?, ?, ?, ?, ?)",
      {r.job_id, r.robot_id, NullIfEmpty(r.request_id), r.action_json, NullIfEmpty(r.outcome),
       r.planning_time_s, r.recorded_ns});
  if (!r.request_id.empty()) {
    recorder_.Execute(
        "UPDATE guidance_requests SET resolved_ns = ?, outcome = ? WHERE request_id = ?",
        {r.recorded_ns, r.outcome.empty() ? std::string("reach") : r.outcome, r.request_id});
  }
}

void SqliteFleetLog::Event(const EventRecord& r) {
  recorder_.Execute(
      "INSERT INTO events (at_ns, kind, robot_id, job_id, detail) VALUES (?, ?, ?, ?, ?)",
      {r.at_ns, r.kind, r.robot_id, r.job_id, r.detail});
}

}  // namespace gf::analytics
