#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <core/pose2.h>

namespace gf::core {
namespace {

TEST(Pose2Test, WrapAngleMapsIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_NEAR(WrapAngle(3.0 * std::numbers::pi), -std::numbers::pi, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5 - 4.0 * std::numbers::pi), -0.5, 1e-12);
  EXPECT_NEAR(WrapAngle(2.0 * std::numbers::pi - 0.1), -0.1, 1e-12);
}

TEST(Pose2Test, ToWorldAndToLocalAreInverse) {
  const Pose2 frame{1.2, -0.3, 0.7};
  const Vec2 p(0.05, -0.02);
  const Vec2 w = ToWorld(frame, p);
  EXPECT_NEAR(w.x(), 1.2 + std::cos(0.7) * 0.05 + std::sin(0.7) * 0.02, 1e-12);
  const Vec2 back = ToLocal(frame, w);
  EXPECT_NEAR(back.x(), p.x(), 1e-12);
  EXPECT_NEAR(back.y(), p.y(), 1e-12);
}

}  // namespace
}  // namespace gf::core
