// HighLevelAction: the paper's (o_i, x_i, y_i) - push object o_i into the target region of diameter
// kTargetDiameter centred at (x, y) - or "reach for the goal now". ActionOutcome says what became
// of one.
#pragma once

#include <string>
#include <string_view>

#include <core/pose2.h>

namespace gf::core {

// The paper's d: a push succeeds when the object's centre ends within d/2 of the target centroid.
inline constexpr double kTargetDiameter = 0.2;

struct HighLevelAction {
  enum class Kind { kPush, kReach };
  Kind kind = Kind::kReach;
  size_t object = 0;  // index into the scene's objects (pushes)
  Vec2 target{0.0, 0.0};

  static HighLevelAction Reach() { return {}; }
  static HighLevelAction Push(size_t object, Vec2 target) { return {Kind::kPush, object, target}; }
  bool is_reach() const { return kind == Kind::kReach; }
};

enum class ActionOutcome {
  kSucceeded,         // approached, pushed, and the object ended in the target region
  kRejected,          // not a valid action (unknown object, the goal, a target off the shelf)
  kNoApproach,        // no approaching state free of the shelf
  kApproachFailed,    // no approach plan within the push time limit
  kPushFailed,        // no push plan within the push time limit
  kExecutionMissed,   // executed, but the object ended outside the target region
  kExecutionInvalid,  // executing it broke a validity rule
};

std::string_view ActionOutcomeName(ActionOutcome outcome);  // "succeeded", "push_failed", ...

}  // namespace gf::core
