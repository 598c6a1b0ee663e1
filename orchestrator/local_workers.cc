#include <chrono>
#include <climits>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <orchestrator/local_workers.h>

extern char** environ;

namespace gf::orchestrator {

core::Status LocalWorkers::Spawn(std::vector<std::string> args) {
  std::vector<char*> argv = {exe_.data()};
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The worker gets stdin, stdout and stderr and nothing else of ours: not the terminal's
  // listening socket, not the orchestrator's DDS sockets, not the database (descriptors that
  // lack close-on-exec would otherwise be inherited, and a worker would hold our ports).
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclosefrom_np(&actions, 3);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, exe_.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    return core::Status::Error("cannot start " + exe_ + " (" +
                               fmt::format("{}", fmt::join(args, " ")) + ")");
  pids_.push_back(pid);
  return core::Status::Ok();
}

core::Result<LocalWorkers> LocalWorkers::Start(int count, const std::vector<RobotSpec>& specs,
                                               const idl::DdsOptions& dds,
                                               const std::string& log_level,
                                               const std::string& keystore, uint64_t seed,
                                               const ScaleModel& model) {
  if (model.on()) {
    for (const RobotSpec& s : specs) {
      if (s.backend == "ros2")
        return core::Status::Error("a scale model (robot_cores) is for simulated robots; " + s.id +
                                   " is a ros2 robot");
    }
  }
  char exe[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return core::Status::Error("cannot find this program's path to start workers");
  LocalWorkers workers;
  workers.exe_ = exe;
  if (model.on()) {
    auto caps = CpuCaps::Create();
    if (!caps.ok()) return caps.status();
    workers.caps_.emplace(std::move(caps).value());
  }
  std::vector<std::string> common = {"--domain", std::to_string(dds.domain_id), "--parent-pid",
                                     std::to_string(getpid())};
  if (!dds.config_file.empty()) {
    common.push_back("--dds-config");
    common.push_back(dds.config_file);
  }
  auto with = [&](const std::vector<std::string>& command) {
    std::vector<std::string> args = {"--log-level", log_level};
    for (const std::string& a : command) args.push_back(a);
    for (const std::string& a : common) args.push_back(a);
    return args;
  };
  for (int i = 1; i <= count; ++i) {
    const std::string id = LocalRobotId(i);
    RobotSpec spec;
    spec.id = id;
    for (const RobotSpec& s : specs) {
      if (s.id == id) spec = s;
    }
    std::vector<std::string> worker = {"worker", "--robot-id", id};
    if (!keystore.empty()) worker.insert(worker.end(), {"--security", keystore});
    if (model.time_scale > 1.0)
      worker.insert(worker.end(), {"--time-scale", fmt::format("{}", model.time_scale)});
    if (spec.backend == "ros2") {
      worker.insert(worker.end(), {"--backend", "ros2", "--namespace", spec.ns});
      if (spec.twin) {
        // The twin starts on any scene: each job asks it (on /NS/setup) for its own.
        const auto range = [](double a, double b) { return fmt::format("{}:{}", a, b); };
        std::vector<std::string> twin = {
            "twin",
            "--namespace",
            spec.ns,
            "--scene",
            "builtin:paper-s1",
            "--friction-scale",
            range(spec.friction_min, spec.friction_max),
            "--mass-scale",
            range(spec.mass_min, spec.mass_max),
            "--pose-noise",
            fmt::format("{}", spec.pose_noise_m),
            "--seed",
            std::to_string(seed + i),
            "--max-speed",
            fmt::format("{}", spec.max_speed > 0.0 ? spec.max_speed : 0.1)};
        // Secured, the twin is the robot's participant ("ros-NS") of the same keystore.
        if (!keystore.empty()) twin.insert(twin.end(), {"--security", keystore});
        core::Status s = workers.Spawn(with(twin));
        if (!s.ok()) {
          workers.Stop(0.0);
          return s;
        }
      }
    }
    if (core::Status s = workers.Spawn(with(worker)); !s.ok()) {
      workers.Stop(0.0);
      return s;
    }
    // Capped a few milliseconds after it starts: long before its first job.
    if (workers.caps_) {
      if (core::Status s = workers.caps_->Cap(workers.pids_.back(), id, model.share_cores);
          !s.ok()) {
        workers.Stop(0.0);
        return s;
      }
    }
    workers.ids_.push_back(id);
  }
  return workers;
}

LocalWorkers::~LocalWorkers() { Stop(); }

void LocalWorkers::Stop(double grace_s) {
  for (pid_t pid : pids_) kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  for (pid_t pid : pids_) {
    while (waitpid(pid, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() >= deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  pids_.clear();
  ids_.clear();
}

}  // namespace gf::orchestrator
