// The mutable state of one run (style.md principle 1: Model is const, World changes), and the
// tick that advances it. Robots and resources are addressed by index.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "sim/controller.h"
#include "sim/model.h"
#include "sim/monitors.h"
#include "sim/physics.h"
#include "sim/placement.h"
#include "sim/rng.h"
#include "sim/snapshot.h"
#include "sim/spatial_grid.h"

namespace battswarm {

struct Resource {
  double x = 0, y = 0;  // m, on the floor
  int carrier = -1;     // robot index while carried
  bool active = false;  // on the field or carried (false once delivered)
};

// What happened in one tick, read by energy accounting, recorders and metrics (no callbacks).
struct TickEvents {
  struct Pair {
    int a, b;
  };
  std::vector<Pair> pickups;      // (robot, resource)
  std::vector<Pair> drops;        // (robot, resource) delivered in the nest
  std::vector<Pair> encounters;   // (robot, robot) onsets, a < b
  std::vector<int> deaths;        // robots whose battery reached 0
  std::vector<RoundRecord> rounds;
  void clear() {
    pickups.clear();
    drops.clear();
    encounters.clear();
    deaths.clear();
    rounds.clear();
  }
};

enum class StopReason : uint8_t { None, AllCollected, AllLost, Endgame, TimeLimit };
const char* stop_reason_name(StopReason r);

struct World {
  int64_t tick = 0;
  std::unique_ptr<Physics> physics;
  // per robot (index = robot id)
  std::vector<Pose2> pose;
  std::vector<ControllerState> ctrl;
  std::vector<Readings> readings;
  std::vector<Action> actions;
  std::vector<Rng> rng;
  std::vector<Energy> battery, energy_in, energy_used;
  Energy energy_start = 0;              // swarm total of the starting charges (part of energy_in)
  std::vector<int> carrying;            // resource index or -1
  std::vector<int> delivered;           // resources this robot brought home
  std::vector<char> lost;
  std::vector<char> on_nest;            // floor sensor of each robot this tick
  // resources
  std::vector<Resource> resources;
  int spawned = 0;
  int collected = 0;
  std::vector<Vec2> cluster_centres;    // clusters / powerlaw distributions
  std::vector<double> cluster_weights;  // cumulative, normalised
  // sensing
  Rng env_rng;
  SpatialGrid grid;
  std::vector<double> xs, ys;           // robot centres, m, for the grid
  std::unordered_set<uint64_t> engaged; // robot pairs in an encounter, not yet 0.4 m apart
  TickEvents events;
  StopReason stop = StopReason::None;
  MonitorState monitor;                 // physics monitors; a run stops at monitor.fault
};

// A new world: robots placed per swarm.placement, resources spawned, ODE seeded from the seed.
// `stop` is polled between the build's steps (sim/placement.h); true throws BuildStopped.
World make_world(const Model& model, StopPoll stop = nullptr);

// One tick: sense, control, actuate, physics, events, energy, stop check, monitors.
void step(const Model& model, World& world);

// Runs ticks until a stop rule fires or a monitor faults; returns the reason (None on a fault).
StopReason run_to_end(const Model& model, World& world);

// The plain picture of the world now (for recorders, trajectories and the renderer).
Snapshot snapshot(const Model& model, const World& world);

// Swarm totals, in energy units.
struct EnergyTotals {
  Energy in = 0, used = 0, left = 0;
};
EnergyTotals energy_totals(const World& world);

// A 64-bit hash of the world's observable state (poses, batteries, states, resources).
uint64_t state_hash(const World& world);

}  // namespace battswarm
