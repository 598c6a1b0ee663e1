#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <core/geometry2d.h>

namespace gf::core {
namespace {

TEST(Geometry2dTest, CircleGapIsExactDistanceBetweenRims) {
  EXPECT_NEAR(Gap(Circle{{0, 0}, 0.03}, Circle{{0.07, 0}, 0.03}), 0.01, 1e-12);
  EXPECT_NEAR(Gap(Circle{{0, 0}, 0.03}, Circle{{0.05, 0}, 0.03}), -0.01, 1e-12);
}

TEST(Geometry2dTest, CircleBoxGapOutsideAndInside) {
  const OrientedBox box{{0, 0}, 0.0, 0.1, 0.05};
  EXPECT_NEAR(Gap(Circle{{0.15, 0}, 0.02}, box), 0.03, 1e-12);
  // Near a corner the gap is measured to the corner.
  EXPECT_NEAR(Gap(Circle{{0.13, 0.09}, 0.01}, box), 0.05 - 0.01, 1e-12);
  // Centre inside: penetration through the nearest face.
  EXPECT_NEAR(Gap(Circle{{0.09, 0}, 0.02}, box), -0.01 - 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(Gap(box, Circle{{0.15, 0}, 0.02}), Gap(Circle{{0.15, 0}, 0.02}, box));
}

TEST(Geometry2dTest, RotatedBoxesUseTheirOwnAxes) {
  const OrientedBox a{{0, 0}, 0.0, 0.05, 0.05};
  // A diamond (square turned 45 degrees) whose corner points at a: its corner is at 0.1 -
  // 0.05*sqrt2.
  const OrientedBox b{{0.1, 0}, std::numbers::pi / 4.0, 0.05, 0.05};
  EXPECT_LT(Gap(a, b), 0.0);
  const OrientedBox far{{0.2, 0}, std::numbers::pi / 4.0, 0.05, 0.05};
  EXPECT_GT(Gap(a, far), 0.0);
  EXPECT_LE(Gap(a, far), 0.2 - 0.05 - 0.05 * std::numbers::sqrt2 + 1e-12);  // a lower bound
}

TEST(Geometry2dTest, BoundsOfRotatedBoxAndContainment) {
  const OrientedBox b{{1.0, 2.0}, std::numbers::pi / 2.0, 0.3, 0.1};
  const AxisBox bounds = Bounds(b);
  EXPECT_NEAR(bounds.min.x(), 0.9, 1e-12);
  EXPECT_NEAR(bounds.max.y(), 2.3, 1e-12);
  EXPECT_TRUE(Contains({{0.8, 1.6}, {1.2, 2.4}}, bounds));
  EXPECT_FALSE(Contains({{0.95, 1.6}, {1.2, 2.4}}, bounds));
}

TEST(Geometry2dTest, PointInBoxCountsTheBorderAsInside) {
  const AxisBox box{{1.0, -0.5}, {2.0, 0.5}};
  EXPECT_TRUE(Contains(box, Vec2(1.5, 0.0)));
  EXPECT_TRUE(Contains(box, Vec2(1.0, -0.5)));  // a corner
  EXPECT_TRUE(Contains(box, Vec2(2.0, 0.2)));   // an edge
  EXPECT_FALSE(Contains(box, Vec2(0.999, 0.0)));
  EXPECT_FALSE(Contains(box, Vec2(2.001, 0.0)));
  EXPECT_FALSE(Contains(box, Vec2(1.5, -0.501)));
  EXPECT_FALSE(Contains(box, Vec2(1.5, 0.501)));
  EXPECT_FALSE(Contains(box, Vec2(std::nan(""), 0.0)));
}

TEST(Geometry2dTest, CornersAreCounterClockwise) {
  const auto c = Corners(OrientedBox{{0, 0}, 0.0, 2.0, 1.0});
  EXPECT_DOUBLE_EQ(c[0].x(), 2.0);
  EXPECT_DOUBLE_EQ(c[0].y(), 1.0);
  EXPECT_DOUBLE_EQ(c[1].x(), -2.0);
  EXPECT_DOUBLE_EQ(c[2].y(), -1.0);
}

}  // namespace
}  // namespace gf::core
