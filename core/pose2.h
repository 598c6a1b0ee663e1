// Pose2: a planar pose (x, y in metres, yaw in radians, counter-clockwise from +x), and the
// few operations on it that every module needs.
#pragma once

#include <Eigen/Core>

namespace gf::core {

using Vec2 = Eigen::Vector2d;

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Vec2 position() const { return {x, y}; }
  bool operator==(const Pose2&) const = default;
};

// Wraps an angle into [-pi, pi).
double WrapAngle(double radians);

// The point p, given in the frame of `frame`, expressed in the world frame.
Vec2 ToWorld(const Pose2& frame, const Vec2& p);

// The world point p expressed in the frame of `frame`.
Vec2 ToLocal(const Pose2& frame, const Vec2& p);

}  // namespace gf::core
