// Statistics against hand-computed values and published t tables.
#include "analysis/stats.h"

#include <cmath>

#include <gtest/gtest.h>

namespace battswarm::analysis {
namespace {

TEST(TQuantile, MatchesTables) {
  // two-sided 95% critical values (e.g. NIST/SEMATECH table; R's qt)
  EXPECT_NEAR(t_quantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(t_quantile(0.975, 2), 4.30265273, 1e-7);
  EXPECT_NEAR(t_quantile(0.975, 4), 2.77644511, 1e-7);
  EXPECT_NEAR(t_quantile(0.975, 7), 2.36462425, 1e-7);
  EXPECT_NEAR(t_quantile(0.975, 19), 2.09302405, 1e-7);
  EXPECT_NEAR(t_quantile(0.975, 1000), 1.96233908, 1e-7);
  EXPECT_NEAR(t_quantile(0.95, 10), 1.81246112, 1e-7);
  EXPECT_NEAR(t_quantile(0.995, 5), 4.03214298, 1e-7);
  EXPECT_NEAR(t_quantile(0.025, 3), -3.18244631, 1e-7);
  EXPECT_DOUBLE_EQ(t_quantile(0.5, 9), 0.0);
  // large df tends to the normal quantile
  EXPECT_NEAR(t_quantile(0.975, 1e7), 1.95996398, 1e-6);
}

TEST(TQuantile, InvertsTheCdf) {
  for (double df : {1.0, 2.5, 30.0})
    for (double p : {0.6, 0.9, 0.999}) EXPECT_NEAR(t_cdf(t_quantile(p, df), df), p, 1e-12);
  // df = 1 is the Cauchy distribution: F(t) = 1/2 + atan(t)/pi
  EXPECT_NEAR(t_cdf(2.0, 1), 0.5 + std::atan(2.0) / M_PI, 1e-13);
  EXPECT_DOUBLE_EQ(t_cdf(0, 5), 0.5);
}

TEST(IncompleteBeta, ClosedForms) {
  EXPECT_NEAR(incomplete_beta(1, 1, 0.3), 0.3, 1e-14);
  // I_x(2,3) = sum_{j=2..4} C(4,j) x^j (1-x)^(4-j) = 0.5248 at x = 0.4
  EXPECT_NEAR(incomplete_beta(2, 3, 0.4), 0.5248, 1e-13);
  EXPECT_NEAR(incomplete_beta(2, 3, 0.9), 1 - incomplete_beta(3, 2, 0.1), 1e-14);
}

TEST(Quantile7, LinearInterpolation) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile7(v, 0.25), 1.75);  // h = 0.75
  EXPECT_DOUBLE_EQ(quantile7(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile7(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile7(v, 1), 4);
  EXPECT_DOUBLE_EQ(quantile7({5}, 0.3), 5);
}

TEST(Describe, HandComputed) {
  // unsorted on purpose; sorted: 2 4 4 4 5 5 7 9
  const Stats s = describe({9, 4, 2, 5, 4, 7, 4, 5});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_NEAR(s.std, std::sqrt(32.0 / 7.0), 1e-14);  // sum of squares 32, n - 1 = 7
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  EXPECT_DOUBLE_EQ(s.q1, 4);    // h = 1.75: 4 + 0.75 * (4 - 4)
  EXPECT_DOUBLE_EQ(s.q3, 5.5);  // h = 5.25: 5 + 0.25 * (7 - 5)
  const double half = 2.36462425 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);  // t(0.975, 7)
  EXPECT_NEAR(s.ci_low, 5 - half, 1e-7);
  EXPECT_NEAR(s.ci_high, 5 + half, 1e-7);
  EXPECT_NEAR(s.ci_high, 6.78749, 1e-5);
}

TEST(Describe, SmallSamples) {
  const Stats one = describe({3});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 3);
  EXPECT_DOUBLE_EQ(one.median, 3);
  EXPECT_TRUE(std::isnan(one.std));
  EXPECT_TRUE(std::isnan(one.ci_low));
  const Stats two = describe({1, 3});
  EXPECT_NEAR(two.ci_high - two.mean, 12.7062047 * std::sqrt(2.0) / std::sqrt(2.0), 1e-6);
  const Stats none = describe({});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
}

}  // namespace
}  // namespace battswarm::analysis
