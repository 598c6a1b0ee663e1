#include <gtest/gtest.h>

#include <core/robot_geometry.h>

namespace gf::core {
namespace {

constexpr double kQuarterTurn = 1.5707963267948966;

// Every hand closes no finger on the paper's 6 cm cylinder standing against its palm face.
TEST(RobotGeometryTest, EveryHandHoldsThePaperCylinderAgainstItsPalm) {
  for (const HandKind kind : {HandKind::kPrototype, HandKind::kCompact,
                              HandKind::kPrototypeDeepGrasp, HandKind::kCompactShallowGrasp}) {
    const RobotHand& hand = Hand(kind);
    EXPECT_EQ(hand.kind, kind);
    const auto parts = RobotFootprint(kind, {0.0, 0.0, 0.0});
    ASSERT_EQ(parts.size(), hand.parts.size());
    const Circle object{{hand.palm_face_x + 0.0301, 0.0}, 0.03};
    for (const OrientedBox& part : parts)
      EXPECT_GT(Gap(object, part), 0.0) << kHandNames.Name(kind);
    EXPECT_EQ(GraspDistance(kind, {0.0, 0.0, 0.0}, object.center), 0.0) << kHandNames.Name(kind);
  }
}

// The prototype's numbers (docs/reference-numbers): 14 cm wide over the fingers, which reach
// 5.5 cm ahead of the end-effector point, and the palm face at that point.
TEST(RobotGeometryTest, ThePrototypeHandIsTheAuthorsFootprint) {
  const RobotHand& prototype = Hand(HandKind::kPrototype);
  EXPECT_EQ(prototype.palm_face_x, 0.0);
  EXPECT_NEAR(prototype.parts[1].y_max - prototype.parts[2].y_min, 0.14, 1e-12);
  EXPECT_NEAR(prototype.parts[1].x_max, 0.055, 1e-12);
  const RobotHand& compact = Hand(HandKind::kCompact);
  EXPECT_EQ(compact.palm_face_x, -0.04);
  EXPECT_NEAR(compact.parts[1].y_max - compact.parts[2].y_min, 0.11, 1e-12);
  // The two diagnostic hands change one thing each.
  EXPECT_EQ(Hand(HandKind::kPrototypeDeepGrasp).palm_face_x, compact.palm_face_x);
  EXPECT_EQ(Hand(HandKind::kPrototypeDeepGrasp).parts[1].y_max, prototype.parts[1].y_max);
  EXPECT_EQ(Hand(HandKind::kCompactShallowGrasp).palm_face_x, prototype.palm_face_x);
  EXPECT_EQ(Hand(HandKind::kCompactShallowGrasp).parts[1].y_max, compact.parts[1].y_max);
  for (const HandKind kind : {HandKind::kPrototype, HandKind::kCompact,
                              HandKind::kPrototypeDeepGrasp, HandKind::kCompactShallowGrasp}) {
    EXPECT_EQ(kHandNames.Parse(kHandNames.Name(kind)), kind);
  }
  EXPECT_FALSE(kHandNames.Parse("robotiq").has_value());
}

TEST(RobotGeometryTest, FootprintFollowsThePose) {
  const auto parts = RobotFootprint(HandKind::kPrototype, {1.0, 2.0, kQuarterTurn});
  // The forearm reaches back along -x of the hand, which is world -y at yaw pi/2.
  const OrientedBox& forearm = parts.back();
  EXPECT_NEAR(forearm.center.x(), 1.0, 1e-9);
  EXPECT_LT(forearm.center.y(), 2.0 - 0.3);
}

TEST(RobotGeometryTest, CompactGraspRegionIsInFrontOfThePalmWithinTheFingers) {
  const HandKind hand = HandKind::kCompact;
  const Pose2 ee{1.0, 0.0, 0.0};
  EXPECT_EQ(GraspDistance(hand, ee, {1.0, 0.0}), 0.0);             // on the end-effector point
  EXPECT_EQ(GraspDistance(hand, ee, {1.04, 0.03}), 0.0);           // near a finger tip, inside
  EXPECT_EQ(GraspDistance(hand, ee, {1.065, 0.0}), 0.0);           // past the tips, within 0.07 m
  EXPECT_NEAR(GraspDistance(hand, ee, {1.09, 0.0}), 0.02, 1e-12);  // 2 cm beyond 0.07 m
  EXPECT_NEAR(GraspDistance(hand, ee, {1.0, 0.06}), 0.02, 1e-12);  // beside a finger, in the disc
  EXPECT_NEAR(GraspDistance(hand, ee, {0.95, 0.0}), 0.01, 1e-12);  // behind the palm face
  // The region turns with the hand.
  EXPECT_EQ(GraspDistance(hand, {1.0, 0.0, kQuarterTurn}, {1.0, 0.04}), 0.0);
  EXPECT_GT(GraspDistance(hand, {1.0, 0.0, kQuarterTurn}, {1.05, 0.0}), 0.0);
}

TEST(RobotGeometryTest, PrototypeGraspRegionStartsAtTheEndEffectorPoint) {
  const HandKind hand = HandKind::kPrototype;
  const Pose2 ee{1.0, 0.0, 0.0};
  EXPECT_EQ(GraspDistance(hand, ee, {1.0, 0.0}), 0.0);
  EXPECT_EQ(GraspDistance(hand, ee, {1.05, 0.01}), 0.0);
  EXPECT_NEAR(GraspDistance(hand, ee, {0.99, 0.0}), 0.01, 1e-12);   // behind the palm face
  EXPECT_NEAR(GraspDistance(hand, ee, {1.03, 0.05}), 0.01, 1e-12);  // inside a finger
}

}  // namespace
}  // namespace gf::core
