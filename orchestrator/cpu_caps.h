// CpuCaps: holds local worker processes to a share of the machine's CPU time, each in a cgroup of
// its own under <cpu controller>/guidefleet-<this pid>/ (cgroup v1's cpu controller, or v2 with
// cpu enabled): `cfs_quota_us` / `cpu.max` = cores x a 100 ms period. Needs root, or a delegated
// cgroup; refused with the reason otherwise. For a scale model of a fleet (scale_model.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

#include <core/status.h>

namespace gf::orchestrator {

class CpuCaps {
 public:
  // Finds the cpu controller and makes this process's folder there; the folders of orchestrators
  // that are gone (killed before they could remove theirs) are removed on the way.
  static core::Result<CpuCaps> Create();
  CpuCaps(CpuCaps&& other) noexcept;
  CpuCaps& operator=(CpuCaps&&) = delete;
  CpuCaps(const CpuCaps&) = delete;
  // Removes the cgroups, which are empty once their processes have exited (a cgroup whose process
  // still runs stays, and is removed by the next orchestrator's Create).
  ~CpuCaps();

  // Holds `pid`, and every thread it starts, to `cores` of CPU time (> 0), in a cgroup `name`.
  core::Status Cap(pid_t pid, const std::string& name, double cores);
  const std::filesystem::path& folder() const { return folder_; }

 private:
  CpuCaps(std::filesystem::path folder, bool v2) : folder_(std::move(folder)), v2_(v2) {}
  std::filesystem::path folder_;  // empty once moved from
  bool v2_ = false;
  std::vector<std::filesystem::path> groups_;
};

}  // namespace gf::orchestrator
