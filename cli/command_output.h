// PrintOrWrite: a command's document to standard output, or to the file `out` names (then
// "wrote OUT" on stderr). Returns the exit status: 0, or 1 with "guidefleet COMMAND: OUT: cannot
// write" when the file cannot be written.
#pragma once

#include <fstream>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace gf::cli {

inline int PrintOrWrite(std::string_view command, const std::string& text, const std::string& out) {
  if (out.empty()) {
    fmt::print("{}", text);
    return 0;
  }
  std::ofstream f(out, std::ios::binary);
  f << text;
  if (!f) {
    fmt::print(stderr, "guidefleet {}: {}: cannot write\n", command, out);
    return 1;
  }
  fmt::print(stderr, "wrote {}\n", out);
  return 0;
}

}  // namespace gf::cli
