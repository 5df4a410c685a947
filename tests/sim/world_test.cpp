// The ODE world: integrity over long runs, determinism, sensors and exact energy accounting.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/model.h"
#include "sim/placement.h"
#include "sim/sensors.h"
#include "sim/world.h"
#include "sim/scenarios.h"
#include "tests/method_test_names.h"

namespace battswarm {
namespace {

// the methods that start at the adaptive E^U (EL_init + C_init = 0.8)
bool adaptive_method(const std::string& m) {
  return m == "well" || m == "ill" || m == "null" || m == "labella+null" || m == "liu+null";
}

// No NaN, nobody outside the arena, nobody resting inside another robot.
void expect_sound(const Model& model, const World& w) {
  const RunConfig& c = model.config;
  const double r = c.robot.radius;
  EXPECT_EQ(w.physics->numerical_faults(), 0);
  for (int i = 0; i < model.robots; ++i) {
    const Pose2 p = w.physics->pose(i);
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw)) << "robot " << i;
    EXPECT_GE(p.x, r - 0.02) << "robot " << i;
    EXPECT_LE(p.x, c.arena.size_x - r + 0.02) << "robot " << i;
    EXPECT_GE(p.y, r - 0.02) << "robot " << i;
    EXPECT_LE(p.y, c.arena.size_y - r + 0.02) << "robot " << i;
  }
  int deep = 0;
  double worst = 0;
  for (int i = 0; i < model.robots; ++i)
    for (int j = i + 1; j < model.robots; ++j) {
      const Pose2 a = w.physics->pose(i), b = w.physics->pose(j);
      const double overlap = 2 * r - std::hypot(a.x - b.x, a.y - b.y);
      worst = std::max(worst, overlap);
      if (overlap > 0.02) ++deep;  // more than 2 cm of interpenetration is "inside"
    }
  EXPECT_EQ(deep, 0) << "worst overlap " << worst << " m";
}

TEST(World, PlanarSwarmOf256StaysSoundFor20000Ticks) {
  RunConfig c = scenario_arena(256, Fidelity::Planar, 11);
  c.stop.time_limit_s = 20000 / c.physics.control_hz;
  const Model model = make_model(c);
  World w = make_world(model);
  for (int t = 0; t < 20000; ++t) {
    step(model, w);
    if (t % 5000 == 4999) expect_sound(model, w);
  }
  EXPECT_EQ(w.tick, 20000);
  // robots really moved: the swarm spread out of the nest
  int away = 0;
  for (int i = 0; i < model.robots; ++i) away += in_nest(c.arena, w.pose[i].x, w.pose[i].y) ? 0 : 1;
  EXPECT_GT(away, 128);
}

TEST(World, FullSbotSwarmOf256StaysSound) {
  // the 3D multibody is ~30x costlier per tick; the same checks over fewer ticks
  RunConfig c = scenario_arena(256, Fidelity::Full, 12);
  const Model model = make_model(c);
  World w = make_world(model);
  for (int t = 0; t < 500; ++t) step(model, w);
  expect_sound(model, w);
  // upright: the chassis z axis still points up
  for (int i = 0; i < model.robots; ++i) {
    const Eigen::Vector3d up = w.physics->orientation(i) * Eigen::Vector3d::UnitZ();
    EXPECT_GT(up.z(), 0.9) << "robot " << i << " tipped over";
  }
}

TEST(World, FullSbotDrivesStraightAtCommandedSpeed) {
  RunConfig c = scenario_arena(1, Fidelity::Full, 3);
  const Model model = make_model(c);
  World w = make_world(model);
  const Pose2 start = w.physics->pose(0);
  for (int t = 0; t < 25; ++t) {  // 5 s at 0.1 m/s on both treels
    w.physics->set_drive(0, 0.1, 0.1);
    w.physics->step();
  }
  const Pose2 end = w.physics->pose(0);
  const double dist = std::hypot(end.x - start.x, end.y - start.y);
  EXPECT_NEAR(dist, 0.5, 0.05);
  EXPECT_NEAR(wrap_angle(end.yaw - start.yaw), 0.0, 0.05);
  // heading of travel matches the body heading
  EXPECT_NEAR(wrap_angle(std::atan2(end.y - start.y, end.x - start.x) - start.yaw), 0.0, 0.05);
}

