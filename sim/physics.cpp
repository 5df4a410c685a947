#include "sim/physics.h"

#include <ode/ode.h>

namespace battswarm {

std::unique_ptr<Physics> make_planar_physics(const Model& model, const std::vector<Pose2>& start);
std::unique_ptr<Physics> make_sbot_physics(const Model& model, const std::vector<Pose2>& start);

std::unique_ptr<Physics> make_physics(const Model& model, const std::vector<Pose2>& start,
                                      unsigned long ode_seed) {
  static const bool initialised = dInitODE2(0) != 0;
  (void)initialised;
  // ODE's constraint reordering draws from one process-global generator: reset it per run
  dRandSetSeed(ode_seed);
  if (model.fidelity == Fidelity::Full) return make_sbot_physics(model, start);
  return make_planar_physics(model, start);
}

}  // namespace battswarm
