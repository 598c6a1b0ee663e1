#include <cstdlib>

#include <mujoco/mujoco.h>
#include <spdlog/spdlog.h>

#include <sim/mujoco_log.h>

namespace gf::sim {
namespace {

void OnError(const char* message) {
  spdlog::critical("MuJoCo: {}", message);
  std::abort();
}

void OnWarning(const char* message) { spdlog::warn("MuJoCo: {}", message); }

}  // namespace

void InstallMujocoLogging() {
  mju_user_error = OnError;
  mju_user_warning = OnWarning;
}

}  // namespace gf::sim