TEST(World, PlanarTurnsInPlaceAtCommandedRate) {
  RunConfig c = scenario_arena(1, Fidelity::Planar, 3);
  const Model model = make_model(c);
  World w = make_world(model);
  const Pose2 start = w.physics->pose(0);
  // omega = (vr - vl) / wheel_base = 0.116 / 0.116 = 1 rad/s, for 1 s (5 ticks)
  for (int t = 0; t < 5; ++t) {
    w.physics->set_drive(0, -0.058, 0.058);
    w.physics->step();
  }
  const Pose2 end = w.physics->pose(0);
  EXPECT_NEAR(wrap_angle(end.yaw - start.yaw), 1.0, 5e-3);  // ODE's first-order rotation update
  EXPECT_NEAR(end.x, start.x, 1e-9);
  EXPECT_NEAR(end.y, start.y, 1e-9);
}

TEST(World, SameSeedSameStateTwiceInOneProcess) {
  const RunConfig c = scenario_foraging("baseline", 12, Fidelity::Planar, 5, 200);
  auto run = [&](const RunConfig& cfg) {
    const Model m = make_model(cfg);
    World w = make_world(m);
    run_to_end(m, w);
    return state_hash(w);
  };
  const uint64_t first = run(c);
  // a different run in between must not leak into the next one (ODE's global generator)
  run(scenario_foraging("null", 20, Fidelity::Full, 9, 20));
  EXPECT_EQ(run(c), first);
  RunConfig other = c;
  other.seed = 6;
  EXPECT_NE(run(other), first);
}

TEST(World, FullFidelityIsDeterministicToo) {
  const RunConfig c = scenario_foraging("well", 8, Fidelity::Full, 4, 30);
  auto run = [&] {
    const Model m = make_model(c);
    World w = make_world(m);
    run_to_end(m, w);
    return state_hash(w);
  };
  EXPECT_EQ(run(), run());
}

TEST(World, RobotsStartInTheNestFirst) {
  RunConfig c = scenario_arena(256, Fidelity::Planar, 1);
  const Model model = make_model(c);
  Rng rng(1, kEnvironmentStream);
  const std::vector<Pose2> p = place_robots(model, rng);
  ASSERT_EQ(p.size(), 256u);
  // a 1 m x 4 m nest holds about 1 / (0.156^2 * sqrt(3)/2) * 4 ~ 190 lattice points minus the
  // border; everything placed after the nest is full lies outside it, nearer ones first
  int inside = 0;
  for (const Pose2& q : p) inside += in_nest(c.arena, q.x, q.y) ? 1 : 0;
  EXPECT_GT(inside, 100);
  EXPECT_LT(inside, 256);
  for (int i = 0; i < inside; ++i) EXPECT_TRUE(in_nest(c.arena, p[i].x, p[i].y)) << i;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j)
      ASSERT_GE(std::hypot(p[i].x - p[j].x, p[i].y - p[j].y), 2 * c.robot.radius) << i << "," << j;
}

TEST(World, TooManyRobotsIsAnError) {
  RunConfig c = scenario_arena(100000, Fidelity::Planar, 1);
  const Model model = make_model(c);
  Rng rng(1, kEnvironmentStream);
  EXPECT_THROW(place_robots(model, rng), std::invalid_argument);
}

