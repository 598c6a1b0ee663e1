// HttpCall: one synchronous HTTP request to the orchestrator's terminal server, for the text
// client (`guidefleet queue`, `guidefleet answer`). Loopback by default like everything else.
#pragma once

#include <cstdint>
#include <string>

#include <core/status.h>

namespace gf::terminal {

struct HttpReply {
  int status = 0;
  std::string body;
};

// `method` "GET" or "POST"; fails with a readable reason when the server cannot be reached or does
// not answer within `timeout_s`.
core::Result<HttpReply> HttpCall(const std::string& host, uint16_t port, const std::string& method,
                                 const std::string& target, const std::string& body = "",
                                 double timeout_s = 10.0);

}  // namespace gf::terminal
