// OperatorCommands: the terminal's command protocol, one JSON object per command, the same over
// the WebSocket (pages) and POST /api/command (the text client). Every command is carried out
// through the OperatorClient, which refuses what is not this operator's to do.
//
//   {"op": "claim",  "request_id": ID}
//   {"op": "answer", "request_id": ID, "reach": true}
//   {"op": "answer", "request_id": ID, "object": NAME, "x": X, "y": Y}
//   {"op": "later",  "request_id": ID}
//   {"op": "drawn",  "request_ids": [ID, ...]}
//   {"op": "policy", "name": POLICY}
// Optional in each: "seq" (echoed in the reply). The reply is
//   {"type": "result", "op": OP, "seq": SEQ, "request_id": ID, "ok": true|false, "error": WHY}.
// An answer to a request nobody holds claims it on the way, so one command is enough from a
// script; a request another operator holds is refused with that operator's name.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <orchestrator/operator_client.h>

namespace gf::terminal {

// A command is at most this long, and nested at most this deep (arrays and objects).
inline constexpr size_t kMaxCommandBytes = 64 * 1024;
inline constexpr int kMaxCommandDepth = 8;

// Parses and carries out one command for `operator_id`; never throws: malformed commands (not an
// object, too long, too deeply nested, a field of the wrong type) get a reply with ok false and
// the reason. Only a number or a short string is echoed as "seq".
// A page that only watches may report what it drew and nothing else.
nlohmann::json RunCommand(orchestrator::OperatorClient& client, const std::string& operator_id,
                          const std::string& text, bool watch_only = false);

}  // namespace gf::terminal
