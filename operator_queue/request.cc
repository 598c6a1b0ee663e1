#include <operator_queue/request.h>

namespace gf::operator_queue {

std::string_view RequestStateName(RequestState s) {
  switch (s) {
    case RequestState::kPending:
      return "pending";
    case RequestState::kShown:
      return "shown";
    case RequestState::kClaimed:
      return "claimed";
    case RequestState::kAnswered:
      return "answered";
    case RequestState::kWithdrawn:
      return "withdrawn";
    case RequestState::kExpired:
      return "expired";
  }
  return "?";
}

}  // namespace gf::operator_queue
