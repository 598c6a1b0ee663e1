// Request: one robot's request for a high-level action, as the operator queue keeps it.
//
// Lifecycle: pending -> shown (drawn in an operator's view; still claimable) -> claimed (an
// operator took it) -> answered. A claim that sees no answer in time goes back to pending. Before
// it is answered a request can end as withdrawn (from outside: the robot solved it, died or its job
// ended) or expired (the queue's clock passed the robot's deadline).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gf::operator_queue {

enum class RequestState { kPending, kShown, kClaimed, kAnswered, kWithdrawn, kExpired };

std::string_view RequestStateName(RequestState s);

// An operator's claim that ended without an answer: the operator thought about the request for
// released_ns - claimed_ns and then gave it back, put it off ("later"), let the claim lapse, or the
// request was withdrawn or expired while held. That time is the operator's work too (the reports
// count it as busy; docs/metrics.md).
struct UnansweredClaim {
  std::string request_id;
  std::string operator_id;
  int64_t claimed_ns = 0;
  int64_t released_ns = 0;
  std::string why;  // "given_back", "deferred", "lapsed", "withdrawn", "expired"
};

struct Request {
  std::string request_id;
  std::string robot_id;
  std::string job_id;
  std::string observation_json;  // what the operator must see
  double time_left_s = 0.0;      // of the robot's budget, when it asked
  uint32_t actions_so_far = 0;
  std::string last_outcome;
  int64_t created_ns = 0;
  // A request that replaces its robot's look-ahead (shown a scene that did not come to be) takes
  // that look-ahead's place in age order: its creation time here; 0 for a request of its own.
  int64_t replaced_created_ns = 0;
  uint64_t arrival = 0;  // the queue's count of requests added, this one included (set by Add)
  // When the robot's budget runs out on the queue's clock (wall-clock budgets); 0: no deadline
  // (a CPU-time budget does not run while the robot waits).
  int64_t deadline_ns = 0;

  RequestState state = RequestState::kPending;
  bool deferred = false;  // an operator said "later": served after the others until claimed
  // A look-ahead (the robot asks for its next action while still busy with this one): served after
  // the requests whose robots wait, until its robot comes to wait for it (OperatorQueue::Needed).
  bool ahead = false;
  std::string operator_id;  // who claimed it
  int64_t shown_ns = 0;
  int64_t claimed_ns = 0;  // when this operator took it
  int64_t renewed_ns = 0;  // its latest claim (the claim timeout runs from here)
  std::string end_reason;  // why it was withdrawn or expired
  int64_t ended_ns = 0;    // when it was answered, withdrawn or expired (on the queue's clock)

  bool open() const {
    return state == RequestState::kPending || state == RequestState::kShown ||
           state == RequestState::kClaimed;
  }
  bool claimable() const {
    return state == RequestState::kPending || state == RequestState::kShown;
  }
  // Its place in age order (the policies' tie-break, and the whole of first-in first-out).
  int64_t place_ns() const { return replaced_created_ns != 0 ? replaced_created_ns : created_ns; }
  // Seconds of budget left at `now_ns`.
  double slack_s(int64_t now_ns) const {
    return deadline_ns == 0 ? time_left_s : static_cast<double>(deadline_ns - now_ns) * 1e-9;
  }
};

}  // namespace gf::operator_queue
