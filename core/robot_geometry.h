// The robot's planar gripper, the one geometry that the physics model, the scene checker and the
// renderer all draw from. Parts are axis-aligned rectangles in the end-effector frame: the origin
// is the end-effector point between the open fingers, +x points along the gripper axis out of the
// fingers. The forearm reaches back far enough to leave the shelf through its open side.
#pragma once

#include <array>
#include <numbers>
#include <string_view>
#include <vector>

#include <core/geometry2d.h>
#include <core/pose2.h>

namespace gf::core {

struct RobotPart {
  std::string_view name;
  double x_min, x_max, y_min, y_max;  // metres, end-effector frame
};

// The palm's front face: where a forward push meets the object, 4 cm behind the end-effector point.
inline constexpr double kPalmFaceX = -0.040;

// The forearm is last: the hand is every part before it.
inline constexpr std::array<RobotPart, 4> kRobotParts = {{
    {"palm", -0.070, kPalmFaceX, -0.055, 0.055},
    {"finger_left", kPalmFaceX, 0.045, 0.040, 0.055},
    {"finger_right", kPalmFaceX, 0.045, -0.055, -0.040},
    {"forearm", -0.620, -0.070, -0.030, 0.030},
}};

// The hand may turn at most this far either side of facing straight into the shelf (paper: pi/4).
inline constexpr double kRobotYawLimit = std::numbers::pi / 4.0;

// Where an object is "inside the gripper": its centre within the prototype's 0.07 m of the
// end-effector point (docs/reference-numbers), and, tighter than the prototype, in front of the
// palm face and within the fingers' inner edges. The prototype's disc alone also counts a goal
// beside the hand, outside a finger, as grasped.
inline constexpr double kGraspRadius = 0.07;
inline constexpr double kGraspXMin = kPalmFaceX;
inline constexpr double kGraspHalfWidth = 0.040;  // the fingers' inner edges

// How far `point` (world) is from the grasp region of a hand at `ee`: exactly 0 inside, positive
// and growing with the distance outside.
double GraspDistance(const Pose2& ee, const Vec2& point);

// The robot's parts placed at end-effector pose `ee`, in kRobotParts order.
std::vector<OrientedBox> RobotFootprint(const Pose2& ee);

}  // namespace gf::core
