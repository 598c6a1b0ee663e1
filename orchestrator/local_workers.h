// LocalWorkers: worker processes this orchestrator starts on its own machine
// (`guidefleet worker --robot-id rN ...`, the same binary), and stops when it is done. A robot
// whose RobotSpec says ros2 gets a ros2 worker and, if asked, a hardware twin
// (`guidefleet twin`) standing in for the robot and its motion capture.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

#include <core/status.h>
#include <idl/dds_bus.h>
#include <orchestrator/cpu_caps.h>
#include <orchestrator/robot_spec.h>
#include <orchestrator/scale_model.h>

namespace gf::orchestrator {

class LocalWorkers {
 public:
  // Starts robots r1..rN on `dds`, each as its spec in `specs` says (simulated if none).
  // `log_level` is passed on; a non-empty `keystore` (a DDS Security keystore folder,
  // security/keystore.h) is passed to each worker and twin as --security, so that robot rK speaks
  // as the participant rK of it (its ROS 2 link as link-NS, its twin as ros-NS); twin k is seeded
  // with `seed` + k. With a scale `model` (simulated robots only), each worker is held to the
  // model's share of the CPU and its clock slowed by the model's time scale (scale_model.h).
  static core::Result<LocalWorkers> Start(int count, const std::vector<RobotSpec>& specs,
                                          const idl::DdsOptions& dds, const std::string& log_level,
                                          const std::string& keystore = "", uint64_t seed = 1,
                                          const ScaleModel& model = {});
  LocalWorkers(LocalWorkers&&) = default;
  ~LocalWorkers();

  // SIGTERM to every worker, SIGKILL to those still running after `grace_s`.
  void Stop(double grace_s = 3.0);
  const std::vector<pid_t>& pids() const { return pids_; }
  const std::vector<std::string>& robot_ids() const { return ids_; }

 private:
  LocalWorkers() = default;
  core::Status Spawn(std::vector<std::string> args);
  std::string exe_;
  std::vector<pid_t> pids_;  // workers and twins
  std::vector<std::string> ids_;
  std::optional<CpuCaps> caps_;  // a scale model's; destroyed after Stop() has reaped the workers
};

}  // namespace gf::orchestrator
