#include <core/high_level_action.h>

namespace gf::core {

std::string_view ActionOutcomeName(ActionOutcome outcome) {
  switch (outcome) {
    case ActionOutcome::kSucceeded:
      return "succeeded";
    case ActionOutcome::kRejected:
      return "rejected";
    case ActionOutcome::kNoApproach:
      return "no_approach";
    case ActionOutcome::kApproachFailed:
      return "approach_failed";
    case ActionOutcome::kPushFailed:
      return "push_failed";
    case ActionOutcome::kExecutionMissed:
      return "execution_missed";
    case ActionOutcome::kExecutionInvalid:
      return "execution_invalid";
  }
  return "?";
}

}  // namespace gf::core
