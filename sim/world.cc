#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <core/check.h>
#include <core/format.h>
#include <core/geometry2d.h>
#include <core/robot_geometry.h>
#include <sim/world.h>

namespace gf::sim {
namespace {

bool IsShelf(const GeomInfo& g) {
  return g.role == GeomRole::kWall || g.role == GeomRole::kSurface;
}

bool IsRobotShelfPair(const GeomInfo& a, const GeomInfo& b) {
  return (a.role == GeomRole::kRobot && IsShelf(b)) || (b.role == GeomRole::kRobot && IsShelf(a));
}

bool InvolvesWall(const GeomInfo& a, const GeomInfo& b) {
  return a.role == GeomRole::kWall || b.role == GeomRole::kWall;
}

// Magnitude of the force (normal and friction) transmitted by contact c.
double ContactForce(const mjModel* m, const mjData* d, int c) {
  mjtNum force[6];
  mj_contactForce(m, d, c, force);
  return std::sqrt(force[0] * force[0] + force[1] * force[1] + force[2] * force[2]);
}

std::string Number(double v) { return core::FormatNumber(v, 3); }

}  // namespace

std::string DescribeCounts(const PropagationCounts& counts) {
  std::string text = fmt::format("propagations {}, rejected:", counts.propagations);
  for (const auto& [violation, name] : kViolationNames.entries()) {
    if (violation == Violation::kNone) continue;
    text += fmt::format(" {} {}", name, counts.Rejected(violation));
  }
  return text;
}

std::string Validity::Describe(const core::Scene& scene) const {
  const std::string name = object >= 0 && static_cast<size_t>(object) < scene.objects.size()
                               ? scene.objects[object].name
                               : "?";
  switch (violation) {
    case Violation::kNone:
      return "valid";
    case Violation::kObjectOffShelf:
      return "object " + name + " left the shelf";
    case Violation::kRobotTouchesShelf:
      return "the robot touches the shelf";
    case Violation::kShelfForce:
      return (object >= 0 ? "object " + name + " pressed" : std::string("a contact pressed")) +
             " against the shelf with " + Number(value) + " N (limit 9 N)";
    case Violation::kObjectTilted:
      return "object " + name + " tilted " + Number(value) + " rad (limit 0.1)";
    case Violation::kUnstable:
      return "the physics diverged";
  }
  return "?";
}

World::World(const WorldModel& model) : model_(model), data_(mj_makeData(model.mj())) {
  GF_CHECK(data_ != nullptr, "mj_makeData failed");
  Reset();
}

World::~World() { mj_deleteData(data_); }

void World::Reset() {
  mj_resetData(model_.mj(), data_);
  const core::Scene& scene = model_.scene();
  SetRobotPose(scene.robot);
  for (size_t i = 0; i < scene.objects.size(); ++i) SetObjectPose(i, scene.objects[i].pose);
}

WorldState World::GetState() const {
  const mjModel* m = model_.mj();
  WorldState s;
  s.qpos.assign(data_->qpos, data_->qpos + m->nq);
  s.qvel.assign(data_->qvel, data_->qvel + m->nv);
  s.qacc_warmstart.assign(data_->qacc_warmstart, data_->qacc_warmstart + m->nv);
  return s;
}

void World::SetState(const WorldState& s) {
  const mjModel* m = model_.mj();
  GF_CHECK(s.qpos.size() == static_cast<size_t>(m->nq) &&
               s.qvel.size() == static_cast<size_t>(m->nv) &&
               s.qacc_warmstart.size() == static_cast<size_t>(m->nv),
           "WorldState does not match this model");
  std::copy(s.qpos.begin(), s.qpos.end(), data_->qpos);
  std::copy(s.qvel.begin(), s.qvel.end(), data_->qvel);
  std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), data_->qacc_warmstart);
  forward_stale_ = true;
}

core::Pose2 World::RobotPose() const {
  const double* q = data_->qpos + model_.robot_qpos();
  return {q[0], q[1], q[2]};
}

core::Pose2 World::ObjectPose(size_t i) const {
  const double* q = data_->qpos + model_.object_qpos(i);
  const double w = q[3], x = q[4], y = q[5], z = q[6];
  return {q[0], q[1], std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))};
}

std::vector<core::Pose2> World::ObjectPoses() const {
  std::vector<core::Pose2> poses;
  for (size_t i = 0; i < model_.object_count(); ++i) poses.push_back(ObjectPose(i));
  return poses;
}

Placement World::ObjectPlacement(size_t i) const {
  const double* q = data_->qpos + model_.object_qpos(i);
  return {q[0], q[1], q[2], q[3], q[4], q[5], q[6]};
}

double World::ObjectTilt(size_t i) const {
  const double* q = data_->qpos + model_.object_qpos(i);
  const double w = q[3], x = q[4], y = q[5], z = q[6];
  const double norm2 = w * w + x * x + y * y + z * z;
  // The z-z entry of the rotation matrix is the cosine of the tilt.
  const double cos_tilt = 1.0 - 2.0 * (x * x + y * y) / norm2;
  return std::acos(std::clamp(cos_tilt, -1.0, 1.0));
}

