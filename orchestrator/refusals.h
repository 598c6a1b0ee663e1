// Refusals: what the orchestrator refused from the wire, counted by kind ("unknown_robot",
// "not_its_job", "not_its_request", ...) and logged as core::RefusalCounts says (the first 20
// of a kind, then every 100th).
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <spdlog/spdlog.h>

#include <core/refusal_counts.h>

namespace gf::orchestrator {

class Refusals {
 public:
  void Count(const std::string& kind, const std::string& detail) {
    const uint64_t n = counts_.Count(kind);
    if (core::RefusalCounts::WorthLogging(n)) spdlog::warn("refused ({}, {}): {}", kind, n, detail);
  }
  std::map<std::string, uint64_t> counts() const { return counts_.counts(); }

 private:
  core::RefusalCounts counts_;
};

}  // namespace gf::orchestrator
