// Each method through scripted rounds (tests/sim/scripted_world.h) up to its stop rule.
// Per tick at 5 ticks/s: Searching 2.5e-4, Retreating 2.0e-4; p 0.005; nest delay 100 ticks;
// tau 50 ticks. Robots leave the nest floor after their first searching tick.
#include <gtest/gtest.h>

#include <vector>

#include "sim/controller.h"
#include "tests/sim/scripted_world.h"

namespace battswarm {
namespace {

using testing::params_for;
using testing::RoundScript;
using testing::ScriptedWorld;

constexpr double kTol = 1e-12;
const RoundScript kNeverFinds{1, -1, 50, 0};

bool stop_one(const ControllerParams& p, const ScriptedWorld& w) {
  return endgame_stop(p, &w.state, 1);
}

// Round 0 of every adaptive method with nothing found, from E^U = 0.8 and E^L = 0.3:
// searches k ticks until 0.8 - k*2.5e-4 < 0.3, k = 2001; 50 retreat ticks; so
// dE = 0.50025 + 0.01 = 0.51025, f = 0, m = max(0, 0.5 - 0.51025) = 0, and
// E^L = 0.3 + 0.1 = 0.4, C = 0.5 + 0.1 = 0.6, E^U = 1.0: the critical point.
void expect_round0_enters_eee(const RoundRecord& r) {
  EXPECT_DOUBLE_EQ(r.dE, 0.51025);
  EXPECT_DOUBLE_EQ(r.t_return_s, (2001 + 50) * 0.2);
  EXPECT_NEAR(r.EL_before, 0.3, kTol);
  EXPECT_NEAR(r.C_before, 0.5, kTol);
  EXPECT_NEAR(r.EL_after, 0.4, kTol);
  EXPECT_NEAR(r.C_after, 0.6, kTol);
  EXPECT_NEAR(r.EU_after, 1.0, kTol);
  EXPECT_EQ(r.eee, 1);
  EXPECT_DOUBLE_EQ(r.nest_delay_s, 20.0);
}

TEST(MethodsRounds, WellFreezesGrowsNestDelayAndStops) {
  const ControllerParams p = params_for("well");
  ScriptedWorld w(p, {kNeverFinds});
  // round 0: arrival at tick 2051, 100 charging ticks, leaves at 2151 charged to 1
  ASSERT_TRUE(w.run_until([&] { return w.records.size() == 1; }, 5000));
  expect_round0_enters_eee(w.records[0]);
  EXPECT_EQ(w.last_action.charge_to, kFullBattery);
  EXPECT_EQ(w.state.nest_delay, 150);  // 100 + tau
  EXPECT_FALSE(stop_one(p, w));        // in EEE but out foraging
  // round 1: from 1.0 searching until below 0.4: k = 2401 (ticks 2151..4551), retreat
  // 4552..4601, back on the nest at 4602: every live robot in EEE in the nest
  ASSERT_TRUE(w.run_until([&] { return stop_one(p, w); }, 5000));
  EXPECT_EQ(w.tick, 4603);
  EXPECT_EQ(w.state.state, RobotState::Charging);
  // thresholds frozen, the delay served grows by tau per round: 30 s, then 40 s
  ASSERT_TRUE(w.run_until([&] { return w.records.size() == 3; }, 20000));
  for (int i : {1, 2}) {
    const RoundRecord& r = w.records[i];
    EXPECT_NEAR(r.EL_after, 0.4, kTol);
    EXPECT_NEAR(r.C_after, 0.6, kTol);
    EXPECT_NEAR(r.EU_after, 1.0, kTol);
    EXPECT_EQ(r.eee, 1);
    // dE = 2401*2.5e-4 + 50*2e-4
    EXPECT_NEAR(r.dE, 0.61025, kTol);
  }
  EXPECT_DOUBLE_EQ(w.records[1].nest_delay_s, 30.0);
  EXPECT_DOUBLE_EQ(w.records[2].nest_delay_s, 40.0);
  EXPECT_EQ(w.energy_initial + w.energy_in, w.energy_used + w.battery);
}

TEST(MethodsRounds, IllAdaptsELInEndgameThenRetires) {
  const ControllerParams p = params_for("ill");
  ScriptedWorld w(p, {kNeverFinds});
  ASSERT_TRUE(w.run_until([&] { return w.state.state == RobotState::Retired; }, 100000));
  // in EEE each round searches from 1 until E < E^L, so dE = (1 - E^L) + 2.5e-4 + 0.01 > C and
  // m = 0: E^L rises by w2 = 0.1 per round, 0.4 0.5 ... 0.9, and in round 6 the unclamped
  // E^L = 1.0 reaches 1 - C_min = 0.95: retired
  ASSERT_EQ(w.records.size(), 7u);
  expect_round0_enters_eee(w.records[0]);
  for (int i = 1; i <= 6; ++i) {
    const RoundRecord& r = w.records[i];
    const double EL = 0.3 + 0.1 * i;  // before this round
    EXPECT_NEAR(r.EL_before, EL, 1e-9) << i;
    EXPECT_NEAR(r.dE, (1.0 - EL) + 0.01 + 0.00025, 1e-9) << i;
    EXPECT_NEAR(r.EL_after, std::min(EL + 0.1, 0.95), 1e-9) << i;
    EXPECT_NEAR(r.C_after, 1.0 - r.EL_after, kTol) << i;
    EXPECT_NEAR(r.EU_after, 1.0, kTol) << i;
    EXPECT_DOUBLE_EQ(r.nest_delay_s, 20.0 + 10.0 * i) << i;
  }
  // retired in the nest, not recharged: the battery stays at its arrival level
  EXPECT_FALSE(w.last_action.charge);
  EXPECT_EQ(w.battery, w.state.battery_at_return);
  EXPECT_TRUE(stop_one(p, w));
  const Energy left = w.battery;
  for (int i = 0; i < 100; ++i) {
    const Action a = w.step();
    EXPECT_FALSE(a.charge || a.round_ended || a.pickup);
    EXPECT_GT(a.v_left + a.v_right, 0.0);  // wanders on the nest floor, off the doorway
  }
  EXPECT_EQ(w.battery, left);
  EXPECT_EQ(w.state.state, RobotState::Retired);
}

TEST(MethodsRounds, NullRetiresOnEnteringEndgameWithoutRecharge) {
  const ControllerParams p = params_for("null");
  ScriptedWorld w(p, {kNeverFinds});
  ASSERT_TRUE(w.run_until([&] { return stop_one(p, w); }, 10000));
  ASSERT_EQ(w.records.size(), 1u);
  expect_round0_enters_eee(w.records[0]);
  EXPECT_EQ(w.state.state, RobotState::Retired);
  EXPECT_FALSE(w.last_action.charge);
  EXPECT_EQ(w.energy_in, 0);
  EXPECT_EQ(w.battery, to_energy(0.8 - 0.51025));  // its remaining charge, counted in E_b
  EXPECT_EQ(w.tick, 2001 + 50 + 100 + 1);          // the round ended at tick 2151
}

TEST(MethodsRounds, NullForagesWhileBelowCriticalPoint) {
  const ControllerParams p = params_for("null");
  // round 0 finds a resource 10 ticks out and is back 20 ticks later:
  // dE = 11*2.5e-4 + 0.005 + 20*2e-4 = 0.01175, f = 1, m = 0.5 - 0.01175 = 0.48825
  // E^L = 0.3 - 0.3*0.48825 = 0.153525; C = 0.5 - 0.2*0.48825 = 0.40235; E^U = 0.555875
  ScriptedWorld w(p, {RoundScript{1, 10, 20, 0}, kNeverFinds});
  ASSERT_TRUE(w.run_until([&] { return w.records.size() == 1; }, 1000));
  const RoundRecord& r = w.records[0];
  EXPECT_EQ(r.f, 1);
  EXPECT_NEAR(r.dE, 0.01175, kTol);
  EXPECT_NEAR(r.EL_after, 0.153525, kTol);
  EXPECT_NEAR(r.C_after, 0.40235, kTol);
  EXPECT_NEAR(r.EU_after, 0.555875, kTol);
  EXPECT_EQ(r.eee, 0);
  EXPECT_EQ(w.state.state, RobotState::Searching);
  EXPECT_EQ(w.last_action.charge_to, to_energy(0.555875));
  // the battery (0.78825) is above the new E^U: the world never lowers it, the robot leaves with it
  EXPECT_EQ(w.state.battery_at_leave, to_energy(0.78825));
  EXPECT_EQ(w.energy_in, 0);
  EXPECT_FALSE(stop_one(p, w));
}

// Liu+Null: Searching ends at T_s (here 200 s = 1000 ticks) before the battery reaches E^L.
TEST(MethodsRounds, LiuNullRetreatsAtEitherLimit) {
  RunConfig c;
  c.method = "liu+null";
  c.liu.Ts_init_s = 200.0;
  const ControllerParams p = make_controller_params(c);
  ScriptedWorld w(p, {RoundScript{1, -1, 50, 2}});
  ASSERT_TRUE(w.run_until([&] { return stop_one(p, w); }, 100000));
  ASSERT_EQ(w.records.size(), 2u);
  // round 0: 1000 search ticks (battery 0.55 > 0.3); dE = 0.25 + 0.01 = 0.26, f 0, v 2;
  //   m = 0.24; E^L = 0.3 - 0.072 + 0.1 + 0.01 = 0.338; C = 0.5 + 0.1 + 0.01 = 0.61; E^U = 0.948
  //   T_s = 200 - 40 - 80 = 80 -> 100 s
  // round 1: 500 ticks; dE = 0.125 + 0.01 = 0.135; m = 0.475;
  //   E^L = 0.338 - 0.1425 + 0.11 = 0.3055; C = 0.61 + 0.11 = 0.72; E^U = 1.0255 -> EEE, retired
  const RoundRecord& r0 = w.records[0];
  EXPECT_EQ(r0.v, 2);
  EXPECT_NEAR(r0.dE, 0.26, kTol);
  EXPECT_NEAR(r0.EL_after, 0.338, kTol);
  EXPECT_NEAR(r0.C_after, 0.61, kTol);
  EXPECT_NEAR(r0.EU_after, 0.948, kTol);
  EXPECT_NEAR(r0.Ts_s, 100.0, kTol);
  const RoundRecord& r1 = w.records[1];
  EXPECT_NEAR(r1.dE, 0.135, kTol);
  EXPECT_NEAR(r1.EL_after, 0.3055, kTol);
  EXPECT_NEAR(r1.C_after, 1.0 - 0.3055, kTol);
  EXPECT_EQ(r1.eee, 1);
  EXPECT_NEAR(r1.Ts_s, 100.0, kTol);  // 100 - 40 - 80 -> 100
  EXPECT_EQ(w.state.state, RobotState::Retired);
  EXPECT_FALSE(w.last_action.charge);
}

// Liu+Null with the default T_s = 800 s (4000 ticks): E < E^L comes first (2001 ticks).
TEST(MethodsRounds, LiuNullRetreatsAtELFirst) {
  const ControllerParams p = params_for("liu+null");
  ScriptedWorld w(p, {kNeverFinds});
  ASSERT_TRUE(w.run_until([&] { return stop_one(p, w); }, 10000));
  ASSERT_EQ(w.records.size(), 1u);
  expect_round0_enters_eee(w.records[0]);
  EXPECT_NEAR(w.records[0].Ts_s, 720.0, kTol);  // 800 - 80
}

// Liu with baseline energy: T_s = 200 s stops the first round after 1000 searching ticks,
// then T_s = max(100, 200 - 80) = 120 s stops the second after 600; charged to 1 each time.
TEST(MethodsRounds, LiuSearchingTimeLimit) {
  RunConfig c;
  c.method = "liu";
  c.liu.Ts_init_s = 200.0;
  const ControllerParams p = make_controller_params(c);
  ScriptedWorld w(p, {kNeverFinds});
  std::vector<int> searching(4, 0);
  while (w.records.size() < 3 && w.tick < 100000) {
    w.step();  // the leave tick already searches in the new round
    if (w.state.state == RobotState::Searching) ++searching[size_t(w.state.round)];
  }
  ASSERT_EQ(w.records.size(), 3u);
  EXPECT_EQ(searching[0], 1000);
  EXPECT_EQ(searching[1], 600);
  EXPECT_EQ(searching[2], 500);  // 120 - 80 = 40 -> 100 s
  EXPECT_NEAR(w.records[0].Ts_s, 120.0, kTol);
  EXPECT_NEAR(w.records[1].Ts_s, 100.0, kTol);
  // dE = 1000*2.5e-4 + 50*2e-4 from a full battery; no adaptation
  EXPECT_NEAR(w.records[0].dE, 0.26, kTol);
  EXPECT_NEAR(w.records[0].EU_after, 1.0, kTol);
  EXPECT_FALSE(stop_one(p, w));
}

// Labella: after the nest delay the robot rests and leaves with probability P per tick.
TEST(MethodsRounds, LabellaRestsThenLeavesWithP) {
  RunConfig c;
  c.method = "labella";
  c.labella.P_min = c.labella.P_max = c.labella.P_init = 1.0;
  ScriptedWorld w(make_controller_params(c), {RoundScript{1, 0, 1, 0}});
  // tick 0 leaves the floor with a resource in reach; 1..5 collecting; 6 retreating; 7 arrival;
  // 7..106 charging; 107 the round ends and the robot rests, charged to 1; P = 1 leaves at 108
  ASSERT_TRUE(w.run_until([&] { return w.records.size() == 1; }, 1000));
  EXPECT_EQ(w.tick, 108);
  EXPECT_EQ(w.state.state, RobotState::Resting);
  EXPECT_EQ(w.last_action.charge_to, kFullBattery);
  EXPECT_DOUBLE_EQ(w.records[0].P, 1.0);
  w.step();
  EXPECT_EQ(w.state.state, RobotState::Searching);
  EXPECT_EQ(w.state.leave_tick, 108);
  EXPECT_EQ(w.state.battery_at_leave, kFullBattery);

  c.labella.P_min = c.labella.P_max = c.labella.P_init = 0.0;  // never leaves
  ScriptedWorld stay(make_controller_params(c), {RoundScript{1, 0, 1, 0}});
  stay.run_until([&] { return stay.tick == 20000; }, 20000);
  EXPECT_EQ(stay.state.state, RobotState::Resting);
  EXPECT_EQ(stay.records.size(), 1u);
}

TEST(MethodsRounds, LabellaMeanRestIsOneOverP) {
  RunConfig c;
  c.method = "labella";
  c.labella.P_min = c.labella.P_max = c.labella.P_init = 0.05;
  ScriptedWorld w(make_controller_params(c), {RoundScript{1, 0, 1, 0}}, 0, 99);
  int64_t resting = 0;
  while (w.records.size() < 500) {
    w.step();
    resting += w.state.state == RobotState::Resting;
  }
  // 499 finished rests, geometric with mean 1/P = 20 ticks (sd of the mean ~0.9)
  w.run_until([&] { return w.state.state != RobotState::Resting; }, 100000);
  const double mean = double(resting) / 499.0;
  EXPECT_NEAR(mean, 20.0, 3.5);
}

TEST(MethodsRounds, LabellaPThroughRounds) {
  const RoundScript finds{1, 10, 20, 0};
  ScriptedWorld w(params_for("labella"), {finds, finds, kNeverFinds});
  ASSERT_TRUE(w.run_until([&] { return w.records.size() == 3; }, 100000));
  EXPECT_NEAR(w.records[0].P, 0.038, kTol);  // 0.033 + 1*0.005
  EXPECT_NEAR(w.records[1].P, 0.048, kTol);  // + 2*0.005
  EXPECT_NEAR(w.records[2].P, 0.043, kTol);  // - 1*0.005
  EXPECT_EQ(w.collected, 2);
}

// Labella+Null: adaptive thresholds, rests with P, retires (never rests) on entering EEE.
TEST(MethodsRounds, LabellaNullReachesStop) {
  const ControllerParams p = params_for("labella+null");
  ScriptedWorld w(p, {RoundScript{1, 10, 20, 0}, kNeverFinds});
  ASSERT_TRUE(w.run_until([&] { return w.records.size() == 1; }, 1000));
  // same round as NullForagesWhileBelowCriticalPoint, then rests with P = 0.038
  EXPECT_NEAR(w.records[0].EU_after, 0.555875, kTol);
  EXPECT_NEAR(w.records[0].P, 0.038, kTol);
  EXPECT_EQ(w.state.state, RobotState::Resting);
  EXPECT_EQ(w.last_action.charge_to, to_energy(0.555875));
  // then with nothing found m = 0 each round (dE > C), so E^L and C rise by 0.1:
  // E^U 0.755875, 0.955875, then 1.155875 -> EEE in round 3: retired, not resting
  ASSERT_TRUE(w.run_until([&] { return stop_one(p, w); }, 100000));
  ASSERT_EQ(w.records.size(), 4u);
  EXPECT_NEAR(w.records[1].EU_after, 0.755875, 1e-9);
  EXPECT_NEAR(w.records[2].EU_after, 0.955875, 1e-9);
  EXPECT_EQ(w.records[3].eee, 1);
  EXPECT_NEAR(w.records[3].EL_after, 0.453525, 1e-9);
  EXPECT_EQ(w.state.state, RobotState::Retired);
  EXPECT_FALSE(w.last_action.charge);
}

// Well with three robots: the stop waits until all are in EEE and in the nest at once, which
// the growing nest delay brings about.
TEST(MethodsRounds, WellSwarmStopsWhenAllWaitInTheNest) {
  const ControllerParams p = params_for("well");
  std::vector<ScriptedWorld> ws;
  for (int i = 0; i < 3; ++i) ws.emplace_back(p, std::vector<RoundScript>{{1, -1, 50 + 173 * i, 0}}, i);
  auto stop = [&] {
    ControllerState s[3];
    for (int i = 0; i < 3; ++i) s[i] = ws[i].state;
    return endgame_stop(p, s, 3);
  };
  bool all_eee_seen_before_stop = false;
  int64_t t = 0;
  for (; t < 200000 && !stop(); ++t) {
    for (auto& w : ws) w.step();
    bool all = true;
    for (auto& w : ws) all = all && w.state.eee;
    all_eee_seen_before_stop |= all && !stop();
  }
  ASSERT_LT(t, 200000);
  EXPECT_TRUE(all_eee_seen_before_stop);  // EEE alone is not the stop
  for (auto& w : ws) {
    EXPECT_TRUE(w.state.eee);
    EXPECT_TRUE(w.on_nest);
    EXPECT_EQ(w.state.state, RobotState::Charging);
  }
}

}  // namespace
}  // namespace battswarm