void World::SetRobotPose(const core::Pose2& ee) {
  const double inward = core::InwardYaw(model_.scene().shelf);
  double* q = data_->qpos + model_.robot_qpos();
  q[0] = ee.x;
  q[1] = ee.y;
  const double turn = ee.yaw - inward;
  q[2] = std::abs(turn) <= std::numbers::pi ? ee.yaw : inward + core::WrapAngle(turn);
  double* v = data_->qvel + model_.robot_qvel();
  v[0] = v[1] = v[2] = 0.0;
  forward_stale_ = true;
}

void World::SetObjectPose(size_t i, const core::Pose2& pose) {
  double* q = data_->qpos + model_.object_qpos(i);
  double* v = data_->qvel + model_.object_qvel(i);
  q[0] = pose.x;
  q[1] = pose.y;
  q[2] = model_.scene().shelf.surface_z + 0.5 * model_.scene().objects[i].height;
  q[3] = std::cos(0.5 * pose.yaw);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(0.5 * pose.yaw);
  for (int k = 0; k < 6; ++k) v[k] = 0.0;
  forward_stale_ = true;
}

PropagateResult World::Propagate(const RobotControl& control, double duration_s) {
  const mjModel* m = model_.mj();
  const int steps = std::max(0, static_cast<int>(std::lround(duration_s / m->opt.timestep)));
  PropagateResult result;
  double* robot_vel = data_->qvel + model_.robot_qvel();
  for (int k = 0; k < steps; ++k) {
    const int bad_before = data_->warning[mjWARN_BADQACC].number;
    robot_vel[0] = control.vx;
    robot_vel[1] = control.vy;
    robot_vel[2] = control.wz;
    mj_step(m, data_);
    ++result.steps;
    if (data_->warning[mjWARN_BADQACC].number != bad_before) {
      result.validity = {Violation::kUnstable};
      break;
    }
    // The contacts and forces in data_ are those of the step just taken.
    result.validity = CheckContacts();
    if (!result.validity.ok()) break;
    result.validity = CheckPositions();
    if (!result.validity.ok()) break;
  }
  forward_stale_ = true;
  return result;
}

void World::EnsureForward() const {
  if (!forward_stale_) return;
  mj_forward(model_.mj(), data_);
  forward_stale_ = false;
}

Validity World::CheckPositions() const {
  const core::AxisBox interior = core::Interior(model_.scene().shelf);
  for (size_t i = 0; i < model_.object_count(); ++i) {
    const core::Pose2 p = ObjectPose(i);
    if (!core::Contains(interior, p.position())) {
      return {Violation::kObjectOffShelf, static_cast<int>(i)};
    }
    const double tilt = ObjectTilt(i);
    if (tilt > kMaxTilt) return {Violation::kObjectTilted, static_cast<int>(i), tilt};
  }
  return {};
}

Validity World::CheckContacts() const {
  for (int c = 0; c < data_->ncon; ++c) {
    const GeomInfo& a = model_.geom(data_->contact[c].geom1);
    const GeomInfo& b = model_.geom(data_->contact[c].geom2);
    if (IsRobotShelfPair(a, b)) return {Violation::kRobotTouchesShelf};
    if (!InvolvesWall(a, b)) continue;
    const double force = ContactForce(model_.mj(), data_, c);
    if (force > kMaxShelfForce) {
      return {Violation::kShelfForce, a.role == GeomRole::kObject ? a.object : b.object, force};
    }
  }
  return {};
}

Validity World::CheckValidity() const {
  EnsureForward();
  Validity v = CheckContacts();
  return v.ok() ? CheckPositions() : v;
}

bool World::RobotTouchesShelf() const {
  EnsureForward();
  for (int c = 0; c < data_->ncon; ++c) {
    if (IsRobotShelfPair(model_.geom(data_->contact[c].geom1),
                         model_.geom(data_->contact[c].geom2)))
      return true;
  }
  return false;
}

double World::MaxShelfContactForce() const {
  EnsureForward();
  double largest = 0.0;
  for (int c = 0; c < data_->ncon; ++c) {
    if (!InvolvesWall(model_.geom(data_->contact[c].geom1), model_.geom(data_->contact[c].geom2)))
      continue;
    largest = std::max(largest, ContactForce(model_.mj(), data_, c));
  }
  return largest;
}

std::vector<size_t> World::ObjectsTouchedByRobot() const {
  EnsureForward();
  std::vector<size_t> touched;
  for (int c = 0; c < data_->ncon; ++c) {
    const GeomInfo& a = model_.geom(data_->contact[c].geom1);
    const GeomInfo& b = model_.geom(data_->contact[c].geom2);
    int object = -1;
    if (a.role == GeomRole::kRobot && b.role == GeomRole::kObject) object = b.object;
    if (b.role == GeomRole::kRobot && a.role == GeomRole::kObject) object = a.object;
    if (object < 0) continue;
    const auto index = static_cast<size_t>(object);
    if (std::find(touched.begin(), touched.end(), index) == touched.end()) touched.push_back(index);
  }
  std::sort(touched.begin(), touched.end());
  return touched;
}

bool World::GoalInGripper() const {
  const auto goal = model_.goal_index();
  if (!goal) return false;
  const core::Pose2 ee = RobotPose();
  const core::Pose2 g = ObjectPose(*goal);
  return core::GraspDistance(model_.scene().hand, ee, g.position()) == 0.0;
}

double World::time_s() const { return data_->time; }

}  // namespace gf::sim
