#include "sim/motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace battswarm {

double ObstacleVector::length() const { return std::hypot(x, y); }
double ObstacleVector::bearing() const { return std::atan2(y, x); }
namespace {
// ahead()'s two tests, shared with avoid(), which has the length and bearing at hand
bool seen(double length) { return length > 1e-9; }
bool in_front(double bearing) { return std::abs(bearing) < std::numbers::pi / 2; }
}  // namespace

bool ObstacleVector::ahead() const { return seen(length()) && in_front(bearing()); }

namespace {

// Unit vectors of an n-sensor ring, sensor i at 2 pi i / n: one table per ring size, built once
struct SensorDirections {
  std::array<std::array<double, kMaxProximitySensors>, kMaxProximitySensors + 1> cos{}, sin{};
  SensorDirections() {
    for (int n = 1; n <= kMaxProximitySensors; ++n)
      for (int i = 0; i < n; ++i) {
        const double b = 2.0 * std::numbers::pi * i / n;
        cos[n][i] = std::cos(b);
        sin[n][i] = std::sin(b);
      }
  }
};

}  // namespace

ObstacleVector obstacle_vector(const ControllerParams& params, const Readings& readings) {
  static const SensorDirections directions;
  ObstacleVector o;
  const int n = std::clamp(readings.proximity_count, 0, kMaxProximitySensors);
  for (int i = 0; i < n; ++i) {
    // closeness: 0 at the edge of the IR range, 1 touching
    const double closeness =
        std::clamp(1.0 - double(readings.proximity[i]) / params.proximity_range, 0.0, 1.0);
    if (closeness == 0) continue;  // adds nothing: the sum is the same without it
    o.x += closeness * directions.cos[n][i];
    o.y += closeness * directions.sin[n][i];
  }
  return o;
}

double max_turn_per_tick(const ControllerParams& params) {
  return 2.0 * params.speed / params.wheel_base * params.dt;
}

Wheels wheels_for(const ControllerParams& params, double forward, double heading_change) {
  const double omega = heading_change / params.dt;  // rad/s
  const double limit = params.max_wheel_speed;
  double half = omega * params.wheel_base / 2.0;  // m/s, each treel's share of the turn
  // keep the turn, give up forward speed first
  if (std::abs(half) >= limit) {
    half = std::copysign(limit, half);
    forward = 0.0;
  } else {
    const double room = limit - std::abs(half);
    forward = std::clamp(forward, -room, room);
  }
  return {forward - half, forward + half};
}

namespace {

// Turn away from an obstacle ahead, harder and slower the closer it is. Returns false when
// nothing is ahead.
bool avoid(const ControllerParams& params, const ObstacleVector& o, double& forward,
           double& heading_change) {
  // o.ahead(), keeping the length and bearing it computes
  const double length = o.length();
  if (!seen(length)) return false;
  const double bearing = o.bearing();
  if (!in_front(bearing)) return false;
  const double strength = std::min(1.0, length);
  // obstacle on the left (bearing >= 0) -> turn right (clockwise, negative)
  const double side = bearing >= 0.0 ? 1.0 : -1.0;
  heading_change = -side * params.avoid_gain * strength * max_turn_per_tick(params);
  forward = params.speed * (1.0 - strength);
  return true;
}

}  // namespace

Wheels random_walk(const ControllerParams& params, const Readings& readings, Rng& rng) {
  // draw the noise every tick so the stream does not depend on what the IR saw
  const double noise = rng.normal(0.0, params.heading_noise);
  double forward = params.speed;
  double turn = 0.0;
  avoid(params, obstacle_vector(params, readings), forward, turn);
  return wheels_for(params, forward, turn + noise);
}

Wheels steer_towards(const ControllerParams& params, const Readings& readings, double bearing) {
  double forward = 0.0;
  double turn = 0.0;
  if (!avoid(params, obstacle_vector(params, readings), forward, turn)) {
    const double max_turn = max_turn_per_tick(params);
    turn = std::clamp(bearing, -max_turn, max_turn);
    // turn on the spot towards a target behind, drive on when it is ahead
    forward = params.speed * std::max(0.0, std::cos(bearing));
  }
  return wheels_for(params, forward, turn);
}

Wheels nest_wander(const ControllerParams& params, const Readings& readings, Rng& rng) {
  if (readings.on_nest) return random_walk(params, readings, rng);
  return phototaxis(params, readings);
}

}  // namespace battswarm
