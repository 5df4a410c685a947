// The rigid-body layer: ODE worlds for the two fidelities behind one small interface, so that
// sensors, controllers and the tick never see ODE. Robots are addressed by index.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "sim/model.h"

namespace battswarm {

// What the solver did, summed over the run so far (for benchmarks and tests).
struct PhysicsStats {
  int64_t contacts = 0;  // contact points handed to the solver
  int64_t solves = 0;    // solver calls (physics substeps)
};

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
  virtual PhysicsStats stats() const { return {}; }
};

// The full fidelity's s-bot, derived from robot.radius and robot.height. Body frame: x forward,
// y left, z up; heights are above the floor when the robot stands on it.
struct SbotGeometry {
  double wheel_radius = 0;  // m, each treel's central wheel (a sphere against the floor)
  double track_radius = 0;  // m, the track's ends: smaller, so they clear the floor when level
  double track_x = 0;       // m, track ends at x = +-track_x
  double treel_y = 0;       // m, treels at y = +-treel_y (the track gauge is 2 treel_y)
  double hull_radius = 0;   // m, the upright cylinder that touches other robots and walls
  double hull_z = 0;        // m, height of the hull's contact point
  double base_share = 0;    // share of the mass in the low base (the rest is the turret)
  double base_z = 0, turret_z = 0;  // m, heights of the two mass parts' centres
  double com_x = 0;         // m, centre of mass ahead of the wheel axle (negative: behind)
  double com_z = 0;         // m, height of the centre of mass (the body origin)
};
SbotGeometry sbot_geometry(const RobotConfig& robot);

// Creates the physics for model.fidelity with robots at the given starting poses. Seeds ODE's
// process-global generator from `ode_seed` (platform.md): call once per run, one run at a time.
std::unique_ptr<Physics> make_physics(const Model& model, const std::vector<Pose2>& start,
                                      unsigned long ode_seed);

}  // namespace battswarm
