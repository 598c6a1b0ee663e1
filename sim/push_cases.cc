#include <algorithm>
#include <cmath>
#include <numbers>

#include <core/random.h>
#include <core/robot_geometry.h>
#include <sim/push_cases.h>

namespace gf::sim {
namespace {

constexpr double kPushSpeed = 0.1;     // m/s, the paper's control bound
constexpr double kStandOff = 0.035;    // m between the object's edge and the palm at the start
constexpr double kMaxAimError = 0.35;  // rad, spread of push directions about "into the shelf"
constexpr double kClearance = 0.002;   // m, required between the robot start and anything

bool RobotStartIsFree(const core::Scene& scene, const core::Pose2& ee) {
  if (std::abs(core::WrapAngle(ee.yaw - core::InwardYaw(scene.shelf))) > core::kRobotYawLimit)
    return false;
  for (const core::OrientedBox& part : core::RobotFootprint(scene.hand, ee)) {
    for (const core::Wall& wall : core::Walls(scene.shelf)) {
      if (core::Gap(part, wall.box) < kClearance) return false;
    }
    for (const core::SceneObject& object : scene.objects) {
      if (core::Gap(part, core::Footprint(object)) < kClearance) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<PushCase> MakePushCases(const core::Scene& scene, size_t count, uint64_t seed) {
  core::Rng rng(seed);
  const double inward = core::InwardYaw(scene.shelf);
  const core::Vec2 in_dir(std::cos(inward), std::sin(inward));
  // Objects ordered by how far they are from the open side: the front ones are reachable.
  std::vector<size_t> order(scene.objects.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return scene.objects[a].pose.position().dot(in_dir) <
           scene.objects[b].pose.position().dot(in_dir);
  });
  std::vector<PushCase> cases;
  constexpr int kAttemptsPerCase = 200;
  // Round after round over the objects, front first, one push each per round, until `count` or
  // a round finds no free start (a wide hand has free starts behind few objects).
  for (size_t round_start = cases.size(), k = 0; cases.size() < count; ++k) {
    if (k == order.size()) {
      if (cases.size() == round_start) break;
      round_start = cases.size();
      k = 0;
    }
    const core::SceneObject& target = scene.objects[order[k]];
    for (int attempt = 0; attempt < kAttemptsPerCase; ++attempt) {
      const double aim = inward + rng.Uniform(-kMaxAimError, kMaxAimError);
      const core::Vec2 dir(std::cos(aim), std::sin(aim));
      const double back =
          core::EnclosingRadius(target) + kStandOff - core::Hand(scene.hand).palm_face_x;
      const core::Vec2 ee = target.pose.position() - back * dir;
      const core::Pose2 start{ee.x(), ee.y(), aim};
      if (!RobotStartIsFree(scene, start)) continue;
      PushCase push;
      push.robot_start = start;
      push.target_object = order[k];
      const double lateral = rng.Uniform(-0.3, 0.3);
      const core::Vec2 side(-dir.y(), dir.x());
      const core::Vec2 v1 = kPushSpeed * (dir + lateral * side).normalized();
      push.segments.push_back({{v1.x(), v1.y(), rng.Uniform(-0.1, 0.1)}, rng.Uniform(1.0, 1.5)});
      if (rng.Uniform01() < 0.5) {
        const double turn = aim + rng.Uniform(-0.6, 0.6);
        push.segments.push_back({{kPushSpeed * std::cos(turn), kPushSpeed * std::sin(turn), 0.0},
                                 rng.Uniform(0.3, 0.5)});
      }
      cases.push_back(push);
      break;
    }
  }
  return cases;
}

PushCase MakeStraightPush(const core::Scene& scene, size_t object, double distance_m) {
  const core::SceneObject& target = scene.objects[object];
  const double inward = core::InwardYaw(scene.shelf);
  const core::Vec2 in_dir(std::cos(inward), std::sin(inward));
  const core::Vec2 side(-in_dir.y(), in_dir.x());
  PushCase push;
  push.robot_start = scene.robot;
  push.target_object = object;
  auto add = [&](core::Vec2 velocity, double wz, double duration) {
    if (duration > 0.0) push.segments.push_back({{velocity.x(), velocity.y(), wz}, duration});
  };
  const double turn = core::WrapAngle(inward - scene.robot.yaw);
  add({0.0, 0.0}, std::copysign(kPushSpeed, turn), std::abs(turn) / kPushSpeed);
  const core::Vec2 offset = target.pose.position() - scene.robot.position();
  const double lateral = offset.dot(side);
  add(std::copysign(kPushSpeed, lateral) * side, 0.0, std::abs(lateral) / kPushSpeed);
  // The palm's face meets the object at its near edge.
  const double to_contact =
      offset.dot(in_dir) - core::EnclosingRadius(target) - core::Hand(scene.hand).palm_face_x;
  add(kPushSpeed * in_dir, 0.0, std::max(0.0, to_contact + distance_m) / kPushSpeed);
  return push;
}

PushOutcome RunPush(World& world, const PushCase& push) {
  constexpr double kSampleInterval = 0.1;
  world.Reset();
  world.SetRobotPose(push.robot_start);
  PushOutcome outcome;
  outcome.robot_path.push_back(push.robot_start.position());
  const double dt = world.model().settings().timestep_s;
  const int chunk = std::max(1, static_cast<int>(std::lround(kSampleInterval / dt)));
  for (const ControlSegment& segment : push.segments) {
    // Whole-step chunks, so that sampling the path does not change the physics.
    int remaining = static_cast<int>(std::lround(segment.duration_s / dt));
    while (remaining > 0 && outcome.validity.ok()) {
      const int steps = std::min(chunk, remaining);
      const PropagateResult r = world.Propagate(segment.control, steps * dt);
      outcome.steps += r.steps;
      remaining -= steps;
      outcome.validity = r.validity;
      outcome.robot_path.push_back(world.RobotPose().position());
    }
    if (!outcome.validity.ok()) break;
  }
  outcome.final_poses = world.ObjectPoses();
  outcome.robot_end = world.RobotPose();
  return outcome;
}

double MaxPositionError(const std::vector<core::Pose2>& a, const std::vector<core::Pose2>& b) {
  double largest = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    largest = std::max(largest, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  }
  return largest;
}

}  // namespace gf::sim
