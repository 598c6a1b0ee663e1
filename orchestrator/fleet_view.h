// FleetView: what the fleet looks like now, for live displays (the terminal's fleet tiles), and a
// way to wait for it to change.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <core/robot_state.h>

namespace gf::orchestrator {

struct WorkerInfo {
  std::string robot_id;
  std::string backend;
  int64_t pid = 0;
  bool alive = false;
  std::string job_id;                                // the job it runs, empty when idle
  core::RobotState state = core::RobotState::kIdle;  // its last reported state
  std::string phase;
  double used_s = 0.0;
  double budget_s = 0.0;
  uint32_t actions = 0;
  std::string fault;  // what keeps the robot from working (stale motion capture, ...); empty: none
};

struct RobotView {
  WorkerInfo worker;
  std::string scene_json;  // the running job's scene; empty when idle
  // The latest poses while executing (objects in scene order); empty before the first.
  double robot_x = 0.0, robot_y = 0.0, robot_yaw = 0.0;
  std::vector<double> objects_xy;
  int64_t pose_ns = 0;
  std::string last_action_json;  // the outcome of its latest action (result record entry)
};

// Change counters: `queue` moves when a request arrives, is claimed, answered or leaves; `fleet`
// when a robot's state, poses or actions change.
struct FleetVersion {
  uint64_t queue = 0;
  uint64_t fleet = 0;
  bool operator==(const FleetVersion&) const = default;
};

class FleetView {
 public:
  virtual ~FleetView() = default;
  virtual std::vector<RobotView> Robots() = 0;
  // Waits until the version differs from `seen` or `timeout_s` passes; returns the version.
  virtual FleetVersion WaitForChange(const FleetVersion& seen, double timeout_s) = 0;
};

}  // namespace gf::orchestrator
