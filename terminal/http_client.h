// HttpCall: one synchronous HTTP request to the orchestrator's terminal server, for the text
// client (`guidefleet queue`, `guidefleet answer`). Loopback by default like everything else.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <core/status.h>

namespace gf::terminal {

struct HttpReply {
  int status = 0;
  std::string body;
};

using HttpHeaders = std::vector<std::pair<std::string, std::string>>;

// {"Authorization", "Bearer TOKEN"}: how the text client presents the terminal's access token.
HttpHeaders BearerToken(const std::string& token);

// https: the terminal's certificate is verified against `ca_file` (PEM; the lab authority of
// `guidefleet security tls`) and must name the host called.
struct HttpTls {
  bool on = false;
  std::string ca_file;
};

// `method` "GET" or "POST"; Host is HOST:PORT. Fails with a readable reason when the server cannot
// be reached, its certificate does not verify, or it does not answer within `timeout_s`.
core::Result<HttpReply> HttpCall(const std::string& host, uint16_t port, const std::string& method,
                                 const std::string& target, const std::string& body = "",
                                 double timeout_s = 10.0, const HttpHeaders& headers = {},
                                 const HttpTls& tls = {});

}  // namespace gf::terminal
