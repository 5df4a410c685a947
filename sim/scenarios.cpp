#include "sim/scenarios.h"

#include <algorithm>
#include <cmath>

namespace battswarm {

RunConfig scenario_arena(int robots, Fidelity fidelity, uint64_t seed) {
  RunConfig c;
  c.seed = seed;
  c.method = "random_walk";
  c.swarm.size = robots;
  c.swarm.fidelity = fidelity == Fidelity::Full ? "full" : "planar";
  return c;
}

RunConfig scenario_foraging(const std::string& method, int robots, Fidelity fidelity,
                            uint64_t seed, double time_limit_s) {
  RunConfig c = scenario_arena(robots, fidelity, seed);
  c.method = method;
  c.stop.time_limit_s = time_limit_s;
  return c;
}

namespace {

// Random walkers scattered over the paper's arena grown by `scale` (the nest with it).
RunConfig scattered_in_scaled_arena(int robots, Fidelity fidelity, uint64_t seed, double scale) {
  RunConfig c = scenario_arena(robots, fidelity, seed);
  c.arena.size_x *= scale;
  c.arena.size_y *= scale;
  c.arena.nest_center = {c.arena.nest_center.x * scale, c.arena.nest_center.y * scale};
  c.arena.nest_size = {c.arena.nest_size.x * scale, c.arena.nest_size.y * scale};
  c.swarm.placement = "scatter";
  c.swarm.scatter_min = {0.0, 0.0};
  c.swarm.scatter_max = {c.arena.size_x, c.arena.size_y};
  return c;
}

}  // namespace

RunConfig scenario_constant_density(int robots, Fidelity fidelity, uint64_t seed) {
  return scattered_in_scaled_arena(robots, fidelity, seed, std::sqrt(std::max(1.0, robots / 64.0)));
}

RunConfig scenario_density(int robots, Fidelity fidelity, uint64_t seed, double robots_per_m2) {
  const RunConfig paper;
  const double area = paper.arena.size_x * paper.arena.size_y;
  return scattered_in_scaled_arena(robots, fidelity, seed, std::sqrt(std::max(1.0, robots / robots_per_m2 / area)));
}

}  // namespace battswarm
