// The validated, derived, read-only parameters of one run (style.md principle 1). Built once
// from a RunConfig; every stage takes it as `const Model&`.
#pragma once

#include <cstdint>

#include "sim/config.h"
#include "sim/controller.h"

namespace battswarm {

enum class Fidelity : uint8_t { Planar, Full };
enum class Distribution : uint8_t { SingleSource, Uniform, Clusters, PowerLaw };

struct Model {
  RunConfig config;
  ControllerParams controller;
  Fidelity fidelity = Fidelity::Planar;
  Distribution distribution = Distribution::SingleSource;
  int robots = 0;
  double dt = 0.2;                 // s per control tick
  int substeps = 2;                // physics steps per control tick
  int64_t time_limit_ticks = 0;    // ticks
  int64_t ticks_per_second = 5;    // control ticks per timeseries row
  int total_resources = 0;         // resources that can ever be collected (on_field + respawn_until)
  double contact_distance = 0.0;   // m, centre distance at which two robots touch (2 r)
  double proximity_centre = 0.0;   // m, centre distance within which IR sensors see a robot
  double encounter_centre = 0.0;   // m, centre distance of an encounter onset (2 r + encounter_range)
  double reach_centre = 0.0;       // m, robot-centre to resource-centre distance within reach
};

// Derives the model; throws std::invalid_argument on names that loading should have rejected.
Model make_model(const RunConfig& config);

}  // namespace battswarm
