// An Observation as JSON, the form in which a robot's request travels to the operators (and the
// operator terminal draws it):
//   {"robot_id": "r1", "scene": {...scene file...}, "robot": {"x", "y", "yaw"},
//    "objects": [{"name", "x", "y", "yaw"}, ...], "actions_so_far": 2, "last_outcome":
//    "push_failed", "last_action": {"object", "x", "y"}, "time_left_s": 251.3,
//    "expected_after": "push o4 -> (1.550, 0.120) succeeds", "replaces": "...",
//    "suggestion": {"action": "push", "object", "x", "y", "note"} | {"action": "reach", "note"}}
// (`last_action`: the push `last_outcome` belongs to; `expected_after`: only for look-ahead
// requests, `replaces`: only for a request that replaces one, lookahead.h).
#pragma once

#include <memory>
#include <string>

#include <core/status.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

std::string ObservationToJson(const Observation& observation);

// An observation with the scene it points to.
struct ParsedObservation {
  std::unique_ptr<core::Scene> scene;
  Observation observation;  // observation.scene points into `scene`
};

core::Result<ParsedObservation> ObservationFromJson(const std::string& text);

}  // namespace gf::worker::guidance
