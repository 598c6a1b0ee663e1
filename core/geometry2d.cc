#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <core/geometry2d.h>

namespace gf::core {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

Vec2 Axis(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

double GapCircleCircle(const Circle& a, const Circle& b) {
  return (a.center - b.center).norm() - a.radius - b.radius;
}

double GapCircleBox(const Circle& c, const OrientedBox& box) {
  const Vec2 local = ToLocal({box.center.x(), box.center.y(), box.yaw}, c.center);
  const double dx = std::abs(local.x()) - box.half_x;
  const double dy = std::abs(local.y()) - box.half_y;
  if (dx <= 0.0 && dy <= 0.0) {
    // Centre inside the box: the circle must move out through the nearest face.
    return std::max(dx, dy) - c.radius;
  }
  const Vec2 outside(std::max(dx, 0.0), std::max(dy, 0.0));
  return outside.norm() - c.radius;
}

// Separating-axis test over the four face normals of the two boxes.
double GapBoxBox(const OrientedBox& a, const OrientedBox& b) {
  const Vec2 axes[4] = {Axis(a.yaw), Axis(a.yaw + kHalfPi), Axis(b.yaw), Axis(b.yaw + kHalfPi)};
  const Vec2 a_x = axes[0], a_y = axes[1], b_x = axes[2], b_y = axes[3];
  const Vec2 delta = b.center - a.center;
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec2& n : axes) {
    const double ra = a.half_x * std::abs(a_x.dot(n)) + a.half_y * std::abs(a_y.dot(n));
    const double rb = b.half_x * std::abs(b_x.dot(n)) + b.half_y * std::abs(b_y.dot(n));
    best = std::max(best, std::abs(delta.dot(n)) - ra - rb);
  }
  return best;
}

}  // namespace

double Gap(const Shape2& a, const Shape2& b) {
  if (const auto* ca = std::get_if<Circle>(&a)) {
    if (const auto* cb = std::get_if<Circle>(&b)) return GapCircleCircle(*ca, *cb);
    return GapCircleBox(*ca, std::get<OrientedBox>(b));
  }
  const auto& ba = std::get<OrientedBox>(a);
  if (const auto* cb = std::get_if<Circle>(&b)) return GapCircleBox(*cb, ba);
  return GapBoxBox(ba, std::get<OrientedBox>(b));
}

AxisBox Bounds(const Shape2& shape) {
  if (const auto* c = std::get_if<Circle>(&shape)) {
    const Vec2 r(c->radius, c->radius);
    return {c->center - r, c->center + r};
  }
  const auto& box = std::get<OrientedBox>(shape);
  const double ex =
      box.half_x * std::abs(std::cos(box.yaw)) + box.half_y * std::abs(std::sin(box.yaw));
  const double ey =
      box.half_x * std::abs(std::sin(box.yaw)) + box.half_y * std::abs(std::cos(box.yaw));
  return {box.center - Vec2(ex, ey), box.center + Vec2(ex, ey)};
}

bool Contains(const AxisBox& outer, const AxisBox& inner) {
  return inner.min.x() >= outer.min.x() && inner.min.y() >= outer.min.y() &&
         inner.max.x() <= outer.max.x() && inner.max.y() <= outer.max.y();
}

bool Contains(const AxisBox& box, const Vec2& p) {
  return p.x() >= box.min.x() && p.x() <= box.max.x() && p.y() >= box.min.y() &&
         p.y() <= box.max.y();
}

std::array<Vec2, 4> Corners(const OrientedBox& box) {
  const Pose2 frame{box.center.x(), box.center.y(), box.yaw};
  return {ToWorld(frame, {box.half_x, box.half_y}), ToWorld(frame, {-box.half_x, box.half_y}),
          ToWorld(frame, {-box.half_x, -box.half_y}), ToWorld(frame, {box.half_x, -box.half_y})};
}

}  // namespace gf::core
