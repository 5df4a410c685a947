/* battswarm method plugins: the one public header a plugin is built against.
 *
 * A plugin is a shared library exporting one C function, battswarm_plugin(), that returns a
 * table of methods. A method is either
 *   - a battery policy (bsw_policy): the part Eqs. 4-6 fill in the shipped forager. It sets the
 *     starting thresholds, and after every round gets the round's record and returns the next
 *     E^L and C (and, if it wants, the endgame, retirement, the nest delay, a searching-time
 *     limit or a resting rule); or
 *   - a controller (bsw_controller): the whole control step, readings in, action out.
 * battswarm's own methods (baseline, well, ill, null, labella, liu, labella+null, liu+null,
 * random_walk) are tables of exactly these types, registered the same way.
 *
 * Rules the host enforces (a breach fails the run with a message naming the method, the robot
 * and the tick): callbacks return 0 (nonzero is an error; the text in ctx->error is shown);
 * thresholds are finite battery fractions in [0, 1] with E^L + C <= 1; times are finite and
 * >= 0. A callback sees only its own robot: its state block, its round record and its robot's
 * random stream (bsw_rng), so runs stay byte-deterministic. The ABI is plain C: a plugin built
 * by another compiler loads, as long as it was built against the same BSW_ABI_VERSION.
 * docs/extending.md walks through writing, building and running one. */
#ifndef BATTSWARM_PLUGIN_H
#define BATTSWARM_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised whenever a type below changes layout or meaning; the host refuses any other. */
#define BSW_ABI_VERSION 1

/* Per-robot state a method may keep, in bytes (the host stores it inline, 16-byte aligned). */
#define BSW_MAX_STATE_BYTES 256
/* Declared parameters per method. */
#define BSW_MAX_PARAMS 32

/* A declared parameter: read from the config's method.params.NAME, validated by battswarm's
 * strict loader against type and [min, max], shown by `battswarm show --keys`. */
typedef enum bsw_param_type { BSW_NUMBER = 0, BSW_INTEGER = 1, BSW_BOOL = 2 } bsw_param_type;
typedef struct bsw_param {
  const char* name;     /* [A-Za-z_][A-Za-z0-9_]* */
  bsw_param_type type;
  double min, max;      /* inclusive; ignored for BSW_BOOL */
  double deflt;         /* the value when the config leaves it out (0 or 1 for BSW_BOOL) */
  const char* doc;      /* one line, with the unit */
} bsw_param;

/* The robot's own random stream (the one its forager draws from). */
typedef struct bsw_rng {
  void* self;
  double (*uniform)(void* self);  /* uniform in [0, 1) */
} bsw_rng;

/* What every callback is told. */
typedef struct bsw_context {
  int robot;                /* robot index */
  int swarm_size;
  int64_t tick;             /* control tick of the call */
  double dt_s;              /* s per control tick */
  double nest_delay_s;      /* energy.nest_delay_s */
  const double* params;     /* the method's parameter values, in declaration order */
  const void* host_config;  /* battswarm's own config, for the built-in methods; NULL for plugins */
  char* error;              /* a callback that returns nonzero may write why here (NUL-terminated) */
  size_t error_size;
} bsw_context;

/* One finished round, as the forager saw it. */
typedef struct bsw_round {
  int round;            /* counts from 0 */
  int success;          /* 1 when it brought a resource home */
  int encounters;       /* v, after adaptive.v_cap */
  double dE;            /* battery at leaving minus at arrival (battery fractions) */
  double t_leave_s, t_return_s;
  double battery;       /* now, in the nest before charging (battery fraction) */
  double EL, C;         /* the thresholds this round used */
  int endgame;          /* 1 when already in the endgame */
} bsw_round;

/* A policy's decision. Before each call the host fills it with the robot's current values, so
 * a policy sets only what it decides. The forager charges to E^U = E^L + C. */
