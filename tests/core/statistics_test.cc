#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <core/statistics.h>

namespace gf::core {
namespace {

TEST(StatisticsTest, MeanAndSampleStandardDeviation) {
  EXPECT_DOUBLE_EQ(Mean({}), 0.0);
  EXPECT_DOUBLE_EQ(Mean({1, 2, 3, 4, 5}), 3.0);
  EXPECT_NEAR(SampleStdDev({1, 2, 3, 4, 5}), 1.5811388, 1e-6);
  EXPECT_DOUBLE_EQ(SampleStdDev({7}), 0.0);
}

TEST(StatisticsTest, WilsonIntervalMatchesThePublishedValues) {
  // 8 of 10: (0.490, 0.943) (Wilson 1927; Newcombe 1998, table I).
  const Interval i = WilsonInterval(8, 10);
  EXPECT_NEAR(i.low, 0.4902, 1e-4);
  EXPECT_NEAR(i.high, 0.9433, 1e-4);
  const Interval none = WilsonInterval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TEST(StatisticsTest, StudentTQuantilesAtWholeAndFractionalDegreesOfFreedom) {
  EXPECT_NEAR(StudentT975(1), 12.706, 1e-3);
  EXPECT_NEAR(StudentT975(4), 2.776, 1e-3);
  EXPECT_NEAR(StudentT975(30), 2.042, 1e-3);
  EXPECT_NEAR(StudentT975(120), 1.980, 2e-3);  // tables: 1.980
  EXPECT_NEAR(StudentT975(1e9), 1.960, 1e-3);
  EXPECT_NEAR(StudentT975(5.882), 2.459, 3e-3);  // qt(0.975, 5.882) = 2.45886
  EXPECT_GT(StudentT975(4.5), StudentT975(5));
  EXPECT_LT(StudentT975(4.5), StudentT975(4));
}

TEST(StatisticsTest, StudentTQuantilesAreExact) {
  // The quantiles to 1e-9, computed independently (mpmath: the root of the regularized incomplete
  // beta's t distribution function at 0.975, 30 digits).
  EXPECT_NEAR(StudentT975(4), 2.776445105, 1e-9);
  EXPECT_NEAR(StudentT975(30), 2.042272456, 1e-9);
  EXPECT_NEAR(StudentT975(120), 1.979930405, 1e-9);
  EXPECT_NEAR(StudentT975(5.882), 2.458860313, 1e-9);
  EXPECT_NEAR(StudentT975(std::numeric_limits<double>::infinity()), 1.959963985, 1e-9);
  EXPECT_EQ(StudentT975(0.0), StudentT975(1.0));  // outside the domain: the value at df = 1
}

TEST(StatisticsTest, MeanIntervalUsesStudentsT) {
  const Interval i = MeanInterval({1, 2, 3, 4, 5});  // 3 +- 2.776 * 1.5811 / sqrt(5)
  EXPECT_NEAR(i.low, 3.0 - 1.9630, 1e-3);
  EXPECT_NEAR(i.high, 3.0 + 1.9630, 1e-3);
  const Interval one = MeanInterval({4});  // unknown from one value
  EXPECT_TRUE(std::isnan(one.low));
  EXPECT_TRUE(std::isnan(one.high));
}

TEST(StatisticsTest, NewcombesDifferenceOfProportionsMatchesHisExample) {
  // Newcombe 1998, example (a): 56/70 - 48/80 = 0.2000, method 10: (0.0524, 0.3339).
  const Interval d = ProportionDifferenceInterval(56, 70, 48, 80);
  EXPECT_NEAR(d.low, 0.0524, 1e-4);
  EXPECT_NEAR(d.high, 0.3339, 1e-4);
}

TEST(StatisticsTest, WelchDifferenceOfMeans) {
  // a: mean 3, var 2.5; b: mean 6, var 10; se = sqrt(2.5); Welch df = 5.882.
  const Interval d = MeanDifferenceInterval({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  EXPECT_NEAR(d.low, -3.0 - 2.4593 * 1.5811388, 6e-3);
  EXPECT_NEAR(d.high, -3.0 + 2.4593 * 1.5811388, 6e-3);
  const Interval flat = MeanDifferenceInterval({1, 1}, {1, 1});
  EXPECT_EQ(flat.low, 0.0);
  EXPECT_TRUE(std::isnan(MeanDifferenceInterval({1}, {1, 2}).low));
}

}  // namespace
}  // namespace gf::core
