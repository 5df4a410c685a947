#include "sim/labella_liu.h"

#include <algorithm>
#include <cmath>

namespace battswarm {

LabellaState labella_update(const LabellaConfig& c, const LabellaState& before, bool success) {
  LabellaState s = before;
  if (success) {
    s.successes += 1;
    s.failures = 0;
    s.P += s.successes * c.delta;
  } else {
    s.failures += 1;
    s.successes = 0;
    s.P -= s.failures * c.delta;
  }
  s.P = std::min(std::max(s.P, c.P_min), c.P_max);
  return s;
}

double liu_update(const LiuConfig& c, double Ts_s, int v, int f) {
  const double next = Ts_s - c.step_v_s * v + c.step_f_s * f - c.step_nf_s * (1 - f);
  return std::min(std::max(next, c.Ts_min_s), c.Ts_max_s);
}

int64_t liu_limit_ticks(double Ts_s, double dt) {
  // the 1e-9 keeps 800 s / 0.2 s at 4000 ticks despite rounding in dt
  return int64_t(std::ceil(Ts_s / dt - 1e-9));
}

}  // namespace battswarm
