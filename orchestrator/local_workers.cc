#include <chrono>
#include <climits>
#include <thread>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <orchestrator/local_workers.h>

extern char** environ;

namespace gf::orchestrator {

core::Result<LocalWorkers> LocalWorkers::Start(int count, const idl::DdsOptions& dds,
                                               const std::string& log_level) {
  char exe[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return core::Status::Error("cannot find this program's path to start workers");
  LocalWorkers workers;
  for (int i = 1; i <= count; ++i) {
    std::vector<std::string> args = {exe,
                                     "--log-level",
                                     log_level,
                                     "worker",
                                     "--robot-id",
                                     "r" + std::to_string(i),
                                     "--domain",
                                     std::to_string(dds.domain_id),
                                     "--parent-pid",
                                     std::to_string(getpid())};
    if (!dds.config_file.empty()) {
      args.push_back("--dds-config");
      args.push_back(dds.config_file);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, exe, nullptr, nullptr, argv.data(), environ) != 0) {
      workers.Stop(0.0);
      return core::Status::Error("cannot start worker r" + std::to_string(i));
    }
    workers.pids_.push_back(pid);
  }
  return workers;
}

LocalWorkers::~LocalWorkers() { Stop(); }

std::vector<std::string> LocalWorkers::robot_ids() const {
  std::vector<std::string> ids;
  for (size_t i = 1; i <= pids_.size(); ++i) ids.push_back("r" + std::to_string(i));
  return ids;
}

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
}

}  // namespace gf::orchestrator
