#include <cmath>
#include <numbers>

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <core/robot_geometry.h>
#include <worker/planning/world_state_space.h>

namespace gf::worker::planning {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;

using StateType = WorldStateSpace::StateType;

const sim::WorldState& W(const ob::State* s) { return s->as<StateType>()->world; }
sim::WorldState& W(ob::State* s) { return s->as<StateType>()->world; }

}  // namespace

WorldStateSpace::WorldStateSpace(const sim::WorldModel& model, sim::WorldState reference,
                                 std::optional<size_t> tracked_object, uint64_t seed)
    : model_(model), reference_(std::move(reference)), tracked_(tracked_object), seed_(seed) {
  setName("GuidefleetWorld");
  const core::Shelf& shelf = model.scene().shelf;
  interior_ = core::Interior(shelf);
  robot_bounds_ = core::InteriorWithRoomInFront(shelf, kRoomInFront);
  const double inward = core::InwardYaw(shelf);
  yaw_low_ = inward - core::kRobotYawLimit;
  yaw_high_ = inward + core::kRobotYawLimit;
}

core::Pose2 WorldStateSpace::Robot(const ob::State* state) const {
  const double* q = W(state).qpos.data() + model_.robot_qpos();
  return {q[0], q[1], q[2]};
}

core::Vec2 WorldStateSpace::ObjectPosition(const ob::State* state, size_t object) const {
  const double* q = W(state).qpos.data() + model_.object_qpos(object);
  return {q[0], q[1]};
}

void WorldStateSpace::SetRobot(ob::State* state, const core::Pose2& pose) const {
  double* q = W(state).qpos.data() + model_.robot_qpos();
  q[0] = pose.x;
  q[1] = pose.y;
  q[2] = pose.yaw;
}

void WorldStateSpace::SetObjectPosition(ob::State* state, size_t object,
                                        const core::Vec2& p) const {
  double* q = W(state).qpos.data() + model_.object_qpos(object);
  q[0] = p.x();
  q[1] = p.y();
}

unsigned int WorldStateSpace::getDimension() const { return tracked_ ? 5 : 3; }

double WorldStateSpace::getMaximumExtent() const {
  const core::Vec2 span = robot_bounds_.max - robot_bounds_.min;
  return span.norm() * (tracked_ ? 2.0 : 1.0) + kYawWeight * (yaw_high_ - yaw_low_);
}

double WorldStateSpace::getMeasure() const {
  const core::Vec2 span = robot_bounds_.max - robot_bounds_.min;
  const core::Vec2 shelf = interior_.max - interior_.min;
  return span.x() * span.y() * (yaw_high_ - yaw_low_) * (tracked_ ? shelf.x() * shelf.y() : 1.0);
}

bool WorldStateSpace::satisfiesBounds(const ob::State*) const {
  // The physics keeps the robot within its joint limits and the validity rules decide what is
  // allowed; the bounds only shape sampling. (After backing off, the end-effector may well be in
  // front of the shelf.)
  return true;
}

void WorldStateSpace::copyState(ob::State* destination, const ob::State* source) const {
  auto* d = destination->as<StateType>();
  const auto* s = source->as<StateType>();
  d->world.qpos = s->world.qpos;
  d->world.qvel = s->world.qvel;
  d->world.qacc_warmstart = s->world.qacc_warmstart;
  d->valid = s->valid;
}

double WorldStateSpace::distance(const ob::State* a, const ob::State* b) const {
  const core::Pose2 ra = Robot(a), rb = Robot(b);
  double d = std::hypot(ra.x - rb.x, ra.y - rb.y) + kYawWeight * std::abs(ra.yaw - rb.yaw);
  if (tracked_) d += (ObjectPosition(a, *tracked_) - ObjectPosition(b, *tracked_)).norm();
  return d;
}

bool WorldStateSpace::equalStates(const ob::State* a, const ob::State* b) const {
  return W(a) == W(b) && a->as<StateType>()->valid == b->as<StateType>()->valid;
}

void WorldStateSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                  ob::State* state) const {
  // Only the robot's pose (and the tracked object) can be interpolated; physics decides the rest.
  copyState(state, from);
  const core::Pose2 a = Robot(from), b = Robot(to);
  SetRobot(state, {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * (b.yaw - a.yaw)});
  if (tracked_) {
    const core::Vec2 pa = ObjectPosition(from, *tracked_), pb = ObjectPosition(to, *tracked_);
    SetObjectPosition(state, *tracked_, pa + t * (pb - pa));
  }
}

