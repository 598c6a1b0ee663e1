// QueueView: what a display shows of the operator queue - its counts and a bounded part of its
// requests - so that a page's picture of a queue thousands long stays small: the first claimable
// requests (what an operator takes next), the claimed ones (who is answering what), the latest
// closed ones (why a request left), one request asked for by id, and the ids of the requests that
// arrived since the display last looked (a new request alerts the operator wherever it is queued).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <operator_queue/request.h>

namespace gf::operator_queue {

struct QueueCounts {
  size_t open = 0;       // pending, shown and claimed
  size_t claimable = 0;  // pending and shown
  size_t claimed = 0;
  size_t deferred = 0;  // claimable ones an operator put off ("later")
  size_t ahead = 0;     // open look-aheads
  bool operator==(const QueueCounts&) const = default;
};

struct QueueQuery {
  size_t head = 12;                           // claimable requests, the first in the policy's order
  size_t claimed = 64;                        // claimed requests, the first in the policy's order
  std::set<std::string> claimed_by;           // and every one these operators hold
  size_t closed = 20;                         // the latest closed requests ...
  int64_t closed_window_ns = 30'000'000'000;  // ... that ended this recently
  // The ids of the open requests added after the first `arrived_since` (QueueView::arrivals of an
  // earlier view); none when unset.
  std::optional<uint64_t> arrived_since;
  std::string include;  // a further request, by id, wherever it is queued (if open)
};

struct QueueView {
  int64_t now_ns = 0;
  uint64_t arrivals = 0;  // requests ever added to the queue
  QueueCounts counts;
  std::vector<Request> requests;  // in the policy's order
  std::vector<Request> closed;    // the latest first
  std::vector<std::string> arrived;
};

}  // namespace gf::operator_queue
