// Closed-form contacts of the full fidelity's shapes: spheres (treel wheels and track ends)
// on the floor plane z = 0, upright hull cylinders against each other and against the walls.
// These are the points, normals and depths ODE's own colliders give for the same shapes
// (tests/sim/sbot_physics_test.cpp checks them against dCollide), without the cost of ODE's
// spaces and dispatch. Header-only, no ODE.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace battswarm {

// One contact: `normal` points from the second body (or the static world) towards the first,
// so that moving the first along it separates them; `gap` < 0 is a penetration depth.
struct ContactPoint {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // m, on the second body's surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double gap = 0;  // m
};

// A sphere of `radius` centred at `centre` against the floor plane z = 0.
inline ContactPoint sphere_on_floor(const Eigen::Vector3d& centre, double radius) {
  return {{centre.x(), centre.y(), 0.0}, Eigen::Vector3d::UnitZ(), centre.z() - radius};
}

// Two upright cylinders of `radius` whose axes pass through a and b (points at the contact
// height): the normal is horizontal, from b's axis to a's, the point midway between the axes.
inline ContactPoint hull_on_hull(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const double dx = a.x() - b.x(), dy = a.y() - b.y(), d = std::hypot(dx, dy);
  ContactPoint c;
  c.normal = d > 1e-9 ? Eigen::Vector3d(dx / d, dy / d, 0) : Eigen::Vector3d::UnitX();
  c.pos = 0.5 * (a + b);
  c.gap = d - 2 * radius;
  return c;
}

// An upright cylinder of `radius` with its axis through a against the wall plane through
// `wall` with inward normal `inward` (horizontal).
inline ContactPoint hull_on_wall(const Eigen::Vector3d& a, double radius, const Eigen::Vector3d& wall,
                                 const Eigen::Vector3d& inward) {
  const double dist = (a - wall).dot(inward);
  return {a - dist * inward, inward, dist - radius};
}

}  // namespace battswarm
