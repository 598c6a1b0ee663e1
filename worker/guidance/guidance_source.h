// GuidanceSource: the paper's NextHighLevelAction(q_current). Implementations: none, heuristic
// (Algorithm 3), NAMO, a scripted list, the synthetic operator, and (later) a human through the
// operator queue. A source sees only an Observation - what the operator terminal shows - never the
// planner's internals.
#pragma once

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
  std::optional<core::ActionOutcome> last_outcome;  // of the previous action, if any
  double time_left_s = 0.0;                         // of the run's overall budget
};

struct Decision {
  core::HighLevelAction action;
  // Time the decision took beyond the call itself (a simulated operator's thinking time, s); the
  // caller adds the call's own measured duration.
  double extra_time_s = 0.0;
  std::string note;  // why, for logs and records (e.g. "o4 blocks the corridor at 0.21 m")
};

class GuidanceSource {
 public:
  virtual ~GuidanceSource() = default;
  virtual std::string Name() const = 0;  // "none", "heuristic", "namo", "synthetic", "scripted"
  // The source's parameters, as "key=value" pairs, recorded with every result.
  virtual std::vector<std::pair<std::string, std::string>> Parameters() const = 0;
  virtual Decision Next(const Observation& observation) = 0;
  // Time spent waiting for an answer from outside (an operator), wall clock; 0 for local sources.
  virtual double WaitingTime() const { return 0.0; }
};

}  // namespace gf::worker::guidance
