// Priority policies: the order in which the operator queue offers open requests.
//   fifo              oldest request first (by place_ns, below)
//   least-slack       least of the robot's budget left first
//   shortest-service  the request expected to take the operator least time first (the robot's
//                     mean claim-to-answer time so far; the queue's overall mean for a robot not
//                     served yet)
//   robot-rr          round robin over robots, starting after the robot served last; each robot's
//                     requests oldest first
// Look-ahead requests (Request::ahead) come after the requests whose robots wait, and deferred
// requests after all others, each group in the same policy's order. Every tie breaks by age
// (Request::place_ns: the creation time, or for a request that replaces its robot's look-ahead,
// the look-ahead's), then request id, so an order is a pure function of the queue's state and the
// time.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <operator_queue/request.h>

namespace gf::operator_queue {

enum class Policy { kFifo, kLeastSlack, kShortestService, kRobotRoundRobin };

std::string_view PolicyName(Policy p);
std::optional<Policy> ParsePolicy(std::string_view name);
// "fifo, least-slack, shortest-service, robot-rr", for help and error messages.
std::string PolicyNames();

// What the policies know beyond the requests themselves.
struct PolicyContext {
  int64_t now_ns = 0;
  // Per robot; not owned (the queue's own, kept up to date); null: none known.
  const std::map<std::string, double>* expected_service_s = nullptr;
  double default_service_s = 0.0;  // for robots not in the map
  std::string last_served_robot;   // for robot-rr
};

// Sorts `requests` into `policy`'s service order: the requests themselves, or pointers to them
// (the same order, without copying a request).
void Order(Policy policy, const PolicyContext& context, std::vector<Request>& requests);
void Order(Policy policy, const PolicyContext& context, std::vector<const Request*>& requests);
// The first of `requests` in `policy`'s order (null for none): without sorting them all, except
// for round robin, whose order is not one request's alone.
const Request* First(Policy policy, const PolicyContext& context,
                     const std::vector<const Request*>& requests);

}  // namespace gf::operator_queue
