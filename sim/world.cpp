// Building a world: robot placement, resource spawning, snapshots, totals and the state hash.
#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "sim/placement.h"

namespace battswarm {

const char* stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::AllCollected: return "all_collected";
    case StopReason::AllLost: return "all_lost";
    case StopReason::Endgame: return "endgame";
    case StopReason::TimeLimit: return "time_limit";
  }
  return "?";
}

World make_world(const Model& model, StopPoll stop) {
  const RunConfig& c = model.config;
  const int n = model.robots;
  World w;
  w.env_rng = Rng(c.seed, kEnvironmentStream);
  w.pose = place_robots(model, w.env_rng, stop);
  w.ctrl.resize(n);
  w.readings.resize(n);
  w.actions.resize(n);
  w.rng.reserve(n);
  w.battery.resize(n);
  w.energy_in.resize(n);
  w.energy_used.assign(n, 0);
  w.carrying.assign(n, -1);
  w.delivered.assign(n, 0);
  w.lost.assign(n, 0);
  w.on_nest.assign(n, 0);
  w.xs.resize(n);
  w.ys.resize(n);
  for (int i = 0; i < n; ++i) {
    w.rng.emplace_back(c.seed, uint64_t(i));
    w.ctrl[i] = initial_controller_state(model.controller, i);
    const Energy start = initial_battery(model.controller, w.ctrl[i]);  // a policy may start robots apart
    w.battery[i] = start;
    w.energy_in[i] = start;  // the first charge counts as energy put in
    w.energy_start += start;
    w.xs[i] = w.pose[i].x;
    w.ys[i] = w.pose[i].y;
  }
  // grid cells span the longer of the two neighbour queries (IR sensing, encounter onset), with
  // up to 16 cells per robot so that a robot in a crowded nest scans few robots out of range
  const double query = std::max(model.proximity_centre, model.encounter_centre);
  w.grid.reset(c.arena.size_x, c.arena.size_y, std::max(query, 0.1), n, 16);
  w.grid.build(w.xs.data(), w.ys.data(), n);
  Rng ode_rng(c.seed, kOdeSeedStream);
  w.physics = make_physics(model, w.pose, static_cast<unsigned long>(ode_rng.next() >> 1));
  if (stop && stop()) throw BuildStopped();
  init_resource_layout(model, w);
  spawn_initial_resources(model, w, stop);
  return w;
}

Snapshot snapshot(const Model& model, const World& w) {
  Snapshot s;
  s.tick = w.tick;
  s.time_s = double(w.tick) * model.dt;
  s.resources_collected = w.collected;
  s.method = model.config.method;
  const int n = int(w.pose.size());
  s.robots.resize(n);
  Energy used = 0;
  for (int i = 0; i < n; ++i) {
    RobotSnapshot& r = s.robots[i];
    r.position = w.physics->position3(i);
    r.orientation = w.physics->orientation(i);
    r.state = w.lost[i] ? RobotState::Lost : w.ctrl[i].state;
    r.battery = to_fraction(w.battery[i]);
    r.EU = w.ctrl[i].EU;
    r.carrying = w.carrying[i] >= 0;
    used += w.energy_used[i];
    s.robots_alive += w.lost[i] ? 0 : 1;
  }
  s.energy_used = to_fraction(used);
  const double size = model.config.resources.size;
  for (const Resource& res : w.resources) {
    if (!res.active) continue;
    ResourceSnapshot rs;
    if (res.carrier >= 0) {
      // held in front of the carrier's gripper, off the floor
      const Pose2 p = w.physics->pose(res.carrier);  // the pose its robot is drawn at
      const double reach = model.config.robot.radius + 0.5 * size;
      rs.position = {p.x + reach * std::cos(p.yaw), p.y + reach * std::sin(p.yaw), 0.06 + size / 2};
      rs.carried = true;
    } else {
      rs.position = {res.x, res.y, size / 2};
    }
    s.resources.push_back(rs);
  }
  return s;
}

EnergyTotals energy_totals(const World& w) {
  EnergyTotals t;
  for (size_t i = 0; i < w.battery.size(); ++i) {
    t.in += w.energy_in[i];
    t.used += w.energy_used[i];
    t.left += w.battery[i];
  }
  return t;
}

uint64_t state_hash(const World& w) {
  // FNV-1a over the bytes of every observable value, in index order
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, size_t len) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < len; ++k) h = (h ^ p[k]) * 1099511628211ull;
  };
  mix(&w.tick, sizeof w.tick);
  for (size_t i = 0; i < w.pose.size(); ++i) {
    mix(&w.pose[i], sizeof(Pose2));
    mix(&w.battery[i], sizeof(Energy));
    mix(&w.energy_in[i], sizeof(Energy));
    const auto st = uint8_t(w.ctrl[i].state);
    mix(&st, 1);
    mix(&w.carrying[i], sizeof(int));
  }
  for (const Resource& r : w.resources) {
    mix(&r.x, sizeof r.x);
    mix(&r.y, sizeof r.y);
    mix(&r.carrier, sizeof r.carrier);
    const char a = r.active;
    mix(&a, 1);
  }
  mix(&w.collected, sizeof w.collected);
  return h;
}

}  // namespace battswarm
