#include <cstdio>

#include <core/format.h>

namespace gf::core {

std::string FormatNumber(double value, int significant_digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  return buffer;
}

}  // namespace gf::core
