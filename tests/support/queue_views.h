// Whole views of an operator client's queue, for tests of small queues: every open request in
// service order, and every request closed in the last half minute (OperatorClient::Queue bounds
// what a display asks for; a test asks for everything).
#pragma once

#include <cstdint>
#include <vector>

#include <operator_queue/queue_view.h>
#include <orchestrator/operator_client.h>

namespace gf::testing {

inline std::vector<operator_queue::Request> OpenRequests(orchestrator::OperatorClient& client) {
  operator_queue::QueueQuery query;
  query.head = query.claimed = SIZE_MAX;
  query.closed = 0;
  return client.Queue(query).requests;
}

inline std::vector<operator_queue::Request> RecentlyClosed(orchestrator::OperatorClient& client) {
  operator_queue::QueueQuery query;
  query.head = query.claimed = 0;
  query.closed = SIZE_MAX;
  return client.Queue(query).closed;
}

}  // namespace gf::testing
