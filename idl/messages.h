// The wire messages as C++ types (docs/wire.md). These are what every module outside idl/ sees;
// only idl/transport.cc knows their DDS form. Every message has the robot id, a sequence number
// (per sender and topic, strictly increasing; it starts from the sender's start time in
// microseconds, so a restarted sender is never mistaken for a stale one) and a timestamp. Enums
// travel as their names (core's name tables); a name the receiver does not know makes the sample
// malformed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <core/clock.h>
#include <core/job_kinds.h>
#include <core/robot_state.h>

namespace gf::idl {

struct MessageHeader {
  std::string robot_id;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
};

struct WorkerAnnouncement {
  MessageHeader header;
  std::string backend;
  std::string version;
  int64_t pid = 0;
};

struct JobAssignment {
  MessageHeader header;
  std::string job_id;
  std::string scene_json;
  core::PlannerKind planner = core::PlannerKind::kRrt;
  core::JobGuidance guidance = core::JobGuidance::kOperator;
  core::BudgetClock budget_clock = core::BudgetClock::kWall;
  core::PhysicsKind physics = core::PhysicsKind::kFast;
  double time_limit_s = 0.0;
  double push_time_limit_s = 0.0;
  uint64_t seed = 0;
  uint64_t max_iterations = 0;
  bool lookahead = false;
  bool speculate = false;
  bool suggest = false;
  double fallback_after_s = 0.0;  // 0: never
  double reach_first_s = 0.0;     // 0: never (grtc.h)
  core::ExecutionPace execution = core::ExecutionPace::kFast;
  // The worker process the job is for (its announcement's pid). Assignments are kept for workers
  // that join later (transient local), so a robot's restarted worker would otherwise find the job
  // its previous process was given; it takes only its own. No clock is compared: hosts' clocks may
  // disagree.
  int64_t worker_pid = 0;
};

struct JobCancel {
  MessageHeader header;
  std::string job_id;
  std::string reason;
};

struct RobotStatus {
  MessageHeader header;
  std::string job_id;
  core::RobotState state = core::RobotState::kIdle;
  std::string phase;
  double used_s = 0.0;
  double budget_s = 0.0;
  uint32_t actions = 0;
  std::string fault;  // empty when the robot is fine
};

struct GuidanceRequest {
  MessageHeader header;
  std::string request_id;
  std::string job_id;
  std::string observation_json;
  double time_left_s = 0.0;
  uint32_t actions_so_far = 0;
  std::string last_outcome;
  bool ahead = false;  // a look-ahead request (the robot still busy with its current action)
  // Empty, or the id of this robot's look-ahead that this request replaces (shown a scene that did
  // not come to be): the new request takes its place in the queue.
  std::string replaces;
};

struct GuidanceAnswer {
  MessageHeader header;  // robot_id: the robot the answer is for
  std::string request_id;
  bool reach = false;
  std::string object;
  double x = 0.0;
  double y = 0.0;
  std::string operator_id;
  double decision_s = 0.0;  // claim to answer
  std::string basis;        // "suggestion", "changed", "own" or "": taken from the suggestion?
};

struct RequestWithdrawal {  // robot to orchestrator
  MessageHeader header;
  std::string request_id;
  std::string reason;
};

struct ActionReport {
  MessageHeader header;
  std::string job_id;
  std::string request_id;
  std::string action_json;
};

struct JobResult {
  MessageHeader header;
  std::string job_id;
  std::string result_json;
};

struct PoseSample {
  MessageHeader header;
  std::string job_id;
  double robot_x = 0.0;
  double robot_y = 0.0;
  double robot_yaw = 0.0;
  std::vector<double> objects_xy;
};

}  // namespace gf::idl
