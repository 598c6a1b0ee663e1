// The page draws the robot from its own table of hands; it must be core's.
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <core/robot_geometry.h>
#include <terminal/assets.h>

namespace gf::terminal {
namespace {

std::string Metres(double v) { return v == 0.0 ? "0.000" : fmt::format("{:.3f}", v); }

TEST(PageHandsTest, ThePageDrawsEveryHandWithCoresParts) {
  const std::string page = kTerminalJs;
  for (const core::HandKind kind :
       {core::HandKind::kPrototype, core::HandKind::kCompact, core::HandKind::kPrototypeDeepGrasp,
        core::HandKind::kCompactShallowGrasp}) {
    std::string parts;
    for (const core::RobotPart& p : core::Hand(kind).parts) {
      if (!parts.empty()) parts += ", ";
      parts += fmt::format("[{}, {}, {}, {}]", Metres(p.x_min), Metres(p.x_max), Metres(p.y_min),
                           Metres(p.y_max));
    }
    const std::string line = fmt::format("\"{}\": [{}],", core::kHandNames.Name(kind), parts);
    EXPECT_NE(page.find(line), std::string::npos) << "terminal.js lacks: " << line;
  }
}

}  // namespace
}  // namespace gf::terminal
