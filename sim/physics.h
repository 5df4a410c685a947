// The rigid-body layer: ODE worlds for the two fidelities behind one small interface, so that
// sensors, controllers and the tick never see ODE. Robots are addressed by index.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "sim/model.h"

namespace battswarm {

struct Pose2 {
  double x = 0, y = 0;  // m
  double yaw = 0;       // rad, heading about +z
};

class Physics {
 public:
  virtual ~Physics() = default;
  // Treel linear speeds in m/s (already clamped to the actuator limit).
  virtual void set_drive(int robot, double v_left, double v_right) = 0;
  // A lost robot: motors off, body held where it stopped (an obstacle for the others).
  virtual void freeze(int robot) = 0;
  // One control tick of physics: model.substeps ODE steps of dt / substeps.
  virtual void step() = 0;
  virtual Pose2 pose(int robot) const = 0;
  virtual Eigen::Vector3d position3(int robot) const = 0;     // m, chassis centre
  virtual Eigen::Quaterniond orientation(int robot) const = 0;
  // Counted numerical trouble: NaN states or bodies outside the arena (style.md principle 11).
  virtual int numerical_faults() const = 0;
};

// Creates the physics for model.fidelity with robots at the given starting poses. Seeds ODE's
// process-global generator from `ode_seed` (platform.md): call once per run, one run at a time.
std::unique_ptr<Physics> make_physics(const Model& model, const std::vector<Pose2>& start,
                                      unsigned long ode_seed);

}  // namespace battswarm
