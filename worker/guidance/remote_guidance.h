// RemoteGuidance: high-level actions from an operator somewhere else - a person at the queue
// terminal or the synthetic operator in the orchestrator - reached through a GuidanceChannel. Each
// Next() sends the observation (or takes up the look-ahead request sent for it, lookahead.h) and
// waits, wall clock, for the answer, a cancel, the robot solving the reach itself
// (Observation::solved) or the end of the robot's time; the wait is the robot's waiting time. With
// a CPU budget clock the wait is reported as extra decision time, so it counts inside T_overall as
// the paper has it; with the wall clock it is already in the call's measured time.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include <core/clock.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

// The reason a robot gives when it withdraws a request because it found the reach itself.
inline constexpr const char* kSolvedOnItsOwn = "solved on its own: an exact reach was found";

class GuidanceChannel {
 public:
  enum class Outcome { kAnswered, kCancelled, kTimedOut, kNotNeeded };
  struct Reply {
    Outcome outcome = Outcome::kTimedOut;
    bool reach = true;
    std::string object;  // by name
    core::Vec2 target{0.0, 0.0};
    std::string operator_id;
    double decision_s = 0.0;  // the operator's time on it, claim to answer
    std::string basis;        // "suggestion", "changed", "own", or empty (unknown)
  };
  virtual ~GuidanceChannel() = default;
  // Publishes a request for `observation` and returns its id at once.
  virtual std::string Send(const Observation& observation, const std::string& observation_json) = 0;
  // Blocks until the request's reply arrives (it may have arrived already), the job is cancelled,
  // `not_needed` is set (kNotNeeded) or `timeout_s` passes.
  virtual Reply Wait(const std::string& request_id, double timeout_s,
                     const std::atomic<bool>* not_needed) = 0;
  // The robot no longer needs an answer: the operators are told why, and a reply that still
  // arrives is dropped.
  virtual void Withdraw(const std::string& request_id, const std::string& reason) = 0;
};

class RemoteGuidance : public GuidanceSource {
 public:
  // `suggester` (not owned, may be null): whose decision each request carries as a suggestion.
  // `fallback_after_s` > 0 (with a suggester): a request on the real scene that has no answer after
  // that long is withdrawn and the robot follows its suggestion (the action's source "fallback",
  // never the operator's).
  RemoteGuidance(GuidanceChannel& channel, core::BudgetClock clock,
                 GuidanceSource* suggester = nullptr, double fallback_after_s = 0.0)
      : channel_(channel),
        clock_(clock),
        suggester_(suggester),
        fallback_after_s_(fallback_after_s) {}

  std::string Name() const override { return "operator"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override {
    return {{"suggestions", suggester_ != nullptr ? suggester_->Name() : "none"}};
  }
  Decision Next(const Observation& observation) override;
  bool WaitsForSomeone() const override { return true; }
  void LookAhead(const Observation& expected) override;
  void SolvedOnItsOwn() override;
  void RunEnded() override;
  WaitAccount Waiting() const override { return account_; }

 private:
  // Counts an answer's basis (Decision::basis).
  void CountBasis(const std::string& basis);
  // Sends `observation` with the suggester's suggestion, if there is a suggester; its id. The
  // suggestion is kept in last_suggestion_.
  std::string Ask(Observation observation);
  // Waits for a request on the real scene; with a fallback, follows the suggestion instead when
  // no answer comes in time.
  Decision AwaitOrFallBack(const std::string& request_id, const Observation& observation);
  // Waits for the reply to `request_id`, accounting the wait and the operator's time.
  GuidanceChannel::Reply Await(const std::string& request_id, const Observation& observation);
  // The decision a reply makes (the request withdrawn if the robot solved the reach itself).
  Decision Decide(const std::string& request_id, const GuidanceChannel::Reply& reply,
                  const Observation& observation);
  // The pending look-ahead's decision if it stands on `observation`; none (with `replaces` set to
  // why, and `replaced_id` to the look-ahead's id, for the request that replaces it) if it does
  // not.
  std::optional<Decision> FromLookAhead(const Observation& observation, std::string& replaces,
                                        std::string& replaced_id);

  struct Pending {
    std::string request_id;
    Observation shown;
    std::optional<GuidanceChannel::Reply> reply;  // taken early, before its robot needed it
  };
  // Takes the look-ahead's answer if it has arrived (the robot did not wait for it).
  void TakeEarlyReply(Pending& pending);
  // A newer expectation for the pending look-ahead (the push's plan predicts the scene): keeps it
  // if it still stands, else replaces it.
  void Refine(const Observation& expected);

  GuidanceChannel& channel_;
  core::BudgetClock clock_;
  GuidanceSource* suggester_;
  double fallback_after_s_;
  std::optional<Decision> last_suggestion_;
  WaitAccount account_;
  std::optional<Pending> lookahead_;
};

}  // namespace gf::worker::guidance
