// ApproachStates: where the robot should stand to push an object towards a target centroid
// (Algorithm 1's q_a1, q_a2), from the object's minimum enclosing circle of radius R:
//   forward  (q_a2): the end-effector R + 0.025 m behind the object on the line target->object,
//                    facing the target (0.055 m for the paper's 3 cm cylinders);
//   sideways (q_a1): R + 0.09 m behind on the same line, the hand turned 90 degrees so that the
//                    object is beside it (0.12 m for the paper's cylinders);
//   rotated:         the forward pose rotated 90 degrees about the object, either way.
// A candidate that hits the shelf, leaves the robot's reach or turns the hand past its yaw limit is
// rotated 10 degrees about the object either way and retried once; candidates that still fail are
// dropped. Geometry only (core/): no physics.
#pragma once

#include <string>
#include <vector>

#include <core/scene.h>

namespace gf::worker::geometry {

struct ApproachState {
  std::string kind;  // "forward", "sideways", "rotated"
  core::Pose2 pose;  // end-effector
};

std::vector<ApproachState> ApproachStates(const core::Scene& scene, size_t object,
                                          const core::Pose2& object_pose, const core::Vec2& target);

}  // namespace gf::worker::geometry
