#include <cmath>
#include <initializer_list>

#include <core/chart_style.h>

namespace gf::core {

double AxisStep(double max, int ticks) {
  if (max <= 0.0) return 1.0;
  const double raw = max / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (raw <= m * p) return m * p;
  }
  return 10.0 * p;
}

const char* SeriesColour(size_t i) {
  static constexpr const char* kPalette[] = {"#2563eb", "#f59e0b", "#16a34a", "#dc2626",
                                             "#7c3aed", "#0891b2", "#db2777", "#65a30d"};
  return kPalette[i % (sizeof kPalette / sizeof *kPalette)];
}

}  // namespace gf::core
