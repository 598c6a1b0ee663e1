// Text for messages and documents: FormatNumber(v, digits) is printf's %.<digits>g ("0.03",
// "1.193", "1e+03"); EscapeXml makes text safe inside SVG/HTML elements and attributes.
#pragma once

#include <string>

namespace gf::core {

std::string FormatNumber(double value, int significant_digits = 6);
std::string EscapeXml(const std::string& text);  // & < > " ' as entities

}  // namespace gf::core
