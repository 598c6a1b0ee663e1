#include "worker_scenes.h"

#include <gtest/gtest.h>

#include <sim/scene_generator.h>
#include <sim/scene_json.h>

namespace gf::worker::testing {

core::Scene Cylinders(const std::vector<core::Vec2>& positions) {
  core::Scene scene;
  scene.name = "test";
  scene.shelf = sim::PaperShelf();
  scene.robot = sim::PaperRobotStart();
  for (size_t i = 0; i < positions.size(); ++i) {
    core::SceneObject o;
    o.name = i == 0 ? "goal" : "o" + std::to_string(i);
    o.radius = 0.03;
    o.height = 0.1;
    o.mass = 10.0;
    o.pose = {positions[i].x(), positions[i].y(), 0.0};
    o.goal = i == 0;
    scene.objects.push_back(o);
  }
  return scene;
}

core::Scene EasyScene() {
  // Both near objects stand 11 cm off the straight line from the start to the goal: clear of the
  // prototype's 14 cm hand, so a direct reach works.
  return Cylinders({{1.70, 0.0}, {1.55, 0.06}, {1.60, -0.16}, {1.50, 0.15}});
}

core::Scene PaperScene(int n) {
  auto scene = sim::LoadScene(std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/paper/paper-s" +
                              std::to_string(n) + ".json");
  EXPECT_TRUE(scene.ok()) << scene.message();
  return scene.ok() ? *scene : core::Scene{};
}

}  // namespace gf::worker::testing
