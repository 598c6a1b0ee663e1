// GF_CHECK: an always-on invariant check. A failed check means a bug in guidefleet, not bad
// input: it prints the condition, the place and the message to stderr and aborts.
#pragma once

#include <string_view>

namespace gf::core {
[[noreturn]] void CheckFailed(std::string_view condition, std::string_view file, int line,
                              std::string_view message);
}  // namespace gf::core

#define GF_CHECK(condition, message)                                      \
  do {                                                                    \
    if (!(condition)) {                                                   \
      ::gf::core::CheckFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                     \
  } while (false)
