// Snapshot: the terminal's picture of the queue and the fleet as one JSON document - what every
// page and `guidefleet queue` draw. The field names are the terminal's wire contract
// (docs/terminal.md).
//
// A snapshot is bounded however large the fleet: the queue's counts and a bounded part of it
// (operator_queue/queue_view.h), the fleet's summary and one page of robots (FleetView::Page).
// What is large and does not change - a request's observation, a running job's scene - goes to a
// page once: given the page's PageMemory, a snapshot leaves out what the page's previous snapshot
// carried or the page already had, and the page keeps it. A snapshot may also leave out the fleet's
// part (`fleet`, `view`, `robots`: the page keeps the last it had), so that a queue that changes
// forty times a second does not redraw the robots' tiles as often.
#pragma once

#include <cstdint>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include <operator_queue/queue_view.h>
#include <orchestrator/fleet_view.h>

namespace gf::terminal {

struct SnapshotParts;

// What one page holds from its previous snapshot: the observations (by request id) and scenes (by
// robot and job) it was sent or kept. A page keeps exactly what its latest snapshot names (and the
// scenes of the tiles it keeps when a snapshot has no robots), so this is always that set.
// Forget() when a snapshot did not reach it.
class PageMemory {
 public:
  void Forget() { held_.clear(); }
  size_t size() const { return held_.size(); }

 private:
  friend nlohmann::json Snapshot(const SnapshotParts&, PageMemory*);
  std::set<std::string> held_;
};

struct SnapshotParts {
  const operator_queue::QueueView& queue;
  // The fleet's part: its summary and the page of robots `robot_query` asked for (echoed). Null:
  // left out, the page keeps what it has.
  const orchestrator::RobotPage* robots;
  const orchestrator::RobotQuery& robot_query;
  const std::string& policy;
  int64_t now_ns = 0;  // wall clock (Unix epoch)
};

// `memory` null: everything in full (the HTTP snapshot, a first frame without memory).
nlohmann::json Snapshot(const SnapshotParts& parts, PageMemory* memory);

}  // namespace gf::terminal