TEST(World, ResourcesFollowTheirDistribution) {
  for (const char* d : {"single_source", "uniform", "clusters", "powerlaw"}) {
    RunConfig c = scenario_arena(16, Fidelity::Planar, 2);
    c.resources.distribution = d;
    c.resources.on_field = 200;
    const Model model = make_model(c);
    World w = make_world(model);
    ASSERT_EQ(w.resources.size(), 200u) << d;
    for (const Resource& r : w.resources) {
      EXPECT_FALSE(in_nest(c.arena, r.x, r.y)) << d;
      EXPECT_GE(r.x, c.resources.wall_margin - 1e-9) << d;
      EXPECT_LE(r.x, c.arena.size_x - c.resources.wall_margin + 1e-9) << d;
      if (std::string(d) == "single_source") {
        EXPECT_GE(r.x, c.resources.band_x_min);
        EXPECT_LE(r.x, c.resources.band_x_max);
      }
    }
    if (std::string(d) == "clusters" || std::string(d) == "powerlaw") {
      // most resources lie within 3 sigma of some centre
      int near = 0;
      for (const Resource& r : w.resources)
        for (const Vec2& ctr : w.cluster_centres)
          if (std::hypot(r.x - ctr.x, r.y - ctr.y) < 3 * c.resources.cluster_sigma) {
            ++near;
            break;
          }
      EXPECT_GT(near, 170) << d;  // crowded clusters push a few draws into the tails
    }
  }
}

// A world with robots at chosen poses, for sensor tests (physics built at those poses).
World world_at(const Model& model, const std::vector<Pose2>& poses) {
  World w = make_world(model);
  w.physics = make_physics(model, poses, 1);
  w.pose = poses;
  return w;
}

TEST(Sensors, ProximityLightFloorAndResource) {
  RunConfig c = scenario_arena(2, Fidelity::Planar, 1);
  c.resources.on_field = 0;
  const Model model = make_model(c);
  // robot 0 at the nest centre facing +x; robot 1 0.2 m to its left (+y), hull gap 0.084 m
  World w = world_at(model, {{2.0, 3.0, 0.0}, {2.0, 3.2, 0.0}});
  w.resources.push_back({2.3, 3.0, -1, true});
  sense(model, w);
  const Readings& r = w.readings[0];
  EXPECT_TRUE(r.on_nest);
  ASSERT_EQ(r.proximity_count, 8);
  // sensor 2 points at +90 deg (2 * 45 deg)
  EXPECT_NEAR(r.proximity[2], 0.2 - 2 * c.robot.radius, 1e-6);
  for (int k : {0, 1, 3, 4, 5, 6, 7}) EXPECT_FLOAT_EQ(r.proximity[k], float(c.robot.proximity_range)) << k;
  EXPECT_TRUE(r.resource_seen);
  EXPECT_NEAR(r.resource_distance, 0.3, 1e-9);
  EXPECT_NEAR(r.resource_bearing, 0.0, 1e-9);
  EXPECT_FALSE(r.resource_in_reach);  // 0.3 m > radius + pickup range = 0.158 m
  // robot 1 sees robot 0 on its right (-90 deg -> sensor 6)
  EXPECT_NEAR(w.readings[1].proximity[6], 0.2 - 2 * c.robot.radius, 1e-6);
  // the light is straight below the nest light: bearing of the nest centre from robot 1 is -90 deg
  EXPECT_NEAR(w.readings[1].light_bearing, -M_PI / 2, 1e-9);
}

TEST(Sensors, WallsShowInTheRing) {
  RunConfig c = scenario_arena(1, Fidelity::Planar, 1);
  const Model model = make_model(c);
  // near the right wall, facing +y: the wall (at +x) is at -90 deg relative to the heading
  World w = world_at(model, {{c.arena.size_x - 0.1, 3.0, M_PI / 2}});
  sense(model, w);
  EXPECT_NEAR(w.readings[0].proximity[6], 0.1 - c.robot.radius, 1e-6);
  EXPECT_FALSE(w.readings[0].on_nest);
  EXPECT_NEAR(w.readings[0].light_bearing, M_PI / 2, 1e-3);  // nest is at -x = +90 deg from +y
}

