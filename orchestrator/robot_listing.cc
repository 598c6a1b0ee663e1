#include <algorithm>
#include <cctype>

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

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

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

bool NaturalLess(std::string_view a, std::string_view b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (IsDigit(a[i]) && IsDigit(b[j])) {
      size_t ei = i, ej = j;
      while (ei < a.size() && IsDigit(a[ei])) ++ei;
      while (ej < b.size() && IsDigit(b[ej])) ++ej;
      // Numbers compare by value: without leading zeros, the longer is larger.
      std::string_view x = a.substr(i, ei - i), y = b.substr(j, ej - j);
      while (x.size() > 1 && x.front() == '0') x.remove_prefix(1);
      while (y.size() > 1 && y.front() == '0') y.remove_prefix(1);
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = ei;
      j = ej;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;  // equal up to leading zeros: any fixed order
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
    return NaturalLess(workers[x].robot_id, workers[y].robot_id);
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
