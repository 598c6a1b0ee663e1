// TerminalServer: the operator terminal's HTTP and WebSocket server (Boost.Beast), run by the
// orchestrator. It serves the page and its assets (compiled in: no internet needed), the snapshot
// (GET /api/snapshot), the command protocol (POST /api/command, and over the WebSocket at /ws), and
// pushes a fresh snapshot to every page when the queue changes (at once) or the fleet moves (at
// most 10 times a second). The operator of a page is named by /ws?operator=NAME, or "web-N"; a page
// that only watches (/ws?watch=1, or any unnamed page while the synthetic operator answers) is
// told so in its hello and claims nothing.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <core/status.h>
#include <orchestrator/fleet_view.h>
#include <orchestrator/operator_client.h>

namespace gf::terminal {

struct TerminalOptions {
  std::string bind = "127.0.0.1";
  uint16_t port = 8080;  // 0: any free port
  // A program answers (the synthetic operator): pages watch unless they name an operator.
  bool pages_watch = false;
  // The reports (/reports: "html", /reports.json: "json"), built on each request; none if unset.
  std::function<core::Result<std::string>(const std::string& format)> reports;
};

class TerminalServer {
 public:
  // Binds and starts serving on threads of its own; `client` and `view` must outlive the server.
  static core::Result<std::unique_ptr<TerminalServer>> Start(const TerminalOptions& options,
                                                             orchestrator::OperatorClient& client,
                                                             orchestrator::FleetView& view);
  virtual ~TerminalServer() = default;
  virtual uint16_t port() const = 0;
  // "http://BIND:PORT/".
  virtual std::string url() const = 0;
};

}  // namespace gf::terminal
