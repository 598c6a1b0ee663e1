// TerminalServer: the operator terminal's HTTP and WebSocket server (Boost.Beast), run by the
// orchestrator. It serves the page and its assets (compiled in: no internet needed), the snapshot
// (GET /api/snapshot), its health (GET /api/health: pages, frames, the fleet's own figures), the
// command protocol (POST /api/command, and over the WebSocket at /ws), and pushes each page its
// own bounded snapshot (terminal/snapshot.h) when the queue changes (within 25 ms), the fleet
// moves (at most 10 times a second) or the page asks for another part of the fleet (a "view"
// message, terminal/page_view.h).
//
// Nothing is done for a request that terminal/access.h does not admit: it needs one of the
// server's access tokens (which names its operator; a page may also ask to watch, /ws?watch=1),
// a Host that names this server and, from a browser, this server's own Origin. Limits: a command
// or request body is at most kMaxCommandBytes and nests at most kMaxCommandDepth; a request's head
// must arrive within 15 s; at most `max_connections` connections are open (one more is answered
// 503 and closed); each page, and each operator over HTTP, sends at most CommandRate's rate.
// Beyond loopback the server speaks TLS only (certificate and key files) or does not start. Every
// refusal is counted by kind (stats()) and logged (the first 20 of a kind, then every 100th).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <core/clock.h>
#include <core/status.h>
#include <orchestrator/fleet_view.h>
#include <orchestrator/operator_client.h>
#include <terminal/access.h>

namespace gf::terminal {

struct TerminalOptions {
  std::string bind = "127.0.0.1";
  uint16_t port = 8080;  // 0: any free port
  // Who may come in: each access token and the operator it names (at least one).
  std::vector<std::pair<std::string, Grant>> tokens;
  std::vector<std::string> allow_hosts;    // names besides loopback and `bind` allowed in Host
  std::vector<std::string> allow_origins;  // origins besides the server's own
  // TLS (PEM files); required when `bind` is not a loopback address.
  std::string tls_cert_file;
  std::string tls_key_file;
  int max_connections = 64;
  // A request's head and body must arrive within this, and a connection idle between requests
  // closes after it; one that sent part of a request by then (a slow client holding a place) is
  // refused as "idle".
  double request_timeout_s = 15.0;
  // A page's connection that stops answering the terminal's pings closes after this (a page that
  // answers them, an operator's open tab, stays).
  double page_idle_timeout_s = 300.0;
  // The reports (/reports: "html", /reports.json: "json"), built on each request; none if unset.
  std::function<core::Result<std::string>(const std::string& format)> reports;
  // The fleet's figures for GET /api/health (the recorder's backlog, the wire's counts); the
  // terminal adds its own under "terminal". None if unset.
  std::function<nlohmann::json()> health;
  // The fleet's clock, which its requests' times are on (a scale model's runs slower); null: the
  // system clock. Must outlive the server.
  const core::Clock* clock = nullptr;
};

class TerminalServer {
 public:
  // Binds and starts serving on threads of its own; `client` and `view` must outlive the server.
  static core::Result<std::unique_ptr<TerminalServer>> Start(const TerminalOptions& options,
                                                             orchestrator::OperatorClient& client,
                                                             orchestrator::FleetView& view);
  virtual ~TerminalServer() = default;
  virtual uint16_t port() const = 0;
  // "http://BIND:PORT/" (https with TLS).
  virtual std::string url() const = 0;
  // What was refused so far, by kind: "host", "origin", "token", "content_type", "too_large",
  // "malformed", "rate", "connections", "idle". Thread-safe.
  virtual std::map<std::string, uint64_t> refusals() const = 0;
};

// The address that opens the terminal with `token`: url + "?token=" + token.
std::string AccessUrl(const TerminalServer& server, const std::string& token);

}  // namespace gf::terminal
