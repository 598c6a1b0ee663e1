#include <limits>

#include <worker/guidance/observation_json.h>
#include <worker/guidance/remote_guidance.h>

namespace gf::worker::guidance {

Decision RemoteGuidance::Next(const Observation& observation) {
  const double started = core::WallSeconds();
  const GuidanceChannel::Reply reply = channel_.Ask(observation, ObservationToJson(observation),
                                                    std::max(0.0, observation.time_left_s));
  const double waited = core::WallSeconds() - started;
  waiting_s_ += waited;
  Decision d;
  d.extra_time_s = clock_ == core::BudgetClock::kCpu ? waited : 0.0;
  switch (reply.outcome) {
    case GuidanceChannel::Outcome::kAnswered:
      if (reply.reach) {
        d.action = core::HighLevelAction::Reach();
        d.note = "operator " + reply.operator_id + ": reach";
      } else {
        const auto index = core::FindObject(*observation.scene, reply.object);
        // An unknown object becomes an index past the end, which Guided-RTC rejects.
        d.action = core::HighLevelAction::Push(index.value_or(std::numeric_limits<size_t>::max()),
                                               reply.target);
        d.note = "operator " + reply.operator_id + ": push " + reply.object;
      }
      break;
    case GuidanceChannel::Outcome::kWithdrawn:
      d.note = "request withdrawn: " + reply.reason + "; reaching";
      break;
    case GuidanceChannel::Outcome::kCancelled:
      d.note = "cancelled while waiting for the operator";
      break;
    case GuidanceChannel::Outcome::kTimedOut:
      d.note = "no answer before the time ran out";
      break;
  }
  return d;
}

}  // namespace gf::worker::guidance
