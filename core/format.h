// Numbers in messages: FormatNumber(v, digits) is printf's %.<digits>g ("0.03", "1.193", "1e+03").
#pragma once

#include <string>

namespace gf::core {

std::string FormatNumber(double value, int significant_digits = 6);

}  // namespace gf::core
