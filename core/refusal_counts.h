// RefusalCounts: what a process refused from outside - the orchestrator from the wire, the
// terminal from its clients - counted by kind ("unknown_robot", "token", ...), and the rule for
// logging refusals without flooding the log: the first 20 of a kind, then every 100th. A sender
// that floods a process with what it refuses leaves a bounded trace. Thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace gf::core {

class RefusalCounts {
 public:
  // Counts one refusal of `kind` and returns how many of that kind there have been.
  uint64_t Count(const std::string& kind) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return ++counts_[kind];
  }
  std::map<std::string, uint64_t> counts() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return counts_;
  }
  // Whether the `n`th refusal of a kind should be logged.
  static bool WorthLogging(uint64_t n) { return n <= 20 || n % 100 == 0; }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, uint64_t> counts_;
};

}  // namespace gf::core
