// RobotBackend: the robot Guided-RTC drives, simulated (SimRobot) or real (hardware/Ros2Robot),
// shaped like ros2_control's hardware interface: activate, read the state, execute commands,
// deactivate. Guided-RTC cannot tell a simulated robot from a real one.
//
// Contract: Activate before the first ReadState; ReadState gives the state the next planning call
// starts from (a real robot's comes from motion capture, and ReadState waits while that is stale);
// Execute runs a plan's controls and stops at the first violation, saying which; world() is the
// latest state (observed or executed) for poses and the goal test. One thread drives a backend.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <core/status.h>
#include <sim/world.h>

namespace gf::worker::grtc {

// Why an execution stopped early (the paper's execution failures and the real robot's own).
enum class ExecutionFailure {
  kNone,
  kHitShelf,           // the robot touched (or, on hardware, came within the margin of) a wall
  kObjectOffShelf,     // an object left the shelf
  kObjectToppled,      // an object tilted past the limit
  kUnstable,           // the simulation diverged
  kDeviation,          // the robot left the plan's predicted path by more than the tolerance
  kMotionCaptureLost,  // motion capture went stale or lost a body: the robot stopped, paused
  kEmergencyStop,      // the emergency stop was pressed
};
// "none", "hit_shelf", "object_off_shelf", "object_toppled", "unstable", "deviation",
// "motion_capture_lost", "emergency_stop".
std::string_view ExecutionFailureName(ExecutionFailure failure);
// Broke one of the paper's validity rules: the run cannot go on from there.
bool IsSafetyViolation(ExecutionFailure failure);

struct Execution {
  ExecutionFailure failure = ExecutionFailure::kNone;
  std::string detail;                  // what happened, for people; empty when ok
  std::vector<core::Vec2> robot_path;  // end-effector positions, about every 0.1 s
  bool ok() const { return failure == ExecutionFailure::kNone; }
};

using WorldSink = std::function<void(const sim::World&)>;

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  virtual std::string_view Name() const = 0;  // "sim", "ros2"

  // Ready to run the model's scene: a real robot waits until the shelf is set up as the scene says
  // and observed. Fails only when it cannot become ready (cancelled, emergency stop).
  virtual core::Status Activate() = 0;
  // The state now, as observed. Fails only when cancelled or stopped.
  virtual core::Result<sim::WorldState> ReadState() = 0;
  // Executes `controls`; `on_sample`, if set, sees the world about every 0.1 s.
  virtual Execution Execute(const std::vector<sim::ControlSegment>& controls,
                            const WorldSink& on_sample) = 0;
  // Moves the hand straight back along its axis by up to `distance_m`, stopping before anything
  // that would break a validity rule.
  virtual void BackOff(double distance_m) = 0;
  // Stops the robot (zero velocity).
  virtual void Deactivate() = 0;
  virtual const sim::World& world() const = 0;
};

}  // namespace gf::worker::grtc