TEST(Sensors, EncountersCountOncePerPairUntilApart) {
  RunConfig c = scenario_arena(2, Fidelity::Planar, 1);
  const Model model = make_model(c);
  World w = world_at(model, {{6.0, 3.0, 0.0}, {6.25, 3.0, 0.0}});  // 0.25 m < 0.266 m: onset
  sense(model, w);
  EXPECT_EQ(w.readings[0].encounters, 1);
  EXPECT_EQ(w.readings[1].encounters, 1);
  // still close: no new onset
  w.events.clear();
  sense(model, w);
  EXPECT_EQ(w.readings[0].encounters, 0);
  // 0.35 m apart: out of range but within the 0.4 m hysteresis; coming back does not count
  w.physics = make_physics(model, {{6.0, 3.0, 0.0}, {6.35, 3.0, 0.0}}, 1);
  sense(model, w);
  w.physics = make_physics(model, {{6.0, 3.0, 0.0}, {6.2, 3.0, 0.0}}, 1);
  w.events.clear();
  sense(model, w);
  EXPECT_EQ(w.readings[0].encounters, 0);
  // beyond 0.4 m re-arms the pair; the next approach counts again
  w.physics = make_physics(model, {{6.0, 3.0, 0.0}, {6.45, 3.0, 0.0}}, 1);
  sense(model, w);
  w.physics = make_physics(model, {{6.0, 3.0, 0.0}, {6.2, 3.0, 0.0}}, 1);
  w.events.clear();
  sense(model, w);
  EXPECT_EQ(w.readings[0].encounters, 1);
  // inside the nest an onset is not counted for that robot
  World n = world_at(model, {{2.0, 3.0, 0.0}, {2.2, 3.0, 0.0}});
  sense(model, n);
  EXPECT_EQ(n.readings[0].encounters, 0);
  EXPECT_EQ(n.events.encounters.size(), 1u);
}

TEST(Sensors, EncounterRangeIsItsOwnKey) {
  // 0.2 m between hulls: beyond the default 0.15 m onset, within a 0.25 m one; IR range unchanged
  RunConfig c = scenario_arena(2, Fidelity::Planar, 1);
  const double gap = 0.2, centres = 2 * c.robot.radius + gap;
  {
    const Model model = make_model(c);
    World w = world_at(model, {{6.0, 3.0, 0.0}, {6.0 + centres, 3.0, 0.0}});
    sense(model, w);
    EXPECT_EQ(w.readings[0].encounters, 0);
  }
  c.robot.encounter_range = 0.25;
  const Model model = make_model(c);
  EXPECT_DOUBLE_EQ(model.encounter_centre, 2 * c.robot.radius + 0.25);
  EXPECT_DOUBLE_EQ(model.proximity_centre, 2 * c.robot.radius + c.robot.proximity_range);
  World w = world_at(model, {{6.0, 3.0, 0.0}, {6.0 + centres, 3.0, 0.0}});
  sense(model, w);
  EXPECT_EQ(w.readings[0].encounters, 1);
  EXPECT_EQ(w.readings[1].encounters, 1);
  // the IR ring still sees nothing beyond its own 0.15 m
  for (int k = 0; k < c.robot.proximity_sensors; ++k)
    EXPECT_FLOAT_EQ(w.readings[0].proximity[k], float(c.robot.proximity_range)) << k;
}

class InitialBattery : public ::testing::TestWithParam<const char*> {};

