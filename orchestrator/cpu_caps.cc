#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <orchestrator/cpu_caps.h>

namespace gf::orchestrator {
namespace {

namespace fs = std::filesystem;

constexpr int64_t kPeriodUs = 100'000;
const fs::path kV1 = "/sys/fs/cgroup/cpu";
const fs::path kV2 = "/sys/fs/cgroup";

// Writes `text` to a cgroup control file; the reason when the kernel refuses it.
core::Status Write(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  if (out) out << text << std::flush;
  if (!out)
    return core::Status::Error(
        fmt::format("cannot write '{}' to {}: {}", text, file.string(), std::strerror(errno)));
  return core::Status::Ok();
}

bool HasCpuController(const fs::path& v2_root) {
  std::ifstream in(v2_root / "cgroup.controllers");
  std::string word;
  while (in >> word)
    if (word == "cpu") return true;
  return false;
}

// Removes the folders "guidefleet-PID" of processes that are gone, and their (empty) groups.
void RemoveAbandoned(const fs::path& root) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("guidefleet-", 0) != 0 || !e.is_directory(ec)) continue;
    const pid_t pid = static_cast<pid_t>(std::atoll(name.c_str() + 11));
    if (pid <= 0 || kill(pid, 0) == 0 || errno != ESRCH) continue;
    for (const fs::directory_entry& g : fs::directory_iterator(e.path(), ec))
      if (g.is_directory(ec)) (void)rmdir(g.path().c_str());
    (void)rmdir(e.path().c_str());
  }
}

}  // namespace

core::Result<CpuCaps> CpuCaps::Create() {
  bool v2 = false;
  fs::path root;
  std::error_code ec;
  if (fs::exists(kV1 / "cpu.cfs_quota_us", ec)) {
    root = kV1;
  } else if (HasCpuController(kV2)) {
    root = kV2;
    v2 = true;
  } else {
    return core::Status::Error(
        "no cgroup cpu controller here (neither /sys/fs/cgroup/cpu nor cgroup v2 with cpu): a "
        "scale model cannot hold each worker to its share of the CPU");
  }
  RemoveAbandoned(root);
  const fs::path folder = root / ("guidefleet-" + std::to_string(getpid()));
  if (mkdir(folder.c_str(), 0755) != 0 && errno != EEXIST) {
    return core::Status::Error(fmt::format(
        "cannot make the cgroup {}: {} (holding workers to a share of the CPU needs root or a "
        "delegated cgroup)",
        folder.string(), std::strerror(errno)));
  }
  if (v2) {
    // The controller must be enabled for the children of the root and of our folder.
    for (const fs::path& parent : {root, folder}) {
      if (core::Status s = Write(parent / "cgroup.subtree_control", "+cpu"); !s.ok()) {
        (void)rmdir(folder.c_str());
        return s;
      }
    }
  }
  return CpuCaps(folder, v2);
}

CpuCaps::CpuCaps(CpuCaps&& other) noexcept
    : folder_(std::move(other.folder_)), v2_(other.v2_), groups_(std::move(other.groups_)) {
  other.folder_.clear();
  other.groups_.clear();
}

CpuCaps::~CpuCaps() {
  if (folder_.empty()) return;
  for (const fs::path& g : groups_) (void)rmdir(g.c_str());
  (void)rmdir(folder_.c_str());
}

core::Status CpuCaps::Cap(pid_t pid, const std::string& name, double cores) {
  if (!(cores > 0.0)) return core::Status::Error(fmt::format("a CPU share of {:g} cores", cores));
  const fs::path group = folder_ / name;
  if (mkdir(group.c_str(), 0755) != 0 && errno != EEXIST)
    return core::Status::Error(
        fmt::format("cannot make the cgroup {}: {}", group.string(), std::strerror(errno)));
  groups_.push_back(group);
  const int64_t quota = std::max<int64_t>(1000, std::llround(cores * kPeriodUs));
  if (v2_) {
    if (core::Status s = Write(group / "cpu.max", fmt::format("{} {}", quota, kPeriodUs)); !s.ok())
      return s;
  } else {
    if (core::Status s = Write(group / "cpu.cfs_period_us", std::to_string(kPeriodUs)); !s.ok())
      return s;
    if (core::Status s = Write(group / "cpu.cfs_quota_us", std::to_string(quota)); !s.ok())
      return s;
  }
  return Write(group / "cgroup.procs", std::to_string(pid));
}

}  // namespace gf::orchestrator
