// random_walk: the arena tests' controller (issue 2). A whole step of its own: a random walk
// with obstacle avoidance, forever, free of charge (MethodImpl::energy_free).
#include "sim/methods/builtin.h"
#include "sim/motion.h"

namespace battswarm {

Action random_walk_step(const ControllerParams& params, const Readings& readings, ControllerState& state, Rng& rng) {
  Action a;
  state.state = RobotState::Searching;
  const Wheels w = random_walk(params, readings, rng);
  a.v_left = w.left;
  a.v_right = w.right;
  return a;
}

}  // namespace battswarm
