// ExecutionMonitor: what a real robot's execution is checked against, sample by sample of motion
// capture (pure; time passed in as seconds since the execution started). The first rule broken,
// in this order, stops the robot:
//  - the robot closer than `wall_margin_m` to a shelf wall (hit the shelf) - or, where the plan
//    itself passes closer than the margin (the planner only forbids touching), closer than the
//    plan's predicted clearance less kClearanceSlack_m;
//  - an object's centre outside the shelf interior (object off the shelf);
//  - an object tilted past sim::kMaxTilt (object toppled);
//  - the end-effector farther than `deviation_m` from where the plan predicted it at that time.
#pragma once

#include <string>
#include <vector>

#include <core/pose2.h>
#include <core/scene.h>
#include <worker/grtc/robot_backend.h>

namespace gf::hardware {

inline constexpr double kClearanceSlack_m = 0.002;

struct MonitorLimits {
  double wall_margin_m = 0.001;
  double deviation_m = 0.05;
};

// Where the plan puts the end-effector, sampled in time (t_s increasing, from 0).
struct PredictedPath {
  std::vector<double> t_s;
  std::vector<core::Pose2> robot;
  // The prediction at `t_s`, interpolated; the last sample after the end.
  core::Pose2 At(double t_s) const;
};

struct Observed {
  core::Pose2 robot;
  std::vector<core::Pose2> objects;  // scene order
  std::vector<double> tilts_rad;     // scene order
};

struct Verdict {
  worker::grtc::ExecutionFailure failure = worker::grtc::ExecutionFailure::kNone;
  std::string detail;
  bool ok() const { return failure == worker::grtc::ExecutionFailure::kNone; }
};

class ExecutionMonitor {
 public:
  ExecutionMonitor(const core::Scene& scene, MonitorLimits limits, PredictedPath predicted);
  Verdict Check(double t_s, const Observed& observed) const;
  // The rules that need no prediction (walls, shelf, tilt): for backing off and for the state
  // between executions.
  Verdict CheckSafety(const Observed& observed) const;
  const MonitorLimits& limits() const { return limits_; }

 private:
  Verdict CheckWalls(const core::Pose2& robot, double threshold_m) const;
  Verdict CheckObjects(const Observed& observed) const;
  const core::Scene& scene_;
  MonitorLimits limits_;
  PredictedPath predicted_;
  std::vector<core::Wall> walls_;
  std::vector<double> predicted_clearance_m_;  // per predicted sample: robot to nearest wall
};

}  // namespace gf::hardware
