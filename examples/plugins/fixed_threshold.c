/* fixed_threshold: E^L and C constant for the whole run, the control the paper lacks. A battery
 * policy for battswarm's forager (include/battswarm/plugin.h, docs/extending.md). */
#include <battswarm/plugin.h>

static const bsw_param params[] = {
    {"EL", BSW_NUMBER, 0.0, 1.0, 0.3, "battery fraction: retreat below this"},
    {"C", BSW_NUMBER, 0.0, 1.0, 0.5, "battery fraction: foraging budget; charges to EL + C"},
};

/* the thresholds are set once, at the start, and every round keeps them */
static int start(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out) {
  (void)state, (void)rng;
  out->EL = ctx->params[0];
  out->C = ctx->params[1];
  if (out->EL + out->C > 1.0) {
    /* the host would refuse it too; saying so here names the parameters */
    const char msg[] = "EL + C exceeds a full battery";
    for (size_t i = 0; i < sizeof msg && i < ctx->error_size; ++i) ctx->error[i] = msg[i];
    return 1;
  }
  return 0;
}

static int round_end(const bsw_context* ctx, void* state, const bsw_round* round, bsw_rng* rng,
                     bsw_decision* out) {
  (void)ctx, (void)state, (void)round, (void)rng, (void)out;
  return 0;
}

static const bsw_policy policies[] = {
    {"fixed_threshold", "constant E^L and C", params, 2, 0, BSW_STOP_NEVER, start, round_end},
};
static const bsw_plugin plugin = {BSW_ABI_VERSION, "1.0.0", policies, 1, 0, 0};

const bsw_plugin* battswarm_plugin(void) { return &plugin; }
