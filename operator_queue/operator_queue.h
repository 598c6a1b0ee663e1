// OperatorQueue: the robots' requests for a high-level action, waiting for an operator. Pure logic:
// time is passed in (ns), no threads, no I/O; not thread-safe (its owner locks).
//
// A request is pending until an operator claims it; a claimed request is answered by that operator,
// or goes back to pending when the claim sees no answer within `claim_timeout_ns`; it can be
// withdrawn at any time before it is answered (the robot finished, died or ran out of time), and
// then leaves every view with its reason. No request can be answered twice. This order is
// FIFO: the oldest pending request first; ties (same time) by request id.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <core/status.h>

namespace gf::operator_queue {

enum class RequestState { kPending, kClaimed, kAnswered, kWithdrawn };

struct Request {
  std::string request_id;
  std::string robot_id;
  std::string job_id;
  std::string observation_json;  // what the operator must see
  double time_left_s = 0.0;
  uint32_t actions_so_far = 0;
  std::string last_outcome;
  int64_t created_ns = 0;

  RequestState state = RequestState::kPending;
  std::string operator_id;  // who claimed it
  int64_t claimed_ns = 0;
  std::string withdraw_reason;
};

class OperatorQueue {
 public:
  explicit OperatorQueue(int64_t claim_timeout_ns = 60'000'000'000)
      : claim_timeout_ns_(claim_timeout_ns) {}

  // Adds a pending request; a request id seen before is refused.
  core::Status Add(Request request);
  // The pending requests in service order (FIFO), after expiring stale claims at `now_ns`.
  std::vector<Request> Pending(int64_t now_ns);
  std::optional<Request> Head(int64_t now_ns);
  // `operator_id` takes the request: it must be pending.
  core::Result<Request> Claim(const std::string& request_id, const std::string& operator_id,
                              int64_t now_ns);
  // The claiming operator answers: the request leaves the queue. Refused if it is not claimed by
  // that operator (someone else has it, it was answered, withdrawn or unknown).
  core::Result<Request> Answer(const std::string& request_id, const std::string& operator_id,
                               int64_t now_ns);
  // Withdraws a pending or claimed request; false if it is unknown or already answered.
  bool Withdraw(const std::string& request_id, const std::string& reason);
  // Withdraws every open request of a robot (it died); returns their ids.
  std::vector<std::string> WithdrawRobot(const std::string& robot_id, const std::string& reason);

  std::optional<Request> Find(const std::string& request_id) const;
  size_t open() const;  // pending + claimed

 private:
  void ExpireClaims(int64_t now_ns);
  int64_t claim_timeout_ns_;
  std::map<std::string, Request> requests_;
};

}  // namespace gf::operator_queue
