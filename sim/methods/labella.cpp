// labella, labella+null: rest in the nest after charging and leave with probability P per
// tick; P grows after successes and shrinks after failures (sim/labella_liu.h). labella keeps
// the baseline's thresholds; labella+null adds the Null method's thresholds and endgame.
#include "sim/labella_liu.h"
#include "sim/methods/builtin.h"

namespace battswarm {

namespace {

struct Runs {
  int successes = 0, failures = 0;  // consecutive
};

void labella_start(const bsw_context* ctx, bsw_decision* out) {
  out->rest = 1;
  out->leave_probability = host_config(ctx).labella.P_init;
}

void labella_round(const bsw_context* ctx, void* state, const bsw_round* r, bsw_decision* out) {
  Runs& runs = *static_cast<Runs*>(state);
  const LabellaState ls = labella_update(host_config(ctx).labella, {out->leave_probability, runs.successes, runs.failures},
                                         r->success == 1);
  out->leave_probability = ls.P;
  runs = {ls.successes, ls.failures};
}

int start(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out) {
  labella_start(ctx, out);
  return baseline_start(ctx, state, rng, out);
}
int round_end(const bsw_context* ctx, void* state, const bsw_round* r, bsw_rng*, bsw_decision* out) {
  labella_round(ctx, state, r, out);
  return 0;
}
int null_start_(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out) {
  labella_start(ctx, out);
  return null_start(ctx, state, rng, out);
}
int null_round_end_(const bsw_context* ctx, void* state, const bsw_round* r, bsw_rng* rng, bsw_decision* out) {
  null_round_end(ctx, state, r, rng, out);
  labella_round(ctx, state, r, out);
  return 0;
}

}  // namespace

const bsw_policy kLabellaPolicy = {"labella", "Labella et al.: rest and leave with an adapted probability P",
                                   nullptr, 0, sizeof(Runs), BSW_STOP_NEVER, start, round_end};
const bsw_policy kLabellaNullPolicy = {"labella+null", "Labella's resting with the Null method's thresholds",
                                       nullptr, 0, sizeof(Runs), BSW_STOP_ALL_IN_ENDGAME, null_start_, null_round_end_};

}  // namespace battswarm
