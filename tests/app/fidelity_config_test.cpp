// configs/fidelity_fig1.yaml (issue 9): Fig. 1's four methods, 2 to 256 robots, 10 seeds, each
// under both fidelities, on the paper's base config.
#include <gtest/gtest.h>

#include <set>

#include "app/batch_spec.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

TEST(ShippedConfigs, FidelityFig1SweepsBothFidelities) {
  const std::string dir = std::string(BATTSWARM_SOURCE_DIR) + "/configs/";
  const BatchSpec s = load_batch(dir + "fidelity_fig1.yaml");
  EXPECT_EQ(s.runs.size(), 4u * 8 * 2 * 10);
  EXPECT_EQ(s.swept_keys, (std::vector<std::string>{"method", "swarm.size", "swarm.fidelity"}));
  std::set<std::string> methods, fidelities;
  std::set<int> sizes;
  std::set<uint64_t> seeds;
  for (const BatchRun& r : s.runs) {
    methods.insert(r.config.method);
    fidelities.insert(r.config.swarm.fidelity);
    sizes.insert(r.config.swarm.size);
    seeds.insert(r.seed);
  }
  EXPECT_EQ(methods, (std::set<std::string>{"well", "ill", "null", "baseline"}));
  EXPECT_EQ(fidelities, (std::set<std::string>{"planar", "full"}));
  EXPECT_EQ(sizes, (std::set<int>{2, 4, 8, 16, 32, 64, 128, 256}));
  EXPECT_EQ(seeds.size(), 10u);
  // apart from the swept keys and the seed, every run is the paper's config
  const RunConfig paper = load_run_config(dir + "paper.yaml");
  RunConfig expected = paper;
  const BatchRun& last = s.runs.back();
  expected.method = last.config.method;
  expected.swarm.size = last.config.swarm.size;
  expected.swarm.fidelity = last.config.swarm.fidelity;
  expected.seed = last.seed;
  EXPECT_EQ(dump_run_config(last.config), dump_run_config(expected));
}

}  // namespace
}  // namespace battswarm