ob::StateSamplerPtr WorldStateSpace::allocDefaultStateSampler() const {
  return std::make_shared<WorldStateSampler>(this, seed_);
}

ob::State* WorldStateSpace::allocState() const {
  auto* state = new StateType;
  state->world = reference_;
  return state;
}

void WorldStateSpace::freeState(ob::State* state) const { delete static_cast<StateType*>(state); }

void WorldStateSpace::registerProjections() {
  registerDefaultProjection(std::make_shared<RobotProjection>(this, 0.05));
}

WorldStateSampler::WorldStateSampler(const WorldStateSpace* space, uint64_t seed)
    : ob::StateSampler(space), space_(space), rng_(seed ^ 0x5a17e5a3015eULL) {}

void WorldStateSampler::sampleUniform(ob::State* state) {
  const core::AxisBox interior = core::Interior(space_->model().scene().shelf);
  const core::AxisBox reach = space_->robot_bounds();
  W(state) = space_->reference();
  const double x = rng_.Uniform(reach.min.x(), reach.max.x());
  const double y = rng_.Uniform(reach.min.y(), reach.max.y());
  space_->SetRobot(state, {x, y, rng_.Uniform(space_->yaw_low(), space_->yaw_high())});
  if (const auto tracked = space_->tracked_object()) {
    space_->SetObjectPosition(state, *tracked,
                              {rng_.Uniform(interior.min.x(), interior.max.x()),
                               rng_.Uniform(interior.min.y(), interior.max.y())});
  }
}

void WorldStateSampler::sampleUniformNear(ob::State* state, const ob::State* near,
                                          double distance) {
  space_->copyState(state, near);
  const core::Pose2 r = space_->Robot(near);
  space_->SetRobot(
      state, {r.x + rng_.Uniform(-distance, distance), r.y + rng_.Uniform(-distance, distance),
              std::clamp(r.yaw + rng_.Uniform(-distance, distance) / WorldStateSpace::kYawWeight,
                         space_->yaw_low(), space_->yaw_high())});
}

void WorldStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  // A box as wide as the standard deviation is enough for the control planners, which do not use
  // it.
  sampleUniformNear(state, mean, std_dev);
}

SeededControlSampler::SeededControlSampler(const oc::ControlSpace* space, uint64_t seed)
    : oc::ControlSampler(space), rng_(seed ^ 0xc0417201ULL) {}

void SeededControlSampler::sample(oc::Control* control) {
  const auto* space = space_->as<oc::RealVectorControlSpace>();
  const ob::RealVectorBounds& bounds = space->getBounds();
  double* values = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  for (unsigned int i = 0; i < space->getDimension(); ++i)
    values[i] = rng_.Uniform(bounds.low[i], bounds.high[i]);
}

unsigned int SeededControlSampler::sampleStepCount(unsigned int min_steps, unsigned int max_steps) {
  return min_steps + static_cast<unsigned int>(rng_.Below(max_steps - min_steps + 1));
}

WorldPropagator::WorldPropagator(const oc::SpaceInformationPtr& si, sim::World& world)
    : oc::StatePropagator(si), world_(world) {}

void WorldPropagator::propagate(const ob::State* from, const oc::Control* control, double duration,
                                ob::State* result) const {
  const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  world_.SetState(W(from));
  const sim::PropagateResult r = world_.Propagate({u[0], u[1], u[2]}, duration);
  counts_.Count(r.validity.violation);
  auto* out = result->as<StateType>();
  out->world = world_.GetState();
  out->valid = r.validity.ok() && from->as<StateType>()->valid;
}

RobotProjection::RobotProjection(const WorldStateSpace* space, double cell_size)
    : ob::ProjectionEvaluator(space), space_(space), cell_size_(cell_size) {}

void RobotProjection::defaultCellSizes() { cellSizes_.assign(3, cell_size_); }

void RobotProjection::project(const ob::State* state,
                              Eigen::Ref<Eigen::VectorXd> projection) const {
  const core::Pose2 r = space_->Robot(state);
  projection[0] = r.x;
  projection[1] = r.y;
  projection[2] = r.yaw;
}

}  // namespace gf::worker::planning
