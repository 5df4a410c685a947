// Synthetic snapshot: spread robots in every state, some carrying, one lost.
#include "render/demo_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/rng.h"

namespace battswarm {

Snapshot demo_snapshot(const RunConfig& cfg, int robots, uint64_t seed) {
  Rng rng(seed, kEnvironmentStream);
  Snapshot s;
  s.tick = 6000;
  s.time_s = 1200.0;
  s.method = cfg.method;
  const double sx = cfg.arena.size_x, sy = cfg.arena.size_y;
  // a grid of cells with the arena's aspect ratio, one robot per cell, jittered
  const int cols = std::max(1, int(std::ceil(std::sqrt(robots * sx / sy))));
  const int rows = (robots + cols - 1) / cols;
  const double cw = (sx - 0.6) / cols, ch = (sy - 0.6) / rows;
  int alive = 0, carrying = 0;
  for (int i = 0; i < robots; ++i) {
    RobotSnapshot r;
    const int cx = i % cols, cy = i / cols;
    r.position = {0.3 + (cx + 0.5) * cw + rng.uniform(-0.25, 0.25) * cw,
                  0.3 + (cy + 0.5) * ch + rng.uniform(-0.25, 0.25) * ch, 0.5 * cfg.robot.height};
    const double yaw = rng.uniform(-std::numbers::pi, std::numbers::pi);
    r.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    r.state = RobotState(i % (kNumStates - 1));  // Lost only where set below
    r.battery = double((i * 37) % 101) / 100.0;
    r.carrying = i % 5 == 1;
    if (i == 3) {
      r.state = RobotState::Lost;
      r.battery = 0.0;
      r.carrying = false;
    }
    alive += r.state != RobotState::Lost;
    if (r.carrying) {
      ResourceSnapshot c;
      c.position = r.position;
      c.carried = true;
      s.resources.push_back(c);
      ++carrying;
    }
    s.robots.push_back(r);
  }
  const double a = cfg.resources.size, m = cfg.resources.wall_margin;
  for (int k = 0; k < cfg.resources.on_field; ++k) {
    ResourceSnapshot q;
    q.position = {rng.uniform(cfg.resources.band_x_min, cfg.resources.band_x_max),
                  rng.uniform(m, sy - m), 0.5 * a};
    s.resources.push_back(q);
  }
  s.robots_alive = alive;
  s.resources_collected = 37 + carrying;
  s.energy_used = 0.013 * robots * 7.5;
  return s;
}

}  // namespace battswarm
