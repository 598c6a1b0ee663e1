#include <cstring>
#include <mutex>
#include <string_view>

#include <mujoco/mujoco.h>

#include <sim/mjcf.h>
#include <sim/world_model.h>

namespace gf::sim {
namespace {

constexpr const char* kModelFile = "guidefleet.xml";

// Compiles MJCF text through a private virtual file system (the VFS is large: heap-allocate).
core::Result<mjModel*> Compile(const std::string& mjcf) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(mjcf.size())) != 0) {
    return core::Status::Error("MuJoCo: cannot create the in-memory model file");
  }
  const int index = mj_findFileVFS(vfs.get(), kModelFile);
  std::memcpy(vfs->filedata[index], mjcf.data(), mjcf.size());
  char error[1024] = "";
  // MuJoCo 2.2's XML loader is not documented as thread-safe: compile one model at a time.
  static std::mutex compile_mutex;
  mjModel* model = nullptr;
  {
    const std::lock_guard<std::mutex> lock(compile_mutex);
    model = mj_loadXML(kModelFile, vfs.get(), error, sizeof error);
  }
  mj_deleteVFS(vfs.get());
  if (model == nullptr)
    return core::Status::Error(std::string("MuJoCo cannot compile the scene: ") + error);
  return model;
}

}  // namespace

core::Result<std::unique_ptr<WorldModel>> WorldModel::Create(const core::Scene& scene,
                                                             const PhysicsSettings& settings) {
  std::string mjcf = BuildMjcf(scene, settings);
  core::Result<mjModel*> compiled = Compile(mjcf);
  if (!compiled.ok()) return compiled.status();
  std::unique_ptr<WorldModel> model(new WorldModel(scene, settings, std::move(mjcf), *compiled));
  if (core::Status indexed = model->Index(); !indexed.ok()) return indexed;
  return model;
}

WorldModel::WorldModel(core::Scene scene, PhysicsSettings settings, std::string mjcf,
                       mjModel_* model)
    : scene_(std::move(scene)), settings_(settings), mjcf_(std::move(mjcf)), model_(model) {
  goal_ = core::GoalIndex(scene_);
}

WorldModel::~WorldModel() { mj_deleteModel(model_); }

int WorldModel::nq() const { return model_->nq; }
int WorldModel::nv() const { return model_->nv; }

core::Status WorldModel::Index() {
  const mjModel* m = model_;
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    const std::string body_name = "object_" + std::to_string(i);
    const int body = mj_name2id(m, mjOBJ_BODY, body_name.c_str());
    if (body < 0) return core::Status::Error("MuJoCo model has no body " + body_name);
    const int joint = m->body_jntadr[body];
    objects_.push_back({body, m->jnt_qposadr[joint], m->jnt_dofadr[joint]});
  }
  const int robot_body = mj_name2id(m, mjOBJ_BODY, "robot");
  geoms_.assign(static_cast<size_t>(m->ngeom), GeomInfo{GeomRole::kSurface});
  for (int g = 0; g < m->ngeom; ++g) {
    GeomInfo& info = geoms_[static_cast<size_t>(g)];
    const int body = m->geom_bodyid[g];
    if (body == robot_body) {
      info.role = GeomRole::kRobot;
      continue;
    }
    if (body != 0) {
      info.role = GeomRole::kObject;
      for (size_t i = 0; i < objects_.size(); ++i) {
        if (objects_[i].body == body) info.object = static_cast<int>(i);
      }
      continue;
    }
    const char* raw = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string_view name = raw ? raw : "";
    if (name == "surface") {
      info.role = GeomRole::kSurface;
    } else if (name.starts_with("wall_")) {
      info.role = GeomRole::kWall;
      info.wall_side = core::ParseSide(name.substr(5)).value_or(core::ShelfSide::kXMin);
    } else {
      return core::Status::Error("MuJoCo model has an unexpected geom '" + std::string(name) + "'");
    }
  }
  const int robot_x = mj_name2id(m, mjOBJ_JOINT, "robot_x");
  if (robot_x < 0) return core::Status::Error("MuJoCo model has no robot_x joint");
  robot_qpos_ = m->jnt_qposadr[robot_x];
  robot_qvel_ = m->jnt_dofadr[robot_x];
  return core::Status::Ok();
}

}  // namespace gf::sim
