/* bandit_threshold: each robot learns its own (E^L, C) by an epsilon-greedy bandit over four
 * threshold pairs, {EL_low, EL_high} x {C_low, C_high}. After a round the pair it used earns
 * the round's efficiency, resources per battery spent (f / dE); the next round uses the best
 * pair so far, or with probability epsilon a random one (from the robot's own stream). Unlike
 * Eqs. 4-6 it never moves the thresholds between the arms, and it has no endgame. */
#include <battswarm/plugin.h>

enum { ARMS = 4 };

static const bsw_param params[] = {
    {"epsilon", BSW_NUMBER, 0.0, 1.0, 0.1, "probability of trying a random pair"},
    {"EL_low", BSW_NUMBER, 0.05, 0.9, 0.2, "battery fraction"},
    {"EL_high", BSW_NUMBER, 0.05, 0.9, 0.4, "battery fraction"},
    {"C_low", BSW_NUMBER, 0.05, 0.9, 0.3, "battery fraction (C is cut to 1 - E^L)"},
    {"C_high", BSW_NUMBER, 0.05, 0.9, 0.5, "battery fraction (C is cut to 1 - E^L)"},
};

typedef struct robot_state {
  int arm;             /* the pair in use this round */
  int pulls[ARMS];
  double value[ARMS];  /* mean reward */
} robot_state;

static void set_arm(const bsw_context* ctx, int arm, bsw_decision* out) {
  const double* p = ctx->params;
  out->EL = (arm & 1) ? p[2] : p[1];
  out->C = (arm & 2) ? p[4] : p[3];
  if (out->EL + out->C > 1.0) out->C = 1.0 - out->EL;
}

static int start(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out) {
  robot_state* s = (robot_state*)state;
  s->arm = (int)(rng->uniform(rng->self) * ARMS) % ARMS;
  set_arm(ctx, s->arm, out);
  return 0;
}

static int round_end(const bsw_context* ctx, void* state, const bsw_round* round, bsw_rng* rng,
                     bsw_decision* out) {
  robot_state* s = (robot_state*)state;
  const double spent = round->dE > 1e-6 ? round->dE : 1e-6;
  const double reward = round->success / spent;
  s->pulls[s->arm] += 1;
  s->value[s->arm] += (reward - s->value[s->arm]) / s->pulls[s->arm];
  int next = 0;
  for (int a = 0; a < ARMS; ++a) {
    if (s->pulls[a] == 0) { next = a; break; }  /* try every pair once first */
    if (s->value[a] > s->value[next]) next = a;
  }
  if (rng->uniform(rng->self) < ctx->params[0]) next = (int)(rng->uniform(rng->self) * ARMS) % ARMS;
  s->arm = next;
  set_arm(ctx, next, out);
  return 0;
}

static const bsw_policy policies[] = {
    {"bandit_threshold", "epsilon-greedy bandit over four (E^L, C) pairs", params, 5, sizeof(robot_state),
     BSW_STOP_NEVER, start, round_end},
};
static const bsw_plugin plugin = {BSW_ABI_VERSION, "1.0.0", policies, 1, 0, 0};

const bsw_plugin* battswarm_plugin(void) { return &plugin; }
