// Where robots start and where resources appear (spec: World). All draws come from the
// environment stream, so placement depends on the seed alone. Every count is checked at load
// against the room it is placed in (robot_start_spots, resource_room), so that placement costs
// time linear in the counts.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/model.h"
#include "sim/physics.h"
#include "sim/rng.h"

namespace battswarm {

struct World;

// Asked between the steps of building a world (lattice rows, spawns): true stops the build with
// BuildStopped. The app passes its stop-signal flag; null never stops.
using StopPoll = bool (*)();
struct BuildStopped : std::runtime_error {
  BuildStopped() : std::runtime_error("the world's build was stopped") {}
};

// Robot start poses: `nest` fills a hexagonal lattice in the nest first and then the free
// lattice points nearest to it; `scatter` takes random lattice points in the scatter box.
// Throws std::invalid_argument when the robots do not fit (robot_start_spots says so at load).
std::vector<Pose2> place_robots(const Model& model, Rng& rng, StopPoll stop = nullptr);

// How many start spots place_robots lays out for this config, counted exactly as it lays them
// out but only up to `limit`, so that the count costs O(limit + lattice rows).
size_t robot_start_spots(const RunConfig& config, size_t limit);

// The floor resources are drawn on and how much of it on_field of them keep clear: each keeps a
// disk of radius 1.5 sizes free of other centres. resources.on_field fits when need_m2 <= floor_m2:
// the cubes then cover at most a quarter of the floor, where random draws still land clear within
// a few tries (random packing jams near 55%), so spawning stays cheap.
struct ResourceRoom {
  double floor_m2 = 0;  // the band or field less the nest; for clusters at most their 3-sigma disks
  double need_m2 = 0;   // on_field keep-out disks
  int max_on_field = 0;
  std::vector<std::string> keys;  // the keys that decide it, for the load error
};
ResourceRoom resource_room(const RunConfig& config);

// True when (x, y) lies on the nest patch.
bool in_nest(const ArenaConfig& arena, double x, double y);

// Chooses cluster centres and weights for the clusters / powerlaw distributions.
void init_resource_layout(const Model& model, World& world);

// Places one new resource by the configured distribution, outside the nest and clear of robots
// and other resources. Returns its index. Costs O(resources) plus O(1) per draw.
int spawn_resource(const Model& model, World& world);

// The first resources.on_field spawns of a new world (the same draws as that many
// spawn_resource calls, in O(1) per draw); polls `stop` between spawns.
void spawn_initial_resources(const Model& model, World& world, StopPoll stop = nullptr);

}  // namespace battswarm
