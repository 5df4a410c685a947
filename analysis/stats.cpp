// Sample statistics; the t quantile inverts the t CDF written through the incomplete beta; the
// two-sample tests follow SciPy 1.10's code paths (scipy/stats/_mannwhitneyu.py, _morestats.py).
#include "analysis/stats.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace battswarm::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// continued fraction for I_x(a, b) by the modified Lentz method (Numerical Recipes 6.4)
double beta_cf(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-16;
  const double qab = a + b, qap = a + 1, qam = a - 1;
  double c = 1, d = 1 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1) < kEps) break;
  }
  return h;
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
  assert(a > 0 && b > 0 && x >= 0 && x <= 1);
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double lbt = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                     b * std::log1p(-x);
  const double bt = std::exp(lbt);
  // the continued fraction converges fast for x below (a+1)/(a+b+2); use symmetry above it
  if (x < (a + 1) / (a + b + 2)) return bt * beta_cf(a, b, x) / a;
  return 1 - bt * beta_cf(b, a, 1 - x) / b;
}

double t_cdf(double t, double df) {
  assert(df > 0);
  // P(|T| > t) = I_{df/(df+t^2)}(df/2, 1/2)
  const double tail = 0.5 * incomplete_beta(df / 2, 0.5, df / (df + t * t));
  return t >= 0 ? 1 - tail : tail;
}

double t_quantile(double p, double df) {
  assert(p > 0 && p < 1 && df > 0);
  if (p < 0.5) return -t_quantile(1 - p, df);
  if (p == 0.5) return 0;
  double lo = 0, hi = 1;
  while (t_cdf(hi, df) < p) {
    lo = hi;
    hi *= 2;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double quantile7(const std::vector<double>& sorted, double p) {
  assert(!sorted.empty() && p >= 0 && p <= 1);
  const double h = (double(sorted.size()) - 1) * p;
  const size_t lo = size_t(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - double(lo)) * (sorted[lo + 1] - sorted[lo]);
}

namespace {
// t(0.975, df) for the CI of a mean, df = n - 1: bisection costs ~60 incomplete-beta calls, and a
// seed bootstrap describes every point again in each of its resamples with the same few n
double t975(int df) {
  thread_local std::unordered_map<int, double> cache;
  const auto it = cache.find(df);
  if (it != cache.end()) return it->second;
  return cache[df] = t_quantile(0.975, double(df));
}
}  // namespace

Stats describe(std::vector<double> v) {
  Stats s;
  s.n = int(v.size());
  if (v.empty()) {
    s.mean = s.std = s.median = s.q1 = s.q3 = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  std::sort(v.begin(), v.end());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(s.n);
  s.median = quantile7(v, 0.5);
  s.q1 = quantile7(v, 0.25);
  s.q3 = quantile7(v, 0.75);
  if (s.n < 2) {
    s.std = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(ss / double(s.n - 1));
  const double half = t975(s.n - 1) * s.std / std::sqrt(double(s.n));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_sf(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (std::isnan(p) || p < 0 || p > 1) return kNaN;
  if (p == 0) return -std::numeric_limits<double>::infinity();
  if (p == 1) return std::numeric_limits<double>::infinity();
  // Acklam's rational approximation (relative error 1.15e-9), then one Halley step on erfc
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x;
  if (p < kLow) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p <= 1 - kLow) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  // refine in the tail that keeps precision: the lower tail through Phi, the upper through 1 - Phi
  for (int i = 0; i < 2; ++i) {
    const double e = p < 0.5 ? normal_cdf(x) - p : (1 - p) - normal_sf(x);
    const double u = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
    x = x - u / (1 + x * u / 2);
  }
  return x;
}

std::vector<double> average_ranks(const std::vector<double>& v) {
  std::vector<size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < idx.size();) {
    size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    const double rank = 0.5 * double(i + j) + 1;  // mean of ranks i+1 .. j+1
    for (size_t k = i; k <= j; ++k) r[idx[k]] = rank;
    i = j + 1;
  }
  return r;
}

namespace {

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

double variance_of(const std::vector<double>& v, double mean) {
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return ss / double(v.size() - 1);
}

// sum over groups of tied values of t^3 - t (t = group size), of sorted values
double tie_term(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j < v.size() && v[j] == v[i]) ++j;
    const double t = double(j - i);
    sum += t * t * t - t;
    i = j;
  }
  return sum;
}

int sign_of(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

bool has_ties(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) != v.end();
}

// P(U >= u) for the Mann-Whitney U of samples of sizes m and n without ties: the counts of U = k
// over all C(m+n, m) arrangements, from c(m, n, k) = c(m-1, n, k-n) + c(m, n-1, k) (additions only,
// so the relative precision of small tails is kept); SciPy's _MWU, same recursion
double mwu_exact_sf(long long u, int m, int n) {
  if (m > n) std::swap(m, n);  // U's distribution is symmetric in (m, n)
  // row[i]: the counts for (i, j) at the current j, for i = 0..m
  std::vector<std::vector<double>> row(size_t(m) + 1);
  for (int i = 0; i <= m; ++i) row[size_t(i)] = std::vector<double>(1, 1.0);  // j = 0: only U = 0
  for (int j = 1; j <= n; ++j) {
    std::vector<std::vector<double>> next(size_t(m) + 1);
    next[0] = {1.0};
    for (int i = 1; i <= m; ++i) {
      std::vector<double> c(size_t(i) * size_t(j) + 1, 0.0);
      const auto& left = next[size_t(i - 1)];  // (i-1, j), shifted by j
      for (size_t k = 0; k < left.size(); ++k) c[k + size_t(j)] += left[k];
      const auto& up = row[size_t(i)];  // (i, j-1)
      for (size_t k = 0; k < up.size(); ++k) c[k] += up[k];
      next[size_t(i)] = std::move(c);
    }
    row = std::move(next);
  }
  const std::vector<double>& c = row[size_t(m)];
  const double total = std::accumulate(c.begin(), c.end(), 0.0);
  double tail = 0;
  for (long long k = std::max(0LL, u); k < (long long)c.size(); ++k) tail += c[size_t(k)];
  return tail / total;
}

}  // namespace

TestResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) return {kNaN, kNaN, 0};
  const double ma = mean_of(a), mb = mean_of(b);
  const double va = variance_of(a, ma) / double(a.size()), vb = variance_of(b, mb) / double(b.size());
  const double se2 = va + vb;
  if (!(se2 > 0)) return {kNaN, kNaN, 0};
  const double t = (ma - mb) / std::sqrt(se2);
  // Welch-Satterthwaite degrees of freedom
  const double df = se2 * se2 / (va * va / double(a.size() - 1) + vb * vb / double(b.size() - 1));
  // two-sided: P(|T| > |t|) = I_{df/(df+t^2)}(df/2, 1/2), computed directly to keep small p exact
  return {t, incomplete_beta(df / 2, 0.5, df / (df + t * t)), sign_of(t)};
}

