// OperatorClient: the one interface through which operators - the synthetic operator, the web
// terminal and the text client - see and answer the robots' requests. An operator takes a request
// (the head of the queue), claims it, decides, and answers; the fleet delivers the answer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <core/status.h>
#include <operator_queue/operator_queue.h>

namespace gf::orchestrator {

struct OperatorAnswer {
  bool reach = false;
  std::string object;  // by name, for a push
  double x = 0.0;
  double y = 0.0;
  // Whether it is the request's suggestion: "suggestion" (as staged), "changed" (edited), "own"
  // (another action), or empty (the request had none, or the operator does not say).
  std::string basis = {};
};

class OperatorClient {
 public:
  virtual ~OperatorClient() = default;
  // The request at the head of the queue for `operator_id`, waiting up to `timeout_s` for one.
  virtual std::optional<operator_queue::Request> NextRequest(const std::string& operator_id,
                                                             double timeout_s) = 0;
  // The queue's counts and the bounded part of it `query` asks for (operator_queue/queue_view.h):
  // its first requests in service order, those being answered, the latest to leave and why.
  virtual operator_queue::QueueView Queue(const operator_queue::QueueQuery& query) = 0;
  // A terminal page drew the request for `operator_id`.
  virtual void MarkDrawn(const std::string& request_id, const std::string& operator_id) = 0;
  // Takes the request (or renews this operator's claim on it).
  virtual core::Status Claim(const std::string& request_id, const std::string& operator_id) = 0;
  // "Later": gives the request back, to be offered after the others.
  virtual core::Status Defer(const std::string& request_id, const std::string& operator_id) = 0;
  // Gives the request back as it is, in its place (an operator called away to a robot that waits).
  virtual core::Status GiveBack(const std::string& request_id, const std::string& operator_id) = 0;
  // Answers a request this operator holds, or one nobody holds (claiming it on the way). Refused
  // (with the reason, and nothing claimed) when another operator holds it, it is no longer open,
  // or the action is invalid for the robot's scene (unknown or goal object for a push, target off
  // the shelf).
  virtual core::Status Answer(const std::string& request_id, const std::string& operator_id,
                              const OperatorAnswer& answer) = 0;
  // Whether the request is still open (pending, shown or claimed).
  virtual bool IsOpen(const std::string& request_id) = 0;
  // The queue's priority policy, by name (operator_queue/policy.h); switchable while running.
  virtual core::Status SetPolicy(const std::string& name) = 0;
  virtual std::string policy() = 0;
};

}  // namespace gf::orchestrator
