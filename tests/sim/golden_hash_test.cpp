// Golden determinism: a small run's final state hashes to a fixed value. When a deliberate
// change to the world or the controllers moves it, rerun this test, check the change is
// intended, and paste the new value (the failure message prints it).
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/scenarios.h"
#include "sim/world.h"

namespace battswarm {
namespace {

uint64_t final_hash(const RunConfig& c) {
  const Model m = make_model(c);
  World w = make_world(m);
  run_to_end(m, w);
  return state_hash(w);
}

TEST(GoldenHash, SmallPlanarNullRun) {
  const uint64_t h = final_hash(scenario_foraging("null", 8, Fidelity::Planar, 42, 300));
  EXPECT_EQ(h, 0x9dced7e7fb35c708ull) << "new hash: 0x" << std::hex << h;
}

TEST(GoldenHash, SmallFullBaselineRun) {
  const uint64_t h = final_hash(scenario_foraging("baseline", 4, Fidelity::Full, 42, 30));
  EXPECT_EQ(h, 0xf2cfcbc75be1526aull) << "new hash: 0x" << std::hex << h;
}

}  // namespace
}  // namespace battswarm
