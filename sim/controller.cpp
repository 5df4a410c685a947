// The forager: one finite state machine for every method (ARGoS footbot_foraging style: enum
// state + switch). Searching -> Collecting -> Retreating -> Charging, then a new round, Resting
// (Labella) or Retired (endgames); Lost at an empty battery outside the nest.
#include "sim/controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/adaptive_battery.h"
#include "sim/labella_liu.h"
#include "sim/motion.h"

namespace battswarm {

namespace {

struct MethodEntry {
  Method method;
  const char* name;
};
constexpr MethodEntry kMethods[] = {
    {Method::Baseline, "baseline"},     {Method::Well, "well"},
    {Method::Ill, "ill"},               {Method::Null, "null"},
    {Method::Labella, "labella"},       {Method::Liu, "liu"},
    {Method::LabellaNull, "labella+null"}, {Method::LiuNull, "liu+null"},
    {Method::RandomWalk, "random_walk"},
};

Endgame endgame_of(Method m) {
  if (m == Method::Well) return Endgame::Well;
  if (m == Method::Ill) return Endgame::Ill;
  return Endgame::Null;  // null, labella+null, liu+null
}

int64_t to_ticks(double seconds, double dt) { return std::llround(seconds / dt); }

void set_wheels(Action& a, const Wheels& w) {
  a.v_left = w.left;
  a.v_right = w.right;
}

bool out_on_a_round(RobotState s) {
  return s == RobotState::Searching || s == RobotState::Collecting ||
         s == RobotState::Retreating;
}

// One tick of searching motion: approach a seen resource, else the random walk.
void search_move(const ControllerParams& p, const Readings& r, ControllerState& s, Rng& rng,
                 Action& a) {
  s.state = RobotState::Searching;
  set_wheels(a, r.resource_seen ? approach_resource(p, r) : random_walk(p, r, rng));
  ++s.search_ticks;  // this tick is spent searching (Liu's limit counts these)
}

void start_round(ControllerState& s, int64_t tick, Energy battery) {
  s.state = RobotState::Searching;
  s.leave_tick = tick;
  s.battery_at_leave = battery;
  s.v = 0;
  s.f = 0;
  s.search_ticks = 0;
  s.pickup_pending = false;
}

// End of the nest delay (Algorithm 1, charging branch): adapt, charge, record, leave or stay.
void end_round(const ControllerParams& p, const Readings& r, ControllerState& s, Rng& rng,
               Action& a) {
  const RunConfig& cfg = p.config;
  const int v = cfg.adaptive.v_cap >= 0 ? std::min(s.v, cfg.adaptive.v_cap) : s.v;
  const double dE = to_fraction(s.battery_at_leave - s.battery_at_return);

  RoundRecord rec;
  rec.robot = s.robot;
  rec.round = s.round;
  rec.t_leave_s = double(s.leave_tick) * p.dt;
  rec.t_return_s = double(s.return_tick) * p.dt;
  rec.f = s.f;
  rec.v = v;
  rec.dE = dE;
  rec.EL_before = s.EL;
  rec.C_before = s.C;
  rec.nest_delay_s = double(s.nest_delay) * p.dt;

  bool retire = false;
  Energy charge_to = kFullBattery;  // baseline energy handling: always charged full
  if (method_adaptive(p.method)) {
    const AdaptResult ar = adapt_thresholds(cfg.adaptive, endgame_of(p.method),
                                            {s.EL, s.C, s.EU, s.eee}, {dE, s.f, v});
    s.EL = ar.after.EL;
    s.C = ar.after.C;
    s.EU = ar.after.EU;
    s.eee = ar.after.eee;
    charge_to = to_energy(s.EU);
    // Null endgames retire on entering EEE; Ill retires when E^L leaves no room to forage
    retire = (endgame_of(p.method) == Endgame::Null && s.eee) || ar.retire;
    // Well and Ill: the delay served next round grows by tau after every round in EEE
    if (s.eee && (p.method == Method::Well || p.method == Method::Ill)) s.nest_delay += p.tau_ticks;
  }
  if (method_labella(p.method)) {
    const LabellaState ls = labella_update(cfg.labella, {s.P, s.successes, s.failures}, s.f == 1);
    s.P = ls.P;
    s.successes = ls.successes;
    s.failures = ls.failures;
    rec.P = s.P;
  }
  if (method_liu(p.method)) {
    s.Ts_s = liu_update(cfg.liu, s.Ts_s, v, s.f);
    rec.Ts_s = s.Ts_s;
  }
  rec.EL_after = s.EL;
  rec.C_after = s.C;
  rec.EU_after = s.EU;
  rec.eee = s.eee ? 1 : 0;
  s.last_round = rec;
  a.round_ended = true;
  ++s.round;

  if (retire) {  // stays in the nest, not recharged
    s.state = RobotState::Retired;
    set_wheels(a, nest_wander(p, r, rng));
    return;
  }
  a.charge = true;
  a.charge_to = charge_to;
  if (method_labella(p.method)) {
    s.state = RobotState::Resting;
    set_wheels(a, nest_wander(p, r, rng));
    return;
  }
  // the world never lowers a battery, so the robot leaves with the larger of the two
  start_round(s, r.tick, std::max(r.battery, charge_to));
  search_move(p, r, s, rng, a);
}

// Reaching the nest: drop a carried resource, note the return and start the nest delay.
void arrive(const ControllerParams& p, const Readings& r, ControllerState& s, Rng& rng,
            Action& a) {
  if (r.carrying) {
    a.drop = true;
    s.f = 1;
    ++s.resources_delivered;
  }
  s.return_tick = r.tick;
  s.battery_at_return = r.battery;
  s.state = RobotState::Charging;
  set_wheels(a, nest_wander(p, r, rng));
  // this tick is the first of nest_delay ticks in Charging
  s.timer = s.nest_delay - 1;
  if (s.nest_delay <= 0) end_round(p, r, s, rng, a);
}

void enter_retreat(const ControllerParams& p, const Readings& r, ControllerState& s, Action& a) {
  s.state = RobotState::Retreating;
  set_wheels(a, phototaxis(p, r));
}

void collect_step(const ControllerParams& p, const Readings& r, ControllerState& s, Rng& rng,
                  Action& a) {
  set_wheels(a, {});  // stopped at the resource
  if (s.pickup_pending) {
    s.pickup_pending = false;
    if (r.carrying) {
      enter_retreat(p, r, s, a);
    } else {
      search_move(p, r, s, rng, a);  // someone else took it: a failed Collecting
    }
    return;
  }
  if (!r.resource_in_reach) {  // the resource went (taken by another robot) before the grab
    search_move(p, r, s, rng, a);
    return;
  }
  if (--s.timer > 0) return;
  if (rng.bernoulli(p.config.adaptive.collect_success)) {
    a.pickup = true;
    s.pickup_pending = true;
  } else {
    search_move(p, r, s, rng, a);
  }
}

void search_step(const ControllerParams& p, const Readings& r, ControllerState& s, Rng& rng,
                 Action& a) {
  if (r.carrying) {  // holds a resource (a pick-up that landed late): take it home
    enter_retreat(p, r, s, a);
    return;
  }
  const bool over_limit =
      method_liu(p.method) && s.search_ticks >= liu_limit_ticks(s.Ts_s, p.dt);
  if (r.battery < to_energy(s.EL) || r.battery <= 0 || over_limit) {
    if (r.on_nest) {
      arrive(p, r, s, rng, a);  // already home: no wandering off
    } else {
      enter_retreat(p, r, s, a);
    }
    return;
  }
  if (r.resource_in_reach) {
    s.state = RobotState::Collecting;
    s.timer = p.collect_ticks;  // this tick is the first of collect_ticks
    s.pickup_pending = false;
    collect_step(p, r, s, rng, a);
    return;
  }
  search_move(p, r, s, rng, a);
}

}  // namespace

Method parse_method(const std::string& name) {
  for (const auto& e : kMethods)
    if (name == e.name) return e.method;
  std::string known;
  for (const auto& e : kMethods) known += std::string(known.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("unknown method '" + name + "' (known: " + known + ")");
}

const char* method_name(Method m) {
  for (const auto& e : kMethods)
    if (m == e.method) return e.name;
  return "?";
}

bool method_adaptive(Method m) {
  return m == Method::Well || m == Method::Ill || m == Method::Null ||
         m == Method::LabellaNull || m == Method::LiuNull;
}
bool method_labella(Method m) { return m == Method::Labella || m == Method::LabellaNull; }
bool method_liu(Method m) { return m == Method::Liu || m == Method::LiuNull; }

ControllerParams make_controller_params(const RunConfig& config) {
  ControllerParams p;
  p.method = parse_method(config.method);
  p.dt = 1.0 / config.physics.control_hz;
  p.speed = config.robot.speed;
  p.wheel_base = 2.0 * config.robot.radius;  // treels at the body's sides
  p.heading_noise = config.robot.heading_noise;
  p.proximity_range = config.robot.proximity_range;
  p.avoid_gain = config.robot.avoid_gain;
  p.max_wheel_speed = config.robot.max_wheel_speed;
  p.nest_delay_ticks = to_ticks(config.energy.nest_delay_s, p.dt);
  p.tau_ticks = to_ticks(config.adaptive.tau_s, p.dt);
  p.collect_ticks = to_ticks(config.adaptive.collect_s, p.dt);
  p.alpha_s_tick = to_energy(config.energy.alpha_s / config.physics.control_hz);
  p.alpha_r_tick = to_energy(config.energy.alpha_r / config.physics.control_hz);
  p.pickup_energy = to_energy(config.energy.p);
  p.config = config;
  return p;
}

Energy initial_battery(const ControllerParams& params) {
  const double given = params.config.energy.initial_battery;
  if (given > 0) return to_energy(given);  // one starting charge for every method
  if (!method_adaptive(params.method)) return kFullBattery;
  return to_energy(initial_thresholds(params.config.adaptive).EU);
}

ControllerState initial_controller_state(const ControllerParams& params, int robot) {
  ControllerState s;
  s.robot = robot;
  s.state = RobotState::Searching;
  if (method_adaptive(params.method)) {
    const Thresholds t = initial_thresholds(params.config.adaptive);
    s.EL = t.EL;
    s.C = t.C;
    s.EU = t.EU;
    s.eee = t.eee;
  } else if (params.method == Method::RandomWalk) {
    s.EL = 0.0;
    s.C = 1.0;
    s.EU = 1.0;
  } else {
    // baseline energy handling as thresholds: retreat below retreat_below, charge to 1
    s.EL = params.config.baseline.retreat_below;
    s.C = 1.0 - s.EL;
    s.EU = 1.0;
  }
  s.nest_delay = params.nest_delay_ticks;
  s.round = 0;
  s.leave_tick = 0;
  s.battery_at_leave = initial_battery(params);
  s.P = params.config.labella.P_init;
  s.successes = s.failures = 0;
  s.Ts_s = params.config.liu.Ts_init_s;
  s.last_round.robot = robot;
  return s;
}

Energy tick_cost(const ControllerParams& params, RobotState s) {
  if (params.method == Method::RandomWalk) return 0;
  if (s == RobotState::Searching) return params.alpha_s_tick;
  if (s == RobotState::Retreating) return params.alpha_r_tick;
  return 0;
}

Energy pickup_cost(const ControllerParams& params) {
  return params.method == Method::RandomWalk ? 0 : params.pickup_energy;
}

Action control_step(const ControllerParams& params, const Readings& readings,
                    ControllerState& state, Rng& rng) {
  Action a;
  if (params.method == Method::RandomWalk) {  // arena tests: wander forever, free of charge
    state.state = RobotState::Searching;
    set_wheels(a, random_walk(params, readings, rng));
    return a;
  }
  if (state.state == RobotState::Lost) return a;
  if (out_on_a_round(state.state)) {
    state.v += readings.encounters;  // the world counts only outside the nest
    if (readings.battery <= 0 && !readings.on_nest) {
      state.state = RobotState::Lost;  // for good
      return a;
    }
  }
  switch (state.state) {
    case RobotState::Searching: search_step(params, readings, state, rng, a); break;
    case RobotState::Collecting: collect_step(params, readings, state, rng, a); break;
    case RobotState::Retreating:
      if (readings.on_nest) {
        arrive(params, readings, state, rng, a);
      } else {
        set_wheels(a, phototaxis(params, readings));
      }
      break;
    case RobotState::Charging:
      if (state.timer > 0) {
        --state.timer;
        set_wheels(a, nest_wander(params, readings, rng));
      } else {
        end_round(params, readings, state, rng, a);
      }
      break;
    case RobotState::Resting:
      // Labella: leave with probability P per tick (the battery was charged when resting began)
      if (rng.bernoulli(state.P)) {
        start_round(state, readings.tick, readings.battery);
        search_move(params, readings, state, rng, a);
      } else {
        set_wheels(a, nest_wander(params, readings, rng));
      }
      break;
    case RobotState::Retired: set_wheels(a, nest_wander(params, readings, rng)); break;
    case RobotState::Lost: break;
  }
  return a;
}

bool endgame_stop(const ControllerParams& params, const ControllerState* states, int count) {
  if (!method_adaptive(params.method)) return false;
  const bool null_rule = endgame_of(params.method) == Endgame::Null;
  int live = 0;
  for (int i = 0; i < count; ++i) {
    const ControllerState& s = states[i];
    if (s.state == RobotState::Lost) continue;
    ++live;
    if (!s.eee) return false;
    // Well/Ill: "no robot is foraging" = every live robot is in EEE and waiting in the nest.
    // Waiting states are only entered on the nest; the floor sensor is not asked, because
    // waiting robots wander over the patch and at large N some are always crossing its edge.
    if (!null_rule && out_on_a_round(s.state)) return false;
  }
  return live > 0;  // a swarm with no live robot stops as all_lost, not as an endgame
}

}  // namespace battswarm
