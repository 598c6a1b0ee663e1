// Small statistics for reports: mean, sample standard deviation and the Wilson score interval of
// a proportion. Pure functions.
#pragma once

#include <vector>

namespace gf::core {

double Mean(const std::vector<double>& values);          // 0 for no values
double SampleStdDev(const std::vector<double>& values);  // 0 for fewer than two values

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// The 95% (z = 1.96) Wilson score interval for `successes` out of `trials` (0..1 for no trials).
Interval WilsonInterval(int successes, int trials, double z = 1.959963984540054);

}  // namespace gf::core
