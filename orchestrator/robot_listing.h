// The fleet panel's arithmetic over the workers' records, for FleetView::Page: the summary in
// numbers, and which robots a query lists in which order (fleet_view.h). Pure functions.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include <orchestrator/fleet_view.h>

namespace gf::orchestrator {

FleetSummary Summarize(const std::vector<WorkerInfo>& workers);

// Indices into `workers` of the robots `query.show` and `query.id_contains` let through, in
// display order (RobotQuery); `first` and `count` are not applied.
std::vector<size_t> Listing(const std::vector<WorkerInfo>& workers, const RobotQuery& query);

// The page `query` asks for, as indices into `workers`: the summary, how many the filter lets
// through, where the page starts among them (at most that many), and its robots in display order.
struct ListedPage {
  FleetSummary summary;
  size_t matching = 0;
  size_t first = 0;
  std::vector<size_t> robots;
};
ListedPage ListPage(const std::vector<WorkerInfo>& workers, const RobotQuery& query);

}  // namespace gf::orchestrator
