// The DDS options every command on the fleet's domain takes: --domain, --dds-config and, for the
// fleet's own participants, --security (a keystore that `guidefleet security init` made).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <security/keystore.h>

#include <CLI/CLI.hpp>
#include <core/status.h>
#include <idl/dds_bus.h>

namespace gf::cli {

struct DdsArgs {
  uint32_t domain = 0;
  std::string config;
  std::string keystore;  // --security DIR; empty: unsecured

  // `secured`: the command's participant is one of the fleet's (the orchestrator, a worker, a
  // twin, the stop button), so it takes --security.
  void Register(CLI::App& app, const std::string& domain_help = "DDS domain id",
                bool secured = false) {
    app.add_option("--domain", domain, domain_help)
        ->check(CLI::Range(0, 200))
        ->capture_default_str();
    app.add_option(
           "--dds-config", config,
           "Cyclone DDS configuration file for a fleet across machines (default: loopback only)")
        ->check(CLI::ExistingFile);
    if (secured) {
      app.add_option("--security", keystore,
                     "DDS Security keystore (made by `guidefleet security init`): authenticate, "
                     "authorise and encrypt this participant (default: off)")
          ->check(CLI::ExistingDirectory);
    }
  }

  // Whether the keystore (if any) holds participant `participant`, with the command that adds it
  // (`security init DIR` and `init_option`: "--robots ID" by default).
  core::Status CheckKeystore(const std::string& participant,
                             const std::string& init_option = "") const {
    if (!keystore.empty() && !security::ParticipantNameOk(participant))
      return core::Status::Error("'" + participant + "' cannot name a participant of a keystore");
    if (keystore.empty() ||
        std::filesystem::exists(security::FilesOf(keystore, participant).identity_certificate))
      return core::Status::Ok();
    return core::Status::Error(
        "the DDS Security keystore " + keystore + " has no participant '" + participant +
        "': add it with `guidefleet security init " + keystore + " " +
        (init_option.empty() ? "--robots " + participant : init_option) + "`");
  }

  // The options of participant `participant` ("orchestrator", or a robot id) of the keystore.
  idl::DdsOptions Options(const std::string& participant = "") const {
    idl::DdsOptions options{domain, config, {}};
    if (!keystore.empty()) {
      options.security =
          security::FilesOf(std::filesystem::absolute(keystore).string(), participant);
    }
    return options;
  }
};

}  // namespace gf::cli
