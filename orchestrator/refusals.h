// Refusals: what the orchestrator refused from the wire, counted by kind ("unknown_robot",
// "not_its_job", "not_its_request", ...) and logged without flooding the log: the first 20 of a
// kind, then every 100th. A forged participant sending samples as fast as it can leaves a bounded
// trace. Not thread-safe: the Fleet calls it under its lock.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <spdlog/spdlog.h>

namespace gf::orchestrator {

class Refusals {
 public:
  void Count(const std::string& kind, const std::string& detail) {
    const uint64_t n = ++counts_[kind];
    if (n <= 20 || n % 100 == 0) spdlog::warn("refused ({}, {}): {}", kind, n, detail);
  }
  const std::map<std::string, uint64_t>& counts() const { return counts_; }

 private:
  std::map<std::string, uint64_t> counts_;
};

}  // namespace gf::orchestrator
