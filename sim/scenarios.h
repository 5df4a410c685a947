// Named scenarios shared by tests, benchmarks and examples (style.md principle 9), so that all
// three exercise the same worlds.
#pragma once

#include <string>

#include "sim/config.h"
#include "sim/model.h"

namespace battswarm {

// The paper's arena with `robots` random walkers (no energy, no foraging): for arena tests.
RunConfig scenario_arena(int robots, Fidelity fidelity, uint64_t seed);

// The paper's foraging task with a method, swarm size and time limit (s).
RunConfig scenario_foraging(const std::string& method, int robots, Fidelity fidelity,
                            uint64_t seed, double time_limit_s);

// Random walkers in an arena grown with the swarm so that the density stays that of 64 robots
// in the paper's 12 m x 6 m arena (the nest scales with it): for cost-versus-N benchmarks.
RunConfig scenario_constant_density(int robots, Fidelity fidelity, uint64_t seed);

// Random walkers scattered over an arena of the paper's 2:1 shape whose area gives `robots_per_m2`
// (the nest scales with it; an arena never shrinks below the paper's): issue 9's scaling measure
// at 0.25 robots/m2 (256 robots on 45 m x 23 m, 1024 on 91 m x 45 m).
RunConfig scenario_density(int robots, Fidelity fidelity, uint64_t seed, double robots_per_m2);

}  // namespace battswarm
