// Descriptive statistics of a sample and the Student t quantile behind its confidence interval.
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

}  // namespace battswarm::analysis
