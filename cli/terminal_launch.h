// The operator terminal as `run` and `serve` start it: its options on the command line, an access
// token per operator (printed as the address to open, and left in the token file for the text
// client), and the token file removed again when the command ends.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <core/status.h>
#include <terminal/server.h>

namespace gf::cli {

struct TerminalArgs {
  std::string bind = "127.0.0.1";
  uint16_t port = 8080;
  std::vector<std::string> operator_names;  // empty: "operator" (a person answers) or a watcher
  std::string token_file;                   // empty: terminal::DefaultTokenFile(port)
  std::vector<std::string> allow_hosts;
  std::vector<std::string> allow_origins;
  std::string tls_cert;
  std::string tls_key;
  void Register(CLI::App& app);
};

// A running terminal and the token file it left; the file goes when this does.
struct LaunchedTerminal {
  std::unique_ptr<terminal::TerminalServer> server;
  std::string token_file;
  ~LaunchedTerminal();
};

// Starts the terminal: a person answers (`people_answer`) or the synthetic operator does (then,
// unless names are given, the one token only watches). Prints each operator's address.
core::Result<std::unique_ptr<LaunchedTerminal>> LaunchTerminal(const TerminalArgs& args,
                                                               bool people_answer,
                                                               terminal::TerminalOptions options,
                                                               orchestrator::OperatorClient& client,
                                                               orchestrator::FleetView& view);

}  // namespace gf::cli
