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

}  // namespace gf::core
