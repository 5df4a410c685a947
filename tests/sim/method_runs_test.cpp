// Full physics runs of every method that end by their own stop rule, not the time limit.
#include <gtest/gtest.h>

#include "sim/recorder.h"
#include "sim/scenarios.h"
#include "sim/world.h"
#include "tests/method_test_names.h"

namespace battswarm {
namespace {

struct Case {
  const char* method;
  StopReason expected;
};

class MethodRun : public ::testing::TestWithParam<Case> {};

TEST_P(MethodRun, ReachesItsStopRule) {
  // a small task: 8 robots, 10 resources in all (5 on the field, 5 respawns)
  RunConfig c = scenario_foraging(GetParam().method, 8, Fidelity::Planar, 3, 20000);
  c.resources.on_field = 5;
  c.resources.respawn_until = 5;
  const Model model = make_model(c);
  World w = make_world(model);
  const StopReason stop = run_to_end(model, w);
  const RunSummary s = summarize(model, w, 0);
  EXPECT_EQ(stop, GetParam().expected) << "stopped by " << stop_reason_name(stop) << " at "
                                       << s.sim_seconds << " s with " << s.resources_collected;
  EXPECT_LT(w.tick, model.time_limit_ticks);
  EXPECT_EQ(s.numerical_faults, 0);
  if (stop == StopReason::AllCollected) {
    EXPECT_EQ(w.collected, 10);
  }
}

// Null endgames stop when every robot has reached the critical point; Well/Ill when every
// endgame robot waits in the nest; with only 10 resources the swarm collects them all first.
INSTANTIATE_TEST_SUITE_P(
    AllMethods, MethodRun,
    ::testing::Values(Case{"baseline", StopReason::AllCollected}, Case{"well", StopReason::AllCollected},
                      Case{"ill", StopReason::AllCollected}, Case{"null", StopReason::AllCollected},
                      Case{"labella", StopReason::AllCollected}, Case{"liu", StopReason::AllCollected},
                      Case{"labella+null", StopReason::AllCollected},
                      Case{"liu+null", StopReason::AllCollected}),
    [](const auto& info) { return method_test_name(info.param.method); });

class EndgameRun : public ::testing::TestWithParam<const char*> {};

TEST_P(EndgameRun, StopsByTheEndgameRule) {
  // plenty of resources, but encounters push thresholds to the critical point within a few
  // rounds (w3 = w3C = 0.05) and a long tau soon keeps Well/Ill robots in the nest
  RunConfig c = scenario_foraging(GetParam(), 32, Fidelity::Planar, 4, 20000);
  c.resources.respawn_until = 100000;
  c.adaptive.w3 = c.adaptive.w3C = 0.05;
  c.adaptive.tau_s = 2000;
  const Model model = make_model(c);
  World w = make_world(model);
  EXPECT_EQ(run_to_end(model, w), StopReason::Endgame)
      << "stopped by " << stop_reason_name(w.stop) << " at " << w.tick * model.dt << " s";
  for (int i = 0; i < model.robots; ++i) {
    if (w.lost[i]) continue;
    EXPECT_TRUE(w.ctrl[i].eee) << "robot " << i << " not in the endgame";
  }
}

INSTANTIATE_TEST_SUITE_P(EndgameMethods, EndgameRun,
                         ::testing::Values("well", "ill", "null", "labella+null", "liu+null"),
                         [](const auto& info) { return method_test_name(info.param); });

}  // namespace
}  // namespace battswarm
