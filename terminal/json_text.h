// JsonText: a JSON document as the text the terminal sends (pages, the HTTP API). Never throws:
// a string that is not valid UTF-8 (a name that arrived from somewhere else) has its invalid bytes
// replaced by U+FFFD instead of aborting the thread that sends it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace gf::terminal {

inline std::string JsonText(const nlohmann::json& doc) {
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace gf::terminal
