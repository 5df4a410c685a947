// A scripted stand-in for the world, for controller tests without physics: it builds synthetic
// Readings from a per-round script and plays the world's side of the contract in
// sim/controller.h (pick-up with p, drop, charge that never lowers the battery, tick_cost,
// Lost at 0 outside the nest), counting energy exactly.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "sim/controller.h"

namespace battswarm::testing {

// What the world does to a robot during one round.
struct RoundScript {
  int64_t leave_ticks = 1;    // Searching ticks before the robot is off the nest floor
  int64_t find_after = -1;    // Searching ticks off the nest before a resource is in reach; -1 never
  int64_t return_ticks = 10;  // Retreating ticks before it is back on the nest
  int encounters = 0;         // encounter onsets, reported on the first tick off the nest
};

class ScriptedWorld {
 public:
  // The script for round k is rounds[min(k, size-1)]: the last entry repeats.
  ScriptedWorld(const ControllerParams& params, std::vector<RoundScript> rounds, int robot = 0,
                uint64_t seed = 1)
      : params_(params), rounds_(std::move(rounds)), rng_(seed, uint64_t(robot)) {
    state = initial_controller_state(params_, robot);
    battery = initial_battery(params_);
    energy_initial = battery;
  }

  // One control tick: sense, control, actuate, move, energy.
  Action step() {
    const Readings r = readings();
    if (!on_nest) encounters_sent_ = true;
    const RobotState before = state.state;
    last_action = control_step(params_, r, state, rng_);
    const Action& a = last_action;

    if (a.pickup && resource_) {
      carrying = true;
      resource_ = false;
      spend(pickup_cost(params_));
    }
    if (a.drop && on_nest && carrying) {
      carrying = false;
      ++collected;
    }
    if (a.charge && a.charge_to > battery) {
      energy_in += a.charge_to - battery;
      battery = a.charge_to;
    }
    if (a.round_ended) records.push_back(state.last_round);
    // leaving the nest starts the next round's script
    if (state.state == RobotState::Searching &&
        (before == RobotState::Charging || before == RobotState::Resting))
      reset_round();
    move();
    spend(tick_cost(params_, state.state));
    ++tick;
    return a;
  }

  // Steps until pred() holds (checked before each step) or max_ticks pass; true if it held.
  bool run_until(const std::function<bool()>& pred, int64_t max_ticks) {
    for (int64_t i = 0; i < max_ticks; ++i) {
      if (pred()) return true;
      step();
    }
    return pred();
  }

  const RoundScript& script() const {
    return rounds_[std::min<size_t>(size_t(state.round), rounds_.size() - 1)];
  }

  Readings readings() const {
    Readings r;
    r.tick = tick;
    r.on_nest = on_nest;
    r.light_bearing = 0.0;
    r.resource_seen = resource_;
    r.resource_in_reach = resource_;
    r.proximity_count = 8;
    r.proximity.fill(float(params_.proximity_range));  // nothing in IR range
    r.encounters = (!on_nest && !encounters_sent_) ? script().encounters : 0;
    r.carrying = carrying;
    r.battery = battery;
    return r;
  }

  ControllerState state;
  Energy battery = 0;
  Energy energy_initial = 0;
  Energy energy_in = 0;    // put in by charges
  Energy energy_used = 0;  // tick costs and pick-ups
  int64_t tick = 0;
  bool on_nest = true;
  bool carrying = false;
  int collected = 0;
  Action last_action;
  std::vector<RoundRecord> records;

 private:
  void spend(Energy e) {
    e = std::min(e, battery);
    battery -= e;
    energy_used += e;
  }

  void reset_round() {
    leave_progress_ = searched_ = retreat_progress_ = 0;
    resource_ = false;
    encounters_sent_ = false;
  }

  // the script's geometry: leave the nest, find a resource, come back
  void move() {
    const RoundScript& s = script();
    if (state.state == RobotState::Searching) {
      if (on_nest) {
        if (++leave_progress_ >= s.leave_ticks) on_nest = false;
      } else {
        ++searched_;
      }
      if (!on_nest && s.find_after >= 0 && searched_ >= s.find_after && !carrying) resource_ = true;
    } else if (state.state == RobotState::Retreating) {
      if (++retreat_progress_ >= s.return_ticks) on_nest = true;
    }
  }

  ControllerParams params_;
  std::vector<RoundScript> rounds_;
  Rng rng_;
  int64_t leave_progress_ = 0, searched_ = 0, retreat_progress_ = 0;
  bool resource_ = false;
  bool encounters_sent_ = false;
};

// Params for a method with the spec's defaults.
inline ControllerParams params_for(const char* method) {
  RunConfig c;
  c.method = method;
  return make_controller_params(c);
}

}  // namespace battswarm::testing
