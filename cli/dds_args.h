// The DDS options every command on the fleet's domain takes: --domain and --dds-config.
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>
#include <idl/dds_bus.h>

namespace gf::cli {

struct DdsArgs {
  uint32_t domain = 0;
  std::string config;
  void Register(CLI::App& app, const std::string& domain_help = "DDS domain id") {
    app.add_option("--domain", domain, domain_help)
        ->check(CLI::Range(0, 200))
        ->capture_default_str();
    app.add_option(
           "--dds-config", config,
           "Cyclone DDS configuration file for a fleet across machines (default: loopback only)")
        ->check(CLI::ExistingFile);
  }
  idl::DdsOptions Options() const { return {domain, config}; }
};

}  // namespace gf::cli
