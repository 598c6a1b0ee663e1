#include <cmath>
#include <numbers>

#include <core/pose2.h>

namespace gf::core {

double WrapAngle(double radians) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(radians + std::numbers::pi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

Vec2 ToWorld(const Pose2& frame, const Vec2& p) {
  const double c = std::cos(frame.yaw);
  const double s = std::sin(frame.yaw);
  return {frame.x + c * p.x() - s * p.y(), frame.y + s * p.x() + c * p.y()};
}

Vec2 ToLocal(const Pose2& frame, const Vec2& p) {
  const double c = std::cos(frame.yaw);
  const double s = std::sin(frame.yaw);
  const double dx = p.x() - frame.x;
  const double dy = p.y() - frame.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace gf::core
