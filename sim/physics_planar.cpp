// Planar fidelity: one ODE body per robot, held to the floor plane, driven by setting its
// velocity from the differential-drive kinematics every substep. Holding is by projection after
// each step (z, roll and pitch reset, as ODE's demo_plane2d does after its Plane2D joint): with
// no gravity and contact normals in the plane, a Plane2D joint would only add solver rows (it
// halved the speed). Robot-robot and robot-wall contacts are found with our own grid (discs
// against discs and four walls, cheaper than ODE's spaces for equal discs) and resolved by ODE
// contact joints.
#include <ode/ode.h>

#include <cmath>

#include "sim/physics.h"
#include "sim/spatial_grid.h"

namespace battswarm {
namespace {

class PlanarPhysics final : public Physics {
 public:
  PlanarPhysics(const Model& model, const std::vector<Pose2>& start) : model_(model) {
    const RunConfig& c = model.config;
    radius_ = c.robot.radius;
    h_ = model.dt / model.substeps;
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, 0);  // held to the plane by projection; no floor contacts
    dWorldSetQuickStepNumIterations(world_, c.physics.quickstep_iterations);
    dWorldSetERP(world_, 0.2);
    dWorldSetCFM(world_, 1e-5);
    contacts_ = dJointGroupCreate(0);
    const int n = int(start.size());
    bodies_.resize(n);
    drive_v_.assign(n, 0.0);
    drive_w_.assign(n, 0.0);
    frozen_.assign(n, 0);
    x_.resize(n);
    y_.resize(n);
    for (int i = 0; i < n; ++i) {
      dBodyID b = dBodyCreate(world_);
      dMass m;
      dMassSetCylinderTotal(&m, c.robot.mass, 3, radius_, c.robot.height);
      dBodySetMass(b, &m);
      dBodySetPosition(b, start[i].x, start[i].y, c.robot.height / 2);
      set_yaw(b, start[i].yaw);
      bodies_[i] = b;
    }
    yaw_.resize(n);
    for (int i = 0; i < n; ++i) yaw_[i] = yaw_of(bodies_[i]);
    grid_.reset(c.arena.size_x, c.arena.size_y, std::max(model.contact_distance, 0.05), n);
  }
  ~PlanarPhysics() override {
    dJointGroupDestroy(contacts_);
    dWorldDestroy(world_);
  }

  void set_drive(int i, double vl, double vr) override {
    drive_v_[i] = 0.5 * (vl + vr);
    drive_w_[i] = (vr - vl) / model_.controller.wheel_base;
  }
  void freeze(int i) override {
    if (frozen_[i]) return;
    frozen_[i] = 1;
    drive_v_[i] = drive_w_[i] = 0;
    dBodySetLinearVel(bodies_[i], 0, 0, 0);
    dBodySetAngularVel(bodies_[i], 0, 0, 0);
    dBodySetKinematic(bodies_[i]);
  }

  void step() override {
    for (int s = 0; s < model_.substeps; ++s) substep();
  }

  Pose2 pose(int i) const override {
    const dReal* p = dBodyGetPosition(bodies_[i]);
    return {p[0], p[1], yaw_[i]};
  }
  Eigen::Vector3d position3(int i) const override {
    const dReal* p = dBodyGetPosition(bodies_[i]);
    return {p[0], p[1], p[2]};
  }
  Eigen::Quaterniond orientation(int i) const override {
    const dReal* q = dBodyGetQuaternion(bodies_[i]);
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  }
  int numerical_faults() const override { return faults_; }

