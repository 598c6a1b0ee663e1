// Small statistics for reports: mean, sample standard deviation, 95% intervals for a proportion
// (Wilson), a mean (Student's t), and the differences of two (Newcombe's hybrid score interval;
// Welch's t). Pure functions.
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

// The 0.975 quantile of Student's t with `df` degrees of freedom (the two-sided 95% critical
// value; df > 0, not necessarily whole, infinity gives the normal's 1.959964), from Boost.Math to
// full double precision. df <= 0 or NaN gives the value at df = 1.
double StudentT975(double df);

// The 95% interval of the mean of `values` (t with n - 1 df); NaN bounds (unknown) for fewer than
// two values.
Interval MeanInterval(const std::vector<double>& values);

// 95% interval of p_a - p_b (Newcombe 1998, method 10: the hybrid of the two Wilson intervals).
Interval ProportionDifferenceInterval(int successes_a, int trials_a, int successes_b, int trials_b);

// 95% interval of mean(a) - mean(b), Welch's t (unequal variances); NaN bounds (unknown) when
// either sample has fewer than two values.
Interval MeanDifferenceInterval(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace gf::core
