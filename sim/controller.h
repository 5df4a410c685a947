// The controller interface: what a robot senses, what it decides, and the per-robot state it
// keeps. A controller is a plain function of (params, readings, state, rng) -> action with no
// access to ODE or the world (style.md, principle 4). The world turns actions into motion,
// pick-ups, drops and charging, and does all energy accounting itself.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <battswarm/plugin.h>

#include "sim/config.h"
#include "sim/rng.h"
#include "sim/robot_state.h"

namespace battswarm {

inline constexpr int kMaxProximitySensors = 64;

// One tick of sensor readings for one robot.
struct Readings {
  int64_t tick = 0;
  bool on_nest = false;          // floor sensor: chassis centre over the nest patch
  double light_bearing = 0.0;    // rad, direction of the nest light relative to the heading, (-pi, pi]
  bool resource_seen = false;    // a free resource within the resource sensor range
  double resource_bearing = 0.0; // rad, to the nearest free resource, relative to the heading
  double resource_distance = 0;  // m, centre to centre
  bool resource_in_reach = false;  // the nearest free resource is within pickup range (hull to centre)
  int proximity_count = 8;       // sensors in the IR ring; sensor i points at bearing 2*pi*i/count
  // m, hull-to-obstacle distance seen by each IR sensor; proximity_range when nothing is seen
  std::array<float, kMaxProximitySensors> proximity{};
  int encounters = 0;            // encounter onsets this tick (with hysteresis), outside the nest
  bool carrying = false;         // holds a resource
  Energy battery = 0;            // current battery level
};

// What the controller asks of the world this tick.
struct Action {
  double v_left = 0.0;   // m/s, left treel linear speed (clamped by the world)
  double v_right = 0.0;  // m/s, right treel linear speed
  bool pickup = false;   // grab the resource in reach; the result shows in next tick's carrying
  bool drop = false;     // deposit the carried resource (counts as collected when on the nest)
  // raise the battery to charge_to and count charge_to - battery as energy put in; the world
  // never removes energy: a charge_to below the current battery leaves the battery as it is
  bool charge = false;
  Energy charge_to = 0;
  bool round_ended = false;  // state.last_round holds a finished round to record
};
// The world applies an Action in this order: wheels; pickup (a free resource within reach is
// attached, lowest robot index wins, pickup_cost charged once); drop (on the nest and carrying:
// one resource collected); charge; round_ended (append state.last_round to rounds.csv). After
// physics it subtracts tick_cost(params, state.state) for the state this step left, clamped
// at 0; a battery at 0 outside the nest makes the robot Lost (wheels 0, kept as an obstacle).

struct MethodImpl;  // sim/method.h: the registry's handle for one method

// Derived, read-only controller parameters in ticks and energy units (built once per run).
struct ControllerParams {
  const MethodImpl* method = nullptr;  // resolved once from config.method (sim/method.h)
  std::vector<double> method_params;   // a plugin method's parameters, in declaration order
  double dt = 0.2;                 // s per control tick
  double speed = 0.15;             // m/s cruise
  double wheel_base = 0.116;       // m, distance between treels
  double heading_noise = 0.1;      // rad per tick
  double proximity_range = 0.15;   // m
  double avoid_gain = 1.0;
  double max_wheel_speed = 0.3;    // m/s, treel limit
  int64_t nest_delay_ticks = 100;  // ticks, base nest delay (energy.nest_delay_s)
  int64_t tau_ticks = 50;          // ticks, endgame nest-delay growth per round (adaptive.tau_s)
  int64_t collect_ticks = 5;       // ticks, time Collecting takes (adaptive.collect_s)
  Energy alpha_s_tick = 250000;    // energy per tick while Searching
  Energy alpha_r_tick = 200000;    // energy per tick while Retreating
  Energy pickup_energy = 5000000;  // energy per successful pick-up (p)
  RunConfig config;                // the source values, for anything not derived above
};
ControllerParams make_controller_params(const RunConfig& config);

// One finished round, as written to rounds.csv. round counts from 0; v is the count the update
// used (after adaptive.v_cap); for baseline, labella and liu EL/C/EU hold the fixed handling
// (EL = baseline.retreat_below, C = 1 - EL, EU = 1); P and Ts_s are 0 unless the method has them.
struct RoundRecord {
  int robot = 0;
  int round = 0;
  double t_leave_s = 0, t_return_s = 0;
  int f = 0;
  int v = 0;
  double dE = 0;
  double EL_before = 0, C_before = 0, EL_after = 0, C_after = 0, EU_after = 0;
  int eee = 0;
  double nest_delay_s = 0;
  double P = 0;     // Labella only
  double Ts_s = 0;  // Liu only
};

// Everything a robot's controller remembers between ticks.
struct ControllerState {
  int robot = 0;                 // robot index, copied into every RoundRecord
  RobotState state = RobotState::Searching;
  // adaptive thresholds, battery fractions
  double EL = 0.3, C = 0.5, EU = 0.8;
  bool eee = false;              // entered the Energy Efficiency Endgame
  int64_t timer = 0;             // ticks left in the current timed phase (collecting, nest delay)
  bool pickup_pending = false;   // Collecting: asked for a pick-up, its result is in next readings
  int64_t nest_delay = 0;        // ticks, current nest delay (grows in the endgame)
  // the current round
  int round = 0;
  int64_t leave_tick = 0, return_tick = 0;
  Energy battery_at_leave = 0, battery_at_return = 0;
  int v = 0;                     // encounters this round
  int f = 0;                     // brought a resource home this round
  int64_t search_ticks = 0;      // ticks spent searching this round
  // the policy's other decisions (bsw_decision)
  bool rest = false;             // rest in the nest after charging (Labella)
  double P = 0.033;              // leave probability per tick while resting (Labella)
  double Ts_s = 0;               // s, searching-time limit per round, 0 for none (Liu)
  int64_t search_limit_ticks = INT64_MAX;  // ticks, Ts_s in ticks
  int resources_delivered = 0;
  RoundRecord last_round;
  // the method's own per-robot state (bsw_policy::state_size bytes of it)
  alignas(16) unsigned char method_state[BSW_MAX_STATE_BYTES] = {};
};

// A fresh robot at the start of a run, in the nest with a battery at E^U: the policy's start
// decision (a controller method's start). May throw MethodFault (sim/method.h).
ControllerState initial_controller_state(const ControllerParams& params, int robot);
// The battery a robot starts with: E^U of its policy's starting thresholds (1 for baseline, Labella,
// Liu and controllers), times energy.initial_battery under initial_rule own; energy.initial_battery
// itself under same, or under auto when it is set (> 0).
Energy initial_battery(const ControllerParams& params, const ControllerState& robot);
// The same for robot 0 (the built-in policies start every robot alike).
Energy initial_battery(const ControllerParams& params);
// The name rounds.csv and messages use.
const char* method_name(const ControllerParams& params);

// Energy the world subtracts after a tick that ended in state s: alpha_s / control_hz while
// Searching, alpha_r / control_hz while Retreating, 0 otherwise and always 0 for random_walk.
Energy tick_cost(const ControllerParams& params, RobotState s);
// Energy the world subtracts once for a successful pick-up (p; 0 for RandomWalk).
Energy pickup_cost(const ControllerParams& params);

// One control step, through params.method (one indirect call). Pure: reads params and
// readings, updates state, draws from rng; a plugin's fault throws MethodFault.
// Timing: Collecting lasts collect_ticks ticks, the pick-up is asked on the last of them and the
// next step reads carrying (Retreating) or not (Searching); Charging lasts nest_delay ticks from
// the arrival tick, and the step after them ends the round (adapt, charge, record) and, in the
// same tick, leaves (Searching), rests (Labella) or retires (not recharged). Liu: Searching
// ends once liu_limit_ticks(T_s) ticks were spent searching this round.
Action control_step(const ControllerParams& params, const Readings& readings,
                    ControllerState& state, Rng& rng);

// Whether the method's own endgame stop rule holds for this swarm (paper Table 1), given every
// robot's state, by the policy's stop_rule. BSW_STOP_ALL_IN_ENDGAME_HOME (Well/Ill): every live
// (non-Lost) robot is in EEE and waiting in the nest, i.e. not out on a round (Charging, Resting
// or Retired, states only entered on the nest); BSW_STOP_ALL_IN_ENDGAME (Null, labella+null,
// liu+null): every live robot is in EEE. False with no live robot (that stop is all_lost) and
// always false for baseline, labella, liu and controller methods.
bool endgame_stop(const ControllerParams& params, const ControllerState* states, int count);

}  // namespace battswarm
