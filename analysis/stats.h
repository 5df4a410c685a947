// Descriptive statistics of a sample, the distributions behind them (Student t, normal), and the
// two-sample tests the claims report uses (Welch, Mann-Whitney U, Wilcoxon signed-rank, Holm).
// The tests match SciPy 1.10 (Debian 12's python3-scipy) call for call; docs/analysis.md says which.
#pragma once

#include <vector>

namespace battswarm::analysis {

// Summary of one sample. Undefined entries are NaN: std and the CI need n >= 2, all need n >= 1.
struct Stats {
  int n = 0;
  double mean = 0, std = 0;       // std: sample standard deviation (divides by n - 1)
  double median = 0, q1 = 0, q3 = 0;  // quantiles of type 7 (linear interpolation, as R's default)
  double ci_low = 0, ci_high = 0;     // 95% CI of the mean: mean -+ t(0.975, n-1) * std / sqrt(n)
};

Stats describe(std::vector<double> values);

// Quantile of type 7 (Hyndman & Fan): h = (n-1) p, interpolate between the order statistics
// floor(h) and floor(h)+1 (0-based). `sorted` must be sorted and non-empty; p in [0, 1].
double quantile7(const std::vector<double>& sorted, double p);

// Regularized incomplete beta function I_x(a, b), a, b > 0, x in [0, 1].
double incomplete_beta(double a, double b, double x);

// CDF of Student's t distribution with `df` > 0 degrees of freedom.
double t_cdf(double t, double df);

// Quantile of Student's t: the t with t_cdf(t, df) = p, p in (0, 1); found by bisection on
// t_cdf to machine precision.
double t_quantile(double p, double df);

// Standard normal CDF, survival function (accurate in the upper tail) and quantile (SciPy's ndtr,
// norm.sf, ndtri; the quantile to about 1e-15 relative).
double normal_cdf(double z);
double normal_sf(double z);
double normal_quantile(double p);

// Average ranks (1-based, ties share their mean rank): scipy.stats.rankdata(v, method='average').
std::vector<double> average_ranks(const std::vector<double>& v);

// A test's statistic and two-sided p-value; both NaN when the test is undefined for the input.
struct TestResult {
  double statistic = 0;
  double p = 0;
  int sign = 0;  // +1 when the first sample tends to be larger (t > 0, U above its mean, r+ > r-), -1 below
};

// Welch's unequal-variance t-test: scipy.stats.ttest_ind(a, b, equal_var=False,
// alternative='two-sided'); statistic t. NaN when a sample has fewer than 2 values or both
// have zero variance.
TestResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

enum class TestMethod { Auto, Exact, Asymptotic };

// Mann-Whitney U: scipy.stats.mannwhitneyu(a, b, use_continuity=True, alternative='two-sided',
// method=auto|exact|asymptotic); statistic U of a. Auto is SciPy's: exact when a sample has at
// most 8 values and no value is tied, else the normal approximation with tie and continuity
// corrections. Exact ignores ties (as SciPy does). NaN when a sample is empty.
TestResult mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b,
                          TestMethod method = TestMethod::Auto);

// Wilcoxon signed-rank test of the paired differences x[i] - y[i]: scipy.stats.wilcoxon(x, y,
// zero_method='wilcox', correction=False, alternative='two-sided', method=exact|approx);
// statistic min(r+, r-). Zero differences are dropped. Auto: exact when there are at most 50
// pairs, no zero and no tied |difference|, else the normal approximation with its tie correction
// (SciPy 1.10's own auto keeps exact on tied |d| and truncates r+; we do not). Exact with zeros or
// ties falls back to the approximation. All differences zero: statistic 0, p = 1 (SciPy raises);
// no pairs: NaN. x and y must have the same length.
TestResult wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y,
                                TestMethod method = TestMethod::Auto);

// Holm's step-down adjusted p-values, in input order (statsmodels multipletests(method='holm')):
// sorted ascending, p_(i) * (m - i + 1), made monotone, capped at 1. NaN stays NaN and counts as
// a member of the family (m includes it).
std::vector<double> holm(const std::vector<double>& p);

}  // namespace battswarm::analysis
