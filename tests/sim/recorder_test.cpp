// The recorder's summary against values computed tick by tick here: the energy split and the
// equal-work view (output.equal_work_resources).
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/recorder.h"
#include "sim/scenarios.h"
#include "sim/world.h"
#include "tests/method_test_names.h"

namespace battswarm {
namespace {

// the methods that start at the adaptive E^U (EL_init + C_init = 0.8)
bool adaptive_method(const std::string& m) {
  return m == "well" || m == "ill" || m == "null" || m == "labella+null" || m == "liu+null";
}

namespace fs = std::filesystem;

class RecorderSummary : public ::testing::TestWithParam<const char*> {};

TEST_P(RecorderSummary, EnergySplitAndEqualWorkMatchTheTicks) {
  RunConfig c = scenario_foraging(GetParam(), 16, Fidelity::Planar, 9, 1500);
  c.output.timeseries = c.output.rounds = false;
  c.output.equal_work_resources = 12;
  const Model model = make_model(c);
  World w = make_world(model);
  const fs::path dir = fs::temp_directory_path() / ("battswarm-recorder-" + method_test_name(GetParam()));
  fs::create_directories(dir);
  Recorder rec(model, dir);
  rec.begin(w);
  const Energy start = energy_totals(w).in;
  int64_t ew_tick = -1;
  Energy ew_in = 0;
  while (w.stop == StopReason::None) {
    step(model, w);
    rec.after_tick(w);
    if (ew_tick < 0 && w.collected >= 12) ew_tick = w.tick, ew_in = energy_totals(w).in;
  }
  const RunSummary s = rec.finish(w);
  fs::remove_all(dir);
  ASSERT_GE(ew_tick, 0) << "the run collected only " << w.collected;
  EXPECT_EQ(s.energy_start, to_fraction(start));
  EXPECT_EQ(s.energy_start, 16 * (adaptive_method(model.config.method) ? 0.8 : 1.0));
  // the split is exact in energy units
  EXPECT_EQ(to_energy(s.energy_start) + to_energy(s.energy_charged), to_energy(s.energy_in));
  EXPECT_GT(s.energy_charged, 0);
  ASSERT_TRUE(s.equal_work_seconds && s.equal_work_energy_in && s.eta_prime_equal_work);
  EXPECT_EQ(*s.equal_work_seconds, double(ew_tick) * model.dt);
  EXPECT_EQ(*s.equal_work_energy_in, to_fraction(ew_in));
  EXPECT_EQ(*s.eta_prime_equal_work, 12 / to_fraction(ew_in));
  EXPECT_LE(*s.equal_work_energy_in, s.energy_in);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, RecorderSummary,
                         ::testing::Values("baseline", "well", "ill", "null", "labella", "liu",
                                           "labella+null", "liu+null"),
                         [](const auto& info) { return method_test_name(info.param); });

TEST(RecorderSummary, NeverReachedLeavesTheEqualWorkViewUnset) {
  RunConfig c = scenario_foraging("baseline", 4, Fidelity::Planar, 1, 60);
  c.output.equal_work_resources = 125;
  const Model model = make_model(c);
  World w = make_world(model);
  run_to_end(model, w);
  const RunSummary s = summarize(model, w, 0, {});
  EXPECT_LT(w.collected, 125);
  EXPECT_FALSE(s.equal_work_seconds || s.equal_work_energy_in || s.eta_prime_equal_work);
  EXPECT_EQ(s.energy_start, 4.0);
  EXPECT_EQ(to_energy(s.energy_start) + to_energy(s.energy_charged), to_energy(s.energy_in));
}

}  // namespace
}  // namespace battswarm
