// The status the ledger's store holds for one job of an experiment ("pending", "running", "done",
// "interrupted"), "(none)" for a job it does not know, or why it could not be read: for tests of
// what the ledger and the dispatcher record.
#pragma once

#include <cstdint>
#include <string>

#include <orchestrator/ledger.h>

namespace gf::testing {

inline std::string JobStatus(orchestrator::Ledger& ledger, int64_t experiment_id,
                             const std::string& job_id) {
  auto states = ledger.store().JobStates(experiment_id);
  if (!states.ok()) return states.message();
  for (const auto& s : *states) {
    if (s.id == job_id) return s.status;
  }
  return "(none)";
}

}  // namespace gf::testing
