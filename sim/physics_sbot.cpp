// Full fidelity: each s-bot is a 3D multibody under gravity on a floor with friction: a chassis
// box carrying the turret cylinder and two passive frictionless casters, and two treel wheels
// on motorised hinges (differential drive with speed and torque limits). Collision through
// an ODE hash space; walls are static boxes.
#include <ode/ode.h>

#include <array>
#include <cmath>

#include "sim/physics.h"

namespace battswarm {
namespace {

// Part kinds, stored in each geom's data pointer with the robot index, for surface selection.
enum Part : int { kFloor = 0, kWall, kChassis, kCaster, kWheel, kTurret };

struct GeomTag {
  int robot = -1;
  Part part = kFloor;
};

// s-bot dimensions (m), derived from its ~0.116 m width and ~0.1 m height.
struct SbotGeometry {
  double wheel_r = 0.022, wheel_w = 0.018;
  double chassis_lx = 0.09, chassis_ly = 0.07, chassis_lz = 0.03;
  double caster_r = 0.012;
  double turret_h = 0.05;
};

class SbotPhysics final : public Physics {
 public:
  SbotPhysics(const Model& model, const std::vector<Pose2>& start) : model_(model) {
    const RunConfig& c = model.config;
    h_ = model.dt / model.substeps;
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, -9.81);
    dWorldSetQuickStepNumIterations(world_, c.physics.quickstep_iterations);
    dWorldSetERP(world_, 0.2);
    dWorldSetCFM(world_, 1e-5);
    dWorldSetContactSurfaceLayer(world_, 0.0005);
    space_ = dHashSpaceCreate(nullptr);
    dHashSpaceSetLevels(space_, -5, 0);
    contacts_ = dJointGroupCreate(0);
    tags_.reserve(4 + 5 * start.size());
    add_static(dCreatePlane(space_, 0, 0, 1, 0), kFloor);
    const double sx = c.arena.size_x, sy = c.arena.size_y, t = c.arena.wall_thickness,
                 wh = c.arena.wall_height;
    add_static(at(dCreateBox(space_, sx + 2 * t, t, wh), sx / 2, -t / 2, wh / 2), kWall);
    add_static(at(dCreateBox(space_, sx + 2 * t, t, wh), sx / 2, sy + t / 2, wh / 2), kWall);
    add_static(at(dCreateBox(space_, t, sy, wh), -t / 2, sy / 2, wh / 2), kWall);
    add_static(at(dCreateBox(space_, t, sy, wh), sx + t / 2, sy / 2, wh / 2), kWall);
    robots_.resize(start.size());
    for (size_t i = 0; i < start.size(); ++i) build_robot(int(i), start[i]);
  }
  ~SbotPhysics() override {
    dJointGroupDestroy(contacts_);
    dSpaceDestroy(space_);
    dWorldDestroy(world_);
  }

