#include <cmath>
#include <numbers>
#include <optional>

#include <core/geometry2d.h>
#include <core/robot_geometry.h>
#include <worker/geometry/approach_states.h>

namespace gf::worker::geometry {
namespace {

constexpr double kForwardClearance = 0.025;
constexpr double kSidewaysClearance = 0.09;
constexpr double kRetryTurn = 10.0 * std::numbers::pi / 180.0;
constexpr double kHalfTurn = std::numbers::pi / 2.0;
// The end-effector may stand this far in front of the open side.
constexpr double kRoomInFront = 0.15;

// The pose with its yaw on the branch nearest "into the shelf", if the hand can turn that far and
// the gripper touches no wall.
std::optional<core::Pose2> Admissible(const core::Scene& scene, core::Pose2 pose) {
  const double inward = core::InwardYaw(scene.shelf);
  const double turn = core::WrapAngle(pose.yaw - inward);
  if (std::abs(turn) > core::kRobotYawLimit) return std::nullopt;
  pose.yaw = inward + turn;
  const core::AxisBox reach = core::InteriorWithRoomInFront(scene.shelf, kRoomInFront);
  if (!core::Contains(reach, pose.position())) return std::nullopt;
  for (const core::OrientedBox& part : core::RobotFootprint(scene.hand, pose)) {
    for (const core::Wall& wall : core::Walls(scene.shelf)) {
      if (core::Gap(part, wall.box) < 0.0) return std::nullopt;
    }
  }
  return pose;
}

// `pose` turned by `angle` about `centre`.
core::Pose2 RotatedAbout(const core::Pose2& pose, const core::Vec2& centre, double angle) {
  const core::Vec2 p = core::ToWorld({centre.x(), centre.y(), angle}, pose.position() - centre);
  return {p.x(), p.y(), pose.yaw + angle};
}

}  // namespace

std::vector<ApproachState> ApproachStates(const core::Scene& scene, size_t object,
                                          const core::Pose2& object_pose,
                                          const core::Vec2& target) {
  const core::Vec2 centre = object_pose.position();
  core::Vec2 dir = target - centre;
  if (dir.norm() < 1e-9) {
    const double inward = core::InwardYaw(scene.shelf);
    dir = {std::cos(inward), std::sin(inward)};
  }
  dir.normalize();
  const double heading = std::atan2(dir.y(), dir.x());
  const double r = core::EnclosingRadius(scene.objects[object]);
  const core::Vec2 forward_at = centre - (r + kForwardClearance) * dir;
  const core::Vec2 sideways_at = centre - (r + kSidewaysClearance) * dir;
  const core::Pose2 forward{forward_at.x(), forward_at.y(), heading};

  struct Candidate {
    const char* kind;
    core::Pose2 pose;
  };
  std::vector<Candidate> candidates = {
      {"forward", forward},
      {"sideways", {sideways_at.x(), sideways_at.y(), heading + kHalfTurn}},
      {"sideways", {sideways_at.x(), sideways_at.y(), heading - kHalfTurn}},
      {"rotated", RotatedAbout(forward, centre, kHalfTurn)},
      {"rotated", RotatedAbout(forward, centre, -kHalfTurn)},
  };
  std::vector<ApproachState> states;
  for (const Candidate& c : candidates) {
    for (double retry : {0.0, kRetryTurn, -kRetryTurn}) {
      if (auto pose = Admissible(scene, RotatedAbout(c.pose, centre, retry))) {
        states.push_back({c.kind, *pose});
        break;
      }
    }
  }
  return states;
}

}  // namespace gf::worker::geometry
