#include "sim/adaptive_battery.h"

#include <algorithm>

namespace battswarm {

namespace {

// "reaches" comparisons tolerate rounding in sums such as 0.7 + 0.3
constexpr double kReach = 1e-12;

// E^L into [EL_min, 1 - C_min]; the upper bound wins if a config makes the two cross
double clamp_EL(const AdaptiveConfig& c, double EL) {
  return std::min(std::max(EL, c.EL_min), 1.0 - c.C_min);
}

// Eq. 6 and the critical point, on clamped E^L and C
Thresholds close(double EL, double C, bool eee) {
  Thresholds t{EL, C, EL + C, eee};
  if (t.EU >= 1.0 - kReach) {
    t.EU = 1.0;
    t.C = 1.0 - t.EL;
    t.eee = true;
  }
  return t;
}

}  // namespace

Thresholds initial_thresholds(const AdaptiveConfig& config) {
  Thresholds t = close(clamp_EL(config, config.EL_init), std::max(config.C_init, config.C_min), false);
  t.eee = false;  // the endgame is entered by an update, never by the config alone
  return t;
}

AdaptResult adapt_thresholds(const AdaptiveConfig& c, Endgame endgame, const Thresholds& before,
                             const RoundInputs& in) {
  AdaptResult r;
  r.after = before;
  r.EL_unclamped = before.EL;
  if (before.eee && endgame != Endgame::Ill) return r;  // Well, Null: frozen

  const double m = std::max(0.0, before.C - in.dE);  // energy left of the foraging budget
  const double nf = 1.0 - in.f;
  // Eq. 5
  const double EL = before.EL - c.w1 * m + c.w2 * nf + c.w3 * in.v;
  r.EL_unclamped = EL;
  r.retire = endgame == Endgame::Ill && EL >= 1.0 - c.C_min - kReach;

  if (before.eee) {
    // Ill endgame: only E^L adapts; E^U stays 1
    const double EL_c = clamp_EL(c, EL);
    r.after = {EL_c, 1.0 - EL_c, 1.0, true};
    return r;
  }

  // Eq. 4
  const double C = before.C - c.w1C * in.f * m + c.w2C * nf + c.w3C * in.v;
  r.after = close(clamp_EL(c, EL), std::max(C, c.C_min), false);
  r.entered_eee = r.after.eee;
  return r;
}

}  // namespace battswarm