TEST_P(InitialBattery, EveryMethodStartsAtTheGivenChargeCountedAsPutIn) {
  RunConfig c = scenario_foraging(GetParam(), 8, Fidelity::Planar, 5, 600);
  // -1: the method's own E^U (0.8 adaptive, 1 otherwise)
  const Model own = make_model(c);
  const World w0 = make_world(own);
  const Energy eu = adaptive_method(own.config.method) ? to_energy(0.8) : kFullBattery;
  EXPECT_EQ(w0.battery[0], eu);
  for (const double start : {0.5, 1.0}) {
    c.energy.initial_battery = start;
    const Model model = make_model(c);
    World w = make_world(model);
    for (int i = 0; i < model.robots; ++i) {
      EXPECT_EQ(w.battery[i], to_energy(start)) << "robot " << i;
      EXPECT_EQ(w.energy_in[i], to_energy(start)) << "robot " << i;
      EXPECT_EQ(w.ctrl[i].battery_at_leave, to_energy(start)) << "robot " << i;
    }
    // the thresholds stay the method's own: only the charge differs
    EXPECT_DOUBLE_EQ(w.ctrl[0].EU, w0.ctrl[0].EU);
    run_to_end(model, w);
    for (int i = 0; i < model.robots; ++i)
      EXPECT_EQ(w.energy_used[i] + w.battery[i], w.energy_in[i]) << "robot " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, InitialBattery,
                         ::testing::Values("baseline", "well", "ill", "null", "labella", "liu",
                                           "labella+null", "liu+null"),
                         [](const auto& info) { return method_test_name(info.param); });

TEST(World, ARobotLostWhileCarryingDropsTheResourceAtItsCentre) {
  RunConfig c = scenario_foraging("baseline", 1, Fidelity::Planar, 1, 100);
  c.resources.on_field = 0;
  const Model model = make_model(c);
  World w = world_at(model, {{6.0, 3.0, 0.0}});
  w.resources.push_back({6.1, 3.0, 0, true});
  w.carrying[0] = 0;
  w.ctrl[0].state = RobotState::Retreating;
  w.battery[0] = 1;  // one nano-battery: this tick's retreat cost empties it
  w.energy_in[0] = w.energy_used[0] + 1;
  step(model, w);
  ASSERT_TRUE(w.lost[0]);
  EXPECT_EQ(w.ctrl[0].state, RobotState::Lost);
  EXPECT_EQ(w.events.deaths.size(), 1u);
  const Pose2 p = w.physics->pose(0);
  EXPECT_EQ(w.resources[0].carrier, -1);
  EXPECT_EQ(w.carrying[0], -1);
  EXPECT_DOUBLE_EQ(w.resources[0].x, p.x);
  EXPECT_DOUBLE_EQ(w.resources[0].y, p.y);
  EXPECT_EQ(w.battery[0] + w.energy_used[0], w.energy_in[0]);
  // frozen where it stopped
  step(model, w);
  EXPECT_DOUBLE_EQ(w.physics->pose(0).x, p.x);
}

TEST(World, AFlatBatteryOnTheNestFloorIsNotLost) {
  RunConfig c = scenario_foraging("baseline", 1, Fidelity::Planar, 1, 100);
  c.baseline.retreat_below = 0;  // the authors' setting: search until the battery is empty
  const Model model = make_model(c);
  World w = world_at(model, {{2.0, 3.0, 0.0}});
  w.ctrl[0].state = RobotState::Searching;
  w.energy_in[0] -= w.battery[0] - 1;
  w.battery[0] = 1;
  step(model, w);
  EXPECT_FALSE(w.lost[0]);
  EXPECT_EQ(w.battery[0], 0);
  step(model, w);  // the controller sees an empty battery on the nest: it goes to charge
  EXPECT_EQ(w.ctrl[0].state, RobotState::Charging);
}

class EnergyAccounting : public ::testing::TestWithParam<const char*> {};

TEST_P(EnergyAccounting, UsedPlusLeftEqualsPutInExactlyPerRobot) {
  const RunConfig c = scenario_foraging(GetParam(), 16, Fidelity::Planar, 7, 1500);
  const Model model = make_model(c);
  World w = make_world(model);
  run_to_end(model, w);
  Energy total_used = 0;
  for (int i = 0; i < model.robots; ++i) {
    // integer energy units: the identity holds with no rounding at all
    EXPECT_EQ(w.energy_used[i] + w.battery[i], w.energy_in[i]) << "robot " << i;
    EXPECT_GE(w.battery[i], 0);
    total_used += w.energy_used[i];
  }
  EXPECT_GT(total_used, 0) << "the run used no energy";
  EXPECT_GT(w.collected, 0) << "nothing collected in 1500 s";
}

INSTANTIATE_TEST_SUITE_P(AllMethods, EnergyAccounting,
                         ::testing::Values("baseline", "well", "ill", "null", "labella", "liu",
                                           "labella+null", "liu+null"),
                         [](const auto& info) { return method_test_name(info.param); });

}  // namespace
}  // namespace battswarm
