// What the SVG charts of the reports and of the capacity plan share: a round step for an axis
// (AxisStep) and the colours of their series (SeriesColour).
#pragma once

#include <cstddef>

namespace gf::core {

// A round step (1, 2, 2.5 or 5 times a power of ten) for a chart's axis from 0 to `max` with
// about `ticks` ticks; 1 for an axis with nothing on it (max <= 0).
double AxisStep(double max, int ticks);

// The colour (an SVG/CSS hex colour) of the i-th series of a chart: eight, repeated.
const char* SeriesColour(size_t i);

}  // namespace gf::core
