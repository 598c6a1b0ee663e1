// RobotProvider: where a worker gets the robot for each job. The simulated one is built in; the
// CLI plugs in hardware's (the worker never includes hardware/). A provider lives as long as the
// worker; the robots it makes live for one job.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <string_view>

#include <core/status.h>
#include <sim/world_model.h>
#include <worker/grtc/robot_backend.h>

namespace gf::worker::node {

// What the robot's side says about itself between and during jobs.
struct RobotHealth {
  bool halted = false;  // emergency stop: no job runs until it is released
  std::string fault;    // shown to operators ("motion capture stale: o3 ..."); empty when fine
  bool operator==(const RobotHealth&) const = default;
};

class RobotProvider {
 public:
  virtual ~RobotProvider() = default;
  virtual std::string_view Backend() const = 0;  // "ros2", ...
  // A robot for one job on `model` (which outlives it); it stops waiting when `cancel` reads true.
  virtual core::Result<std::unique_ptr<grtc::RobotBackend>> ForJob(
      const sim::WorldModel& model, const std::atomic<bool>& cancel) = 0;
  // Thread-safe; polled by the worker about ten times a second.
  virtual RobotHealth Health() const = 0;
};

}  // namespace gf::worker::node
