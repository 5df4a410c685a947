// The forager state machine through scripted rounds (tests/sim/scripted_world.h), no physics.
// Defaults at 5 ticks/s: alpha_s 2.5e-4/tick, alpha_r 2.0e-4/tick, p 0.005, nest delay 100 ticks.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/controller.h"
#include "sim/method.h"
#include "tests/sim/scripted_world.h"

namespace battswarm {
namespace {

using testing::params_for;
using testing::RoundScript;
using testing::ScriptedWorld;

TEST(Controller, MethodNamesRoundTrip) {
  // every built-in name resolves through the registry to the method of that name
  for (const std::string& name : method_names()) EXPECT_EQ(method_name(params_for(name.c_str())), name);
  ASSERT_EQ(builtin_methods().size(), method_names().size());
  RunConfig c;
  c.method = "labella+liu";
  EXPECT_THROW(resolve_method(c), std::invalid_argument);
}

TEST(Controller, TickAndPickupCosts) {
  const ControllerParams p = params_for("baseline");
  // 0.00125 / 5 = 2.5e-4 and 0.001 / 5 = 2.0e-4 of a battery, in 1e-9 units
  EXPECT_EQ(tick_cost(p, RobotState::Searching), 250'000);
  EXPECT_EQ(tick_cost(p, RobotState::Retreating), 200'000);
  for (RobotState s : {RobotState::Collecting, RobotState::Charging, RobotState::Resting,
                       RobotState::Retired, RobotState::Lost})
    EXPECT_EQ(tick_cost(p, s), 0);
  EXPECT_EQ(pickup_cost(p), 5'000'000);
  EXPECT_EQ(p.nest_delay_ticks, 100);  // 20 s * 5
  EXPECT_EQ(p.tau_ticks, 50);          // 10 s * 5
  EXPECT_EQ(p.collect_ticks, 5);       // 1 s * 5

  const ControllerParams rw = params_for("random_walk");
  EXPECT_EQ(tick_cost(rw, RobotState::Searching), 0);
  EXPECT_EQ(tick_cost(rw, RobotState::Retreating), 0);
  EXPECT_EQ(pickup_cost(rw), 0);
}

TEST(Controller, StartingRules) {
  // own: the level times the method's own E^U (own at 1 is the spec); same and auto with a level:
  // the level for every method; baseline's E^U is 1, so there both rules agree
  const std::vector<std::pair<const char*, Energy>> spec = {
      {"baseline", kFullBattery}, {"well", 800'000'000}, {"null", 800'000'000}, {"labella", kFullBattery}, {"liu", kFullBattery}};
  for (const auto& [m, start] : spec) {
    RunConfig c;
    c.method = m;
    EXPECT_EQ(initial_battery(make_controller_params(c)), start) << m;
    c.energy.initial_rule = "own";
    c.energy.initial_battery = 1.0;
    EXPECT_EQ(initial_battery(make_controller_params(c)), start) << m;
    c.energy.initial_battery = 0.5;
    EXPECT_EQ(initial_battery(make_controller_params(c)), start / 2) << m;
    c.energy.initial_rule = "same";
    EXPECT_EQ(initial_battery(make_controller_params(c)), 500'000'000) << m;
    c.energy.initial_rule = "auto";
    EXPECT_EQ(initial_battery(make_controller_params(c)), 500'000'000) << m;
  }
}

TEST(Controller, InitialStates) {
  const ControllerParams b = params_for("baseline");
  EXPECT_EQ(initial_battery(b), kFullBattery);
  const ControllerState sb = initial_controller_state(b, 3);
  EXPECT_EQ(sb.state, RobotState::Searching);
  EXPECT_EQ(sb.robot, 3);
  EXPECT_DOUBLE_EQ(sb.EL, 0.3);  // retreat_below
  EXPECT_DOUBLE_EQ(sb.EU, 1.0);
  EXPECT_EQ(sb.nest_delay, 100);

  const ControllerParams w = params_for("well");
  EXPECT_EQ(initial_battery(w), to_energy(0.8));  // E^U = 0.3 + 0.5
  const ControllerState sw = initial_controller_state(w, 0);
  EXPECT_DOUBLE_EQ(sw.EL, 0.3);
  EXPECT_DOUBLE_EQ(sw.C, 0.5);
  EXPECT_DOUBLE_EQ(sw.EU, 0.8);
  EXPECT_FALSE(sw.eee);
  EXPECT_EQ(sw.battery_at_leave, to_energy(0.8));
}

// Baseline, no resource found: searching from a full battery, the robot retreats at the first
// tick that sees E < 0.3: after k searching ticks E = 1 - k*2.5e-4 < 0.3 <=> k > 2800, so k = 2801.
TEST(Controller, BaselineRetreatsBelowThresholdThenChargesFull) {
  ScriptedWorld w(params_for("baseline"), {RoundScript{1, -1, 50, 0}});
  int charging_ticks = 0;
  int64_t retreat_tick = -1;
  while (w.records.empty() && w.tick < 10000) {
    const int64_t t = w.tick;
    w.step();
    if (w.state.state == RobotState::Retreating && retreat_tick < 0) retreat_tick = t;
    if (w.state.state == RobotState::Charging) ++charging_ticks;
  }
  EXPECT_EQ(retreat_tick, 2801);
  ASSERT_EQ(w.records.size(), 1u);
  const RoundRecord& r = w.records[0];
  // 50 retreating ticks (2801..2850), arrival seen at tick 2851; 100 charging ticks 2851..2950;
  // the round ends at tick 2951
  EXPECT_EQ(charging_ticks, 100);
  EXPECT_EQ(w.tick, 2952);
  EXPECT_EQ(r.round, 0);
  EXPECT_DOUBLE_EQ(r.t_leave_s, 0.0);
  EXPECT_DOUBLE_EQ(r.t_return_s, 2851 * 0.2);
  EXPECT_EQ(r.f, 0);
  EXPECT_EQ(r.v, 0);
  // dE = 2801*2.5e-4 + 50*2e-4 = 0.70025 + 0.01
  EXPECT_DOUBLE_EQ(r.dE, 0.71025);
  EXPECT_DOUBLE_EQ(r.EL_before, 0.3);
  EXPECT_DOUBLE_EQ(r.EL_after, 0.3);
  EXPECT_DOUBLE_EQ(r.EU_after, 1.0);
  EXPECT_EQ(r.eee, 0);
  EXPECT_DOUBLE_EQ(r.nest_delay_s, 20.0);
  // charged back to 1 and left at once; the leave tick already cost one search tick
  EXPECT_TRUE(w.last_action.charge);
  EXPECT_EQ(w.last_action.charge_to, kFullBattery);
  EXPECT_EQ(w.energy_in, to_energy(0.71025));
  EXPECT_EQ(w.state.state, RobotState::Searching);
  EXPECT_EQ(w.state.leave_tick, 2951);
  EXPECT_EQ(w.state.battery_at_leave, kFullBattery);
  EXPECT_EQ(w.battery, kFullBattery - 250'000);
  EXPECT_EQ(w.energy_initial + w.energy_in, w.energy_used + w.battery);
}

// Baseline with a resource in reach after 10 searching ticks off the nest.
TEST(Controller, BaselineCollectsAndDelivers) {
  ScriptedWorld w(params_for("baseline"), {RoundScript{1, 10, 20, 0}});
  std::vector<RobotState> states;
  while (w.records.empty() && w.tick < 1000) {
    w.step();
    states.push_back(w.state.state);
  }
  // ticks 0..10 searching (tick 0 leaves the nest floor), 11..15 collecting with the pick-up
  // asked at 15, 16..35 retreating, 36 arrival (drop), 36..135 charging, 136 leaves
  for (int t = 0; t <= 10; ++t) EXPECT_EQ(states[t], RobotState::Searching) << t;
  for (int t = 11; t <= 15; ++t) EXPECT_EQ(states[t], RobotState::Collecting) << t;
  for (int t = 16; t <= 35; ++t) EXPECT_EQ(states[t], RobotState::Retreating) << t;
  for (int t = 36; t <= 135; ++t) EXPECT_EQ(states[t], RobotState::Charging) << t;
  ASSERT_EQ(states.size(), 137u);
  EXPECT_EQ(states[136], RobotState::Searching);
  const RoundRecord& r = w.records[0];
  EXPECT_EQ(r.f, 1);
  EXPECT_EQ(w.collected, 1);
  EXPECT_FALSE(w.carrying);
  // dE = 11 search ticks * 2.5e-4 + p 0.005 + 20 retreat ticks * 2e-4 = 0.00275 + 0.005 + 0.004
  EXPECT_DOUBLE_EQ(r.dE, 0.01175);
  EXPECT_DOUBLE_EQ(r.t_return_s, 36 * 0.2);
  EXPECT_EQ(w.state.resources_delivered, 1);
  EXPECT_EQ(w.energy_initial + w.energy_in, w.energy_used + w.battery);
}

// A Collecting that fails its draw goes back to Searching and tries again.
TEST(Controller, FailedCollectionReturnsToSearching) {
  RunConfig c;
  c.method = "baseline";
  c.adaptive.collect_success = 0.0;
  ScriptedWorld w(make_controller_params(c), {RoundScript{1, 0, 5, 0}});
  bool saw_collecting = false, back_to_search = false;
  for (int i = 0; i < 50; ++i) {
    const RobotState before = w.state.state;
    w.step();
    EXPECT_FALSE(w.last_action.pickup);
    saw_collecting |= w.state.state == RobotState::Collecting;
    back_to_search |= before == RobotState::Collecting && w.state.state == RobotState::Searching;
  }
  EXPECT_TRUE(saw_collecting);
  EXPECT_TRUE(back_to_search);
  EXPECT_EQ(w.collected, 0);
}

// On the nest and below the threshold while Searching: straight to Charging, never Retreating.
TEST(Controller, BelowThresholdOnNestChargesWithoutLeaving) {
  ScriptedWorld w(params_for("baseline"), {RoundScript{1'000'000, -1, 50, 0}});
  bool retreated = false;
  while (w.state.state != RobotState::Charging && w.tick < 10000) {
    w.step();
    retreated |= w.state.state == RobotState::Retreating;
  }
  EXPECT_FALSE(retreated);
  EXPECT_TRUE(w.on_nest);
  EXPECT_EQ(w.tick, 2802);  // the tick 2801 step saw E = 0.29975 < 0.3 on the nest
  EXPECT_EQ(w.state.return_tick, 2801);
}

// With retreat_below = 0 (authors' code) the baseline runs flat: 1 / 2.5e-4 = 4000 search
// ticks, then the step at tick 4000 sees 0 outside the nest and the robot is Lost for good.
TEST(Controller, LostAtEmptyBatteryOutsideTheNest) {
  RunConfig c;
  c.method = "baseline";
  c.baseline.retreat_below = 0.0;
  ScriptedWorld w(make_controller_params(c), {RoundScript{1, -1, 50, 0}});
  w.run_until([&] { return w.state.state == RobotState::Lost; }, 10000);
  EXPECT_EQ(w.state.state, RobotState::Lost);
  EXPECT_EQ(w.tick, 4001);
  EXPECT_EQ(w.battery, 0);
  for (int i = 0; i < 20; ++i) {
    const Action a = w.step();
    EXPECT_EQ(w.state.state, RobotState::Lost);
    EXPECT_EQ(a.v_left, 0.0);
    EXPECT_EQ(a.v_right, 0.0);
    EXPECT_FALSE(a.charge || a.pickup || a.round_ended);
  }
  EXPECT_EQ(w.energy_used, kFullBattery);
  EXPECT_TRUE(w.records.empty());
}

// RandomWalk: searching forever, moving, never collecting, free of charge.
TEST(Controller, RandomWalkWandersForFree) {
  const ControllerParams p = params_for("random_walk");
  ControllerState s = initial_controller_state(p, 0);
  Rng rng(7, 0);
  Readings r;
  r.resource_seen = r.resource_in_reach = true;
  r.battery = initial_battery(p);
  r.proximity.fill(float(p.proximity_range));
  double sum_turn = 0.0, sum_turn2 = 0.0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    r.tick = i;
    const Action a = control_step(p, r, s, rng);
    EXPECT_EQ(s.state, RobotState::Searching);
    EXPECT_FALSE(a.pickup || a.drop || a.charge || a.round_ended);
    EXPECT_NEAR((a.v_left + a.v_right) / 2, p.speed, 1e-12);
    // heading change this tick = (v_r - v_l) / wheel_base * dt
    const double turn = (a.v_right - a.v_left) / p.wheel_base * p.dt;
    sum_turn += turn;
    sum_turn2 += turn * turn;
  }
  // the heading noise is N(0, 0.1) per tick: the sample sd is within 5% of 0.1
  const double mean = sum_turn / n;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum_turn2 / n - mean * mean), 0.1, 0.005);
}

TEST(Controller, EndgameStopNeverForNonAdaptiveMethods) {
  for (const char* m : {"baseline", "labella", "liu", "random_walk"}) {
    const ControllerParams p = params_for(m);
    ControllerState s = initial_controller_state(p, 0);
    s.eee = true;
    s.state = RobotState::Retired;
    EXPECT_FALSE(endgame_stop(p, &s, 1)) << m;
  }
}

}  // namespace
}  // namespace battswarm
