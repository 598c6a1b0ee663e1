#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cli/allocator_restart.h>
#include <core/heap_usage.h>

namespace gf::cli {

namespace {

// Set only in a process this module restarted: LD_PRELOAD as it was before ("" when unset).
constexpr const char* kPreloadBefore = "GUIDEFLEET_PRELOAD_BEFORE_RESTART";

// Whether this process is the restarted one (RestorePreloadAfterRestart saw the marker): it never
// restarts again, even if the preload did not take (the loader ignores a library it cannot load).
bool restarted = false;

// LD_PRELOAD set to `value`, or unset when it is empty.
void SetPreload(const std::string& value) {
  if (value.empty()) {
    unsetenv("LD_PRELOAD");
  } else {
    setenv("LD_PRELOAD", value.c_str(), 1);
  }
}

}  // namespace

std::string JemallocLibrary() {
#ifdef GF_JEMALLOC_LIBRARY
  if (access(GF_JEMALLOC_LIBRARY, R_OK) == 0) return GF_JEMALLOC_LIBRARY;
#endif
  return "";
}

void RestorePreloadAfterRestart() {
  const char* before = std::getenv(kPreloadBefore);
  if (before == nullptr) return;
  restarted = true;
  SetPreload(before);
  unsetenv(kPreloadBefore);
}

core::Status RestartOnJemallocIfChosen(AllocatorChoice choice, char** argv) {
  if (choice == AllocatorChoice::kGlibc || core::HeapIsJemalloc()) return core::Status::Ok();
  const bool required = choice == AllocatorChoice::kJemalloc;
  auto decline = [&](const std::string& why) {
    if (required) return core::Status::Error("--allocator jemalloc: " + why);
    spdlog::debug("staying on glibc's allocator: {}", why);
    return core::Status::Ok();
  };
  if (restarted) return decline("restarted with jemalloc preloaded, but it did not load");
  const std::string library = JemallocLibrary();
  if (library.empty()) {
    return decline("jemalloc is not installed (scripts/setup.sh installs libjemalloc-dev)");
  }
  const char* preload = std::getenv("LD_PRELOAD");
  const std::string before = preload != nullptr ? preload : "";
  if (!before.empty() && !required) return decline("LD_PRELOAD is already set (" + before + ")");
  const std::string with_jemalloc = before.empty() ? library : library + ":" + before;
  setenv(kPreloadBefore, before.c_str(), 1);
  SetPreload(with_jemalloc);
  std::fflush(nullptr);
  execv("/proc/self/exe", argv);
  // Only a failed exec gets here: put the environment back and go on as started.
  const std::string error = std::strerror(errno);
  unsetenv(kPreloadBefore);
  SetPreload(before);
  if (required) return core::Status::Error("--allocator jemalloc: could not restart: " + error);
  spdlog::warn("could not restart on jemalloc ({}); staying on glibc's allocator", error);
  return core::Status::Ok();
}

}  // namespace gf::cli
