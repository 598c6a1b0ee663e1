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
// a std::exception"; "out of memory" when even the message cannot be made: a string that short
// needs no allocation, so a failure is never reported as none).
template <typename F>
std::optional<std::string> CatchAll(F&& body) noexcept {
  try {
    body();
    return std::nullopt;
  } catch (const std::exception& e) {
    try {
      return std::string(e.what());
    } catch (...) {
      return std::string("out of memory");
    }
  } catch (...) {
    try {
      return std::string("an exception that is not a std::exception");
    } catch (...) {
      return std::string("out of memory");
    }
  }
}

}  // namespace gf::core
