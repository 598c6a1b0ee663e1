// The terminal's token file: where a running orchestrator leaves its address and access tokens
// for the text client on the same machine (`guidefleet queue`, `guidefleet answer`), as Jupyter
// leaves its runtime file. JSON, readable by its owner only (mode 0600, in a 0700 folder):
//   {"url": "http://127.0.0.1:8080/",
//    "tokens": [{"operator": "alice", "answers": true, "token": "<32 hex digits>"}, ...]}
// Written at start (replacing a file left by a killed run on the same port), removed at exit.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <core/status.h>
#include <terminal/access.h>

namespace gf::terminal {

// $XDG_RUNTIME_DIR/guidefleet/terminal-PORT.json, else ~/.local/state/guidefleet/..., else
// /tmp/guidefleet-UID/...
std::string DefaultTokenFile(uint16_t port);

// Writes the file (its folder made 0700 if missing) atomically, mode 0600.
core::Status WriteTokenFile(const std::string& path, const std::string& url,
                            const std::vector<std::pair<std::string, Grant>>& tokens);

// The token for `operator_id` in the file, or (when empty) the first that answers, else the first.
// Refuses a file that others may read or write, or that is not the expected JSON.
core::Result<std::string> ReadTokenFile(const std::string& path, const std::string& operator_id);

}  // namespace gf::terminal
