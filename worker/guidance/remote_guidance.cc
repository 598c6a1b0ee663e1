#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include <worker/guidance/lookahead.h>
#include <worker/guidance/observation_json.h>
#include <worker/guidance/remote_guidance.h>

namespace gf::worker::guidance {

void RemoteGuidance::LookAhead(const Observation& expected) {
  if (lookahead_) return Refine(expected);
  ++account_.requests;
  lookahead_ = Pending{channel_.Send(expected, ObservationToJson(expected)), expected, {}};
}

void RemoteGuidance::Refine(const Observation& expected) {
  Pending& pending = *lookahead_;
  if (!pending.reply) {
    GuidanceChannel::Reply early = channel_.Wait(pending.request_id, 0.0, nullptr);
    if (early.outcome == GuidanceChannel::Outcome::kAnswered) {
      account_.operator_s += early.decision_s;  // the robot did not wait for it
      pending.reply = early;
    }
  }
  std::string why;
  if (pending.reply) {
    const Decision d = Decide(pending.request_id, *pending.reply, expected);
    if (const auto stale = StaleAnswer(pending.shown, expected, d.action)) why = *stale;
  } else if (const auto moved = MovedMost(pending.shown, expected)) {
    why = fmt::format("the planned push leaves {} {:.3f} m from where it was shown",
                      expected.scene->objects[moved->first].name, moved->second);
  }
  if (why.empty()) {
    // The answer (or the question) stands; later checks compare with the better prediction.
    pending.shown.objects = expected.objects;
    pending.shown.robot = expected.robot;
    return;
  }
  if (pending.reply) {
    ++account_.lookaheads_discarded;
  } else {
    channel_.Withdraw(pending.request_id, "replaced by a look-ahead on the planned scene: " + why);
    ++account_.lookaheads_replaced;
  }
  Observation asked = expected;
  asked.replaces =
      (pending.reply ? "the answer to look-ahead " + pending.request_id + " was not used: "
                     : "look-ahead " + pending.request_id + " was withdrawn: ") +
      why;
  ++account_.requests;
  lookahead_ = Pending{channel_.Send(asked, ObservationToJson(asked)), expected, {}};
}

void RemoteGuidance::RunEnded() {
  if (lookahead_) channel_.Withdraw(lookahead_->request_id, "the robot's run ended");
  lookahead_.reset();
}

GuidanceChannel::Reply RemoteGuidance::Await(const std::string& request_id,
                                             const Observation& observation) {
  const double started = core::WallSeconds();
  GuidanceChannel::Reply reply =
      channel_.Wait(request_id, std::max(0.0, observation.time_left_s), observation.solved);
  const double waited = core::WallSeconds() - started;
  account_.waiting_s += waited;
  if (reply.outcome == GuidanceChannel::Outcome::kAnswered) {
    account_.operator_s += reply.decision_s;
    account_.paper_idle_s += waited - std::min(waited, reply.decision_s);
  } else if (reply.outcome != GuidanceChannel::Outcome::kCancelled) {
    account_.paper_idle_s += waited;
  }
  return reply;
}

Decision RemoteGuidance::Decide(const std::string& request_id, const GuidanceChannel::Reply& reply,
                                const Observation& observation) {
  Decision d;
  d.request_id = request_id;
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
    case GuidanceChannel::Outcome::kNotNeeded:
      channel_.Withdraw(request_id, kSolvedOnItsOwn);
      ++account_.withdrawn_solved;
      d.note = kSolvedOnItsOwn;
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

std::optional<Decision> RemoteGuidance::FromLookAhead(const Observation& observation,
                                                      std::string& replaces) {
  const Pending pending = std::move(*lookahead_);
  lookahead_.reset();
  if (const std::optional<std::string> failed = FailedExpectation(pending.shown, observation)) {
    channel_.Withdraw(pending.request_id, "replaced by a request on the real scene: " + *failed);
    ++account_.lookaheads_replaced;
    replaces = "look-ahead " + pending.request_id + " was withdrawn: " + *failed;
    return std::nullopt;
  }
  const GuidanceChannel::Reply reply =
      pending.reply ? *pending.reply : Await(pending.request_id, observation);
  Decision d = Decide(pending.request_id, reply, observation);
  if (reply.outcome != GuidanceChannel::Outcome::kAnswered) return d;
  if (const std::optional<std::string> stale = StaleAnswer(pending.shown, observation, d.action)) {
    ++account_.lookaheads_discarded;
    replaces = "the answer to look-ahead " + pending.request_id + " was not used: " + *stale;
    return std::nullopt;
  }
  ++account_.lookaheads_used;
  d.note += " (look-ahead)";
  return d;
}

Decision RemoteGuidance::Next(const Observation& observation) {
  const double started = core::WallSeconds();
  std::string replaces;
  std::optional<Decision> decided;
  if (lookahead_) decided = FromLookAhead(observation, replaces);
  if (!decided) {
    Observation asked = observation;
    asked.replaces = replaces;
    ++account_.requests;
    const std::string request_id = channel_.Send(asked, ObservationToJson(asked));
    decided = Decide(request_id, Await(request_id, observation), observation);
    if (!replaces.empty()) decided->note += " (" + replaces + ")";
  }
  // With a CPU budget clock the wait is not in the call's measured CPU time: it is added.
  decided->extra_time_s = clock_ == core::BudgetClock::kCpu ? core::WallSeconds() - started : 0.0;
  return *decided;
}

}  // namespace gf::worker::guidance
