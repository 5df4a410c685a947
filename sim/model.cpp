#include "sim/model.h"

#include <cmath>
#include <stdexcept>

namespace battswarm {

Model make_model(const RunConfig& config) {
  Model m;
  m.config = config;
  m.controller = make_controller_params(config);
  const std::string& f = config.swarm.fidelity;
  if (f == "planar") m.fidelity = Fidelity::Planar;
  else if (f == "full") m.fidelity = Fidelity::Full;
  else throw std::invalid_argument("swarm.fidelity: unknown fidelity '" + f + "'");
  const std::string& d = config.resources.distribution;
  if (d == "single_source") m.distribution = Distribution::SingleSource;
  else if (d == "uniform") m.distribution = Distribution::Uniform;
  else if (d == "clusters") m.distribution = Distribution::Clusters;
  else if (d == "powerlaw") m.distribution = Distribution::PowerLaw;
  else throw std::invalid_argument("resources.distribution: unknown distribution '" + d + "'");
  m.robots = config.swarm.size;
  m.dt = 1.0 / config.physics.control_hz;
  m.substeps = m.fidelity == Fidelity::Planar ? config.physics.substeps : config.physics.full_substeps;
  m.time_limit_ticks = std::llround(config.stop.time_limit_s * config.physics.control_hz);
  m.ticks_per_second = std::max<int64_t>(1, std::llround(config.physics.control_hz));
  m.total_resources = config.resources.on_field + config.resources.respawn_until;
  const double r = config.robot.radius;
  m.contact_distance = 2.0 * r;
  m.proximity_centre = 2.0 * r + config.robot.proximity_range;
  m.encounter_centre = 2.0 * r + config.robot.encounter_range;
  m.reach_centre = r + config.robot.pickup_range;
  return m;
}

}  // namespace battswarm
