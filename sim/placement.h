// Where robots start and where resources appear (spec: World). All draws come from the
// environment stream, so placement depends on the seed alone.
#pragma once

#include <vector>

#include "sim/model.h"
#include "sim/physics.h"
#include "sim/rng.h"

namespace battswarm {

struct World;

// Robot start poses: `nest` fills a hexagonal lattice in the nest first and then the free
// lattice points nearest to it; `scatter` takes random lattice points in the scatter box.
// Throws std::invalid_argument when the robots do not fit.
std::vector<Pose2> place_robots(const Model& model, Rng& rng);

// True when (x, y) lies on the nest patch.
bool in_nest(const ArenaConfig& arena, double x, double y);

// Chooses cluster centres and weights for the clusters / powerlaw distributions.
void init_resource_layout(const Model& model, World& world);

// Places one new resource by the configured distribution, outside the nest and clear of robots
// and other resources. Returns its index.
int spawn_resource(const Model& model, World& world);

}  // namespace battswarm
