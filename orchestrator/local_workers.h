// LocalWorkers: worker processes this orchestrator starts on its own machine
// (`guidefleet worker --robot-id rN ...`, the same binary), and stops when it is done.
#pragma once

#include <string>
#include <vector>

#include <sys/types.h>

#include <core/status.h>
#include <idl/transport.h>

namespace gf::orchestrator {

class LocalWorkers {
 public:
  // Starts robots r1..rN on `dds`. `log_level` is passed on.
  static core::Result<LocalWorkers> Start(int count, const idl::DdsOptions& dds,
                                          const std::string& log_level);
  LocalWorkers(LocalWorkers&&) = default;
  ~LocalWorkers();

  // SIGTERM to every worker, SIGKILL to those still running after `grace_s`.
  void Stop(double grace_s = 3.0);
  const std::vector<pid_t>& pids() const { return pids_; }
  std::vector<std::string> robot_ids() const;

 private:
  LocalWorkers() = default;
  std::vector<pid_t> pids_;
};

}  // namespace gf::orchestrator
