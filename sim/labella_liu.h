// The comparison methods' own rules (docs/paper-reading.md, "The comparison methods"): Labella's
// leave probability and Liu's searching-time limit, each updated once per round.
#pragma once

#include <cstdint>

#include "sim/config.h"

namespace battswarm {

// Labella: the probability of leaving the nest per tick, and the run of equal outcomes.
struct LabellaState {
  double P = 0.033;
  int successes = 0;  // consecutive successful rounds, including the last one
  int failures = 0;   // consecutive failed rounds, including the last one
};
// After a success P += s*delta (s = consecutive successes, this one included), after a failure
// P -= g*delta (g likewise); then P is clamped to [P_min, P_max].
LabellaState labella_update(const LabellaConfig& config, const LabellaState& before, bool success);

// Liu: T_s <- T_s - step_v*v + step_f*f - step_nf*(1-f), clamped to [Ts_min, Ts_max] (s).
double liu_update(const LiuConfig& config, double Ts_s, int v, int f);
// Ticks of searching a limit of Ts_s allows: Searching turns to Retreating once this many
// ticks have been spent searching this round.
int64_t liu_limit_ticks(double Ts_s, double dt);

}  // namespace battswarm
