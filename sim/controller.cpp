// The forager: one finite state machine for every battery policy (ARGoS footbot_foraging style:
// enum state + switch). Searching -> Collecting -> Retreating -> Charging, then a new round,
// Resting (a policy's rest rule, Labella) or Retired (endgames); Lost at an empty battery outside
// the nest. What differs between methods is the policy's decision (sim/methods/*.cpp), taken at
// the start and at the end of every round.
#include "sim/controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/labella_liu.h"
#include "sim/method.h"
#include "sim/motion.h"
#include "sim/plugin.h"

namespace battswarm {

namespace {

int64_t to_ticks(double seconds, double dt) { return std::llround(seconds / dt); }

void set_wheels(Action& a, const Wheels& w) {
  a.v_left = w.left;
  a.v_right = w.right;
}

bool out_on_a_round(RobotState s) {
  return s == RobotState::Searching || s == RobotState::Collecting ||
         s == RobotState::Retreating;
}

// "reaches" comparisons tolerate rounding in sums such as 0.7 + 0.3 (as adaptive_battery.cpp)
constexpr double kReach = 1e-12;

// The policy's call, with the decision pre-filled from the robot's current values; round is
// null for the start. A failure, a throw or a value out of bounds is the method's fault.
bsw_decision decide(const ControllerParams& p, ControllerState& s, int64_t tick, Rng& rng,
                    const bsw_round* round) {
  const bsw_policy& pol = *p.method->policy;
  bsw_decision d{s.EL, s.C, s.eee ? 1 : 0, 0, double(s.nest_delay) * p.dt, s.Ts_s, s.rest ? 1 : 0, s.P};
  char error[256] = "";
  const bsw_context ctx{s.robot, p.config.swarm.size, tick, p.dt, p.config.energy.nest_delay_s,
                        p.method_params.data(), p.method->plugin ? nullptr : &p.config, error, sizeof error};
  bsw_rng abi = abi_rng(rng);
  int rc = 0;
  {
    const PluginCall call(p, s.robot, tick, round ? "round_end" : "start");
    try {
      rc = round ? pol.round_end(&ctx, s.method_state, round, &abi, &d) : pol.start(&ctx, s.method_state, &abi, &d);
    } catch (const std::exception& e) {
      method_fault(p, s.robot, tick, std::string(round ? "round_end" : "start") + " threw an exception: " + e.what());
    } catch (...) {
      method_fault(p, s.robot, tick, std::string(round ? "round_end" : "start") + " threw an exception that is not a std::exception");
    }
  }
  error[sizeof error - 1] = 0;
  if (rc != 0)
    method_fault(p, s.robot, tick, std::string(round ? "round_end" : "start") + " failed (returned " + std::to_string(rc) +
                                       (error[0] ? std::string(": ") + error : std::string()) + ")");
  const auto bad = [&](const char* what, double got, const char* expected) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", got);
    method_fault(p, s.robot, tick, std::string("returned ") + what + " out of bounds (got " + buf + ", expected " + expected + ")");
  };
  if (!(d.EL >= 0 && d.EL <= 1)) bad("E^L", d.EL, "a battery fraction in [0, 1]");
  if (!(d.C >= 0 && d.C <= 1)) bad("C", d.C, "a battery fraction in [0, 1]");
  if (!(d.EL + d.C <= 1 + kReach)) bad("a charge target E^L + C above a full battery", d.EL + d.C, "E^L + C <= 1");
  if (!(d.nest_delay_s >= 0 && d.nest_delay_s <= kMaxSeconds)) bad("nest_delay_s", d.nest_delay_s, "s in [0, 1e6]");
  if (!(d.search_limit_s >= 0 && d.search_limit_s <= kMaxSeconds)) bad("search_limit_s", d.search_limit_s, "s in [0, 1e6], 0 for none");
  if (!(d.leave_probability >= 0 && d.leave_probability <= 1)) bad("leave_probability", d.leave_probability, "a probability in [0, 1]");
  return d;
}

// E^U = E^L + C, exactly 1 where the sum reaches a full battery (Eq. 6's critical point).
void apply_decision(const ControllerParams& p, const bsw_decision& d, ControllerState& s) {
  s.EL = d.EL;
  s.C = d.C;
  s.EU = d.EL + d.C >= 1.0 - kReach ? 1.0 : d.EL + d.C;
  s.eee = d.endgame != 0;
  s.nest_delay = std::llround(d.nest_delay_s / p.dt);
  s.Ts_s = d.search_limit_s;
  s.search_limit_ticks = d.search_limit_s > 0 ? liu_limit_ticks(d.search_limit_s, p.dt) : INT64_MAX;
  s.rest = d.rest != 0;
  s.P = d.leave_probability;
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

  // the policy decides the next thresholds (and the rest of bsw_decision) from the round
  const bsw_round round{s.round, s.f, v, dE, rec.t_leave_s, rec.t_return_s, to_fraction(r.battery), s.EL, s.C, s.eee ? 1 : 0};
  const bsw_decision d = decide(p, s, r.tick, rng, &round);
  apply_decision(p, d, s);
  const bool retire = d.retire != 0;
  const Energy charge_to = to_energy(s.EU);
  rec.P = p.method->rounds_P ? s.P : 0;
  rec.Ts_s = p.method->rounds_Ts ? s.Ts_s : 0;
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
  if (s.rest) {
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
  const bool over_limit = s.search_ticks >= s.search_limit_ticks;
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

const char* method_name(const ControllerParams& params) { return params.method->name.c_str(); }

ControllerParams make_controller_params(const RunConfig& config) {
  ControllerParams p;
  p.method = &resolve_method(config);
  for (const auto& kv : config.method.plugin.params) p.method_params.push_back(kv.second);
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

ControllerState initial_controller_state(const ControllerParams& params, int robot) {
  ControllerState s;
  s.robot = robot;
  s.state = RobotState::Searching;
  s.EL = 0.0;  // a controller method's thresholds: never retreats by them, charges full
  s.C = 1.0;
  s.EU = 1.0;
  s.nest_delay = params.nest_delay_ticks;
  s.P = params.config.labella.P_init;
  s.Ts_s = 0;
  // the start draws from a stream of the robot's own, apart from the one its steps draw from
  Rng start_rng(params.config.seed, kMethodStartStream + uint64_t(robot));
  if (params.method->policy) {
    apply_decision(params, decide(params, s, 0, start_rng, nullptr), s);
  } else if (params.method->controller) {
    start_controller(params, s, start_rng);
  }
  s.round = 0;
  s.leave_tick = 0;
  s.battery_at_leave = initial_battery(params, s);
  s.last_round.robot = robot;
  return s;
}

Energy initial_battery(const ControllerParams& params, const ControllerState& robot) {
  const EnergyConfig& e = params.config.energy;
  // own: the level times the spec's start (E^U, or a full battery for a method without thresholds)
  if (e.initial_rule == "own") return to_energy(e.initial_battery * (params.method->policy ? robot.EU : 1.0));
  if (e.initial_battery > 0) return to_energy(e.initial_battery);  // one starting charge for every method
  if (!params.method->policy) return kFullBattery;
  return to_energy(robot.EU);
}

Energy initial_battery(const ControllerParams& params) {
  return initial_battery(params, initial_controller_state(params, 0));
}

Energy tick_cost(const ControllerParams& params, RobotState s) {
  if (params.method->energy_free) return 0;
  if (s == RobotState::Searching) return params.alpha_s_tick;
  if (s == RobotState::Retreating) return params.alpha_r_tick;
  return 0;
}

Energy pickup_cost(const ControllerParams& params) {
  return params.method->energy_free ? 0 : params.pickup_energy;
}

Action control_step(const ControllerParams& params, const Readings& readings,
                    ControllerState& state, Rng& rng) {
  return params.method->step(params, readings, state, rng);
}

Action forager_step(const ControllerParams& params, const Readings& readings,
                    ControllerState& state, Rng& rng) {
  Action a;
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
      // the policy's rest rule (Labella): leave with probability P per tick (charged already)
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
  const bsw_policy* pol = params.method->policy;
  if (!pol || pol->stop_rule == BSW_STOP_NEVER) return false;
  const bool null_rule = pol->stop_rule == BSW_STOP_ALL_IN_ENDGAME;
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
