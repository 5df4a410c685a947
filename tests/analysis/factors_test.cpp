// Factors from a batch's planned runs: single keys, zip groups found by their one-to-one values,
// constants left out, and numeric levels in ascending order.
#include "analysis/factors.h"

#include <gtest/gtest.h>

#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

BatchData batch_with(const std::vector<testing::Dimension>& dims, bool manifest = true) {
  std::string tag = std::to_string(dims.size());
  tag += manifest ? "m" : "r";
  const std::string dir = testing::temp_dir(tag);
  testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {4};
  spec.seeds = 2;
  spec.eta_prime = testing::paper_like;
  spec.dims = dims;
  spec.manifest = manifest;
  write_batch(dir, spec);
  return load_batch(dir);
}

TEST(Factors, OneKeyAZipAndAConstant) {
  const testing::Dimension p{{"energy.p"}, {{"0.01"}, {"0.002"}, {"0.1"}}};
  const testing::Dimension zip{{"energy.alpha_s", "energy.alpha_r"}, {{"0.002", "0.001"}, {"0.001", "0.0005"}}};
  const testing::Dimension fixed{{"swarm.fidelity"}, {{"planar"}}};
  const auto fs = batch_factors(batch_with({p, zip, fixed}));
  ASSERT_EQ(fs.size(), 2u);  // the one-valued fidelity is a constant, not a factor
  EXPECT_EQ(fs[0].keys, std::vector<std::string>{"energy.p"});
  EXPECT_TRUE(fs[0].numeric);
  EXPECT_EQ(fs[0].levels, (std::vector<std::string>{"0.002", "0.01", "0.1"}));  // ascending, not sweep order
  EXPECT_EQ(fs[1].keys, (std::vector<std::string>{"energy.alpha_s", "energy.alpha_r"}));
  EXPECT_EQ(fs[1].columns, (std::vector<size_t>{1, 2}));
  EXPECT_EQ(fs[1].name(), "energy.alpha_s (zip: energy.alpha_s, energy.alpha_r)");
  EXPECT_EQ(fs[1].levels, (std::vector<std::string>{"0.001", "0.002"}));
  EXPECT_EQ(fs[1].level_index({"0.01", "0.002", "0.001", "planar"}), 1);
  EXPECT_EQ(factor_names(fs), "energy.p; energy.alpha_s (zip: energy.alpha_s, energy.alpha_r)");
}

TEST(Factors, TextLevelsKeepSweepOrderAndGridsAreNotZips) {
  const testing::Dimension dist{{"resources.distribution"}, {{"uniform"}, {"clusters"}, {"powerlaw"}}};
  const testing::Dimension noise{{"robot.heading_noise"}, {{"0.1"}, {"0.2"}, {"0.3"}}};
  // two keys with as many values each, crossed in a grid: two factors, not one zip
  for (bool manifest : {true, false}) {
    const auto fs = batch_factors(batch_with({dist, noise}, manifest));
    ASSERT_EQ(fs.size(), 2u) << manifest;
    EXPECT_FALSE(fs[0].numeric);
    EXPECT_EQ(fs[0].levels, (std::vector<std::string>{"uniform", "clusters", "powerlaw"}));
    EXPECT_TRUE(fs[1].numeric);
  }
  EXPECT_TRUE(batch_factors(batch_with({})).empty());
}

}  // namespace
}  // namespace battswarm::analysis
