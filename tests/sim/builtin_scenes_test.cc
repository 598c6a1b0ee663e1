#include <cstdio>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sim/builtin_scenes.h>
#include <sim/scene_check.h>
#include <sim/scene_generator.h>

namespace gf::sim {
namespace {

using ::testing::ElementsAre;

TEST(BuiltinScenesTest, TheSetsAreThePapersAndTheHardOnesInNaturalOrder) {
  EXPECT_THAT(BuiltinSceneSets(), ElementsAre("paper", "hard"));
  const auto paper = BuiltinSceneSpecs("paper");
  ASSERT_EQ(paper.size(), 10u);
  EXPECT_EQ(paper.front(), "builtin:paper-s1");
  EXPECT_EQ(paper[1], "builtin:paper-s2");
  EXPECT_EQ(paper.back(), "builtin:paper-s10");
  const auto hard = BuiltinSceneSpecs("hard");
  ASSERT_EQ(hard.size(), 20u);
  EXPECT_EQ(hard.front(), "builtin:hard-01");
  EXPECT_EQ(hard.back(), "builtin:hard-20");
  EXPECT_TRUE(BuiltinSceneSpecs("builtin").empty());
  EXPECT_TRUE(BuiltinSceneSpecs("").empty());
}

// scenes/hard/ is what its recorded generator command makes (the name aside), so that anyone can
// make the set again or a larger one like it: 14-20 objects, up to three boxes, valid.
TEST(BuiltinScenesTest, EveryHardSceneIsValidAndWhatItsSeedGenerates) {
  int boxes_in_set = 0;
  for (const std::string& spec : BuiltinSceneSpecs("hard")) {
    SCOPED_TRACE(spec);
    auto loaded = LoadSceneSpec(spec);
    ASSERT_TRUE(loaded.ok()) << loaded.message();
    const core::Scene& scene = loaded.value();
    EXPECT_TRUE(CheckScene(scene).empty());
    EXPECT_GE(scene.objects.size(), 14u);
    EXPECT_LE(scene.objects.size(), 20u);

    GeneratorOptions options;
    unsigned long long seed = 0;
    int objects = 0, boxes = 0;
    ASSERT_EQ(std::sscanf(scene.source.c_str(),
                          "guidefleet scene generate --seed %llu --objects %d --boxes %d", &seed,
                          &objects, &boxes),
              3)
        << scene.source;
    options.seed = seed;
    options.objects = objects;
    options.boxes = boxes;
    boxes_in_set += boxes;
    auto generated = GenerateScene(options);
    ASSERT_TRUE(generated.ok()) << generated.message();
    ASSERT_EQ(generated.value().objects.size(), scene.objects.size());
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const core::SceneObject& a = scene.objects[i];
      const core::SceneObject& b = generated.value().objects[i];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.shape, b.shape);
      EXPECT_EQ(a.goal, b.goal);
      EXPECT_NEAR(a.pose.x, b.pose.x, 1e-9) << a.name;
      EXPECT_NEAR(a.pose.y, b.pose.y, 1e-9) << a.name;
      EXPECT_NEAR(a.pose.yaw, b.pose.yaw, 1e-9) << a.name;
    }
  }
  EXPECT_GE(boxes_in_set, 20);
}

}  // namespace
}  // namespace gf::sim
