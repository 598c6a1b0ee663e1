#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include <worker/guidance/lookahead.h>
#include <worker/guidance/observation_json.h>
#include <worker/guidance/remote_guidance.h>

namespace gf::worker::guidance {

void RemoteGuidance::LookAhead(const Observation& expected) {
  if (lookahead_) return Refine(expected);
  lookahead_ = Pending{Ask(expected), expected, {}};
}

std::string RemoteGuidance::Ask(Observation observation) {
  ++account_.requests;
  last_suggestion_.reset();
  if (suggester_ != nullptr) {
    last_suggestion_ = suggester_->Next(observation);
    observation.suggestion = last_suggestion_->action;
    observation.suggestion_note = last_suggestion_->note;
  }
  return channel_.Send(observation, ObservationToJson(observation));
}

void RemoteGuidance::TakeEarlyReply(Pending& pending) {
  if (pending.reply) return;
  GuidanceChannel::Reply early = channel_.Wait(pending.request_id, 0.0, nullptr);
  if (early.outcome != GuidanceChannel::Outcome::kAnswered) return;
  account_.operator_s += early.decision_s;  // the robot did not wait for it
  CountBasis(early.basis);
  pending.reply = early;
}

void RemoteGuidance::Refine(const Observation& expected) {
  Pending& pending = *lookahead_;
  TakeEarlyReply(pending);
  // Unanswered, the question stands: replacing it would throw away the operator's thinking so far,
  // and its answer is checked against the real scene anyway.
  if (!pending.reply) return;
  const Decision d = Decide(pending.request_id, *pending.reply, expected);
  const std::optional<std::string> stale = StaleAnswer(pending.shown, expected, d.action);
  if (!stale) {
    // The answer stands on the plan's prediction: the last check compares with that instead.
    pending.shown.objects = expected.objects;
    pending.shown.robot = expected.robot;
    return;
  }
  // The answer will not stand: ask again at once, on the planned scene, while the robot executes.
  ++account_.lookaheads_discarded;
  Observation asked = expected;
  asked.replaces = "the answer to look-ahead " + pending.request_id + " was not used: " + *stale;
  asked.replaces_request = pending.request_id;
  lookahead_ = Pending{Ask(asked), expected, {}};
}

void RemoteGuidance::SolvedOnItsOwn() {
  if (!lookahead_) return;
  channel_.Withdraw(lookahead_->request_id, kSolvedOnItsOwn);
  ++account_.withdrawn_solved;
  lookahead_.reset();
}

void RemoteGuidance::RunEnded() {
  if (lookahead_) channel_.Withdraw(lookahead_->request_id, "the robot's run ended");
  lookahead_.reset();
}

void RemoteGuidance::CountBasis(const std::string& basis) {
  if (basis == "suggestion") ++account_.suggestions_taken;
  if (basis == "changed") ++account_.suggestions_changed;
  if (basis == "own") ++account_.suggestions_ignored;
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
    CountBasis(reply.basis);
  } else if (reply.outcome != GuidanceChannel::Outcome::kCancelled) {
    account_.paper_idle_s += waited;
  }
  return reply;
}

Decision RemoteGuidance::Decide(const std::string& request_id, const GuidanceChannel::Reply& reply,
                                const Observation& observation) {
  Decision d;
  d.request_id = request_id;
  d.basis = reply.basis;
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
      if (!reply.basis.empty()) d.note += " [" + reply.basis + "]";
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
                                                      std::string& replaces,
                                                      std::string& replaced_id) {
  Pending pending = std::move(*lookahead_);
  lookahead_.reset();
  replaced_id = pending.request_id;  // what a request asked instead replaces
  // Withdrawn if the push it assumed failed, or if, still unanswered, it shows a scene that is not
  // there: asked again on the real one, in its place, rather than answered on the wrong one and
  // asked again after.
  std::optional<std::string> withdraw = FailedExpectation(pending.shown, observation);
  if (!withdraw) {
    TakeEarlyReply(pending);
    if (!pending.reply) withdraw = DriftedScene(pending.shown, observation);
  }
  if (withdraw) {
    channel_.Withdraw(pending.request_id, "replaced by a request on the real scene: " + *withdraw);
    ++account_.lookaheads_replaced;
    replaces = "look-ahead " + pending.request_id + " was withdrawn: " + *withdraw;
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

Decision RemoteGuidance::AwaitOrFallBack(const std::string& request_id,
                                         const Observation& observation) {
  const std::optional<Decision> suggestion = last_suggestion_;
  if (fallback_after_s_ <= 0.0 || !suggestion || observation.time_left_s <= fallback_after_s_)
    return Decide(request_id, Await(request_id, observation), observation);
  Observation bounded = observation;
  bounded.time_left_s = fallback_after_s_;
  const GuidanceChannel::Reply reply = Await(request_id, bounded);
  if (reply.outcome != GuidanceChannel::Outcome::kTimedOut)
    return Decide(request_id, reply, observation);
  const std::string why =
      fmt::format("no answer in {:g} s: the robot follows its suggestion", fallback_after_s_);
  channel_.Withdraw(request_id, why);
  ++account_.fallbacks;
  Decision d = *suggestion;
  d.request_id = request_id;
  d.source = "fallback";
  d.basis.clear();
  d.note = why + " (" + suggestion->note + ")";
  return d;
}

Decision RemoteGuidance::Next(const Observation& observation) {
  const double started = core::WallSeconds();
  std::string replaces, replaced_id;
  std::optional<Decision> decided;
  if (lookahead_) decided = FromLookAhead(observation, replaces, replaced_id);
  if (!decided) {
    Observation asked = observation;
    asked.replaces = replaces;
    if (!replaces.empty()) asked.replaces_request = replaced_id;
    const std::string request_id = Ask(asked);
    decided = AwaitOrFallBack(request_id, observation);
    if (!replaces.empty()) decided->note += " (" + replaces + ")";
  }
  // With a CPU budget clock the wait is not in the call's measured CPU time: it is added.
  decided->extra_time_s = clock_ == core::BudgetClock::kCpu ? core::WallSeconds() - started : 0.0;
  return *decided;
}

}  // namespace gf::worker::guidance
