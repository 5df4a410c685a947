// A deterministic synthetic world state for render tests, the golden image and the render
// benchmark (one scenario builder shared by all three; style.md principle 9).
#pragma once

#include <cstdint>

#include "sim/config.h"
#include "sim/snapshot.h"

namespace battswarm {

// `robots` robots on a jittered grid over the arena, states cycling through every RobotState
// (so every LED colour shows), batteries spread over [0, 1], every fifth robot carrying, robot
// 3 (when present) Lost with battery 0; cfg.resources.on_field free resources in the source band.
Snapshot demo_snapshot(const RunConfig& cfg, int robots, uint64_t seed = 1);

}  // namespace battswarm
