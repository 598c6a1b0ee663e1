// The partition of every writer a reader has matched, internal to idl/: how the DDS bus knows
// whom a sample's writer speaks for (idl/wire_roles.h). A writer's partition is learnt when it
// matches the reader, since a writer may be gone by the time its last samples are read (a worker
// that sends its result and exits); a writer that unmatches is remembered for its last 1024
// predecessors' time, then forgotten.
#pragma once

#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

#include <dds/dds.h>

namespace gf::idl {

class WriterPartitions {
 public:
  // A listener for dds_create_reader that keeps this up to date; `this` must outlive the reader.
  dds_listener_t* MakeListener();

  // The one partition of writer `publication` (a sample's publication_handle) of `reader`: "" if
  // it has several or none (no robot's writer does), nullopt if the writer is unknown and gone.
  std::optional<std::string> Of(dds_entity_t reader, dds_instance_handle_t publication);

 private:
  static void OnMatched(dds_entity_t reader, dds_subscription_matched_status_t status, void* arg);
  static std::optional<std::string> Lookup(dds_entity_t reader, dds_instance_handle_t publication);

  struct Writer {
    std::string partition;
    bool matched = true;
  };
  static constexpr size_t kGoneKept = 1024;
  std::mutex mutex_;
  std::unordered_map<dds_instance_handle_t, Writer> writers_;
  std::deque<dds_instance_handle_t> gone_;  // unmatched writers, oldest first
};

}  // namespace gf::idl
