#include "domain.h"

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include <unistd.h>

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

// Cyclone DDS's built-in security plugins, found by CMake (GUIDEFLEET_DDS_SECURITY_PLUGINS: the
// folder of libdds_security_{auth,ac,crypto}.so; Debian puts them outside the loader's path).
core::Result<dds_qos_t*> SecuredParticipantQos(const DdsSecurity& files) {
  const std::string plugins = GUIDEFLEET_DDS_SECURITY_PLUGINS;
  if (plugins.empty()) {
    return core::Status::Error(
        "this build of guidefleet found no Cyclone DDS security plugins "
        "(libdds_security_auth.so); install libddsc0debian and build again");
  }
  const std::pair<const char*, const std::string*> required[] = {
      {"identity authority", &files.identity_ca},
      {"identity certificate", &files.identity_certificate},
      {"private key", &files.private_key},
      {"permissions authority", &files.permissions_ca},
      {"governance", &files.governance},
      {"permissions", &files.permissions}};
  for (const auto& [what, path] : required) {
    if (path->empty() || access(path->c_str(), R_OK) != 0) {
      return core::Status::Error(std::string("DDS Security: cannot read the ") + what + " (" +
                                 (path->empty() ? std::string("not given") : *path) + ")");
    }
  }
  dds_qos_t* qos = dds_create_qos();
  auto plugin = [&](const char* kind, const char* library, const char* name) {
    const std::string key = std::string("dds.sec.") + kind + ".library.";
    dds_qset_prop(qos, (key + "path").c_str(), (plugins + "/" + library).c_str());
    dds_qset_prop(qos, (key + "init").c_str(), (std::string("init_") + name).c_str());
    dds_qset_prop(qos, (key + "finalize").c_str(), (std::string("finalize_") + name).c_str());
  };
  plugin("auth", "libdds_security_auth.so", "authentication");
  plugin("access", "libdds_security_ac.so", "access_control");
  plugin("crypto", "libdds_security_crypto.so", "crypto");
  auto file = [&](const char* key, const std::string& path) {
    dds_qset_prop(qos, key, ("file:" + path).c_str());
  };
  file("dds.sec.auth.identity_ca", files.identity_ca);
  file("dds.sec.auth.identity_certificate", files.identity_certificate);
  file("dds.sec.auth.private_key", files.private_key);
  file("dds.sec.access.permissions_ca", files.permissions_ca);
  file("dds.sec.access.governance", files.governance);
  file("dds.sec.access.permissions", files.permissions);
  return qos;
}

}  // namespace

std::string LoopbackConfigXml() {
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General>"
         "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<SPDPInterval>5 s</SPDPInterval>"
         "<MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "</Domain></CycloneDDS>";
}

core::Result<dds_entity_t> CreateParticipant(const DdsOptions& options) {
  dds_qos_t* qos = nullptr;
  if (options.security.enabled()) {
    auto secured = SecuredParticipantQos(options.security);
    if (!secured.ok()) return secured.status();
    qos = *secured;
  }
  const std::string config =
      options.config_file.empty() ? LoopbackConfigXml() : "file://" + options.config_file;
  if (core::Status s = DomainRegistry::Get().Acquire(options.domain_id, config); !s.ok()) {
    dds_delete_qos(qos);
    return s;
  }
  const dds_entity_t participant = dds_create_participant(options.domain_id, qos, nullptr);
  dds_delete_qos(qos);
  if (participant < 0) {
    DomainRegistry::Get().Release(options.domain_id);
    if (options.security.enabled()) {
      return core::Status::Error(
          std::string("cannot create a secured DDS participant (") + dds_strretcode(participant) +
          "): the security plugins refused its files - an identity certificate not issued by "
          "the identity authority, permissions or governance not signed by the permissions "
          "authority, or permissions for another subject or out of their validity (Cyclone DDS "
          "says which in its log)");
    }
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
