// Snapshot: the terminal's picture of the queue and the fleet as one JSON document - what every
// page and `guidefleet queue` draw. The field names are the terminal's wire contract
// (docs/terminal.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <operator_queue/request.h>
#include <orchestrator/fleet_view.h>

namespace gf::terminal {

// `open` in service order, `closed` the requests that recently left the queue; `now_ns` on the
// wall clock (Unix epoch).
nlohmann::json Snapshot(const std::vector<operator_queue::Request>& open,
                        const std::vector<operator_queue::Request>& closed,
                        const std::vector<orchestrator::RobotView>& robots,
                        const std::string& policy, int64_t now_ns);

}  // namespace gf::terminal
