// Statistics against hand-computed values and published t tables.
#include "analysis/stats.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/analysis/scipy_samples.h"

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

// ---- two-sample tests against SciPy 1.10.1 (tests/analysis/scipy_reference.py made every number) ----
namespace battswarm::analysis {
namespace {

using namespace scipy_samples;

// relative agreement to about 12 digits: what the continued fraction and erfc give
void expect_rel(double got, double want, double rel = 1e-11) {
  EXPECT_NEAR(got, want, rel * std::fabs(want)) << "want " << want;
}

TEST(Welch, MatchesScipy) {
  struct Case {
    const std::vector<double> *a, *b;
    double t, p;
  };
  // scipy.stats.ttest_ind(a, b, equal_var=False) (alternative='two-sided')
  const Case cases[] = {
      {&a3, &b4, -3.7198996014676533, 0.01490237605916996},      // n = 3 vs 4
      {&a10, &b10, 2.8858222240984266, 0.010087321391809363},    // n = 10
      {&a20, &b20, 58.426025536248645, 1.1880284814911169e-32},  // n = 20, a tiny p kept exact
      {&t10, &u10, -1.7708987758273496, 0.0936081672361948},     // ties
      {&a10, &a20, 28.535802192362702, 1.7105107556446787e-10},  // 10 vs 20
      {&c5, &d12, -3.2476425955169983, 0.010857910748844768},    // 5 vs 12
      {&one3, &k3, -1.7320508075688774, 0.22540333075851657},    // one sample without variance
  };
  for (const Case& c : cases) {
    const TestResult r = welch_t_test(*c.a, *c.b);
    expect_rel(r.statistic, c.t, 1e-13);
    expect_rel(r.p, c.p);
  }
  EXPECT_TRUE(std::isnan(welch_t_test({1.0}, b4).p));   // n = 1
  EXPECT_TRUE(std::isnan(welch_t_test(one3, one3).p));  // no variance at all (SciPy: nan)
}

TEST(MannWhitney, MatchesScipy) {
  struct Case {
    const std::vector<double> *a, *b;
    TestMethod method;
    double u, p;
  };
  // scipy.stats.mannwhitneyu(a, b, use_continuity=True, alternative='two-sided', method=...)
  const Case cases[] = {
      {&a3, &b4, TestMethod::Auto, 0.0, 0.05714285714285714},          // auto: exact (n <= 8, no ties)
      {&c5, &d12, TestMethod::Auto, 7.0, 0.013574660633484163},        // auto: exact (5 <= 8)
      {&c5, &d12, TestMethod::Asymptotic, 7.0, 0.017706065807366615},  // method='asymptotic'
      {&a10, &b10, TestMethod::Auto, 82.0, 0.017257456083119765},      // auto: asymptotic (both > 8)
      {&a10, &b10, TestMethod::Exact, 82.0, 0.014689644720604474},     // method='exact', n = 10
      {&a20, &b20, TestMethod::Auto, 400.0, 6.348966136613676e-08},    // n = 20, complete separation
      {&t10, &u10, TestMethod::Auto, 29.0, 0.11461542334098174},       // ties: tie-corrected variance
      {&a10, &a20, TestMethod::Auto, 200.0, 1.1743633355511896e-05},   // 10 vs 20
      {&one3, &one3, TestMethod::Auto, 4.5, 1.0},                      // every value tied
  };
  for (const Case& c : cases) {
    const TestResult r = mann_whitney_u(*c.a, *c.b, c.method);
    EXPECT_DOUBLE_EQ(r.statistic, c.u);
    expect_rel(r.p, c.p);
  }
  EXPECT_TRUE(std::isnan(mann_whitney_u({}, b4).p));
}

TEST(Wilcoxon, MatchesScipy) {
  struct Case {
    const std::vector<double> *x, *y;
    TestMethod method;
    double t, p;
  };
  // scipy.stats.wilcoxon(x, y, zero_method='wilcox', correction=False, alternative='two-sided', method=...)
  const Case cases[] = {
      {&p10, &b10, TestMethod::Exact, 6.0, 0.02734375},            // n = 10, no tied |d|
      {&p10, &b10, TestMethod::Auto, 6.0, 0.02734375},             // auto: exact there too
      {&p20, &b20, TestMethod::Exact, 58.0, 0.082550048828125},    // n = 20
      {&c5, &a3c, TestMethod::Exact, 5.0, 0.625},                  // n = 5
      {&a10, &b10, TestMethod::Asymptotic, 4.5, 0.01890354301112134},   // tied |d|: method='approx'
      {&a10, &b10, TestMethod::Auto, 4.5, 0.01890354301112134},         // our auto takes approx on ties
      {&a20, &b20, TestMethod::Auto, 0.0, 8.70783521016157e-05},        // n = 20 with tied |d|
      {&z10, &b10, TestMethod::Auto, 0.0, 0.01775592261403605},         // two zero differences dropped
      {&v10, &b10, TestMethod::Asymptotic, 23.0, 0.6464622026641696},
      {&w10, &v10, TestMethod::Asymptotic, 0.0, 0.15729920705028502},   // 9 of 10 differences zero
  };
  for (const Case& c : cases) {
    const TestResult r = wilcoxon_signed_rank(*c.x, *c.y, c.method);
    EXPECT_DOUBLE_EQ(r.statistic, c.t);
    expect_rel(r.p, c.p);
  }
  // 60 pairs: auto takes the normal approximation
  // scipy.stats.wilcoxon(x60, y60, zero_method='wilcox', correction=False, method='auto')
  std::vector<double> x60, y60;
  for (int i = 0; i < 60; ++i) {
    x60.push_back(1 + 0.01 * ((7 * i) % 23));
    y60.push_back(1 + 0.0105 * ((11 * i) % 19) + 0.001 * i);
  }
  const TestResult r60 = wilcoxon_signed_rank(x60, y60);
  EXPECT_DOUBLE_EQ(r60.statistic, 761.0);
  expect_rel(r60.p, 0.3492994359887399);
  // every difference zero: no evidence of a difference (SciPy raises ValueError here)
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank(b10, b10).p, 1.0);
  EXPECT_TRUE(std::isnan(wilcoxon_signed_rank({}, {}).p));
}

TEST(Normal, MatchesScipy) {
  // scipy.special.ndtri(p)
  expect_rel(normal_quantile(0.025), -1.9599639845400545, 1e-14);
  expect_rel(normal_quantile(0.975), 1.959963984540054, 1e-14);
  expect_rel(normal_quantile(1e-10), -6.361340902404056, 1e-14);
  expect_rel(normal_quantile(0.3), -0.5244005127080409, 1e-14);
  expect_rel(normal_quantile(0.9999999), 5.199337582290661, 1e-12);
  EXPECT_DOUBLE_EQ(normal_quantile(0.5), 0.0);
  expect_rel(normal_sf(8.5), 9.47953482220325e-18, 1e-13);  // scipy.stats.norm.sf(8.5)
  for (double p : {1e-300, 1e-20, 0.01, 0.4, 0.6, 0.99}) expect_rel(normal_cdf(normal_quantile(p)), p, 1e-13);
}

TEST(Ranks, AverageTies) {
  // scipy.stats.rankdata([3, 1, 3, 2, 3]) = [4, 1, 4, 2, 4]
  EXPECT_EQ(average_ranks({3, 1, 3, 2, 3}), (std::vector<double>{4, 1, 4, 2, 4}));
  EXPECT_EQ(average_ranks({2, 2}), (std::vector<double>{1.5, 1.5}));
}

TEST(Holm, HandComputed) {
  // sorted 0.005 0.01 0.03 0.04 times 4 3 2 1: 0.02 0.03 0.06 0.04 -> monotone 0.02 0.03 0.06 0.06
  const std::vector<double> adj = holm({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_DOUBLE_EQ(adj[0], 0.03);
  EXPECT_DOUBLE_EQ(adj[1], 0.06);
  EXPECT_DOUBLE_EQ(adj[2], 0.06);
  EXPECT_DOUBLE_EQ(adj[3], 0.02);
  // a NaN (an untestable comparison) stays NaN and still counts in m = 3; caps at 1
  const std::vector<double> n = holm({0.02, NAN, 0.5});
  EXPECT_DOUBLE_EQ(n[0], 0.06);
  EXPECT_TRUE(std::isnan(n[1]));
  EXPECT_DOUBLE_EQ(n[2], 1.0);
  EXPECT_TRUE(holm({}).empty());
}

}  // namespace
}  // namespace battswarm::analysis
