#include <algorithm>
#include <cmath>

#include <boost/math/distributions/students_t.hpp>

#include <core/statistics.h>

namespace gf::core {

double Mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double SampleStdDev(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double mean = Mean(values);
  double sum = 0.0;
  for (double v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

Interval WilsonInterval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double StudentT975(double df) {
  // Boost.Math throws for df <= 0 or NaN; those get the quantile at df = 1, as before.
  const boost::math::students_t t(df > 0.0 ? df : 1.0);
  return boost::math::quantile(t, 0.975);
}

Interval MeanInterval(const std::vector<double>& values) {
  const double mean = Mean(values);
  if (values.size() < 2) return {std::nan(""), std::nan("")};
  const double n = static_cast<double>(values.size());
  const double half = StudentT975(n - 1.0) * SampleStdDev(values) / std::sqrt(n);
  return {mean - half, mean + half};
}

Interval ProportionDifferenceInterval(int successes_a, int trials_a, int successes_b,
                                      int trials_b) {
  const double pa = trials_a > 0 ? static_cast<double>(successes_a) / trials_a : 0.0;
  const double pb = trials_b > 0 ? static_cast<double>(successes_b) / trials_b : 0.0;
  const Interval a = WilsonInterval(successes_a, trials_a);
  const Interval b = WilsonInterval(successes_b, trials_b);
  const double d = pa - pb;
  return {d - std::sqrt((pa - a.low) * (pa - a.low) + (b.high - pb) * (b.high - pb)),
          d + std::sqrt((a.high - pa) * (a.high - pa) + (pb - b.low) * (pb - b.low))};
}

Interval MeanDifferenceInterval(const std::vector<double>& a, const std::vector<double>& b) {
  const double d = Mean(a) - Mean(b);
  if (a.size() < 2 || b.size() < 2) return {std::nan(""), std::nan("")};
  const double va = SampleStdDev(a) * SampleStdDev(a) / static_cast<double>(a.size());
  const double vb = SampleStdDev(b) * SampleStdDev(b) / static_cast<double>(b.size());
  const double se = std::sqrt(va + vb);
  if (se == 0.0) return {d, d};
  const double df =
      (va + vb) * (va + vb) /
      (va * va / static_cast<double>(a.size() - 1) + vb * vb / static_cast<double>(b.size() - 1));
  const double half = StudentT975(df) * se;
  return {d - half, d + half};
}

}  // namespace gf::core
