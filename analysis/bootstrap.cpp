// BCa bootstrap: resampling with a platform-independent generator, then SciPy's interval formula.
#include "analysis/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>

#include "analysis/stats.h"

namespace battswarm::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// uniform index in [0, n): modulo of a draw below the largest multiple of n, so without bias
size_t draw_index(uint64_t& state, size_t n) {
  const uint64_t range = uint64_t(n), limit = UINT64_MAX - UINT64_MAX % range;
  for (;;) {
    const uint64_t x = splitmix64(state);
    if (x < limit) return size_t(x % range);
  }
}

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

}  // namespace

double ratio_of_means(const Samples& s) {
  const double den = mean_of(s[1]);
  return den == 0 ? kNaN : mean_of(s[0]) / den;
}

uint64_t seed_of(const Samples& samples) {
  uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a over the sizes and the values' bytes
  auto mix = [&](uint64_t v) {
    for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xFF)) * 0x100000001B3ull;
  };
  for (const auto& s : samples) {
    mix(s.size());
    for (double x : s) {
      uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      mix(bits);
    }
  }
  return h;
}

std::vector<double> bootstrap_replicates(const Samples& samples, const Statistic& statistic, int resamples,
                                         uint64_t seed) {
  uint64_t state = seed;
  Samples drawn = samples;
  std::vector<double> out;
  out.reserve(size_t(std::max(0, resamples)));
  for (int b = 0; b < resamples; ++b) {
    for (size_t j = 0; j < samples.size(); ++j)
      for (double& x : drawn[j]) x = samples[j][draw_index(state, samples[j].size())];
    out.push_back(statistic(drawn));
  }
  return out;
}

Interval bca_interval(const Samples& samples, const Statistic& statistic, std::vector<double> replicates,
                      double level) {
  for (const auto& s : samples)
    if (s.size() < 2) return {kNaN, kNaN};
  if (replicates.empty() || std::any_of(replicates.begin(), replicates.end(), [](double v) { return !std::isfinite(v); }))
    return {kNaN, kNaN};
  std::sort(replicates.begin(), replicates.end());
  if (replicates.front() == replicates.back()) return {replicates.front(), replicates.front()};
  const double theta = statistic(samples);
  if (!std::isfinite(theta)) return {kNaN, kNaN};
  // bias: the 'mean' percentile of the estimate among the replicates
  const double below = double(std::lower_bound(replicates.begin(), replicates.end(), theta) - replicates.begin());
  const double at_or_below = double(std::upper_bound(replicates.begin(), replicates.end(), theta) - replicates.begin());
  const double z0 = normal_quantile((below + at_or_below) / (2 * double(replicates.size())));
  // acceleration: jackknife of each sample, the others held whole
  double num = 0, den = 0;
  for (size_t j = 0; j < samples.size(); ++j) {
    const size_t n = samples[j].size();
    Samples jack = samples;
    std::vector<double> theta_i(n);
    for (size_t i = 0; i < n; ++i) {
      jack[j] = samples[j];
      jack[j].erase(jack[j].begin() + long(i));
      theta_i[i] = statistic(jack);
    }
    const double dot = mean_of(theta_i);
    double s2 = 0, s3 = 0;
    for (double t : theta_i) {
      const double u = double(n - 1) * (dot - t);
      s2 += u * u;
      s3 += u * u * u;
    }
    num += s3 / std::pow(double(n), 3);
    den += s2 / std::pow(double(n), 2);
  }
  const double a = num / (6 * std::pow(den, 1.5));
  const double z_alpha = normal_quantile((1 - level) / 2);
  const double n1 = z0 + z_alpha, n2 = z0 - z_alpha;
  const double alpha1 = normal_cdf(z0 + n1 / (1 - a * n1)), alpha2 = normal_cdf(z0 + n2 / (1 - a * n2));
  if (!std::isfinite(alpha1) || !std::isfinite(alpha2)) return {kNaN, kNaN};
  return {quantile7(replicates, alpha1), quantile7(replicates, alpha2)};
}

Interval bootstrap_bca(Samples samples, const Statistic& statistic, int resamples, double level) {
  for (auto& s : samples) std::sort(s.begin(), s.end());
  for (const auto& s : samples)
    if (s.size() < 2) return {kNaN, kNaN};
  return bca_interval(samples, statistic, bootstrap_replicates(samples, statistic, resamples, seed_of(samples)), level);
}

}  // namespace battswarm::analysis
