// A plugin that misbehaves on purpose, for the fault tests: param `fault` picks what goes wrong,
// `robot` and `round` where (the policy behaves like baseline elsewhere).
#include <battswarm/plugin.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <stdexcept>

namespace {

enum Fault { kNone, kThrow, kNaN, kAboveFull, kSegv, kFail, kThrowAtStart };

const bsw_param kParams[] = {
    {"fault", BSW_INTEGER, 0, 6, 0, "0 none, 1 throw, 2 NaN E^L, 3 E^L + C > 1, 4 SIGSEGV, 5 return 1, 6 throw at start"},
    {"robot", BSW_INTEGER, 0, 1000, 1, "the robot that misbehaves"},
    {"round", BSW_INTEGER, 0, 1000, 0, "the round after which it does"},
    {"EL", BSW_NUMBER, 0, 1, 0.3, "battery fraction: retreat below this"},
    {"verbose", BSW_BOOL, 0, 1, 0, "unused: a bool parameter for the loader's tests"},
};

int start(const bsw_context* ctx, void*, bsw_rng*, bsw_decision* out) {
  if (int(ctx->params[0]) == kThrowAtStart && ctx->robot == int(ctx->params[1])) throw std::runtime_error("no thresholds for you");
  out->EL = ctx->params[3];
  out->C = 1 - out->EL;
  return 0;
}

int round_end(const bsw_context* ctx, void*, const bsw_round* r, bsw_rng*, bsw_decision* out) {
  if (ctx->robot != int(ctx->params[1]) || r->round != int(ctx->params[2])) return 0;
  switch (int(ctx->params[0])) {
    case kThrow: throw std::runtime_error("deliberate failure in round_end");
    case kNaN: out->EL = std::nan(""); return 0;
    case kAboveFull: out->EL = 0.6, out->C = 0.6; return 0;
    case kSegv: std::raise(SIGSEGV); return 0;
    case kFail: std::snprintf(ctx->error, ctx->error_size, "the policy gave up\non two lines"); return 1;
  }
  return 0;
}

const bsw_policy kPolicies[] = {
    {"faulty", "baseline, with a fault on demand", kParams, 5, 0, BSW_STOP_NEVER, start, round_end}};
const bsw_plugin kPlugin = {BSW_ABI_VERSION, "0.1-test", kPolicies, 1, nullptr, 0};

}  // namespace

extern "C" const bsw_plugin* battswarm_plugin(void) { return &kPlugin; }
