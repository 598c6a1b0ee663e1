#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sim/scene_check.h>
#include <sim/scene_generator.h>
#include <sim/scene_json.h>

namespace gf::sim {
namespace {

double NearestPair(const core::Scene& scene) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    for (size_t j = i + 1; j < scene.objects.size(); ++j) {
      best = std::min(best,
                      (scene.objects[i].pose.position() - scene.objects[j].pose.position()).norm());
    }
  }
  return best;
}

GeneratorOptions Seeded(uint64_t seed) {
  GeneratorOptions o;
  o.seed = seed;
  return o;
}

TEST(SceneGeneratorTest, SameSeedGivesByteIdenticalFiles) {
  const auto a = GenerateScene(Seeded(17));
  const auto b = GenerateScene(Seeded(17));
  ASSERT_TRUE(a.ok()) << a.message();
  EXPECT_EQ(WriteSceneJson(*a), WriteSceneJson(*b));
  EXPECT_NE(WriteSceneJson(*a), WriteSceneJson(*GenerateScene(Seeded(18))));
  EXPECT_THAT(a->source, ::testing::HasSubstr("--seed 17"));
}

TEST(SceneGeneratorTest, KnownSeedPinsTheRandomizer) {
  // A change here changes every generated experiment: make it on purpose.
  const auto scene = GenerateScene(Seeded(1));
  ASSERT_TRUE(scene.ok());
  EXPECT_EQ(scene->objects[0].name, "o1");
  EXPECT_TRUE(scene->objects[0].goal);
  EXPECT_EQ(scene->objects[0].pose.x, 1.68671);
  EXPECT_EQ(scene->objects[0].pose.y, -0.03629);
  EXPECT_EQ(scene->objects[1].pose.yaw, -2.2395);
}

TEST(SceneGeneratorTest, ScenesAreValidAndLaidOutLikeThePapers) {
  int tightly_packed = 0;
  constexpr int kSeeds = 100;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const auto scene = GenerateScene(Seeded(seed));
    ASSERT_TRUE(scene.ok()) << scene.message();
    // What is written is what was checked: the file parses back into a valid scene.
    const SceneParse reread = ParseSceneJson(WriteSceneJson(*scene));
    ASSERT_TRUE(reread.scene) << FormatProblems(reread.problems, "seed " + std::to_string(seed));
    ASSERT_EQ(scene->objects.size(), 10u);
    const core::SceneObject& goal = scene->objects[0];
    ASSERT_TRUE(goal.goal);
    const double from_back = scene->shelf.x_max - goal.pose.x;
    EXPECT_GE(from_back, 0.03);
    EXPECT_LE(from_back, 0.13);
    for (const core::SceneObject& o : scene->objects) {
      EXPECT_GE(o.pose.x - o.radius, scene->shelf.x_max - 0.35 - 1e-9) << "seed " << seed;
    }
    const double nearest = NearestPair(*scene);
    EXPECT_GE(nearest, 0.061 - 1e-9);
    tightly_packed += nearest <= 0.09;
  }
  // The paper's ten scenes have their nearest pair 6.0-8.5 cm apart.
  EXPECT_GE(tightly_packed, 90);
}

TEST(SceneGeneratorTest, BoxesAndOtherCounts) {
  GeneratorOptions o = Seeded(5);
  o.objects = 14;
  o.boxes = 4;
  const auto scene = GenerateScene(o);
  ASSERT_TRUE(scene.ok()) << scene.message();
  EXPECT_EQ(scene->objects.size(), 14u);
  EXPECT_EQ(
      std::count_if(scene->objects.begin(), scene->objects.end(),
                    [](const core::SceneObject& x) { return x.shape == core::ObjectShape::kBox; }),
      4);
  EXPECT_EQ(scene->objects[0].shape, core::ObjectShape::kCylinder);
  EXPECT_TRUE(CheckScene(*scene).empty());
}

TEST(SceneGeneratorTest, OtherOpenSides) {
  GeneratorOptions o = Seeded(9);
  o.shelf.open_side = core::ShelfSide::kYMax;
  o.robot = {0.5 * (o.shelf.x_min + o.shelf.x_max), o.shelf.y_max - 0.07, -std::numbers::pi / 2.0};
  const auto scene = GenerateScene(o);
  ASSERT_TRUE(scene.ok()) << scene.message();
  // The goal is near the wall opposite the open side.
  EXPECT_LE(scene->objects[0].pose.y - o.shelf.y_min, 0.13);
}

TEST(SceneGeneratorTest, TooManyObjectsIsAClearError) {
  GeneratorOptions o = Seeded(3);
  o.objects = 150;
  const auto scene = GenerateScene(o);
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.message(), ::testing::HasSubstr("could not place object"));
  EXPECT_THAT(scene.message(), ::testing::HasSubstr("use fewer objects or a larger --depth"));
  o.objects = 3;
  o.boxes = 3;
  EXPECT_FALSE(GenerateScene(o).ok());
}

}  // namespace
}  // namespace gf::sim
