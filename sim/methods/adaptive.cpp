// well, ill, null: the paper's adaptive thresholds (Eqs. 4-6, sim/adaptive_battery.h), one
// policy per endgame. Null retires on entering the endgame; Ill retires when E^L leaves no room
// to forage; Well and Ill serve a nest delay that grows by adaptive.tau_s per endgame round.
#include <cmath>

#include "sim/adaptive_battery.h"
#include "sim/methods/builtin.h"

namespace battswarm {

namespace {

int adaptive_start(const bsw_context* ctx, void*, bsw_rng*, bsw_decision* out) {
  const Thresholds t = initial_thresholds(host_config(ctx).adaptive);
  out->EL = t.EL;
  out->C = t.C;
  out->endgame = 0;
  return 0;
}

void adapt(Endgame endgame, const bsw_context* ctx, const bsw_round* r, bsw_decision* out) {
  const AdaptiveConfig& a = host_config(ctx).adaptive;
  const Thresholds before{r->EL, r->C, r->EL + r->C, r->endgame != 0};
  const AdaptResult ar = adapt_thresholds(a, endgame, before, {r->dE, r->success, r->encounters});
  out->EL = ar.after.EL;
  out->C = ar.after.C;
  out->endgame = ar.after.eee ? 1 : 0;
  out->retire = (endgame == Endgame::Null && ar.after.eee) || ar.retire;
  // Well and Ill: the delay served next round grows by tau (in whole ticks) after every round in EEE
  if (ar.after.eee && endgame != Endgame::Null) {
    const long long ticks = std::llround(out->nest_delay_s / ctx->dt_s) + std::llround(a.tau_s / ctx->dt_s);
    out->nest_delay_s = double(ticks) * ctx->dt_s;
  }
}

int well_round_end(const bsw_context* ctx, void*, const bsw_round* r, bsw_rng*, bsw_decision* out) {
  adapt(Endgame::Well, ctx, r, out);
  return 0;
}
int ill_round_end(const bsw_context* ctx, void*, const bsw_round* r, bsw_rng*, bsw_decision* out) {
  adapt(Endgame::Ill, ctx, r, out);
  return 0;
}

}  // namespace

int null_start(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out) {
  return adaptive_start(ctx, state, rng, out);
}
int null_round_end(const bsw_context* ctx, void*, const bsw_round* r, bsw_rng*, bsw_decision* out) {
  adapt(Endgame::Null, ctx, r, out);
  return 0;
}

const bsw_policy kWellPolicy = {"well", "Eqs. 4-6, well-informed endgame", nullptr, 0, 0,
                                BSW_STOP_ALL_IN_ENDGAME_HOME, adaptive_start, well_round_end};
const bsw_policy kIllPolicy = {"ill", "Eqs. 4-6, ill-informed endgame", nullptr, 0, 0,
                               BSW_STOP_ALL_IN_ENDGAME_HOME, adaptive_start, ill_round_end};
const bsw_policy kNullPolicy = {"null", "Eqs. 4-6, null-informed endgame", nullptr, 0, 0,
                                BSW_STOP_ALL_IN_ENDGAME, adaptive_start, null_round_end};

}  // namespace battswarm
