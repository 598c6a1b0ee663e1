// OperatorClient: the one interface through which operators - the synthetic operator here, the web
// terminal and the text client later - see and answer the robots' requests. An operator takes the
// request at the head of its view, claims it, decides, and answers; the fleet delivers the answer.
#pragma once

#include <optional>
#include <string>

#include <core/status.h>
#include <operator_queue/operator_queue.h>

namespace gf::orchestrator {

struct OperatorAnswer {
  bool reach = false;
  std::string object;  // by name, for a push
  double x = 0.0;
  double y = 0.0;
};

class OperatorClient {
 public:
  virtual ~OperatorClient() = default;
  // The request at the head of the queue for `operator_id`, waiting up to `timeout_s` for one.
  virtual std::optional<operator_queue::Request> NextRequest(const std::string& operator_id,
                                                             double timeout_s) = 0;
  virtual core::Status Claim(const std::string& request_id, const std::string& operator_id) = 0;
  // Refused (with the reason) when the request is not this operator's to answer any more, or the
  // action is invalid for the robot's scene (unknown or goal object for a push, target off the
  // shelf).
  virtual core::Status Answer(const std::string& request_id, const std::string& operator_id,
                              const OperatorAnswer& answer) = 0;
  // Whether the request is still open (pending or claimed).
  virtual bool IsOpen(const std::string& request_id) = 0;
};

}  // namespace gf::orchestrator
