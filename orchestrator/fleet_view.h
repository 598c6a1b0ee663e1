// FleetView: what the fleet looks like now, for live displays (the terminal's fleet panel), and a
// way to wait for it to change. A display of a large fleet asks for its summary and one page of
// its robots (Page), never for all of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <core/enum_names.h>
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

// The fleet in numbers: one line however large it is.
struct FleetSummary {
  size_t robots = 0;   // every worker the fleet knows
  size_t lost = 0;     // of them, no longer alive
  size_t faulted = 0;  // alive, with a fault (stale motion capture, an emergency stop)
  size_t waiting = 0;  // alive, waiting for an operator (waiting or speculating)
  std::map<core::RobotState, size_t> by_state;  // the alive ones, by their last state
};

// Which robots a display lists.
enum class RobotShow { kAll, kWaiting, kFaulted, kLost };
inline constexpr core::EnumNames<RobotShow, 4> kRobotShowNames{{{
    {RobotShow::kAll, "all"},
    {RobotShow::kWaiting, "waiting"},
    {RobotShow::kFaulted, "faulted"},
    {RobotShow::kLost, "lost"},
}}};

// A part of the list of robots: those `show` and `id_contains` let through, in display order -
// faulted first, then lost, then waiting for an operator, then the rest, each group by robot id
// in natural order (r2 before r10) - from the `first`th, at most `count`.
struct RobotQuery {
  RobotShow show = RobotShow::kAll;
  std::string id_contains;  // empty: any id
  size_t first = 0;
  size_t count = 24;
};

struct RobotPage {
  FleetSummary summary;
  size_t matching = 0;  // robots the query lets through
  size_t first = 0;     // where `robots` starts among them (the query's, at most `matching`)
  std::vector<RobotView> robots;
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
  // Every robot, in the workers' order (small fleets, tests).
  virtual std::vector<RobotView> Robots() = 0;
  // The summary and the part of the list `query` asks for.
  virtual RobotPage Page(const RobotQuery& query) = 0;
  // Waits until the version differs from `seen` or `timeout_s` passes; returns the version.
  virtual FleetVersion WaitForChange(const FleetVersion& seen, double timeout_s) = 0;
};

}  // namespace gf::orchestrator
