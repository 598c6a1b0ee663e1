// Planar shapes and the overlap tests the scene checker, the randomizer and the renderer share.
// Units are metres and radians. Everything here is pure and thread-safe.
#pragma once

#include <array>
#include <variant>

#include <core/pose2.h>

namespace gf::core {

struct Circle {
  Vec2 center;
  double radius = 0.0;
};

// A rectangle rotated by `yaw` about its centre; half_x and half_y are half extents along its
// own axes.
struct OrientedBox {
  Vec2 center;
  double yaw = 0.0;
  double half_x = 0.0;
  double half_y = 0.0;
};

// An axis-aligned rectangle [min.x, max.x] x [min.y, max.y].
struct AxisBox {
  Vec2 min;
  Vec2 max;
};

using Shape2 = std::variant<Circle, OrientedBox>;

// The signed gap between two shapes. Positive: they are separated by at least this distance
// (exact for circle-circle and circle-box, a lower bound for box-box); negative: they overlap and
// the magnitude is the penetration depth along the axis that separates them best.
double Gap(const Shape2& a, const Shape2& b);

// The smallest axis-aligned rectangle holding the shape.
AxisBox Bounds(const Shape2& shape);

// True when `inner` lies inside `outer` (touching the border counts as inside).
bool Contains(const AxisBox& outer, const AxisBox& inner);

// True when the point lies inside the box or on its border (false when a coordinate is NaN).
bool Contains(const AxisBox& box, const Vec2& p);

// The four corners of a box, counter-clockwise.
std::array<Vec2, 4> Corners(const OrientedBox& box);

}  // namespace gf::core
