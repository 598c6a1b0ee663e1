// World: one simulation of a WorldModel, owned by one thread. It holds its own mjData; the model
// is shared read-only. Everything the planner needs to treat the physics as a state propagator:
// get and set the exact state, propagate a control for a duration, and ask whether a state is
// valid and whether the goal object is in the gripper.
//
// Determinism: the same state and control give bit-identical results, in any World of the same
// model, on any thread. Not thread-safe: one World per thread.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <core/enum_names.h>
#include <core/pose2.h>
#include <sim/world_model.h>

struct mjData_;

namespace gf::sim {

// A robot velocity command in the world frame: m/s and rad/s.
struct RobotControl {
  double vx = 0.0;
  double vy = 0.0;
  double wz = 0.0;
};

// A control held for a duration: the unit plans are made of.
struct ControlSegment {
  RobotControl control;
  double duration_s = 0.0;
};

// Everything needed to continue a simulation exactly: joint positions and velocities, and the
// solver's warm start (MuJoCo's only other history).
struct WorldState {
  std::vector<double> qpos;
  std::vector<double> qvel;
  std::vector<double> qacc_warmstart;
  bool operator==(const WorldState&) const = default;
};

// The paper's validity rules (docs/physics.md).
enum class Violation {
  kNone,
  kObjectOffShelf,     // an object's centre left the shelf interior
  kRobotTouchesShelf,  // the robot touches a wall or the surface
  kShelfForce,         // a contact force on a wall above kMaxShelfForce
  kObjectTilted,       // an object tilted more than kMaxTilt
  kUnstable,           // the physics diverged (MuJoCo rejected the accelerations)
};
inline constexpr core::EnumNames<Violation, 6> kViolationNames{
    {{{Violation::kNone, "none"},
      {Violation::kObjectOffShelf, "object_off_shelf"},
      {Violation::kRobotTouchesShelf, "robot_touches_shelf"},
      {Violation::kShelfForce, "shelf_force"},
      {Violation::kObjectTilted, "object_tilted"},
      {Violation::kUnstable, "unstable"}}}};

// How many propagations a search made and how many of them ended on each rule (the first rule a
// propagation broke; `rejected[kNone]` stays 0).
struct PropagationCounts {
  uint64_t propagations = 0;
  std::array<uint64_t, kViolationNames.entries().size()> rejected{};

  uint64_t Rejected(Violation v) const { return rejected[static_cast<size_t>(v)]; }
  void Count(Violation v) {
    ++propagations;
    if (v != Violation::kNone) ++rejected[static_cast<size_t>(v)];
  }
  PropagationCounts& operator+=(const PropagationCounts& other) {
    propagations += other.propagations;
    for (size_t i = 0; i < rejected.size(); ++i) rejected[i] += other.rejected[i];
    return *this;
  }
};

// "propagations 1234, rejected: object_off_shelf 12, robot_touches_shelf 3, ..." (every rule).
std::string DescribeCounts(const PropagationCounts& counts);

inline constexpr double kMaxShelfForce = 9.0;  // newtons
inline constexpr double kMaxTilt = 0.1;        // radians

struct Validity {
  Violation violation = Violation::kNone;
  int object = -1;     // the object concerned, when there is one
  double value = 0.0;  // the force (N) or tilt (rad) that broke the rule
  bool ok() const { return violation == Violation::kNone; }
  std::string Describe(const core::Scene& scene) const;
};

// A body's full placement: position (m) and orientation quaternion (w, x, y, z), world frame.
struct Placement {
  double x = 0.0, y = 0.0, z = 0.0;
  double qw = 1.0, qx = 0.0, qy = 0.0, qz = 0.0;
};

struct PropagateResult {
  Validity validity;  // the first violation met; propagation stops there
  int steps = 0;      // physics steps taken
};

class World {
 public:
  // A world at the scene's start state.
  explicit World(const WorldModel& model);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldModel& model() const { return model_; }

  // Back to the scene's start: robot and objects at their poses, at rest.
  void Reset();
  WorldState GetState() const;
  // Sizes must match the model (checked).
  void SetState(const WorldState& state);

  core::Pose2 RobotPose() const;  // the end-effector pose
  core::Pose2 ObjectPose(size_t i) const;
  double ObjectTilt(size_t i) const;  // angle between the object's axis and the vertical
  Placement ObjectPlacement(size_t i) const;
  std::vector<core::Pose2> ObjectPoses() const;
  // Teleports (velocities of what moved are zeroed). The yaw is taken on the branch nearest the
  // direction facing into the shelf.
  void SetRobotPose(const core::Pose2& ee);
  void SetObjectPose(size_t i, const core::Pose2& pose);

  // Holds `control` for `duration_s` (rounded to whole timesteps), checking the validity rules
  // after every step and stopping at the first violation.
  PropagateResult Propagate(const RobotControl& control, double duration_s);

  // Queries on the current state.
  Validity CheckValidity() const;
  bool RobotTouchesShelf() const;
  double MaxShelfContactForce() const;  // newtons, over wall contacts
  std::vector<size_t> ObjectsTouchedByRobot() const;
  // The goal object in the gripper (core::GraspDistance == 0).
  bool GoalInGripper() const;
  double time_s() const;

 private:
  void EnsureForward() const;
  Validity CheckContacts() const;
  Validity CheckPositions() const;

  const WorldModel& model_;
  mjData_* data_;
  mutable bool forward_stale_ = true;
};

}  // namespace gf::sim
