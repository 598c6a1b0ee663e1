// An Observation as JSON, the form in which a robot's request travels to the operators (and the
// operator terminal draws it):
//   {"robot_id": "r1", "scene": {...scene file...}, "robot": {"x", "y", "yaw"},
//    "objects": [{"name", "x", "y", "yaw"}, ...], "actions_so_far": 2, "last_outcome":
//    "push_failed", "time_left_s": 251.3}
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
