#include "test_scenes.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <sim/scene_generator.h>
#include <sim/scene_json.h>

namespace gf::sim::testing {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string PaperScenePath(int number) {
  return std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/paper/paper-s" + std::to_string(number) +
         ".json";
}

core::Scene PaperScene(int number) {
  auto scene = LoadScene(PaperScenePath(number));
  EXPECT_TRUE(scene.ok()) << scene.message();
  return scene.ok() ? *scene : core::Scene{};
}

core::Scene ShelfWith(const std::vector<core::Pose2>& cylinders) {
  core::Scene scene;
  scene.name = "constructed";
  scene.shelf = PaperShelf();
  scene.robot = PaperRobotStart();
  for (size_t i = 0; i < cylinders.size(); ++i) {
    core::SceneObject o;
    o.name = "c" + std::to_string(i);
    o.radius = 0.03;
    o.height = 0.1;
    o.mass = 10.0;
    o.pose = cylinders[i];
    o.goal = i == 0;
    scene.objects.push_back(o);
  }
  return scene;
}

}  // namespace gf::sim::testing
