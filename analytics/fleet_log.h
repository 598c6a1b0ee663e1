// FleetLog: what the orchestrator's live fleet records (docs/schema.md), as typed records with
// named fields - workers joining and leaving, robot state intervals, every guidance request's
// lifecycle, actions and events. The one implementation writes SQLite through the Recorder
// (analytics/sqlite_fleet_log.h); the SQL lives there and nowhere else in the fleet.
//
// Contract: calls never block on the database and never fail (a failed write is the recorder's to
// log and count); they are thread-safe; records reach the database in call order.
#pragma once

#include <cstdint>
#include <string>

namespace gf::analytics {

struct WorkerJoinedRecord {
  int64_t experiment_id = 0;  // 0: not in an experiment (recorded as NULL)
  std::string robot_id;
  std::string backend;
  std::string version;
  int64_t pid = 0;
  int64_t joined_ns = 0;
};

// A robot entered `state` (and `phase`) at `start_ns`; its previous interval ends there.
struct RobotStateRecord {
  std::string robot_id;
  std::string job_id;
  std::string state;
  std::string phase;
  int64_t start_ns = 0;
};

struct RequestCreatedRecord {
  std::string request_id;
  std::string job_id;
  std::string robot_id;
  double time_left_s = 0.0;
  int64_t actions_so_far = 0;
  int64_t created_ns = 0;
};

// An operator's claim that ended without an answer (operator_queue::UnansweredClaim): given back,
// put off, lapsed, or the request withdrawn or expired while held.
struct UnansweredClaimRecord {
  std::string request_id;
  std::string operator_id;
  int64_t claimed_ns = 0;
  int64_t released_ns = 0;
  std::string why;
};

// The outcome of one high-level action a robot reported; with a request id it also resolves that
// request (its outcome, or "reach" when the action has none).
struct ActionRecord {
  std::string job_id;
  std::string robot_id;
  std::string request_id;  // empty: an action no request asked for
  std::string action_json;
  std::string outcome;  // empty: none reported
  double planning_time_s = 0.0;
  int64_t recorded_ns = 0;
};

struct EventRecord {
  int64_t at_ns = 0;
  std::string kind;
  std::string robot_id;
  std::string job_id;
  std::string detail;
};

class FleetLog {
 public:
  virtual ~FleetLog() = default;

  virtual void WorkerJoined(const WorkerJoinedRecord& r) = 0;
  // The live worker's clock minus the orchestrator's, in seconds (workers.clock_offset_s), each
  // time a better measure comes (orchestrator/clock_offsets.h).
  virtual void WorkerClockOffset(const std::string& robot_id, double clock_offset_s) = 0;
  // The worker left (lost or stopped) at `at_ns`: its open membership and state interval end.
  virtual void WorkerLeft(const std::string& robot_id, int64_t at_ns) = 0;
  virtual void RobotStateEntered(const RobotStateRecord& r) = 0;

  // A guidance request's lifecycle, in the order it happens (docs/schema.md, guidance_requests).
  // Recording the same creation twice keeps the first.
  virtual void RequestCreated(const RequestCreatedRecord& r) = 0;
  // First offered to an operator (kept if already set).
  virtual void RequestShown(const std::string& request_id, int64_t at_ns) = 0;
  // First drawn on a terminal page (kept if already set; also counts as shown).
  virtual void RequestDrawn(const std::string& request_id, int64_t at_ns) = 0;
  virtual void RequestClaimed(const std::string& request_id, const std::string& operator_id,
                              int64_t at_ns) = 0;
  virtual void RequestAnswered(const std::string& request_id, const std::string& answer_json,
                               int64_t at_ns) = 0;
  virtual void RequestDelivered(const std::string& request_id, int64_t at_ns) = 0;
  virtual void RequestWithdrawn(const std::string& request_id, const std::string& reason,
                                int64_t at_ns) = 0;
  // An operator held the request and let it go unanswered; a request may have several.
  virtual void ClaimUnanswered(const UnansweredClaimRecord& r) = 0;

  virtual void Action(const ActionRecord& r) = 0;
  virtual void Event(const EventRecord& r) = 0;
};

}  // namespace gf::analytics
