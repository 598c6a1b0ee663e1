#include "writer_partitions.h"

namespace gf::idl {

dds_listener_t* WriterPartitions::MakeListener() {
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_subscription_matched(listener, &WriterPartitions::OnMatched);
  return listener;
}

std::optional<std::string> WriterPartitions::Lookup(dds_entity_t reader,
                                                    dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* writer = dds_get_matched_publication_data(reader, publication);
  if (writer == nullptr) return std::nullopt;
  std::string partition;
  uint32_t n = 0;
  char** names = nullptr;
  if (writer->qos != nullptr && dds_qget_partition(writer->qos, &n, &names)) {
    if (n == 1 && names[0] != nullptr) partition = names[0];
    for (uint32_t i = 0; i < n; ++i) dds_free(names[i]);
    dds_free(names);
  }
  dds_builtintopic_free_endpoint(writer);
  return partition;
}

void WriterPartitions::OnMatched(dds_entity_t reader, dds_subscription_matched_status_t status,
                                 void* arg) {
  auto& self = *static_cast<WriterPartitions*>(arg);
  const dds_instance_handle_t handle = status.last_publication_handle;
  if (status.current_count_change > 0) {
    std::optional<std::string> partition = Lookup(reader, handle);
    if (!partition) return;
    const std::lock_guard<std::mutex> lock(self.mutex_);
    self.writers_[handle] = {std::move(*partition), true};
  } else if (status.current_count_change < 0) {
    const std::lock_guard<std::mutex> lock(self.mutex_);
    auto it = self.writers_.find(handle);
    if (it == self.writers_.end() || !it->second.matched) return;
    it->second.matched = false;
    self.gone_.push_back(handle);
    if (self.gone_.size() > kGoneKept) {
      auto oldest = self.writers_.find(self.gone_.front());
      if (oldest != self.writers_.end() && !oldest->second.matched) self.writers_.erase(oldest);
      self.gone_.pop_front();
    }
  }
}

std::optional<std::string> WriterPartitions::Of(dds_entity_t reader,
                                                dds_instance_handle_t publication) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto it = writers_.find(publication);
    if (it != writers_.end()) return it->second.partition;
  }
  // Matched before the listener could ask (or asked in vain): ask now, while it may still exist.
  std::optional<std::string> partition = Lookup(reader, publication);
  if (partition) {
    const std::lock_guard<std::mutex> lock(mutex_);
    writers_.emplace(publication, Writer{*partition, true});
  }
  return partition;
}

}  // namespace gf::idl
