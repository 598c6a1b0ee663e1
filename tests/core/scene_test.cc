#include <numbers>

#include <gtest/gtest.h>

#include <core/scene.h>

namespace gf::core {
namespace {

Shelf PaperLikeShelf(ShelfSide open) {
  Shelf s;
  s.x_min = 1.0;
  s.x_max = 1.6;
  s.y_min = -0.3;
  s.y_max = 0.3;
  s.wall_height = 0.26;
  s.wall_thickness = 0.01;
  s.open_side = open;
  return s;
}

TEST(SceneTest, ThreeWallsOutsideTheInteriorNoneOnTheOpenSide) {
  const auto walls = Walls(PaperLikeShelf(ShelfSide::kXMin));
  ASSERT_EQ(walls.size(), 3u);
  const AxisBox interior = Interior(PaperLikeShelf(ShelfSide::kXMin));
  for (const Wall& wall : walls) {
    EXPECT_NE(wall.side, ShelfSide::kXMin);
    // Walls touch the interior but do not intrude.
    EXPECT_NEAR(Gap(OrientedBox{0.5 * (interior.min + interior.max), 0.0, 0.3, 0.3}, wall.box), 0.0,
                1e-12);
    // Nothing of a wall reaches past the open side.
    EXPECT_GE(Bounds(wall.box).min.x(), 1.0 - 1e-12);
  }
}

TEST(SceneTest, InwardYawFacesAwayFromTheOpenSide) {
  EXPECT_DOUBLE_EQ(InwardYaw(PaperLikeShelf(ShelfSide::kXMin)), 0.0);
  EXPECT_DOUBLE_EQ(InwardYaw(PaperLikeShelf(ShelfSide::kXMax)), std::numbers::pi);
  EXPECT_DOUBLE_EQ(InwardYaw(PaperLikeShelf(ShelfSide::kYMin)), std::numbers::pi / 2.0);
  EXPECT_DOUBLE_EQ(InwardYaw(PaperLikeShelf(ShelfSide::kYMax)), -std::numbers::pi / 2.0);
}

TEST(SceneTest, SideNamesRoundTrip) {
  for (ShelfSide side : {ShelfSide::kXMin, ShelfSide::kXMax, ShelfSide::kYMin, ShelfSide::kYMax}) {
    EXPECT_EQ(ParseSide(SideName(side)), side);
  }
  EXPECT_FALSE(ParseSide("front").has_value());
}

TEST(SceneTest, FootprintsAndEnclosingRadius) {
  SceneObject box;
  box.shape = ObjectShape::kBox;
  box.size_x = 0.06;
  box.size_y = 0.08;
  EXPECT_NEAR(EnclosingRadius(box), 0.05, 1e-12);
  const auto shape = FootprintAt(box, {1.0, 0.0, 0.3});
  ASSERT_TRUE(std::holds_alternative<OrientedBox>(shape));
  EXPECT_DOUBLE_EQ(std::get<OrientedBox>(shape).half_y, 0.04);
  SceneObject cylinder;
  cylinder.radius = 0.03;
  EXPECT_DOUBLE_EQ(std::get<Circle>(Footprint(cylinder)).radius, 0.03);
  EXPECT_DOUBLE_EQ(cylinder.surface_friction(), kDefaultObjectFriction);
}

}  // namespace
}  // namespace gf::core