  void set_drive(int i, double vl, double vr) override {
    Robot& r = robots_[i];
    if (r.frozen) return;
    dJointSetHingeParam(r.hinge[0], dParamVel, vl / g_.wheel_r);
    dJointSetHingeParam(r.hinge[1], dParamVel, vr / g_.wheel_r);
  }
  void freeze(int i) override {
    Robot& r = robots_[i];
    if (r.frozen) return;
    r.frozen = true;
    for (dBodyID b : r.bodies()) {
      dBodySetLinearVel(b, 0, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
      dBodySetKinematic(b);  // held where it stopped: an immovable obstacle
    }
  }
  void step() override {
    for (int s = 0; s < model_.substeps; ++s) {
      dSpaceCollide(space_, this, &SbotPhysics::near_callback);
      dWorldQuickStep(world_, h_);
      dJointGroupEmpty(contacts_);
    }
    check_faults();
  }
  Pose2 pose(int i) const override {
    const dReal* p = dBodyGetPosition(robots_[i].chassis);
    const dReal* R = dBodyGetRotation(robots_[i].chassis);
    return {p[0], p[1], std::atan2(R[4], R[0])};
  }
  Eigen::Vector3d position3(int i) const override {
    const dReal* p = dBodyGetPosition(robots_[i].chassis);
    return {p[0], p[1], p[2]};
  }
  Eigen::Quaterniond orientation(int i) const override {
    const dReal* q = dBodyGetQuaternion(robots_[i].chassis);
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  }
  int numerical_faults() const override { return faults_; }

 private:
  struct Robot {
    dBodyID chassis{};
    std::array<dBodyID, 2> wheel{};   // 0 left (+y), 1 right (-y)
    std::array<dJointID, 2> hinge{};
    bool frozen = false;
    std::array<dBodyID, 3> bodies() const { return {chassis, wheel[0], wheel[1]}; }
  };

  static dGeomID at(dGeomID g, double x, double y, double z) {
    dGeomSetPosition(g, x, y, z);
    return g;
  }
  void add_static(dGeomID g, Part part) { tag(g, -1, part); }
  void tag(dGeomID g, int robot, Part part) {
    tags_.push_back(std::make_unique<GeomTag>(GeomTag{robot, part}));
    dGeomSetData(g, tags_.back().get());
  }

  void build_robot(int i, const Pose2& p) {
    const RobotConfig& rc = model_.config.robot;
    Robot& r = robots_[i];
    dMatrix3 yawR;
    dRFromAxisAndAngle(yawR, 0, 0, 1, p.yaw);
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    auto world_of = [&](double lx, double ly) { return std::array<double, 2>{p.x + c * lx - s * ly, p.y + s * lx + c * ly}; };
    // mass split: chassis with turret 90 %, each treel 5 %
    const double chassis_z = g_.wheel_r + 0.005;
    r.chassis = dBodyCreate(world_);
    dMass m;
    dMassSetBoxTotal(&m, 0.9 * rc.mass, g_.chassis_lx, g_.chassis_ly, g_.chassis_lz);
    dBodySetMass(r.chassis, &m);
    dBodySetPosition(r.chassis, p.x, p.y, chassis_z);
    dBodySetRotation(r.chassis, yawR);
    dGeomID box = dCreateBox(space_, g_.chassis_lx, g_.chassis_ly, g_.chassis_lz);
    dGeomSetBody(box, r.chassis);
    tag(box, i, kChassis);
    for (double cx : {0.04, -0.04}) {  // casters under the front and back, touching the floor
      dGeomID sph = dCreateSphere(space_, g_.caster_r);
      dGeomSetBody(sph, r.chassis);
      dGeomSetOffsetPosition(sph, cx, 0, g_.caster_r - chassis_z);
      tag(sph, i, kCaster);
    }
    // turret: full-width cylinder on top of the chassis, rigidly part of its body (the real
    // turret's rotation carries the gripper; foraging never turns it, so no joint is spent on it)
    dGeomID cyl = dCreateCylinder(space_, rc.radius, g_.turret_h);
    dGeomSetBody(cyl, r.chassis);
    dGeomSetOffsetPosition(cyl, 0, 0, g_.chassis_lz / 2 + g_.turret_h / 2 + 0.002);
    tag(cyl, i, kTurret);
    // treels: wheels whose cylinder axis is the robot's y axis, on motorised hinges
    dMatrix3 wheelR, tilt;
    dRFromAxisAndAngle(tilt, 1, 0, 0, M_PI / 2);
    dMultiply0(wheelR, yawR, tilt, 3, 3, 3);
    const double wy = rc.radius - g_.wheel_w / 2;
    for (int k = 0; k < 2; ++k) {
      const auto w = world_of(0, k == 0 ? wy : -wy);
      dBodyID b = dBodyCreate(world_);
      dMassSetCylinderTotal(&m, 0.05 * rc.mass, 3, g_.wheel_r, g_.wheel_w);
      dBodySetMass(b, &m);
      dBodySetPosition(b, w[0], w[1], g_.wheel_r);
      dBodySetRotation(b, wheelR);
      dGeomID g = dCreateCylinder(space_, g_.wheel_r, g_.wheel_w);
      dGeomSetBody(g, b);
      tag(g, i, kWheel);
      dJointID h = dJointCreateHinge(world_, 0);
      dJointAttach(h, b, r.chassis);
      dJointSetHingeAnchor(h, w[0], w[1], g_.wheel_r);
      dJointSetHingeAxis(h, -s, c, 0);  // robot +y: positive rotation drives forward
      dJointSetHingeParam(h, dParamVel, 0);
      dJointSetHingeParam(h, dParamFMax, rc.max_wheel_torque);
      r.wheel[k] = b;
      r.hinge[k] = h;
    }
  }

  static void near_callback(void* self, dGeomID a, dGeomID b) {
    static_cast<SbotPhysics*>(self)->collide(a, b);
  }
  void collide(dGeomID a, dGeomID b) {
    const auto* ta = static_cast<const GeomTag*>(dGeomGetData(a));
    const auto* tb = static_cast<const GeomTag*>(dGeomGetData(b));
    if (ta->robot >= 0 && ta->robot == tb->robot) return;  // parts of one robot never collide
    if (ta->robot < 0 && tb->robot < 0) return;             // static against static
    constexpr int kMax = 4;
    dContact c[kMax];
    const int n = dCollide(a, b, kMax, &c[0].geom, sizeof(dContact));
    if (n == 0) return;
    const bool floor = ta->part == kFloor || tb->part == kFloor;
    const Part other = ta->part == kFloor ? tb->part : ta->part;
    double mu = 0.2;  // robot against robot or wall
    if (floor) mu = other == kWheel ? model_.config.physics.friction : (other == kCaster ? 0.0 : 0.5);
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    for (int k = 0; k < n; ++k) {
      c[k].surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
      c[k].surface.mu = mu;
      c[k].surface.soft_erp = 0.3;
      c[k].surface.soft_cfm = 1e-4;
      dJointID j = dJointCreateContact(world_, contacts_, &c[k]);
      dJointAttach(j, ba, bb);
    }
  }

  void check_faults() {
    const double sx = model_.config.arena.size_x, sy = model_.config.arena.size_y;
    for (const Robot& r : robots_) {
      const dReal* p = dBodyGetPosition(r.chassis);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || p[0] < 0 ||
          p[0] > sx || p[1] < 0 || p[1] > sy || p[2] < 0 || p[2] > 0.5)
        ++faults_;
    }
  }

  const Model& model_;
  SbotGeometry g_;
  double h_ = 0.01;
  dWorldID world_{};
  dSpaceID space_{};
  dJointGroupID contacts_{};
  std::vector<Robot> robots_;
  std::vector<std::unique_ptr<GeomTag>> tags_;
  int faults_ = 0;
};

}  // namespace

std::unique_ptr<Physics> make_sbot_physics(const Model& model, const std::vector<Pose2>& start) {
  return std::make_unique<SbotPhysics>(model, start);
}

}  // namespace battswarm
