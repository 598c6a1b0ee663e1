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

// `method` "GET" or "POST"; Host is HOST:PORT. Fails with a readable reason when the server cannot
// be reached or does not answer within `timeout_s`.
core::Result<HttpReply> HttpCall(const std::string& host, uint16_t port, const std::string& method,
                                 const std::string& target, const std::string& body = "",
                                 double timeout_s = 10.0, const HttpHeaders& headers = {});

}  // namespace gf::terminal
