// Child processes for the process-level tests: start a program with its output appended to files,
// wait for it with a bound, read what it wrote.
#pragma once

#include <chrono>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace gf::testing {

// Starts `program` with `args`, stdout and stderr appended to `out` and `err`; 0 on failure.
inline pid_t Spawn(const std::string& program, std::vector<std::string> args,
                   const std::string& out, const std::string& err) {
  std::vector<char*> argv;
  std::string exe = program;
  argv.push_back(exe.data());
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), &files, nullptr, argv.data(), environ) != 0) pid = 0;
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

// The exit status, or -1 if it did not exit within `timeout_s` or was killed by a signal.
inline int WaitExit(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return -1;
}

// Polls `condition` every 100 ms until it holds (true), `timeout_s` passes or process `pid` ends
// (false; an ended `pid` is reaped and set to 0).
inline bool WaitWhileRunning(pid_t& pid, const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    if (waitpid(pid, nullptr, WNOHANG) == pid) {
      pid = 0;
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// SIGTERM, then SIGKILL after `grace_s`.
inline void Terminate(pid_t pid, double grace_s = 5.0) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  if (WaitExit(pid, grace_s) == -1) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace gf::testing
