// GuidanceSource: the paper's NextHighLevelAction(q_current). Implementations: none, heuristic
// (Algorithm 3), NAMO, a scripted list, the synthetic operator, and (later) a human through the
// operator queue. A source sees only an Observation - what the operator terminal shows - never the
// planner's internals.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <core/high_level_action.h>
#include <core/scene.h>

namespace gf::worker::guidance {

// The scene state a source decides on.
struct Observation {
  std::string robot_id = "robot";      // which robot asks (one operator may serve several)
  const core::Scene* scene = nullptr;  // shapes, names, the goal, the shelf (poses: the start)
  core::Pose2 robot;                   // the end-effector now
  std::vector<core::Pose2> objects;    // every object now, in scene order
  size_t actions_so_far = 0;
  std::optional<core::ActionOutcome> last_outcome;   // of the previous action, if any
  std::optional<core::HighLevelAction> last_action;  // the push that outcome belongs to
  double time_left_s = 0.0;                          // of the run's overall budget
  // Empty for the scene as it is. For a look-ahead (lookahead.h): the action after which the scene
  // is expected to look like this, shown to the operator ("push o4 -> (1.550, 0.120) succeeds").
  std::string expected_after;
  // Empty, or why this request replaces an earlier look-ahead, shown to the operator ("the
  // answer to r1/j1/3 was not used: o4, the object to push, ended 0.071 m from where it was
  // shown").
  std::string replaces;
  // With `replaces`: the id of the look-ahead request replaced; the new request takes its place in
  // the operators' queue (the robot has been waiting since then, or was to be served by then).
  std::string replaces_request;
  // A suggested action, staged for the operator (CorridorClearing, corridor_clearing.h), and why;
  // none when the robot offers none.
  std::optional<core::HighLevelAction> suggestion;
  std::string suggestion_note;

  // Not part of what an operator sees: set by the robot, from another thread, when it no longer
  // needs this decision (it found an exact way to the goal on its own while waiting). A source
  // that waits for someone withdraws its request and returns at once; the others may ignore it.
  const std::atomic<bool>* solved = nullptr;
};

struct Decision {
  Decision() = default;
  Decision(core::HighLevelAction a, double extra_s, std::string why)
      : action(a), extra_time_s(extra_s), note(std::move(why)) {}

  core::HighLevelAction action;
  // Time the decision took beyond the call itself (a simulated operator's thinking time, s); the
  // caller adds the call's own measured duration.
  double extra_time_s = 0.0;
  std::string note;        // why, for logs and records (e.g. "o4 blocks the corridor at 0.21 m")
  std::string request_id;  // the operator request it answers; empty for local sources
  // For an answer to a request with a suggestion: "suggestion" (taken as staged), "changed" (the
  // suggested object, another target, or ...) or "own"; empty when there was none to take.
  std::string basis = {};
  // Who decided, when not the source itself (its Name()): "fallback" for a robot that followed its
  // suggestion because no answer came (remote_guidance.h).
  std::string source = {};
};

// How a run's requests to an operator went, as the robot saw them (docs/metrics.md). All wall
// clock, seconds.
struct WaitAccount {
  int requests = 0;              // asked, look-aheads included
  int lookaheads_used = 0;       // look-ahead answers executed
  int lookaheads_replaced = 0;   // withdrawn unanswered: the push failed, or the scene drifted
  int lookaheads_discarded = 0;  // answered, but the scene turned out otherwise (lookahead.h)
  int withdrawn_solved = 0;      // requests withdrawn because the robot solved the reach itself
  int suggestions_taken = 0;     // answers that were the suggestion, changed it, or ignored it
  int suggestions_changed = 0;
  int suggestions_ignored = 0;
  int fallbacks = 0;        // requests withdrawn because the robot followed its suggestion instead
  double waiting_s = 0.0;   // the robot blocked on an answer
  double operator_s = 0.0;  // the operators' time on its answers (claim to answer)
  // The paper's planner idle time: waiting while no operator was working on the request (waiting
  // minus the operator's own time on it), so 0 for a robot whose operator serves only it.
  double paper_idle_s = 0.0;
};

class GuidanceSource {
 public:
  virtual ~GuidanceSource() = default;
  // "none", "heuristic", "corridor", "namo", "synthetic", "scripted"
  virtual std::string Name() const = 0;
  // The source's parameters, as "key=value" pairs, recorded with every result.
  virtual std::vector<std::pair<std::string, std::string>> Parameters() const = 0;
  virtual Decision Next(const Observation& observation) = 0;
  // Whether Next() waits for someone else (an operator): only then do look-ahead and speculation
  // (grtc.h) have anything to overlap.
  virtual bool WaitsForSomeone() const { return false; }
  // The robot has its action and will now plan and execute it: a source that waits for someone
  // may ask for the next one already, on the scene `expected` after this action (lookahead.h).
  // The next Next() then uses that answer if the scene turned out as expected, else asks again.
  virtual void LookAhead(const Observation& /*expected*/) {}
  // The robot found its reach without the guidance it asked for ahead (reach first, grtc.h):
  // that request is withdrawn at once, "solved on its own", before the reach is executed.
  virtual void SolvedOnItsOwn() {}
  // The run is over: anything still asked of an operator is withdrawn.
  virtual void RunEnded() {}
  // How waiting for answers from outside went; all zero for local sources.
  virtual WaitAccount Waiting() const { return {}; }
};

}  // namespace gf::worker::guidance
