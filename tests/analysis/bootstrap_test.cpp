// The BCa bootstrap against SciPy 1.10.1: the interval formula exactly (given replicates), the
// whole procedure within Monte Carlo error, and the seeding (same numbers, same interval).
#include "analysis/bootstrap.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/analysis/scipy_samples.h"

namespace battswarm::analysis {
namespace {

using namespace scipy_samples;

TEST(Bca, IntervalFormulaMatchesScipy) {
  // scipy.stats._resampling._bca_interval((a10, b10), ratio of means, axis=-1, alpha=0.025,
  //   theta_hat_b=rep, batch=None) -> alpha_1 0.07085350783673403, alpha_2 0.9926564005305948;
  // np.percentile(rep, alpha_i * 100) = 1.0167310832444896, 1.0993023580504067
  const std::vector<double> rep = {1.02,  1.05,  1.07,  1.04,  1.09,  1.03,  1.06,  1.08,  1.01,  1.10,
                                   1.055, 1.045, 1.065, 1.035, 1.075, 1.025, 1.085, 1.015, 1.095, 1.06};
  const Interval ci = bca_interval({a10, b10}, ratio_of_means, rep, 0.95);
  EXPECT_NEAR(ci.low, 1.0167310832444896, 1e-12);
  EXPECT_NEAR(ci.high, 1.0993023580504067, 1e-12);
}

TEST(Bca, BootstrapAgreesWithScipyWithinMonteCarloError) {
  // scipy.stats.bootstrap((a, b), ratio of means, paired=False, method='BCa', confidence_level=0.95,
  //   n_resamples=200000, random_state=np.random.default_rng(1)): low, high, standard error
  struct Case {
    const std::vector<double> *a, *b;
    double low, high, se;
  };
  const Case cases[] = {{&a10, &b10, 1.0203858755005462, 1.0996974536795203, 0.0202937089744847},
                        {&a20, &b20, 1.3887931034482761, 1.418110405375955, 0.0074808101654217},
                        {&c5, &d12, 0.21818181818181817, 0.769811320754717, 0.13621219278493998}};
  for (const Case& c : cases) {
    const Interval ci = bootstrap_bca({*c.a, *c.b}, ratio_of_means);
    // 10,000 resamples: an end moves by a few percent of the standard error between generators
    EXPECT_NEAR(ci.low, c.low, 0.1 * c.se) << c.low;
    EXPECT_NEAR(ci.high, c.high, 0.1 * c.se) << c.high;
    const double point = ratio_of_means({*c.a, *c.b});
    EXPECT_LT(ci.low, point);
    EXPECT_GT(ci.high, point);
  }
}

TEST(Bca, SeededBySampleValues) {
  const Interval one = bootstrap_bca({a10, b10}, ratio_of_means);
  std::vector<double> shuffled = a10;
  std::reverse(shuffled.begin(), shuffled.end());
  const Interval two = bootstrap_bca({shuffled, b10}, ratio_of_means);
  EXPECT_EQ(one.low, two.low);  // bit for bit: the order of the runs does not matter
  EXPECT_EQ(one.high, two.high);
  std::vector<double> moved = a10;
  moved[0] += 1e-9;
  EXPECT_NE(bootstrap_bca({moved, b10}, ratio_of_means).low, one.low);
  // the stream is fixed by the seed, so replicates are reproducible and differ between seeds
  const auto r1 = bootstrap_replicates({a10, b10}, ratio_of_means, 100, 42);
  EXPECT_EQ(r1, bootstrap_replicates({a10, b10}, ratio_of_means, 100, 42));
  EXPECT_NE(r1, bootstrap_replicates({a10, b10}, ratio_of_means, 100, 43));
}

TEST(Bca, DegenerateInputs) {
  EXPECT_TRUE(std::isnan(bootstrap_bca({{1.0}, b10}, ratio_of_means).low));  // n = 1
  const Interval flat = bootstrap_bca({{2, 2, 2}, {1, 1, 1}}, ratio_of_means);
  EXPECT_EQ(flat.low, 2.0);  // every replicate the same: the interval is that value
  EXPECT_EQ(flat.high, 2.0);
  EXPECT_TRUE(std::isnan(bootstrap_bca({a10, {0, 0, 0}}, ratio_of_means).low));  // ratio undefined
}

}  // namespace
}  // namespace battswarm::analysis
