// The sensors: IR proximity ring, floor (nest) sensor, light sensor, resource detector and the
// encounter detector, all computed from robot centres through one neighbour grid.
#pragma once

#include "sim/model.h"

namespace battswarm {

struct World;

// Fills world.readings for every robot from the current poses, and appends this tick's
// encounter onsets to world.events.encounters (and counts them into readings).
void sense(const Model& model, World& world);

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace battswarm
