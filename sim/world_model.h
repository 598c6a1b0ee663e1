// WorldModel: the immutable MuJoCo model of one scene, shared read-only by every World (one per
// thread) made from it. It owns the mjModel and knows where the robot's and each object's joints
// live and what every geom is (robot part, wall, surface, object). The model must outlive its
// Worlds. Thread-safe: nothing in it changes after Create.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <core/scene.h>
#include <core/status.h>
#include <sim/physics_settings.h>

struct mjModel_;

namespace gf::sim {

enum class GeomRole { kRobot, kWall, kSurface, kObject };

struct GeomInfo {
  GeomRole role;
  int object = -1;                                     // object index for kObject
  core::ShelfSide wall_side = core::ShelfSide::kXMin;  // for kWall
};

class WorldModel {
 public:
  // Builds the MJCF (mjcf.h) and compiles it; a MuJoCo compile error is returned as a Status.
  static core::Result<std::unique_ptr<WorldModel>> Create(const core::Scene& scene,
                                                          const PhysicsSettings& settings);
  ~WorldModel();
  WorldModel(const WorldModel&) = delete;
  WorldModel& operator=(const WorldModel&) = delete;

  const core::Scene& scene() const { return scene_; }
  const PhysicsSettings& settings() const { return settings_; }
  const std::string& mjcf() const { return mjcf_; }
  const mjModel_* mj() const { return model_; }
  size_t object_count() const { return scene_.objects.size(); }
  std::optional<size_t> goal_index() const { return goal_; }

  // Sizes of the exact-replay state (WorldState).
  int nq() const;
  int nv() const;

  const GeomInfo& geom(int geom_id) const { return geoms_[static_cast<size_t>(geom_id)]; }

  // Joint addresses: the robot's x, y, yaw are consecutive; an object's first qpos/qvel address.
  int robot_qpos() const { return robot_qpos_; }
  int robot_qvel() const { return robot_qvel_; }
  int object_qpos(size_t i) const { return objects_[i].qpos; }
  int object_qvel(size_t i) const { return objects_[i].qvel; }
  int object_body(size_t i) const { return objects_[i].body; }

 private:
  struct ObjectIndex {
    int body, qpos, qvel;
  };

  WorldModel(core::Scene scene, PhysicsSettings settings, std::string mjcf, mjModel_* model);
  core::Status Index();

  core::Scene scene_;
  PhysicsSettings settings_;
  std::string mjcf_;
  mjModel_* model_;
  std::optional<size_t> goal_;
  std::vector<GeomInfo> geoms_;
  std::vector<ObjectIndex> objects_;
  int robot_qpos_ = 0;
  int robot_qvel_ = 0;
};

}  // namespace gf::sim
