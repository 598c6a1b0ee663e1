#include <algorithm>
#include <cmath>

#include <core/robot_geometry.h>

namespace gf::core {
namespace {

// The prototype's Robotiq-85 in the objects' height band (docs/reference-numbers, sampled on a
// 1 cm grid): palm 8 cm wide from the end-effector point back 11 cm; fingers 3 cm thick, |y| from
// 4 to 7 cm, from 5 cm behind to 5.5 cm ahead of the end-effector point.
constexpr RobotHand kPrototype{HandKind::kPrototype,
                               {{{"palm", -0.110, 0.0, -0.040, 0.040},
                                 {"finger_left", -0.050, 0.055, 0.040, 0.070},
                                 {"finger_right", -0.050, 0.055, -0.070, -0.040},
                                 {"forearm", -0.620, -0.110, -0.030, 0.030}}},
                               0.0,
                               0.040};

// This project's first hand: palm 11 cm wide and 3 cm deep, its face 4 cm behind the end-effector
// point; fingers 1.5 cm thick to 4.5 cm ahead.
constexpr RobotHand kCompact{HandKind::kCompact,
                             {{{"palm", -0.070, -0.040, -0.055, 0.055},
                               {"finger_left", -0.040, 0.045, 0.040, 0.055},
                               {"finger_right", -0.040, 0.045, -0.055, -0.040},
                               {"forearm", -0.620, -0.070, -0.030, 0.030}}},
                             -0.040,
                             0.040};

// The prototype's widths and finger tips with the palm face 4 cm behind the end-effector point.
constexpr RobotHand kPrototypeDeepGrasp{HandKind::kPrototypeDeepGrasp,
                                        {{{"palm", -0.150, -0.040, -0.040, 0.040},
                                          {"finger_left", -0.090, 0.055, 0.040, 0.070},
                                          {"finger_right", -0.090, 0.055, -0.070, -0.040},
                                          {"forearm", -0.620, -0.150, -0.030, 0.030}}},
                                        -0.040,
                                        0.040};

// The compact widths and finger tips with the palm face at the end-effector point.
constexpr RobotHand kCompactShallowGrasp{HandKind::kCompactShallowGrasp,
                                         {{{"palm", -0.070, 0.0, -0.055, 0.055},
                                           {"finger_left", -0.040, 0.045, 0.040, 0.055},
                                           {"finger_right", -0.040, 0.045, -0.055, -0.040},
                                           {"forearm", -0.620, -0.070, -0.030, 0.030}}},
                                         0.0,
                                         0.040};

}  // namespace

const RobotHand& Hand(HandKind kind) {
  switch (kind) {
    case HandKind::kCompact:
      return kCompact;
    case HandKind::kPrototypeDeepGrasp:
      return kPrototypeDeepGrasp;
    case HandKind::kCompactShallowGrasp:
      return kCompactShallowGrasp;
    case HandKind::kPrototype:
      break;
  }
  return kPrototype;
}

std::vector<OrientedBox> RobotFootprint(HandKind hand, const Pose2& ee) {
  const RobotHand& h = Hand(hand);
  std::vector<OrientedBox> boxes;
  boxes.reserve(h.parts.size());
  for (const RobotPart& part : h.parts) {
    const Vec2 local_center(0.5 * (part.x_min + part.x_max), 0.5 * (part.y_min + part.y_max));
    boxes.push_back({ToWorld(ee, local_center), ee.yaw, 0.5 * (part.x_max - part.x_min),
                     0.5 * (part.y_max - part.y_min)});
  }
  return boxes;
}

double GraspDistance(HandKind hand, const Pose2& ee, const Vec2& point) {
  const RobotHand& h = Hand(hand);
  const Vec2 local = ToLocal(ee, point);
  const double behind_palm = std::max(h.palm_face_x - local.x(), 0.0);
  const double beside = std::max(std::abs(local.y()) - h.grasp_half_width, 0.0);
  const double too_far = std::max(local.norm() - kGraspRadius, 0.0);
  return std::max({std::hypot(behind_palm, beside), too_far});
}

}  // namespace gf::core
