/* A plugin built against another interface version: the host must refuse it in one line. */
#include <battswarm/plugin.h>

static int start(const bsw_context* c, void* s, bsw_rng* r, bsw_decision* d) { (void)c, (void)s, (void)r, (void)d; return 0; }
static int round_end(const bsw_context* c, void* s, const bsw_round* o, bsw_rng* r, bsw_decision* d) {
  (void)c, (void)s, (void)o, (void)r, (void)d;
  return 0;
}
static const bsw_policy policies[] = {{"future", "", 0, 0, 0, BSW_STOP_NEVER, start, round_end}};
static const bsw_plugin plugin = {BSW_ABI_VERSION + 1, "9.0", policies, 1, 0, 0};
const bsw_plugin* battswarm_plugin(void) { return &plugin; }
