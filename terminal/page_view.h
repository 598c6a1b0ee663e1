// PageView: what a terminal page asks to see of the fleet - which robots, and which part of their
// list - from its {"op": "view", ...} message or, for GET /api/snapshot, the query string:
//   {"op": "view", "show": "all|waiting|faulted|lost", "robot": "r1", "first": 0, "count": 24}
// Every field is optional (the defaults of RobotQuery). Refused, with the reason: a show that is
// not one of the four, a robot filter over 64 characters or with characters no robot id has, a
// negative or non-integer first or count, a count over kMaxTiles.
#pragma once

#include <cstddef>
#include <string_view>

#include <nlohmann/json.hpp>

#include <core/status.h>
#include <orchestrator/fleet_view.h>

namespace gf::terminal {

inline constexpr size_t kMaxTiles = 200;  // robots in one snapshot, at most

// Whether `message` (a page's command) is a view message.
bool IsViewMessage(const nlohmann::json& message);
core::Result<orchestrator::RobotQuery> ParseRobotQuery(const nlohmann::json& message);

}  // namespace gf::terminal
