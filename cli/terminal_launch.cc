#include <map>
#include <set>

#include <fmt/format.h>
#include <unistd.h>

#include <cli/terminal_launch.h>
#include <core/plain_text.h>
#include <terminal/access_token.h>
#include <terminal/token_file.h>

namespace gf::cli {

void TerminalArgs::Register(CLI::App& app) {
  app.add_option("--bind", bind,
                 "Address the operator terminal listens on (beyond loopback: TLS only)")
      ->capture_default_str();
  app.add_option("--port", port, "Port of the operator terminal (0: any free port)")
      ->capture_default_str();
  app.add_option("--operator-names", operator_names,
                 "The people who answer, one access token each (default: one, 'operator'; with "
                 "the synthetic operator, a token that only watches)")
      ->delimiter(',');
  app.add_option("--token-file", token_file,
                 "Where to leave the address and tokens for `guidefleet queue`/`answer` (mode "
                 "0600; default $XDG_RUNTIME_DIR/guidefleet/terminal-PORT.json)");
  app.add_option("--allow-host", allow_hosts,
                 "A further name the terminal may be reached by (Host), e.g. the lab machine's")
      ->delimiter(',');
  app.add_option("--allow-origin", allow_origins,
                 "A further web origin allowed to use the terminal, e.g. https://lab-pc:8443")
      ->delimiter(',');
  app.add_option("--tls-cert", tls_cert, "TLS certificate chain (PEM): the terminal speaks https")
      ->check(CLI::ExistingFile);
  app.add_option("--tls-key", tls_key, "The certificate's private key (PEM)")
      ->check(CLI::ExistingFile);
}

LaunchedTerminal::~LaunchedTerminal() {
  if (server) {
    const std::map<std::string, uint64_t> refused = server->refusals();
    if (!refused.empty()) {
      uint64_t total = 0;
      std::string parts;
      for (const auto& [kind, n] : refused) {
        total += n;
        parts += (parts.empty() ? "" : ", ") + fmt::format("{} {}", kind, n);
      }
      fmt::print(stderr, "operator terminal refused {} requests ({})\n", total, parts);
    }
  }
  server.reset();
  if (!token_file.empty()) unlink(token_file.c_str());
}

namespace {

core::Status CheckNames(const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (const std::string& n : names) {
    if (!core::IsPlainName(n, 40, /*slash=*/false)) {
      return core::Status::Error("--operator-names: '" + n +
                                 "' is not a plain name (letters, digits, -_. and at most 40)");
    }
    if (n.starts_with("synthetic")) {
      return core::Status::Error("--operator-names: '" + n +
                                 "' is reserved for the synthetic operators");
    }
    if (!seen.insert(n).second) return core::Status::Error("--operator-names: '" + n + "' twice");
  }
  return core::Status::Ok();
}

}  // namespace

core::Result<std::unique_ptr<LaunchedTerminal>> LaunchTerminal(const TerminalArgs& args,
                                                               bool people_answer,
                                                               terminal::TerminalOptions options,
                                                               orchestrator::OperatorClient& client,
                                                               orchestrator::FleetView& view) {
  if (core::Status s = CheckNames(args.operator_names); !s.ok()) return s;
  std::vector<terminal::Grant> grants;
  for (const std::string& n : args.operator_names) grants.push_back({n, true});
  if (grants.empty()) {
    grants.push_back(people_answer ? terminal::Grant{"operator", true}
                                   : terminal::Grant{"watcher", false});
  }
  for (const terminal::Grant& g : grants) {
    auto token = terminal::NewAccessToken();
    if (!token.ok()) return token.status();
    options.tokens.emplace_back(std::move(token).value(), g);
  }
  options.bind = args.bind;
  options.port = args.port;
  options.allow_hosts = args.allow_hosts;
  options.allow_origins = args.allow_origins;
  options.tls_cert_file = args.tls_cert;
  options.tls_key_file = args.tls_key;
  auto server = terminal::TerminalServer::Start(options, client, view);
  if (!server.ok()) return server.status();
  auto launched = std::make_unique<LaunchedTerminal>();
  launched->server = std::move(server).value();
  const std::string file = args.token_file.empty()
                               ? terminal::DefaultTokenFile(launched->server->port())
                               : args.token_file;
  if (core::Status s = terminal::WriteTokenFile(file, launched->server->url(), options.tokens);
      !s.ok()) {
    fmt::print(stderr, "warning: {}; the text client needs --token\n", s.message());
  } else {
    launched->token_file = file;
  }
  for (const auto& [token, grant] : options.tokens) {
    fmt::print(stderr, "operator terminal for {}{}: {}\n", grant.operator_id,
               grant.answers ? "" : " (watches)", terminal::AccessUrl(*launched->server, token));
  }
  if (!launched->token_file.empty()) {
    fmt::print(stderr, "access tokens for `guidefleet queue`/`answer`: {}\n", launched->token_file);
  }
  return launched;
}

}  // namespace gf::cli
