// The built-in methods' tables, one small file each, registered in sim/method_registry.cpp.
// Their policies are bsw_policy tables, the type a plugin exports (include/battswarm/plugin.h);
// they read their parameters from battswarm's own config (ctx->host_config), the sections
// adaptive, baseline, labella and liu.
#pragma once

#include <battswarm/plugin.h>

#include "sim/config.h"
#include "sim/controller.h"

namespace battswarm {

inline const RunConfig& host_config(const bsw_context* ctx) { return *static_cast<const RunConfig*>(ctx->host_config); }

// baseline.cpp: retreat below baseline.retreat_below, always charge full
extern const bsw_policy kBaselinePolicy;
// adaptive.cpp: Eqs. 4-6 with the Well, Ill and Null endgames
extern const bsw_policy kWellPolicy, kIllPolicy, kNullPolicy;
int baseline_start(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out);
int null_start(const bsw_context* ctx, void* state, bsw_rng* rng, bsw_decision* out);
int null_round_end(const bsw_context* ctx, void* state, const bsw_round* round, bsw_rng* rng, bsw_decision* out);
// labella.cpp: rest after charging, leave with probability P (and with Null's endgame)
extern const bsw_policy kLabellaPolicy, kLabellaNullPolicy;
// liu.cpp: retreat after a searching-time limit T_s (and with Null's endgame)
extern const bsw_policy kLiuPolicy, kLiuNullPolicy;
// random_walk.cpp: the arena tests' controller, a whole step of its own
Action random_walk_step(const ControllerParams& params, const Readings& readings, ControllerState& state, Rng& rng);

}  // namespace battswarm
