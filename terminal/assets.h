// The terminal page's files, compiled into the binary (assets/, embedded by CMake).
#pragma once

#include <string_view>

namespace gf::terminal {

struct Asset {
  std::string_view path;  // as requested, "/index.html"
  std::string_view content_type;
  std::string_view text;
};

// nullptr if there is no such asset.
const Asset* FindAsset(std::string_view path);

extern const char* const kIndexHtml;
extern const char* const kTerminalJs;
extern const char* const kTerminalCss;

}  // namespace gf::terminal
