// Ros2Robot: a real robot as Guided-RTC's RobotBackend, for one job (made by Ros2Link::ForJob).
//  - Activate asks for the shelf to be set up as the job's scene (/NS/setup) and waits until
//    motion capture sees every object within the set-up tolerance of its start pose.
//  - ReadState builds the planning state from the latest motion capture (robot and objects at
//    rest); while any tracked body is stale or missing it waits, paused, with the fault raised.
//  - Execute predicts the plan's path in the planning model, then streams the controls on
//    /NS/cmd_vel at the command rate, checking every tick the emergency stop, the motion capture's
//    freshness and the ExecutionMonitor (whose objections must hold for three ticks in a row, so
//    that one noisy sample does not stop the robot); the first problem sends a zero velocity and
//    ends the execution with its ExecutionFailure. After the plan it stops and lets things settle.
//  - BackOff is a monitored execution of a straight move back along the hand's axis.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <hardware/execution_monitor.h>
#include <hardware/ros2_link.h>
#include <worker/grtc/robot_backend.h>

namespace gf::hardware {

class Ros2Robot : public worker::grtc::RobotBackend {
 public:
  Ros2Robot(Ros2Link& link, const sim::WorldModel& model, const std::atomic<bool>& cancel);
  ~Ros2Robot() override;

  std::string_view Name() const override { return "ros2"; }
  core::Status Activate() override;
  core::Result<sim::WorldState> ReadState() override;
  worker::grtc::Execution Execute(const std::vector<sim::ControlSegment>& controls,
                                  const worker::grtc::WorldSink& on_sample) override;
  void BackOff(double distance_m) override;
  void Deactivate() override;
  const sim::World& world() const override { return *world_; }

 private:
  // The latest motion capture of every tracked body (fresh or not).
  Observed Latest() const;
  // Sets world_ to `o`, at rest.
  void Show(const Observed& o);
  // Waits until motion capture is fresh and `ready` says "" (else what it says is the fault);
  // fails when cancelled or halted.
  core::Status WaitUntil(const std::function<std::string(const Observed&)>& ready);
  // Why the robot must stop now, if it must: the emergency stop or a cancelled job (both
  // kEmergencyStop), or stale motion capture (kMotionCaptureLost).
  std::optional<worker::grtc::Execution> Interrupted() const;
  PredictedPath Predict(const std::vector<sim::ControlSegment>& controls) const;
  void Settle();

  Ros2Link& link_;
  const sim::WorldModel& model_;
  const std::atomic<bool>& cancel_;
  std::vector<std::string> bodies_;  // the end-effector first, then the scene's objects
  std::unique_ptr<sim::World> world_;
};

}  // namespace gf::hardware
