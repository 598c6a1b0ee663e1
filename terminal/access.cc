#include <algorithm>
#include <cctype>

#include <terminal/access.h>
#include <terminal/access_token.h>

namespace gf::terminal {
namespace {

std::string Lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// "name", "name:port", "[v6]" or "[v6]:port" as a lowercase name (v6 without brackets) and its
// port (0 when absent); nullopt when it is neither.
struct HostPort {
  std::string name;
  int port = 0;
};
std::optional<HostPort> ParseHostPort(std::string_view text) {
  HostPort hp;
  std::string_view rest;
  if (text.starts_with('[')) {
    const size_t close = text.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    hp.name = Lower(text.substr(1, close - 1));
    rest = text.substr(close + 1);
  } else {
    const size_t colon = text.find(':');
    hp.name = Lower(text.substr(0, colon));
    rest = colon == std::string_view::npos ? std::string_view() : text.substr(colon);
  }
  if (hp.name.empty()) return std::nullopt;
  for (char c : hp.name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == ':' ||
          c == '_')) {
      return std::nullopt;
    }
  }
  if (!rest.empty()) {
    if (rest.front() != ':' || rest.size() < 2 || rest.size() > 6) return std::nullopt;
    int port = 0;
    for (char c : rest.substr(1)) {
      if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
      port = port * 10 + (c - '0');
    }
    if (port == 0 || port > 65535) return std::nullopt;
    hp.port = port;
  }
  return hp;
}

bool AllowedName(const AccessRules& rules, const std::string& name) {
  if (name == "127.0.0.1" || name == "localhost" || name == "::1") return true;
  if (!rules.bind.empty() && rules.bind != "0.0.0.0" && rules.bind != "::" &&
      name == Lower(rules.bind)) {
    return true;
  }
  return std::any_of(rules.hosts.begin(), rules.hosts.end(),
                     [&](const std::string& h) { return Lower(h) == name; });
}

// Whether `hp` names this server: an allowed name and its port (or none, when the port is the
// scheme's default).
bool NamesThisServer(const AccessRules& rules, const HostPort& hp) {
  const int default_port = rules.tls ? 443 : 80;
  const int port = hp.port == 0 ? default_port : hp.port;
  return port == rules.port && AllowedName(rules, hp.name);
}

bool OriginAllowed(const AccessRules& rules, std::string_view origin) {
  const std::string lower = Lower(origin);
  if (std::any_of(rules.origins.begin(), rules.origins.end(),
                  [&](const std::string& o) { return Lower(o) == lower; })) {
    return true;
  }
  const std::string_view scheme = rules.tls ? "https://" : "http://";
  if (!std::string_view(lower).starts_with(scheme)) return false;
  const std::optional<HostPort> hp = ParseHostPort(std::string_view(lower).substr(scheme.size()));
  return hp && NamesThisServer(rules, *hp);
}

// The value of cookie `name` in a Cookie header ("a=1; b=2"), or "".
std::string_view CookieValue(std::string_view header, std::string_view name) {
  while (!header.empty()) {
    const size_t semi = header.find(';');
    const std::string_view pair = Trim(header.substr(0, semi));
    const size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == name) return pair.substr(eq + 1);
    if (semi == std::string_view::npos) break;
    header.remove_prefix(semi + 1);
  }
  return {};
}

const Grant* Granted(const AccessRules& rules, std::string_view token) {
  const Grant* found = nullptr;
  // Every token is compared, so the time taken does not say which one came close.
  for (const auto& [t, grant] : rules.tokens) {
    if (SameToken(token, t) && found == nullptr) found = &grant;
  }
  return found;
}

Verdict Refuse(int status, std::string kind, std::string reason) {
  Verdict v;
  v.status = status;
  v.kind = std::move(kind);
  v.reason = std::move(reason);
  return v;
}

}  // namespace

std::string CookieName(uint16_t port) { return "guidefleet-" + std::to_string(port); }

std::string TokenCookie(const AccessRules& rules, const std::string& token) {
  return CookieName(rules.port) + "=" + token + "; Path=/; HttpOnly; SameSite=Strict" +
         (rules.tls ? "; Secure" : "");
}

Verdict Admit(const AccessRules& rules, const RequestFacts& facts) {
  const std::optional<HostPort> host = ParseHostPort(Trim(facts.host));
  if (!host) return Refuse(400, "host", "the request names no valid Host");
  if (!NamesThisServer(rules, *host)) {
    return Refuse(403, "host",
                  "Host '" + std::string(Trim(facts.host)).substr(0, 100) +
                      "' is not this terminal's (a page on another name, as after DNS "
                      "rebinding, is refused; allow a name with --allow-host)");
  }
  const std::string_view origin = Trim(facts.origin);
  if (!origin.empty() && !OriginAllowed(rules, origin)) {
    return Refuse(403, "origin",
                  "requests from pages of " + std::string(origin).substr(0, 100) +
                      " are refused (allow an origin with --allow-origin)");
  }
  if (facts.kind == RequestKind::kCommand) {
    const std::string type = Lower(Trim(facts.content_type));
    if (!(type == "application/json" || type.starts_with("application/json;"))) {
      return Refuse(415, "content_type", "a command is sent as application/json");
    }
  }
  Verdict v;
  std::string_view token = facts.query_token;
  v.token_in_address = !token.empty() && facts.kind == RequestKind::kPage;
  if (token.empty()) {
    const std::string_view auth = Trim(facts.authorization);
    if (Lower(auth.substr(0, 7)) == "bearer ") token = Trim(auth.substr(7));
  }
  if (token.empty()) token = CookieValue(facts.cookie, CookieName(rules.port));
  if (token.empty()) {
    return Refuse(401, "token",
                  "this terminal needs its access token: open the address guidefleet printed "
                  "when it started (.../?token=...), or give the text client --token");
  }
  const Grant* grant = Granted(rules, token);
  if (grant == nullptr) return Refuse(401, "token", "the access token is not this terminal's");
  v.grant = *grant;
  v.token = std::string(token);
  return v;
}

}  // namespace gf::terminal
