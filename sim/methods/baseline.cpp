// baseline: the paper's fixed energy handling. Retreat below baseline.retreat_below, charge full.
#include "sim/methods/builtin.h"

namespace battswarm {

int baseline_start(const bsw_context* ctx, void*, bsw_rng*, bsw_decision* out) {
  out->EL = host_config(ctx).baseline.retreat_below;
  out->C = 1.0 - out->EL;  // E^U = 1: always charged full
  return 0;
}

namespace {
int keep(const bsw_context*, void*, const bsw_round*, bsw_rng*, bsw_decision*) { return 0; }
}  // namespace

const bsw_policy kBaselinePolicy = {"baseline", "fixed thresholds: retreat below baseline.retreat_below, charge full",
                                    nullptr, 0, 0, BSW_STOP_NEVER, baseline_start, keep};

}  // namespace battswarm
