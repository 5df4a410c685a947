// Physics monitors (style.md principle 11): checks of a run's state after every tick that fail
// the run loudly, with the tick, the robot and the value, as soon as the simulation stops being
// physical: a NaN, a robot outside the arena or off the floor, two robots inside each other,
// energy that does not add up, or numerical trouble counted by the physics itself.
// They read only the Physics interface and the World; they never change the simulation.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/model.h"

namespace battswarm {

struct World;

// What a monitor found, for the run's error message and .failed record.
struct MonitorFault {
  enum class Kind : uint8_t { NaN, OutsideArena, OffFloor, Tipped, Overlap, Energy, PhysicsCount };
  Kind kind = Kind::NaN;
  int64_t tick = 0;    // the state after this many control ticks
  int robot = -1;      // -1 when the physics counted the fault without naming a robot
  int other = -1;      // the second robot of an overlap, else -1
  double value = 0;    // what was measured (m, rad, nano-batteries or a count; see `message`)
  std::string message; // one line: "physics monitor: tick T (t s), robot i: what (value, limit)"
};
const char* monitor_kind_name(MonitorFault::Kind k);

// Tolerances. Normal runs stay well inside them (tests/sim/monitors_test.cpp prints the margins):
// the planar fidelity's soft contacts let crowded robots sink up to 0.033 m (0.57 r) into each
// other and 0.013 m (0.22 r) into a wall; the full fidelity's chassis rocks by under a millimetre
// and 3 degrees. A fault (an exploding solver, a body through a wall) goes far beyond them.
struct MonitorLimits {
  double overlap = 1.0;   // robot radii: centres closer than 2 r - r = r (each inside the other)
  double wall = 0.5;      // robot radii: a centre may come this much closer than r to a wall
  double height = 0.02;   // m, the chassis may move this far from its resting height
  double tilt = 0.5236;   // rad (30 deg), the body's z axis may lean this far from vertical
  // ticks between overlap checks: at 256 planar robots the pair scan costs 4.6 % of a tick
  // (callgrind), the per-robot checks 1.7 %; every 5th tick keeps the two near 2.6 %
  int64_t overlap_every = 5;
};

// The monitors' own state in World: each robot's resting height, the first fault and the worst
// values seen so far (so that tests can show how far normal runs stay from the limits).
struct MonitorState {
  std::vector<double> rest_z;          // m, chassis height at the start of the run
  std::optional<MonitorFault> fault;   // the first fault; the run stops at it
  double worst_overlap = 0;            // m, deepest interpenetration of two robots seen
  double worst_wall = 0;               // m, deepest a centre came inside r of a wall
  double worst_height = 0;             // m, largest |z - resting z|
  double worst_tilt = 0;               // rad, largest lean of a body's z axis
  double worst_cos_tilt = 1;           // its cosine
  std::vector<double> x, y;            // m, robot centres after the tick (scratch)
};

// Records every robot's resting height from the start pose. step() calls it before tick 0.
void start_monitors(const Model& model, World& world);

// Checks the state the last tick left (step() calls it at the end of every tick; overlaps every
// limits.overlap_every ticks) and records the first fault in world.monitor.fault. Overlaps are
// found through the neighbour grid the sensors built at the start of the tick (robots move far
// less than a grid cell per tick; a body that moved more is checked against every robot).
void check_monitors(const Model& model, World& world, const MonitorLimits& limits = {});

}  // namespace battswarm
