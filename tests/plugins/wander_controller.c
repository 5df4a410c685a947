/* A whole controller through the C ABI: a random walk that draws from the robot's own stream
 * and charges when on the nest (param `charge_to`, which may be set above a full battery to
 * test the fault). */
#include <battswarm/plugin.h>

static const bsw_param params[] = {{"speed", BSW_NUMBER, 0, 0.3, 0.1, "m/s"},
                                   {"charge_to", BSW_NUMBER, 0, 2, 1, "battery fraction to charge to on the nest"}};

static int start(const bsw_context* c, void* s, bsw_rng* r) { (void)c, (void)s, (void)r; return 0; }
static int step(const bsw_context* ctx, void* state, const bsw_readings* in, bsw_rng* rng, bsw_action* out) {
  (void)state;
  const double turn = (rng->uniform(rng->self) - 0.5) * 0.1;
  out->v_left = ctx->params[0] - turn;
  out->v_right = ctx->params[0] + turn;
  out->state = BSW_SEARCHING;
  if (in->on_nest && in->battery < 0.9) {
    out->charge = 1;
    out->charge_to = ctx->params[1];
  }
  return 0;
}
static const bsw_controller controllers[] = {{"wander", "a random walk", params, 2, 0, start, step}};
static const bsw_plugin plugin = {BSW_ABI_VERSION, "0.1-test", 0, 0, controllers, 1};
const bsw_plugin* battswarm_plugin(void) { return &plugin; }
