// Seeded bootstrap confidence intervals (BCa, as scipy.stats.bootstrap(method='BCa')), for a
// statistic of one or more independent samples, e.g. the ratio of two methods' mean eta'.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace battswarm::analysis {

// The resamples a report's interval uses (SciPy's default is 9999).
inline constexpr int kBootstrapResamples = 10000;

struct Interval {
  double low = 0, high = 0;  // NaN when undefined (a sample with < 2 values, a non-finite replicate)
};

using Samples = std::vector<std::vector<double>>;
using Statistic = std::function<double(const Samples&)>;

// The BCa interval at `level` from a given bootstrap distribution: SciPy 1.10's _bca_interval
// (bias z0 from the 'mean' percentile of the estimate among the replicates; acceleration from
// the jackknife of each sample in turn, Efron & Tibshirani Eq. 14.15 summed over samples) and
// np.percentile (linear, type 7) of the replicates. One distinct replicate value: [it, it].
Interval bca_interval(const Samples& samples, const Statistic& statistic, std::vector<double> replicates,
                      double level = 0.95);

// `resamples` replicates of `statistic`, each sample resampled with replacement independently
// (paired=False), from a splitmix64 stream started at `seed` (the same on every platform).
std::vector<double> bootstrap_replicates(const Samples& samples, const Statistic& statistic, int resamples,
                                         uint64_t seed);

// A seed that depends only on the samples' values (their IEEE bits, in the order given).
uint64_t seed_of(const Samples& samples);

// bootstrap_replicates + bca_interval with the seed of the samples' sorted values, so the same
// numbers give the same interval whatever their order.
Interval bootstrap_bca(Samples samples, const Statistic& statistic, int resamples = kBootstrapResamples,
                       double level = 0.95);

// mean(samples[0]) / mean(samples[1]); NaN when the second mean is 0.
double ratio_of_means(const Samples& samples);

}  // namespace battswarm::analysis
