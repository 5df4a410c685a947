// Motion primitives: turn one tick of sensor readings into differential wheel speeds.
// Each primitive picks a heading change for this tick (rad) and a forward speed (m/s); the
// wheels follow from angular rate = heading change / dt. Obstacle avoidance follows the ARGoS
// footbot_foraging example: the IR readings are summed as vectors weighted by closeness, and
// when that obstacle vector points ahead the robot turns away from it and slows down.
#pragma once

#include "sim/controller.h"
#include "sim/rng.h"

namespace battswarm {

// Differential drive command.
struct Wheels {
  double left = 0.0;   // m/s
  double right = 0.0;  // m/s
};

// The summed IR obstacle vector in the robot frame (x ahead, y to the left). Each sensor adds
// closeness = 1 - distance / proximity_range (0 when nothing is seen, 1 at contact) along its
// bearing 2*pi*i/count.
struct ObstacleVector {
  double x = 0.0;
  double y = 0.0;
  double length() const;
  double bearing() const;  // rad, (-pi, pi]
  bool ahead() const;      // something is seen and it lies in the front half (|bearing| < pi/2)
};
ObstacleVector obstacle_vector(const ControllerParams& params, const Readings& readings);

// Largest heading change a tick can ask for: turning in place with the treels at +-speed.
double max_turn_per_tick(const ControllerParams& params);  // rad per tick

// Wheel speeds for a forward speed (m/s) and a heading change this tick (rad, counterclockwise
// positive). If a wheel would pass max_wheel_speed the forward part is cut first, so the turn
// is kept.
Wheels wheels_for(const ControllerParams& params, double forward, double heading_change);

// Searching without a target: correlated random walk (heading noise N(0, heading_noise) per
// tick) plus avoidance.
Wheels random_walk(const ControllerParams& params, const Readings& readings, Rng& rng);
// Steer towards a bearing (rad, relative to the heading) with avoidance; no noise. Used for
// phototaxis (light_bearing) and for approaching a seen resource (resource_bearing).
Wheels steer_towards(const ControllerParams& params, const Readings& readings, double bearing);
inline Wheels phototaxis(const ControllerParams& params, const Readings& readings) {
  return steer_towards(params, readings, readings.light_bearing);
}
inline Wheels approach_resource(const ControllerParams& params, const Readings& readings) {
  return steer_towards(params, readings, readings.resource_bearing);
}

// Waiting in the nest (Charging, Resting, Retired): the random walk while on the nest floor,
// phototaxis back when it drifts off. Ours: robots that stopped where they arrived walled off
// the nest's edge, and robots retreating behind them ran flat there (23 of 64 lost, Null).
Wheels nest_wander(const ControllerParams& params, const Readings& readings, Rng& rng);

}  // namespace battswarm
