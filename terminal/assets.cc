#include <array>

#include <terminal/assets.h>

namespace gf::terminal {

const Asset* FindAsset(std::string_view path) {
  static const std::array<Asset, 3> kAssets = {{
      {"/index.html", "text/html; charset=utf-8", kIndexHtml},
      {"/terminal.js", "text/javascript; charset=utf-8", kTerminalJs},
      {"/terminal.css", "text/css; charset=utf-8", kTerminalCss},
  }};
  for (const Asset& a : kAssets) {
    if (a.path == path) return &a;
  }
  return nullptr;
}

}  // namespace gf::terminal