TestResult mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b, TestMethod method) {
  if (a.empty() || b.empty()) return {kNaN, kNaN, 0};
  const int n1 = int(a.size()), n2 = int(b.size());
  std::vector<double> xy = a;
  xy.insert(xy.end(), b.begin(), b.end());
  if (method == TestMethod::Auto)
    method = (n1 > 8 && n2 > 8) || has_ties(xy) ? TestMethod::Asymptotic : TestMethod::Exact;
  const std::vector<double> ranks = average_ranks(xy);
  const double r1 = std::accumulate(ranks.begin(), ranks.begin() + n1, 0.0);
  const double u1 = r1 - double(n1) * (n1 + 1) / 2, u2 = double(n1) * n2 - u1;
  const double u = std::max(u1, u2);
  double p;
  if (method == TestMethod::Exact) {
    // P(U >= u) = P(U <= mn - u) by symmetry; SciPy truncates a tied u to an integer the same way
    p = 2 * mwu_exact_sf((long long)(u), n1, n2);
  } else {
    const double n = double(n1 + n2);
    const double s = std::sqrt(double(n1) * n2 / 12 * ((n + 1) - tie_term(xy) / (n * (n - 1))));
    const double z = (u - double(n1) * n2 / 2 - 0.5) / s;  // continuity correction
    p = 2 * normal_sf(z);
  }
  return {u1, std::clamp(p, 0.0, 1.0), sign_of(u1 - u2)};
}

TestResult wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y, TestMethod method) {
  assert(x.size() == y.size());
  if (x.empty()) return {kNaN, kNaN, 0};
  std::vector<double> d;
  for (size_t i = 0; i < x.size(); ++i)
    if (x[i] - y[i] != 0) d.push_back(x[i] - y[i]);  // zero_method='wilcox': zeros dropped
  const bool zeros = d.size() < x.size();
  if (d.empty()) return {0, 1, 0};
  std::vector<double> absd(d.size());
  for (size_t i = 0; i < d.size(); ++i) absd[i] = std::fabs(d[i]);
  const bool ties = has_ties(absd);
  if (method == TestMethod::Auto) method = x.size() <= 50 ? TestMethod::Exact : TestMethod::Asymptotic;
  if (zeros || ties) method = TestMethod::Asymptotic;
  const std::vector<double> r = average_ranks(absd);
  double r_plus = 0, r_minus = 0;
  for (size_t i = 0; i < d.size(); ++i) (d[i] > 0 ? r_plus : r_minus) += r[i];
  const double t = std::min(r_plus, r_minus);
  const double count = double(d.size());
  double p;
  if (method == TestMethod::Exact) {
    // counts of r+ = k over the 2^n sign patterns, by adding rank k to each pattern in turn
    std::vector<double> c(1, 1.0);
    for (size_t k = 1; k <= d.size(); ++k) {
      std::vector<double> next(c.size() + k, 0.0);
      for (size_t i = 0; i < c.size(); ++i) next[i] += c[i], next[i + k] += c[i];
      c = std::move(next);
    }
    const double total = std::ldexp(1.0, int(d.size()));
    const size_t rp = size_t(r_plus);
    if (rp == (c.size() - 1) / 2) {
      p = 1;  // r+ at the centre of the distribution (SciPy's special case)
    } else {
      double less = 0, greater = 0;
      for (size_t k = 0; k <= rp; ++k) less += c[k];
      for (size_t k = rp; k < c.size(); ++k) greater += c[k];
      p = 2 * std::min(less, greater) / total;
    }
  } else {
    const double mn = count * (count + 1) * 0.25;
    const double se = std::sqrt((count * (count + 1) * (2 * count + 1) - 0.5 * tie_term(absd)) / 24);
    p = 2 * normal_sf(std::fabs((t - mn) / se));
  }
  return {t, std::clamp(p, 0.0, 1.0), sign_of(r_plus - r_minus)};
}

std::vector<double> holm(const std::vector<double>& p) {
  std::vector<size_t> idx;
  for (size_t i = 0; i < p.size(); ++i)
    if (!std::isnan(p[i])) idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(), [&](size_t i, size_t j) { return p[i] < p[j]; });
  std::vector<double> out(p.size(), kNaN);
  const double m = double(p.size());
  double running = 0;
  for (size_t k = 0; k < idx.size(); ++k) {
    running = std::max(running, std::min(1.0, (m - double(k)) * p[idx[k]]));
    out[idx[k]] = running;
  }
  return out;
}

}  // namespace battswarm::analysis
