// Routes MuJoCo's process-global error and warning hooks to spdlog. Call once, from main, before
// any World exists (the hooks are process-wide and must not be changed while threads simulate).
// A MuJoCo error is fatal: it is logged and the process aborts.
#pragma once

namespace gf::sim {

void InstallMujocoLogging();

}  // namespace gf::sim
