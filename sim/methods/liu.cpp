// liu, liu+null: retreat once a round has spent T_s searching; T_s adapts to encounters and
// success (sim/labella_liu.h). liu keeps the baseline's thresholds; liu+null adds the Null
// method's thresholds and endgame.
#include "sim/labella_liu.h"
#include "sim/methods/builtin.h"

namespace battswarm {

namespace {

int start(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out) {
  out->search_limit_s = host_config(ctx).liu.Ts_init_s;
  return baseline_start(ctx, state, rng, out);
}
int round_end(const bsw_context* ctx, void*, const bsw_round* r, bsw_rng*, bsw_decision* out) {
  out->search_limit_s = liu_update(host_config(ctx).liu, out->search_limit_s, r->encounters, r->success);
  return 0;
}
int null_start_(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out) {
  out->search_limit_s = host_config(ctx).liu.Ts_init_s;
  return null_start(ctx, state, rng, out);
}
int null_round_end_(const bsw_context* ctx, void* state, const bsw_round* r, bsw_rng* rng, bsw_decision* out) {
  null_round_end(ctx, state, r, rng, out);
  return round_end(ctx, state, r, rng, out);
}

}  // namespace

const bsw_policy kLiuPolicy = {"liu", "Liu et al.: retreat after an adapted searching time T_s", nullptr, 0, 0,
                               BSW_STOP_NEVER, start, round_end};
const bsw_policy kLiuNullPolicy = {"liu+null", "Liu's searching-time limit with the Null method's thresholds",
                                   nullptr, 0, 0, BSW_STOP_ALL_IN_ENDGAME, null_start_, null_round_end_};

}  // namespace battswarm
