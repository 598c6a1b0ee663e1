// RequestRouter: the operator queue together with its record. Every request the fleet routes to
// the operators is kept in the OperatorQueue (operator_queue/, pure logic) and written to the
// FleetLog as its lifecycle moves: created, shown, drawn, claimed, answered, withdrawn. Requests
// the queue expires on its own are recorded as withdrawn ("expired: ...") by the next call that
// passes the time. Not thread-safe: the Fleet calls it under its lock.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <analytics/fleet_log.h>
#include <operator_queue/operator_queue.h>

namespace gf::orchestrator {

class RequestRouter {
 public:
  // `log` must outlive the router.
  RequestRouter(analytics::FleetLog& log, const operator_queue::QueueOptions& options)
      : log_(log), queue_(options) {}

  // Queues a new request and records its creation; a repeated id is refused.
  core::Status Add(const operator_queue::Request& request);

  // The head of the queue, recorded as shown to an operator.
  std::optional<operator_queue::Request> Head(int64_t now_ns);
  operator_queue::QueueView View(int64_t now_ns, const operator_queue::QueueQuery& query);
  std::optional<operator_queue::Request> Find(const std::string& request_id) const;
  bool IsOpen(const std::string& request_id) const { return queue_.IsOpen(request_id); }

  // A page drew the request (recorded the first time; not a change of the queue's order).
  void MarkDrawn(const std::string& request_id, int64_t now_ns);
  core::Status Claim(const std::string& request_id, const std::string& operator_id, int64_t now_ns);
  core::Status Defer(const std::string& request_id, const std::string& operator_id, int64_t now_ns);
  core::Status GiveBack(const std::string& request_id, const std::string& operator_id,
                        int64_t now_ns);
  // Answers for `operator_id`, taking the request on the way when nobody holds it (one step for
  // scripts) and renewing the claim when this operator holds it; refused when another operator
  // holds it or it is closed. Records the answer (`answer_json`); returns the answered request.
  core::Result<operator_queue::Request> Answer(const std::string& request_id,
                                               const std::string& operator_id,
                                               const std::string& answer_json, int64_t now_ns);
  // Withdraws an open request, in the queue and in the record; false if it is not open.
  bool Withdraw(const std::string& request_id, const std::string& reason, int64_t now_ns);
  // `robot_id` waits: its look-aheads are served as ordinary requests from now on (how many).
  int Needed(const std::string& robot_id) { return queue_.Needed(robot_id); }
  // Withdraws every open request of `robot_id`, in the queue and in the record; returns how many.
  size_t WithdrawRobot(const std::string& robot_id, const std::string& reason, int64_t now_ns);

  void SetPolicy(operator_queue::Policy policy) { queue_.SetPolicy(policy); }
  operator_queue::Policy policy() const { return queue_.policy(); }

 private:
  // Records the requests the queue expired, and the claims that ended unanswered, since the last
  // call.
  void RecordExpired(int64_t now_ns);

  analytics::FleetLog& log_;
  operator_queue::OperatorQueue queue_;
};

}  // namespace gf::orchestrator
