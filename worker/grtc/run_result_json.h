// The run result record as JSON (one object), with stable field names documented in
// docs/planning.md: success, failure, planning_time_s, guidance_time_s, actions_proposed,
// actions_succeeded, seed, budget_clock, phases, actions, final state, parameters.
#pragma once

#include <string>

#include <worker/grtc/grtc.h>

namespace gf::worker::grtc {

std::string RunResultJson(const RunResult& result, const core::Scene& scene, int indent = -1);

// One entry of the record's "actions".
std::string ActionRecordJson(const ActionRecord& action, const core::Scene& scene);

}  // namespace gf::worker::grtc
