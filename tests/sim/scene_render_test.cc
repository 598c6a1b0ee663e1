#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sim/scene_render.h>

#include "test_scenes.h"

namespace gf::sim {
namespace {

using ::testing::HasSubstr;

TEST(SceneRenderTest, SvgShowsWallsObjectsNamesGoalAndGripper) {
  core::Scene scene = testing::PaperScene(1);
  scene.objects[0].name = "a<b&c";
  const std::string svg = RenderSceneSvg(scene);
  EXPECT_THAT(svg, HasSubstr("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_THAT(svg, HasSubstr(">paper-s1</text>"));
  EXPECT_THAT(svg, HasSubstr(">a&lt;b&amp;c</text>"));  // names are escaped
  EXPECT_THAT(svg, HasSubstr(">o10</text>"));
  EXPECT_THAT(svg, HasSubstr("fill=\"#2e9e48\""));  // the goal, green
  EXPECT_THAT(svg, HasSubstr("open side (x_min)"));
  EXPECT_THAT(svg, HasSubstr("10 cm"));
  // 3 walls + surface + 4 robot parts as polygons, 10 cylinders as circles (+ the end-effector
  // dot).
  size_t circles = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
    ++circles;
  EXPECT_EQ(circles, 11u);
}

TEST(SceneRenderTest, OverlaysShowWhatMovedAndThePath) {
  const core::Scene scene = testing::PaperScene(1);
  RenderOptions options;
  for (const auto& o : scene.objects) options.before_poses.push_back(o.pose);
  options.object_poses = options.before_poses;
  options.object_poses[3].x += 0.05;
  options.robot_path = {{1.27, -0.18}, {1.3, 0.0}, {1.4, 0.04}};
  const std::string svg = RenderSceneSvg(scene, options);
  EXPECT_THAT(svg, HasSubstr("stroke-dasharray=\"4 3\""));  // one dashed "before" outline
  EXPECT_THAT(svg, HasSubstr("<polyline"));
}

TEST(SceneRenderTest, WritesPngAndSvgByExtension) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gf_render_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const core::Scene scene = testing::PaperScene(2);
  ASSERT_TRUE(WriteSceneImage(scene, {}, dir / "s2.png").ok());
  ASSERT_TRUE(WriteSceneImage(scene, {}, dir / "s2.svg").ok());
  std::ifstream png(dir / "s2.png", std::ios::binary);
  char header[8] = {};
  png.read(header, 8);
  EXPECT_EQ(std::string(header + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(dir / "s2.png"), 10000u);
  const core::Status bad = WriteSceneImage(scene, {}, dir / "s2.jpg");
  EXPECT_FALSE(bad.ok());
  EXPECT_THAT(bad.message(), HasSubstr("use .svg or .png"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gf::sim