 private:
  static double yaw_of(dBodyID b) {
    const dReal* q = dBodyGetQuaternion(b);
    return 2.0 * std::atan2(q[3], q[0]);
  }
  static void set_yaw(dBodyID b, double yaw) {
    const dReal q[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
    dBodySetQuaternion(b, q);
  }

  void add_contact(dBodyID a, dBodyID b, double px, double py, double nx, double ny, double depth) {
    dContact c{};
    c.surface.mode = dContactSoftERP | dContactSoftCFM;
    c.surface.mu = 0;  // frictionless hulls: robots slide past each other instead of jamming
    c.surface.soft_erp = 0.5;
    c.surface.soft_cfm = 1e-4;
    c.geom.pos[0] = px;
    c.geom.pos[1] = py;
    c.geom.pos[2] = model_.config.robot.height / 2;
    c.geom.normal[0] = nx;  // points from b towards a: moving a along it separates them
    c.geom.normal[1] = ny;
    c.geom.depth = depth;
    dJointID j = dJointCreateContact(world_, contacts_, &c);
    dJointAttach(j, a, b);
  }

  void substep() {
    const int n = int(bodies_.size());
    const double sx = model_.config.arena.size_x, sy = model_.config.arena.size_y;
    // actuate: velocity from the differential-drive command, along the current heading
    for (int i = 0; i < n; ++i) {
      const dReal* p = dBodyGetPosition(bodies_[i]);
      x_[i] = p[0];
      y_[i] = p[1];
      if (frozen_[i]) continue;
      const double yaw = yaw_[i];
      dBodySetLinearVel(bodies_[i], drive_v_[i] * std::cos(yaw), drive_v_[i] * std::sin(yaw), 0);
      dBodySetAngularVel(bodies_[i], 0, 0, drive_w_[i]);
    }
    // contacts: robot pairs closer than a diameter, and robots touching a wall
    grid_.build(x_.data(), y_.data(), n);
    const double d2 = model_.contact_distance * model_.contact_distance;
    for (int i = 0; i < n; ++i) {
      grid_.for_each_near(x_[i], y_[i], [&](int j) {
        if (j <= i || (frozen_[i] && frozen_[j])) return;
        const double dx = x_[i] - x_[j], dy = y_[i] - y_[j];
        const double dd = dx * dx + dy * dy;
        if (dd >= d2) return;
        const double d = std::sqrt(dd);
        const double nx = d > 1e-9 ? dx / d : 1.0, ny = d > 1e-9 ? dy / d : 0.0;
        add_contact(bodies_[i], bodies_[j], 0.5 * (x_[i] + x_[j]), 0.5 * (y_[i] + y_[j]), nx, ny,
                    model_.contact_distance - d);
      });
      if (frozen_[i]) continue;
      const double r = radius_;
      if (x_[i] < r) add_contact(bodies_[i], nullptr, 0, y_[i], 1, 0, r - x_[i]);
      if (x_[i] > sx - r) add_contact(bodies_[i], nullptr, sx, y_[i], -1, 0, x_[i] - (sx - r));
      if (y_[i] < r) add_contact(bodies_[i], nullptr, x_[i], 0, 0, 1, r - y_[i]);
      if (y_[i] > sy - r) add_contact(bodies_[i], nullptr, x_[i], sy, 0, -1, y_[i] - (sy - r));
    }
    dWorldQuickStep(world_, h_);
    dJointGroupEmpty(contacts_);
    // hold each body to the plane: height, roll and pitch back to the floor pose
    const double z = model_.config.robot.height / 2;
    for (int i = 0; i < n; ++i) {
      dBodyID b = bodies_[i];
      if (frozen_[i]) {
        yaw_[i] = yaw_of(b);  // ODE still renormalises a kinematic body's quaternion
        continue;
      }
      set_yaw(b, yaw_of(b));
      yaw_[i] = yaw_of(b);  // the heading the held quaternion gives: read by pose() and the next actuate
      const dReal* w = dBodyGetAngularVel(b);
      dBodySetAngularVel(b, 0, 0, w[2]);
      const dReal* v = dBodyGetLinearVel(b);
      dBodySetLinearVel(b, v[0], v[1], 0);
      const dReal* p0 = dBodyGetPosition(b);
      dBodySetPosition(b, p0[0], p0[1], z);
      const dReal* p = dBodyGetPosition(b);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || p[0] < -0.01 || p[0] > sx + 0.01 ||
          p[1] < -0.01 || p[1] > sy + 0.01)
        ++faults_;
    }
  }

  const Model& model_;
  double radius_ = 0.058;
  double h_ = 0.1;
  dWorldID world_{};
  dJointGroupID contacts_{};
  std::vector<dBodyID> bodies_;
  std::vector<double> drive_v_, drive_w_, x_, y_;
  std::vector<double> yaw_;  // rad, each body's heading as its quaternion gives it now
  std::vector<char> frozen_;
  SpatialGrid grid_;
  int faults_ = 0;
};

}  // namespace

std::unique_ptr<Physics> make_planar_physics(const Model& model, const std::vector<Pose2>& start) {
  return std::make_unique<PlanarPhysics>(model, start);
}

}  // namespace battswarm
