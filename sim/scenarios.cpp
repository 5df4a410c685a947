#include "sim/scenarios.h"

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

}  // namespace battswarm
