// AxisStep: a round step (1, 2, 2.5 or 5 times a power of ten) for a chart's axis from 0 to `max`
// with about `ticks` ticks; 1 for an axis with nothing on it (max <= 0). Shared by the reports'
// and the capacity plan's SVG charts.
#pragma once

namespace gf::core {

double AxisStep(double max, int ticks);

}  // namespace gf::core
