#include "sim/sensors.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "sim/placement.h"
#include "sim/world.h"

namespace battswarm {

double wrap_angle(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a <= 0) a += 2 * M_PI;
  return a - M_PI;
}

namespace {

uint64_t pair_key(int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); }

// The IR sensor whose direction is nearest to `bearing` (relative to the heading).
int sector(double bearing, int count) {
  const double step = 2 * M_PI / count;
  int k = int(std::lround(bearing / step)) % count;
  return k < 0 ? k + count : k;
}

}  // namespace

void sense(const Model& model, World& w) {
  const RunConfig& c = model.config;
  const int n = model.robots;
  const double r = c.robot.radius, range = c.robot.proximity_range;
  const int count = c.robot.proximity_sensors;
  const double sx = c.arena.size_x, sy = c.arena.size_y;
  for (int i = 0; i < n; ++i) {
    w.pose[i] = w.physics->pose(i);
    w.xs[i] = w.pose[i].x;
    w.ys[i] = w.pose[i].y;
  }
  w.grid.build(w.xs.data(), w.ys.data(), n);
  // the free resources (on the floor, not carried), in index order, read by every robot below
  struct Free {
    double x, y;
  };
  std::vector<Free> free;
  free.reserve(w.resources.size());
  for (const Resource& res : w.resources)
    if (res.active && res.carrier < 0) free.push_back({res.x, res.y});
  const double prox2 = model.proximity_centre * model.proximity_centre;
  const double enc2 = model.encounter_centre * model.encounter_centre;
  for (int i = 0; i < n; ++i) {
    Readings& rd = w.readings[i];
    const Pose2& p = w.pose[i];
    rd.tick = w.tick;
    rd.battery = w.battery[i];
    rd.carrying = w.carrying[i] >= 0;
    rd.encounters = 0;
    rd.on_nest = in_nest(c.arena, p.x, p.y);
    w.on_nest[i] = rd.on_nest;
    // light sensor: bearing of the nest light, straight above the nest centre
    rd.light_bearing = wrap_angle(std::atan2(c.arena.nest_center.y - p.y, c.arena.nest_center.x - p.x) - p.yaw);
    // IR ring: each obstacle within range shows in the sensor pointing nearest to it
    rd.proximity_count = count;
    std::fill(rd.proximity.begin(), rd.proximity.begin() + count, float(range));
    auto see = [&](double bearing, double dist) {
      float& s = rd.proximity[sector(wrap_angle(bearing - p.yaw), count)];
      s = std::min(s, float(std::max(0.0, dist)));
    };
    w.grid.for_each_near(p.x, p.y, [&](int j) {
      if (j == i) return;
      const double dx = w.xs[j] - p.x, dy = w.ys[j] - p.y, dd = dx * dx + dy * dy;
      if (dd < prox2) see(std::atan2(dy, dx), std::sqrt(dd) - 2 * r);
      // encounter onset, once per pair until their centres are encounter_reset apart
      if (j > i && dd < enc2 && !w.engaged.count(pair_key(i, j))) {
        w.engaged.insert(pair_key(i, j));
        w.events.encounters.push_back({i, j});
      }
    });
    if (p.x - r < range) see(M_PI, p.x - r);
    if (sx - p.x - r < range) see(0, sx - p.x - r);
    if (p.y - r < range) see(-M_PI / 2, p.y - r);
    if (sy - p.y - r < range) see(M_PI / 2, sy - p.y - r);
    // resource detector: nearest free resource within sensor range
    rd.resource_seen = rd.resource_in_reach = false;
    double best = c.robot.resource_sensor_range;
    const Free* nearest = nullptr;
    for (const Free& res : free) {
      const double dx = res.x - p.x, dy = res.y - p.y;
      if (dx * dx + dy * dy >= best * best) continue;
      best = std::sqrt(dx * dx + dy * dy);
      nearest = &res;
    }
    if (nearest) {
      rd.resource_seen = true;
      rd.resource_distance = best;
      rd.resource_bearing = wrap_angle(std::atan2(nearest->y - p.y, nearest->x - p.x) - p.yaw);
    }
    rd.resource_in_reach = rd.resource_seen && rd.resource_distance <= model.reach_centre;
  }
  // encounters count for a robot only while it is outside the nest
  for (const TickEvents::Pair& e : w.events.encounters) {
    if (!w.on_nest[e.a]) ++w.readings[e.a].encounters;
    if (!w.on_nest[e.b]) ++w.readings[e.b].encounters;
  }
  // re-arm pairs whose centres are now more than encounter_reset apart
  const double reset2 = c.robot.encounter_reset * c.robot.encounter_reset;
  std::erase_if(w.engaged, [&](uint64_t key) {
    const int a = int(key >> 32), b = int(key & 0xffffffffu);
    const double dx = w.xs[a] - w.xs[b], dy = w.ys[a] - w.ys[b];
    return dx * dx + dy * dy > reset2;
  });
}

}  // namespace battswarm
