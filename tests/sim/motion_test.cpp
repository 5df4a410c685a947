// Motion primitives: wheel speeds from heading changes, the IR obstacle vector, avoidance.
// Defaults: speed 0.15 m/s, wheel base 0.116 m, dt 0.2 s, max wheel 0.3 m/s, IR range 0.15 m.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/motion.h"

namespace battswarm {
namespace {

constexpr double kTol = 1e-9;

ControllerParams defaults() { return make_controller_params(RunConfig{}); }

Readings clear(const ControllerParams& p) {
  Readings r;
  r.proximity_count = 8;
  r.proximity.fill(float(p.proximity_range));
  return r;
}

TEST(Motion, WheelsForHeadingChange) {
  const ControllerParams p = defaults();
  // 0.1 rad in 0.2 s = 0.5 rad/s; each treel's share 0.5 * 0.116 / 2 = 0.029 m/s
  Wheels w = wheels_for(p, 0.15, 0.1);
  EXPECT_NEAR(w.left, 0.121, kTol);
  EXPECT_NEAR(w.right, 0.179, kTol);
  // 1 rad/tick: share 0.29, leaving 0.01 for forward speed under the 0.3 limit
  w = wheels_for(p, 0.15, 1.0);
  EXPECT_NEAR(w.left, -0.28, kTol);
  EXPECT_NEAR(w.right, 0.30, kTol);
  // 2 rad/tick: share 0.58 capped at 0.3, forward dropped, turning in place
  w = wheels_for(p, 0.15, -2.0);
  EXPECT_NEAR(w.left, 0.3, kTol);
  EXPECT_NEAR(w.right, -0.3, kTol);
}

TEST(Motion, ObstacleVectorWeightsByCloseness) {
  const ControllerParams p = defaults();
  Readings r = clear(p);
  EXPECT_NEAR(obstacle_vector(p, r).length(), 0.0, kTol);
  EXPECT_FALSE(obstacle_vector(p, r).ahead());
  r.proximity[0] = 0.075f;  // ahead, half the range: closeness 0.5
  r.proximity[2] = 0.0f;    // left (pi/2), touching: closeness 1
  const ObstacleVector o = obstacle_vector(p, r);
  EXPECT_NEAR(o.x, 0.5, 1e-7);
  EXPECT_NEAR(o.y, 1.0, 1e-7);
  EXPECT_TRUE(o.ahead());
}

TEST(Motion, AvoidanceTurnsAwayFromAnObstacleAhead) {
  const ControllerParams p = defaults();
  Readings r = clear(p);
  r.proximity[1] = 0.0f;  // front-left (pi/4), touching: |O| = 1
  // full strength: heading change -max_turn = -2*0.15/0.116*0.2, no forward speed -> in place,
  // clockwise: left +0.15, right -0.15
  const Wheels w = steer_towards(p, r, 0.0);
  EXPECT_NEAR(w.left, 0.15, kTol);
  EXPECT_NEAR(w.right, -0.15, kTol);
  r.proximity[1] = float(p.proximity_range);
  r.proximity[7] = 0.1125f;  // front-right (-pi/4), closeness 0.25: turn left, slow to 0.75 speed
  const Wheels w2 = steer_towards(p, r, 0.0);
  // heading change 0.25 * 0.51724 rad -> share 0.25 * 0.15 = 0.0375; forward 0.1125
  EXPECT_NEAR(w2.left, 0.1125 - 0.0375, 1e-7);
  EXPECT_NEAR(w2.right, 0.1125 + 0.0375, 1e-7);
}

TEST(Motion, ObstacleBehindIsIgnored) {
  const ControllerParams p = defaults();
  Readings r = clear(p);
  r.proximity[4] = 0.0f;  // directly behind
  const Wheels w = steer_towards(p, r, 0.0);
  EXPECT_NEAR(w.left, 0.15, kTol);
  EXPECT_NEAR(w.right, 0.15, kTol);
}

TEST(Motion, PhototaxisSteersTowardsTheLight) {
  const ControllerParams p = defaults();
  Readings r = clear(p);
  // 0.2 rad: turn it all this tick (1 rad/s -> share 0.058), forward 0.15*cos(0.2)
  r.light_bearing = 0.2;
  Wheels w = phototaxis(p, r);
  const double fwd = 0.15 * std::cos(0.2);
  EXPECT_NEAR(w.left, fwd - 0.058, kTol);
  EXPECT_NEAR(w.right, fwd + 0.058, kTol);
  // light to the left at pi/2: turn in place at the largest turn, 0.15 m/s per treel
  r.light_bearing = std::numbers::pi / 2;
  w = phototaxis(p, r);
  EXPECT_NEAR(w.left, -0.15, kTol);
  EXPECT_NEAR(w.right, 0.15, kTol);
  // approach uses the resource bearing the same way
  r.resource_bearing = -0.2;
  w = approach_resource(p, r);
  EXPECT_NEAR(w.left, fwd + 0.058, kTol);
  EXPECT_NEAR(w.right, fwd - 0.058, kTol);
}

TEST(Motion, RandomWalkWithoutNoiseGoesStraight) {
  RunConfig c;
  c.robot.heading_noise = 0.0;
  const ControllerParams p = make_controller_params(c);
  Rng rng(1, 0);
  const Wheels w = random_walk(p, clear(p), rng);
  EXPECT_NEAR(w.left, 0.15, kTol);
  EXPECT_NEAR(w.right, 0.15, kTol);
}

// Waiting robots wander on the nest floor and turn back to the light when they leave it.
TEST(Motion, NestWanderStaysOnTheNest) {
  RunConfig c;
  c.robot.heading_noise = 0.0;
  const ControllerParams p = make_controller_params(c);
  Rng rng(1, 0);
  Readings r = clear(p);
  r.light_bearing = std::numbers::pi / 2;
  r.on_nest = true;  // on the floor: the random walk, blind to the light
  Wheels w = nest_wander(p, r, rng);
  EXPECT_NEAR(w.left, 0.15, kTol);
  EXPECT_NEAR(w.right, 0.15, kTol);
  r.on_nest = false;  // drifted off: turn in place towards the light at pi/2
  w = nest_wander(p, r, rng);
  EXPECT_NEAR(w.left, -0.15, kTol);
  EXPECT_NEAR(w.right, 0.15, kTol);
}

}  // namespace
}  // namespace battswarm
