#include <fstream>

#include <gtest/gtest.h>
#include <tests/support/scratch_dir.h>

#include <sim/scene_files.h>

namespace gf::sim {
namespace {

TEST(SceneFilesTest, EveryJsonFileInNaturalOrderAndAClearErrorWithoutOne) {
  const testing::ScratchDir dir("gf_scene_files");
  for (const char* name : {"s10.json", "s2.json", "s1.json", "notes.txt"})
    std::ofstream(dir.path() / name) << "{}";
  std::filesystem::create_directories(dir.path() / "deeper.json");  // a directory: not a file
  std::filesystem::create_directories(dir.path() / "sub");
  std::ofstream(dir.path() / "sub" / "s3.json") << "{}";
  auto files = SceneFilesIn(dir.path());
  ASSERT_TRUE(files.ok()) << files.message();
  const std::vector<std::string> expected = {(dir.path() / "s1.json").string(),
                                             (dir.path() / "s2.json").string(),
                                             (dir.path() / "s10.json").string()};
  EXPECT_EQ(*files, expected);

  auto empty = SceneFilesIn(dir.path() / "deeper.json");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.message(), "no .json scene files in " + (dir.path() / "deeper.json").string());
  auto missing = SceneFilesIn(dir.path() / "nowhere");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("cannot read " + (dir.path() / "nowhere").string()),
            std::string::npos);
}

}  // namespace
}  // namespace gf::sim
