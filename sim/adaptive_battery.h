// The paper's adaptive battery thresholds (Eqs. 4-6) with the spec's clamps, critical point
// and endgames (docs/paper-reading.md, "One round and the adaptation", "The three endgames").
// One pure function, applied once at the end of every round's nest delay.
#pragma once

#include "sim/config.h"

namespace battswarm {

// Which Energy Efficiency Endgame (EEE) a robot plays once its thresholds cover the battery.
enum class Endgame : unsigned char { Well, Ill, Null };

// A robot's thresholds, battery fractions. Invariant: EU == EL + C (to 1e-12), all in [0, 1].
struct Thresholds {
  double EL = 0.3;   // E^L: retreat below this
  double C = 0.5;    // foraging capacity
  double EU = 0.8;   // E^U: charge to this
  bool eee = false;  // in the endgame, for good
};

// What one round tells the robot.
struct RoundInputs {
  double dE = 0.0;  // battery at leaving minus battery at arrival (includes p)
  int f = 0;        // 1 if it brought a resource home
  int v = 0;        // robot encounters this round (already capped by adaptive.v_cap)
};

struct AdaptResult {
  Thresholds after;
  bool entered_eee = false;  // this update reached the critical point (E^U >= 1)
  bool retire = false;       // Ill-informed only: E^L before clamping reached 1 - C_min
  double EL_unclamped = 0;   // E^L from Eq. 5 before any clamp (what the retire rule reads)
};

// Thresholds a run starts from: EL_init and C_init, clamped as an update would be, E^U capped
// at 1 with C = 1 - E^L; eee starts false (only an update enters the endgame).
Thresholds initial_thresholds(const AdaptiveConfig& config);

// One round's adaptation.
// Not in the endgame (before.eee false), with m = max(0, C - dE), C and E^L from before:
//   E^L <- E^L - w1*m + w2*(1-f) + w3*v            (Eq. 5)
//   C   <- C - w1C*f*m + w2C*(1-f) + w3C*v          (Eq. 4)
//   clamp in this order: E^L into [EL_min, 1 - C_min], then C >= C_min
//   E^U <- E^L + C                                  (Eq. 6)
//   critical point: if E^U >= 1 then E^U = 1, C = 1 - E^L (>= C_min by the E^L clamp), EEE.
// In the endgame: Well and Null keep the thresholds frozen; Ill applies Eq. 5 alone (with the
// current C = 1 - E^L), clamps E^L, and keeps E^U = 1, C = 1 - E^L.
// Ill retirement: any Ill update whose unclamped E^L reaches 1 - C_min (no room to forage).
AdaptResult adapt_thresholds(const AdaptiveConfig& config, Endgame endgame,
                             const Thresholds& before, const RoundInputs& in);

}  // namespace battswarm
