// The checks an operator's answer passes before it reaches a robot, and its recorded form.
#pragma once

#include <string>

#include <core/scene.h>
#include <core/status.h>
#include <orchestrator/operator_client.h>

namespace gf::orchestrator {

// A reach is always acceptable; a push must name a movable object of `scene` (not the goal: that
// is a reach) and put its target on the shelf's interior. The refusal says which and why.
core::Status CheckAnswer(const core::Scene& scene, const OperatorAnswer& answer);

// An answer's basis is empty or one of suggestion, changed, own.
core::Status CheckBasis(const OperatorAnswer& answer);

// {"reach": true} or {"reach": false, "object": ..., "x": ..., "y": ...}, as recorded, with
// "basis" when the operator said whether it was the suggestion.
std::string AnswerJson(const OperatorAnswer& answer);

}  // namespace gf::orchestrator