typedef struct bsw_decision {
  double EL;                 /* retreat when the battery falls below this */
  double C;                  /* foraging budget; charge target E^U = EL + C (<= 1) */
  int endgame;               /* 1: in the endgame (rounds.csv eee; the stop rule reads it) */
  int retire;                /* 1: stay in the nest from now on, not recharged */
  double nest_delay_s;       /* the wait in the nest before the next round's charging */
  double search_limit_s;     /* 0: none; else retreat after this long searching in a round */
  int rest;                  /* 1: after charging, rest in the nest and leave with ... */
  double leave_probability;  /* ... this probability per tick (in [0, 1]) */
} bsw_decision;

/* When a whole swarm stops early (the paper's Table 1). */
typedef enum bsw_stop_rule {
  BSW_STOP_NEVER = 0,
  BSW_STOP_ALL_IN_ENDGAME = 1,       /* every live robot in the endgame (Null) */
  BSW_STOP_ALL_IN_ENDGAME_HOME = 2,  /* ... and none out on a round (Well, Ill) */
} bsw_stop_rule;

typedef struct bsw_policy {
  const char* name;       /* the method name in configs and outputs */
  const char* doc;        /* one line */
  const bsw_param* params;
  int param_count;
  size_t state_size;      /* per-robot state bytes (<= BSW_MAX_STATE_BYTES), zeroed before start */
  bsw_stop_rule stop_rule;
  /* the starting thresholds, at tick 0 */
  int (*start)(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out);
  /* after each round's nest delay, before charging */
  int (*round_end)(const bsw_context* ctx, void* state, const bsw_round* round, bsw_rng* rng,
                   bsw_decision* out);
} bsw_policy;

/* A whole controller's view of one tick (see battswarm's sim/controller.h for the meaning). */
typedef struct bsw_readings {
  int on_nest;
  double light_bearing;       /* rad, to the nest light, relative to the heading */
  int resource_seen;
  double resource_bearing;    /* rad */
  double resource_distance;   /* m */
  int resource_in_reach;
  int proximity_count;
  const float* proximity;     /* m, hull to obstacle per IR sensor (proximity_range: nothing) */
  double proximity_range;     /* m */
  int encounters;
  int carrying;
  double battery;             /* battery fraction */
} bsw_readings;

/* Robot states a controller reports (the colours and counts of battswarm's outputs). */
typedef enum bsw_state {
  BSW_SEARCHING = 0, BSW_COLLECTING = 1, BSW_RETREATING = 2, BSW_CHARGING = 3,
  BSW_RESTING = 4, BSW_RETIRED = 5,
} bsw_state;

typedef struct bsw_action {
  double v_left, v_right;  /* m/s, treel speeds (clamped by the world) */
  int pickup, drop;
  int charge;              /* raise the battery to charge_to (never lowers it) */
  double charge_to;        /* battery fraction, <= 1 */
  bsw_state state;         /* the state this tick leaves the robot in */
} bsw_action;

typedef struct bsw_controller {
  const char* name;
  const char* doc;
  const bsw_param* params;
  int param_count;
  size_t state_size;
  int (*start)(const bsw_context* ctx, void* state, bsw_rng* rng);
  int (*step)(const bsw_context* ctx, void* state, const bsw_readings* in, bsw_rng* rng,
              bsw_action* out);
} bsw_controller;

/* What battswarm_plugin() returns: static data that lives as long as the library. */
typedef struct bsw_plugin {
  uint32_t abi_version;  /* BSW_ABI_VERSION as the plugin was built */
  const char* version;   /* the plugin's own version, recorded in provenance */
  const bsw_policy* policies;
  int policy_count;
  const bsw_controller* controllers;
  int controller_count;
} bsw_plugin;

/* The one symbol a plugin exports. */
const bsw_plugin* battswarm_plugin(void);

#ifdef __cplusplus
}
#endif

#endif /* BATTSWARM_PLUGIN_H */
