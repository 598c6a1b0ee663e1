// The robot's planar gripper, the one geometry that the physics model, the scene checker, the
// planners' geometry and the renderers all draw from. Parts are axis-aligned rectangles in the
// end-effector frame: the origin is the end-effector point between the open fingers, +x points
// along the gripper axis out of the fingers. The forearm reaches back far enough to leave the
// shelf through its open side.
//
// Which hand a world has is part of its scene (core::Scene::hand, `robot.hand` in scene files), so
// it is recorded with every run. Two hands are real:
// - "prototype" (the default): the authors' Robotiq-85 footprint in the objects' height band,
//   measured from the prototype's model files (docs/reference-numbers): 14 cm wide over the
//   fingers, the palm face at the end-effector point;
// - "compact": this project's first hand, 11 cm wide with its palm face 4 cm behind the
//   end-effector point.
// Two more exist only to measure the width and the grasp depth apart (docs/physics.md):
// "prototype-deep-grasp" is the prototype's widths with the compact hand's palm face, and
// "compact-shallow-grasp" the compact widths with the prototype's palm face.
#pragma once

#include <array>
#include <numbers>
#include <string_view>
#include <vector>

#include <core/enum_names.h>
#include <core/geometry2d.h>
#include <core/pose2.h>

namespace gf::core {

enum class HandKind { kPrototype, kCompact, kPrototypeDeepGrasp, kCompactShallowGrasp };
inline constexpr EnumNames<HandKind, 4> kHandNames{
    {{{HandKind::kPrototype, "prototype"},
      {HandKind::kCompact, "compact"},
      {HandKind::kPrototypeDeepGrasp, "prototype-deep-grasp"},
      {HandKind::kCompactShallowGrasp, "compact-shallow-grasp"}}}};

struct RobotPart {
  std::string_view name;
  double x_min, x_max, y_min, y_max;  // metres, end-effector frame
};

struct RobotHand {
  HandKind kind;
  // palm, finger_left, finger_right, forearm: the forearm is last, the hand is every part before
  // it.
  std::array<RobotPart, 4> parts;
  // The palm's front face: where a forward push meets the object.
  double palm_face_x;
  // The fingers' inner edges: |y| inside them is between the fingers.
  double grasp_half_width;
};

// The hand of each kind (a static table; the reference stays valid).
const RobotHand& Hand(HandKind kind);

// The hand may turn at most this far either side of facing straight into the shelf (paper: pi/4).
inline constexpr double kRobotYawLimit = std::numbers::pi / 4.0;

// Where an object is "inside the gripper": its centre within the prototype's 0.07 m of the
// end-effector point (docs/reference-numbers), and, tighter than the prototype, in front of the
// palm face and within the fingers' inner edges. The prototype's disc alone also counts a goal
// beside the hand, outside a finger, as grasped.
inline constexpr double kGraspRadius = 0.07;

// How far `point` (world) is from the grasp region of `hand` at `ee`: exactly 0 inside, positive
// and growing with the distance outside.
double GraspDistance(HandKind hand, const Pose2& ee, const Vec2& point);

// The parts of `hand` placed at end-effector pose `ee`, in RobotHand::parts order.
std::vector<OrientedBox> RobotFootprint(HandKind hand, const Pose2& ee);

}  // namespace gf::core
