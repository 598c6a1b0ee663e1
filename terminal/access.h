// Who may use the operator terminal, and from where: the one check every HTTP request and every
// WebSocket upgrade passes before the server does anything for it (terminal/server.h).
//
// - A token, always. It arrives as `?token=T` (the address printed at start; a page that opens it
//   is given the cookie and sent to the same address without it), as the cookie CookieName(port)
//   (HttpOnly, SameSite=Strict: a page on another site never sends it), or as
//   `Authorization: Bearer T` (the text client). The token grants an identity: the operator whose
//   name the record keeps, and whether it answers or only watches. No token, or a wrong one: 401.
// - Host must name this server: a loopback name (127.0.0.1, localhost, [::1]), the address it is
//   bound to, or an allowed host, with this server's port. A page on a rebound DNS name
//   (attacker.example resolving to 127.0.0.1) carries its own name: 403.
// - Origin, when present (every browser WebSocket, every cross-site fetch), must be this server's
//   own origin (an allowed host, this port, this scheme) or an allowed origin: 403.
// - A command (POST /api/command) is `application/json`, which no plain cross-site form or
//   text/plain fetch can send without a preflight this server never answers: 415.
// Pure: no sockets, no clock; the server gives it what the request says.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gf::terminal {

// The identity a token grants.
struct Grant {
  std::string operator_id;  // who answers, as the record keeps it
  bool answers = true;      // false: the page only watches (the synthetic operator answers)
};

struct AccessRules {
  std::vector<std::pair<std::string, Grant>> tokens;  // each token and what it grants
  uint16_t port = 0;                                  // the server's port
  bool tls = false;                                   // the server speaks https (and wss)
  std::string bind;                                   // the address it is bound to
  std::vector<std::string> hosts;    // further names allowed in Host ("lab-pc", "10.0.0.5")
  std::vector<std::string> origins;  // further origins allowed ("https://dashboard:9000")
};

enum class RequestKind {
  kPage,       // GET of the page, its assets, the reports
  kRead,       // GET /api/snapshot
  kCommand,    // POST /api/command
  kWebSocket,  // the upgrade at /ws
};

struct RequestFacts {
  RequestKind kind = RequestKind::kPage;
  std::string_view host;           // the Host header
  std::string_view origin;         // the Origin header ("" when absent)
  std::string_view cookie;         // the Cookie header
  std::string_view authorization;  // the Authorization header
  std::string_view content_type;   // the Content-Type header
  std::string_view query_token;    // ?token= on the target
};

struct Verdict {
  int status = 200;    // 200: let in; otherwise the HTTP status of the refusal
  std::string kind;    // what was wrong: "host", "origin", "content_type" or "token"
  std::string reason;  // why it was refused, for the client and the log
  std::optional<Grant> grant;
  // A page opened with ?token=: answer with the cookie and a redirect to the address without it,
  // so the token leaves the address bar, the history and any Referer.
  bool token_in_address = false;
  std::string token;  // the token presented (to set the cookie); empty when refused
};

Verdict Admit(const AccessRules& rules, const RequestFacts& facts);

// "guidefleet-PORT": one cookie per terminal, so two terminals on one machine do not mix.
std::string CookieName(uint16_t port);
// The Set-Cookie value that keeps `token` for this terminal (Secure when it speaks https).
std::string TokenCookie(const AccessRules& rules, const std::string& token);

}  // namespace gf::terminal
