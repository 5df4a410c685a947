// The tick, written once (style.md principle 3; paper Algorithm 1 for the per-robot part):
// sense -> control -> actuate -> physics -> events -> energy -> stop -> monitors.
#include <algorithm>
#include <cmath>

#include "sim/placement.h"
#include "sim/sensors.h"
#include "sim/world.h"

namespace battswarm {
namespace {

void lose(World& w, int i);

// control: every robot's controller, a pure function of its readings and own state
void control(const Model& model, World& w) {
  for (int i = 0; i < model.robots; ++i) {
    w.actions[i] = control_step(model.controller, w.readings[i], w.ctrl[i], w.rng[i]);
    // a controller that finds itself flat off the nest is lost: world and controller agree
    if (w.ctrl[i].state == RobotState::Lost && !w.lost[i]) lose(w, i);
  }
}

// actuate: treel speeds within the actuator limit; lost robots stay still
void actuate(const Model& model, World& w) {
  const double vmax = model.config.robot.max_wheel_speed;
  for (int i = 0; i < model.robots; ++i) {
    if (w.lost[i]) continue;
    const Action& a = w.actions[i];
    w.physics->set_drive(i, std::clamp(a.v_left, -vmax, vmax), std::clamp(a.v_right, -vmax, vmax));
  }
}

// Takes `cost` from robot i's battery (never below 0); returns true if it ran flat.
bool drain(World& w, int i, Energy cost) {
  const Energy used = std::min(cost, w.battery[i]);
  w.battery[i] -= used;
  w.energy_used[i] += used;
  return cost > 0 && w.battery[i] == 0;
}

// A robot whose battery is empty is lost unless it is on the nest floor now (after physics):
// there it is at the charger, and its controller sends it to Charging (controller contract).
bool flat_off_nest(const Model& model, const World& w, int i) {
  const Pose2 p = w.physics->pose(i);
  return !in_nest(model.config.arena, p.x, p.y);
}

void lose(World& w, int i) {
  w.lost[i] = 1;
  w.ctrl[i].state = RobotState::Lost;  // the world decides death; the controller sees battery 0
  w.physics->freeze(i);
  w.events.deaths.push_back(i);
  // a carried resource falls at the robot's centre, so the task stays completable: off the nest
  // (a robot is never lost on it), inside the arena, and within pick-up reach of a neighbour
  if (w.carrying[i] >= 0) {
    Resource& res = w.resources[w.carrying[i]];
    const Pose2 p = w.physics->pose(i);
    res.x = p.x;
    res.y = p.y;
    res.carrier = -1;
    w.carrying[i] = -1;
  }
}

// events: pick-ups (lowest index wins a race), deliveries, charging, finished rounds
void resolve_events(const Model& model, World& w) {
  const Energy p = pickup_cost(model.controller);
  const double reach = model.reach_centre;
  for (int i = 0; i < model.robots; ++i) {
    if (w.lost[i]) continue;
    const Action& a = w.actions[i];
    const Pose2& ps = w.pose[i];
    if (a.pickup && w.carrying[i] < 0) {
      int best = -1;
      double best_d = reach;
      for (size_t k = 0; k < w.resources.size(); ++k) {
        const Resource& r = w.resources[k];
        if (!r.active || r.carrier >= 0) continue;
        const double d = std::hypot(r.x - ps.x, r.y - ps.y);
        if (d <= best_d) best_d = d, best = int(k);
      }
      if (best >= 0) {
        w.resources[best].carrier = i;
        w.carrying[i] = best;
        w.events.pickups.push_back({i, best});
        if (drain(w, i, p) && flat_off_nest(model, w, i)) lose(w, i);
      }
    }
    if (a.drop && w.carrying[i] >= 0 && w.readings[i].on_nest) {
      const int k = w.carrying[i];
      w.resources[k].active = false;
      w.resources[k].carrier = -1;
      w.carrying[i] = -1;
      ++w.collected;
      ++w.delivered[i];
      w.events.drops.push_back({i, k});
      if (w.spawned < model.total_resources) spawn_resource(model, w);
    }
    if (a.charge && a.charge_to > w.battery[i]) {
      // energy is only ever put in; a charge target below the battery leaves it as it is
      w.energy_in[i] += a.charge_to - w.battery[i];
      w.battery[i] = a.charge_to;
    }
    if (a.round_ended) {
      w.events.rounds.push_back(w.ctrl[i].last_round);
      w.events.rounds.back().robot = i;
    }
  }
}

// energy: the per-tick cost of the state each robot is in after this tick's control step
void account_energy(const Model& model, World& w) {
  for (int i = 0; i < model.robots; ++i) {
    if (w.lost[i]) continue;
    if (drain(w, i, tick_cost(model.controller, w.ctrl[i].state)) && flat_off_nest(model, w, i))
      lose(w, i);
  }
}

StopReason check_stop(const Model& model, const World& w) {
  if (w.collected >= model.total_resources) return StopReason::AllCollected;
  if (std::all_of(w.lost.begin(), w.lost.end(), [](char l) { return l != 0; }))
    return StopReason::AllLost;
  // endgame_stop reads the controller states of live robots; lost ones are marked Lost there
  if (endgame_stop(model.controller, w.ctrl.data(), model.robots))
    return StopReason::Endgame;
  if (w.tick >= model.time_limit_ticks) return StopReason::TimeLimit;
  return StopReason::None;
}

}  // namespace

void step(const Model& model, World& w) {
  if (w.tick == 0) start_monitors(model, w);  // resting heights from the start pose
  w.events.clear();
  sense(model, w);
  control(model, w);
  actuate(model, w);
  w.physics->step();
  resolve_events(model, w);
  account_energy(model, w);
  ++w.tick;
  w.stop = check_stop(model, w);
  check_monitors(model, w);  // the state this tick left: NaN, arena, floor, overlaps, energy
}

StopReason run_to_end(const Model& model, World& w) {
  while (w.stop == StopReason::None && !w.monitor.fault) step(model, w);
  return w.stop;
}

}  // namespace battswarm
