#include <algorithm>
#include <cmath>

#include <core/robot_geometry.h>

namespace gf::core {

std::vector<OrientedBox> RobotFootprint(const Pose2& ee) {
  std::vector<OrientedBox> boxes;
  boxes.reserve(kRobotParts.size());
  for (const RobotPart& part : kRobotParts) {
    const Vec2 local_center(0.5 * (part.x_min + part.x_max), 0.5 * (part.y_min + part.y_max));
    boxes.push_back({ToWorld(ee, local_center), ee.yaw, 0.5 * (part.x_max - part.x_min),
                     0.5 * (part.y_max - part.y_min)});
  }
  return boxes;
}

double GraspDistance(const Pose2& ee, const Vec2& point) {
  const Vec2 local = ToLocal(ee, point);
  const double behind_palm = std::max(kGraspXMin - local.x(), 0.0);
  const double beside = std::max(std::abs(local.y()) - kGraspHalfWidth, 0.0);
  const double too_far = std::max(local.norm() - kGraspRadius, 0.0);
  return std::max({std::hypot(behind_palm, beside), too_far});
}

}  // namespace gf::core
