#include <string>

#include <gtest/gtest.h>

#include <sim/scene_check.h>
#include <sim/scene_json.h>

#include "../support/scene_mutator.h"
#include "test_scenes.h"

namespace gf::sim {
namespace {

constexpr int kMutations = 600;

// Every mutated file is either a valid scene or gets at least one located, explained problem; no
// input crashes or hangs the parser.
TEST(SceneFuzzTest, MutatedScenesNeverCrashAndAlwaysExplainThemselves) {
  int valid = 0;
  for (int i = 0; i < kMutations; ++i) {
    const std::string original = testing::ReadFile(testing::PaperScenePath(1 + i % 10));
    const std::string mutated = gf::testing::MutateScene(original, static_cast<uint64_t>(i));
    const SceneParse parse = ParseSceneJson(mutated);
    if (parse.scene) {
      ++valid;
      EXPECT_TRUE(parse.problems.empty());
      EXPECT_TRUE(CheckScene(*parse.scene).empty()) << "mutation " << i;
      continue;
    }
    ASSERT_FALSE(parse.problems.empty()) << "mutation " << i;
    for (const SceneProblem& p : parse.problems) {
      EXPECT_EQ(p.path.rfind('$', 0), 0u) << "mutation " << i << ": " << p.path;
      EXPECT_FALSE(p.message.empty()) << "mutation " << i;
    }
  }
  // Some mutations (a number nudged a little) leave a valid scene; most do not.
  EXPECT_GT(valid, 0);
  EXPECT_LT(valid, kMutations / 2);
}

}  // namespace
}  // namespace gf::sim
