#include <algorithm>

#include <core/natural_order.h>
#include <orchestrator/robot_listing.h>

namespace gf::orchestrator {
namespace {

bool Waits(const WorkerInfo& w) {
  return w.alive &&
         (w.state == core::RobotState::kWaiting || w.state == core::RobotState::kSpeculating);
}
bool Faulted(const WorkerInfo& w) { return w.alive && !w.fault.empty(); }

// 0: faulted, 1: lost, 2: waiting for an operator, 3: the rest.
int Group(const WorkerInfo& w) {
  if (Faulted(w)) return 0;
  if (!w.alive) return 1;
  return Waits(w) ? 2 : 3;
}

bool Shown(const WorkerInfo& w, RobotShow show) {
  switch (show) {
    case RobotShow::kAll:
      return true;
    case RobotShow::kWaiting:
      return Waits(w);
    case RobotShow::kFaulted:
      return Faulted(w);
    case RobotShow::kLost:
      return !w.alive;
  }
  return true;
}

}  // namespace

FleetSummary Summarize(const std::vector<WorkerInfo>& workers) {
  FleetSummary s;
  s.robots = workers.size();
  for (const WorkerInfo& w : workers) {
    if (!w.alive) {
      ++s.lost;
      continue;
    }
    ++s.by_state[w.state];
    if (Faulted(w)) ++s.faulted;
    if (Waits(w)) ++s.waiting;
  }
  return s;
}

std::vector<size_t> Listing(const std::vector<WorkerInfo>& workers, const RobotQuery& query) {
  std::vector<size_t> listed;
  for (size_t i = 0; i < workers.size(); ++i) {
    const WorkerInfo& w = workers[i];
    if (!Shown(w, query.show)) continue;
    if (!query.id_contains.empty() && w.robot_id.find(query.id_contains) == std::string::npos)
      continue;
    listed.push_back(i);
  }
  std::sort(listed.begin(), listed.end(), [&](size_t x, size_t y) {
    const int gx = Group(workers[x]), gy = Group(workers[y]);
    if (gx != gy) return gx < gy;
    return core::NaturalLess(workers[x].robot_id, workers[y].robot_id);
  });
  return listed;
}

ListedPage ListPage(const std::vector<WorkerInfo>& workers, const RobotQuery& query) {
  ListedPage page;
  page.summary = Summarize(workers);
  const std::vector<size_t> listed = Listing(workers, query);
  page.matching = listed.size();
  page.first = std::min(query.first, listed.size());
  for (size_t i = page.first; i < listed.size() && page.robots.size() < query.count; ++i)
    page.robots.push_back(listed[i]);
  return page;
}

}  // namespace gf::orchestrator
