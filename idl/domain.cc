#include "domain.h"

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace gf::idl {
namespace {

// One DDS domain per process and domain id, shared by every participant on it.
struct DomainRegistry {
  struct Entry {
    dds_entity_t domain = 0;
    int users = 0;
    std::string config;
  };
  std::mutex mutex;
  std::map<uint32_t, Entry> domains;

  static DomainRegistry& Get() {
    static DomainRegistry registry;
    return registry;
  }

  core::Status Acquire(uint32_t id, const std::string& config) {
    const std::lock_guard<std::mutex> lock(mutex);
    Entry& e = domains[id];
    if (e.users > 0) {
      if (e.config != config) {
        return core::Status::Error("DDS domain " + std::to_string(id) +
                                   " is already in use with another configuration");
      }
      ++e.users;
      return core::Status::Ok();
    }
    const dds_entity_t domain = dds_create_domain(id, config.c_str());
    if (domain < 0) {
      domains.erase(id);
      return core::Status::Error(std::string("cannot create DDS domain ") + std::to_string(id) +
                                 ": " + dds_strretcode(domain));
    }
    e = {domain, 1, config};
    return core::Status::Ok();
  }

  void Release(uint32_t id) {
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = domains.find(id);
    if (it == domains.end()) return;
    if (--it->second.users == 0) {
      dds_delete(it->second.domain);
      domains.erase(it);
    }
  }
};

}  // namespace

std::string LoopbackConfigXml() {
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General>"
         "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "</Domain></CycloneDDS>";
}

core::Result<dds_entity_t> CreateParticipant(const DdsOptions& options) {
  const std::string config =
      options.config_file.empty() ? LoopbackConfigXml() : "file://" + options.config_file;
  if (core::Status s = DomainRegistry::Get().Acquire(options.domain_id, config); !s.ok()) return s;
  const dds_entity_t participant = dds_create_participant(options.domain_id, nullptr, nullptr);
  if (participant < 0) {
    DomainRegistry::Get().Release(options.domain_id);
    return core::Status::Error(std::string("cannot create a DDS participant: ") +
                               dds_strretcode(participant));
  }
  return participant;
}

void DeleteParticipant(dds_entity_t participant, uint32_t domain_id) {
  dds_delete(participant);
  DomainRegistry::Get().Release(domain_id);
}

int MatchedReaders(dds_entity_t writer) {
  dds_publication_matched_status_t status{};
  if (dds_get_publication_matched_status(writer, &status) < 0) return 0;
  return static_cast<int>(status.current_count);
}

bool WaitForMatchedReaders(dds_entity_t writer, int count, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (MatchedReaders(writer) < count) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace gf::idl
