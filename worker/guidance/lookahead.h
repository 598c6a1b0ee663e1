// Look-ahead requests: a robot that has its action asks its operator for the next one at once, on
// the scene it expects after this action (the target reached: ExpectedAfter), so that the operator
// decides while the robot plans and executes. Once the push is planned, an answer already given is
// checked against the plan's predicted end (PredictedAfter) and, if it does not stand there, asked
// again at once on the planned scene; an unanswered look-ahead stays as it is. When the action is
// over, the answer stands only if the scene turned out as the operator was shown it; otherwise the
// look-ahead request is withdrawn with the reason and replaced by a request on the real scene, and
// its answer is never executed. A look-ahead still unanswered then is replaced at once if the scene
// drifted from what it showed (DriftedScene). A replacement takes the look-ahead's place in the
// operators' queue (Observation::replaces_request).
#pragma once

#include <optional>
#include <string>

#include <core/high_level_action.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

// When an answer given on an expected scene still stands on the real one. Pushes in clutter nudge
// neighbours by several centimetres (5 to 20 cm on the paper's scenes, measured), and a push that
// succeeds leaves its object anywhere in the target region (radius 0.1 m), so the expected scene
// is never exact. That matters only if the answer's own object ended farther from where the
// operator saw it than a push itself promises (`kLookaheadObjectTolerance_m`, the region's
// radius: its approaching states are computed from where it really is), or if an object that
// moved (more than `kLookaheadMoved_m`) ended inside the target region the operator chose as free
// (`kLookaheadTargetClearance_m`). A first rule of 5 cm for the object and 15 cm for the target
// discarded 15 of 26 answered look-aheads on S1-S8 (docs/benchmarks.md).
inline constexpr double kLookaheadMoved_m = 0.05;
inline constexpr double kLookaheadObjectTolerance_m = 0.10;
inline constexpr double kLookaheadTargetClearance_m = 0.10;

// What the operator is shown for the action after `push`: the pushed object at its target's centre
// (yaw unchanged), every other object and the robot as they stand, one more action done and it
// succeeded, `time_left_s` left; `expected_after` names the push.
Observation ExpectedAfter(const Observation& now, const core::HighLevelAction& push,
                          double time_left_s);

// The same once the push is planned: the scene as the plan predicts it at the push's end (the
// robot and every object where the plan leaves them).
Observation PredictedAfter(const Observation& now, const core::HighLevelAction& push,
                           const core::Pose2& robot, const std::vector<core::Pose2>& objects,
                           double time_left_s);

// What the operator is shown for the action a robot will need once what it does now (`doing`, say
// its first try at the reach) is over without changing the scene: the scene as it stands, no action
// assumed, `time_left_s` left; `expected_after` says "`doing` fails" (with reach first, grtc.h).
Observation AsItStands(const Observation& now, const std::string& doing, double time_left_s);

// Why the look-ahead request shown as `shown` (an ExpectedAfter, or an AsItStands) cannot stand
// whatever its answer, or none: the push it assumed did not succeed on the real scene `now`, or,
// for one that assumed no action, an action was done since.
std::optional<std::string> FailedExpectation(const Observation& shown, const Observation& now);

// Why the look-ahead shown as `shown`, still unanswered when its robot comes to need it, is better
// asked again on the real scene `now`, or none: an object other than the one just pushed ended
// farther than `object_tolerance_m` from where it was shown, so that an answer pushing it would
// not stand (StaleAnswer) and the operator would be deciding on a scene that is not there. (The
// pushed object lands anywhere in its target region, as expected; an answer pushing it again is
// still checked when it comes.)
std::optional<std::string> DriftedScene(const Observation& shown, const Observation& now,
                                        double object_tolerance_m = kLookaheadObjectTolerance_m);

// Why `answer`, given on `shown`, does not stand on the real scene `now`, or none. A reach stands.
// A push stands when its object is within `object_tolerance_m` of where the operator saw it, and
// no object that moved more than `moved_m` from where it was shown ended within
// `target_clearance_m` of the push's target.
std::optional<std::string> StaleAnswer(const Observation& shown, const Observation& now,
                                       const core::HighLevelAction& answer,
                                       double object_tolerance_m = kLookaheadObjectTolerance_m,
                                       double moved_m = kLookaheadMoved_m,
                                       double target_clearance_m = kLookaheadTargetClearance_m);

}  // namespace gf::worker::guidance
