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

}  // namespace battswarm
