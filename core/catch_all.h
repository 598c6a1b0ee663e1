// CatchAll: the top level of every thread a long-running process starts (the orchestrator's
// recorder and automatic operators, a DDS bus's receive thread, the terminal's broadcaster), so
// that an exception escaping one step of its loop is that step's failure - logged by the caller
// with its context, counted where it counts - and never std::terminate.
#pragma once

#include <exception>
#include <optional>
#include <string>

namespace gf::core {

// Runs `body`; none when it returned, else what it threw (e.what(), or "an exception that is not
// a std::exception").
template <typename F>
std::optional<std::string> CatchAll(F&& body) noexcept {
  try {
    body();
    return std::nullopt;
  } catch (const std::exception& e) {
    try {
      return std::string(e.what());
    } catch (...) {
      return std::nullopt;  // out of memory for the message itself: nothing more to say
    }
  } catch (...) {
    try {
      return std::string("an exception that is not a std::exception");
    } catch (...) {
      return std::nullopt;
    }
  }
}

}  // namespace gf::core
