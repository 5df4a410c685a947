// Full fidelity: each s-bot is one 3D rigid body under gravity on a floor with friction. It is
// driven as ODE models tracks: a treel is a moving contact surface on the chassis (contact
// motion1 along fdir1 = the heading), so the floor drives the robot by Coulomb friction alone
// and a blocked robot's treels slip. Each treel touches the floor with its central wheel, which
// carries the traction (the s-bot's wheels are larger than its tracks: "efficient rotation on
// the spot due to the larger diameter and position of the wheels", SWARM-BOTS final report), and
// with its track's front and rear ends, frictionless supports that stop it pitching over.
//
// Collision is closed-form, not ODE's spaces: the floor is the plane z = 0, the walls are four
// planes, the hulls are upright cylinders of the robot's radius. Robot pairs come from the
// uniform grid the planar fidelity uses. Contacts are speculative: a gap that the bodies' current
// closing speed would shut within the step gets a contact that lets the gap close and no more
// (ODE's motionN), so fast robots meet without sinking into each other, and robots that are
// merely near are not coupled.
//
// The step is ODE's exact LCP stepper (dWorldStep), island by island of touching robots: stable
// at the 0.2 s control tick, where QuickStep's iterations tip robots over in collisions and
// under-resolve pushing (docs/method.md, "The 3D s-bot").
#include <ode/ode.h>

#include <algorithm>
#include <cmath>

#include "sim/physics.h"
#include "sim/sbot_contacts.h"
#include "sim/spatial_grid.h"

namespace battswarm {

SbotGeometry sbot_geometry(const RobotConfig& rc) {
  SbotGeometry g;
  const double r = rc.radius, h = rc.height;
  g.wheel_radius = 0.2 * h;
  g.track_radius = g.wheel_radius;  // the track ends touch the floor too, level with the wheels
  g.track_x = 0.69 * r;
  g.treel_y = 0.78 * r;
  g.hull_radius = r;
  g.hull_z = 0.5 * h;
  // mass: a low base (motors, battery, treels) and the turret on top; the centre of mass sits a
  // little behind the wheel axle, so the robot rests on its wheels and the rear track ends
  g.base_share = 0.7;
  g.base_z = 0.25 * h;
  g.turret_z = 0.75 * h;
  g.com_x = -0.05 * r;
  g.com_z = g.base_share * g.base_z + (1 - g.base_share) * g.turret_z;
  return g;
}

namespace {

constexpr double kSurfaceLayer = 0.0005;  // m, resting penetration that keeps contacts closed
constexpr double kSlop = 0.002;           // m, a gap this small always gets a contact
constexpr double kSpeculation = 1.5;      // margin on the closing distance (speeds change in a step)
constexpr double kFloorErp = 0.3, kHullErp = 0.5, kContactCfm = 1e-4;

class SbotPhysics final : public Physics {
 public:
  SbotPhysics(const Model& model, const std::vector<Pose2>& start)
      : model_(model), g_(sbot_geometry(model.config.robot)) {
    const RunConfig& c = model.config;
    h_ = model.dt / model.substeps;
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, -9.81);
    dWorldSetERP(world_, 0.2);
    dWorldSetCFM(world_, 1e-5);
    dWorldSetContactSurfaceLayer(world_, kSurfaceLayer);
    joints_ = dJointGroupCreate(0);
    const int n = int(start.size());
    bodies_.resize(n);
    treel_speed_.assign(size_t(2) * n, 0.0);
    frozen_.assign(n, 0);
    hull_.resize(n);
    gx_.resize(n);
    gy_.resize(n);
    const dMass m = body_mass(c.robot);
    for (int i = 0; i < n; ++i) {
      dBodyID b = dBodyCreate(world_);
      dBodySetMass(b, &m);
      dBodySetFiniteRotationMode(b, 1);  // exact rotation over a step: turn rates hold at 0.1-0.2 s steps
      // level, with the wheel spheres just inside the surface layer
      const dReal q[4] = {std::cos(start[i].yaw / 2), 0, 0, std::sin(start[i].yaw / 2)};
      dBodySetQuaternion(b, q);
      const Eigen::Vector3d axle{start[i].x, start[i].y, -0.5 * kSurfaceLayer};
      const Eigen::Vector3d com = axle + Eigen::AngleAxisd(start[i].yaw, Eigen::Vector3d::UnitZ()) *
                                             Eigen::Vector3d(g_.com_x, 0, g_.com_z);
      dBodySetPosition(b, com.x(), com.y(), com.z());
      bodies_[i] = b;
    }
    const double reach = 2 * kSpeculation * c.robot.max_wheel_speed * h_;  // closing in a step
    grid_.reset(c.arena.size_x, c.arena.size_y, 2.0 * g_.hull_radius + reach + kSlop, n);
  }
  ~SbotPhysics() override {
    dJointGroupDestroy(joints_);
    dWorldDestroy(world_);
  }

  // The controller commands an ideal differential drive (v, omega) through wheel speeds on a
  // wheel base of model.controller.wheel_base; the s-bot's drive gives its treels the surface
  // speeds that its own track gauge needs for the same v and omega.
  void set_drive(int i, double vl, double vr) override {
    if (frozen_[i]) return;
    const double v = 0.5 * (vl + vr), w = (vr - vl) / model_.controller.wheel_base;
    const double vmax = model_.config.robot.max_wheel_speed;
    treel_speed_[2 * i] = std::clamp(v - w * g_.treel_y, -vmax, vmax);
    treel_speed_[2 * i + 1] = std::clamp(v + w * g_.treel_y, -vmax, vmax);
  }
  void freeze(int i) override {
    if (frozen_[i]) return;
    frozen_[i] = 1;
    treel_speed_[2 * i] = treel_speed_[2 * i + 1] = 0;
    dBodySetLinearVel(bodies_[i], 0, 0, 0);
    dBodySetAngularVel(bodies_[i], 0, 0, 0);
    dBodySetKinematic(bodies_[i]);  // held where it stopped: an immovable obstacle
  }
  void step() override {
    for (int s = 0; s < model_.substeps; ++s) substep();
    check_faults();
  }
  Pose2 pose(int i) const override {
    const Eigen::Vector3d p = position3(i);
    const dReal* R = dBodyGetRotation(bodies_[i]);
    return {p.x(), p.y(), std::atan2(R[4], R[0])};
  }
  // The point on the robot's axis at half its height above the floor (the renderer's model
  // origin, as for the planar fidelity), not the centre of mass.
  Eigen::Vector3d position3(int i) const override {
    return geo_point(bodies_[i], 0, 0, 0.5 * model_.config.robot.height);
  }
  Eigen::Quaterniond orientation(int i) const override {
    const dReal* q = dBodyGetQuaternion(bodies_[i]);
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  }
  int numerical_faults() const override { return faults_; }
  PhysicsStats stats() const override { return stats_; }

 private:
  struct Hull {
    double x = 0, y = 0, z = 0;  // m, the hull's contact point on the robot's axis
    double vx = 0, vy = 0;       // m/s, its velocity
    double ux = 0, uy = 0;       // m/s, the velocity its treels command by the step's end
  };

  dMass body_mass(const RobotConfig& rc) const {
    const double r = rc.radius, h = rc.height;
    dMass base, turret;
    dMassSetBoxTotal(&base, g_.base_share * rc.mass, 1.5 * r, 1.5 * r, 0.5 * h);
    dMassTranslate(&base, 0, 0, g_.base_z - g_.com_z);
    dMassSetCylinderTotal(&turret, (1 - g_.base_share) * rc.mass, 3, r, 0.5 * h);
    dMassTranslate(&turret, 0, 0, g_.turret_z - g_.com_z);
    dMassAdd(&base, &turret);
    return base;  // centred: both parts sit on the vertical through the centre of mass
  }

  // World position of a point in the robot's geometric frame: origin on the floor under the
  // wheel axle, x forward, z up, in the level pose.
  Eigen::Vector3d geo_point(dBodyID b, double x, double y, double z) const {
    dVector3 w;
    dBodyGetRelPointPos(b, x - g_.com_x, y, z - g_.com_z, w);
    return {w[0], w[1], w[2]};
  }

  // A contact at signed distance `gap` (< 0: penetration). A gap closes within the step at most:
  // ODE's normal row asks for a separating speed of at least motionN = -gap / step.
  static void set_gap(dContact& c, double gap, double step) {
    c.surface.mode |= dContactMotionN;
    c.geom.depth = std::max(-gap, 0.0);
    c.surface.motionN = gap > 0 ? -gap / step : 0.0;
  }
  // Whether a gap would close within the step at this closing speed.
  static bool may_touch(double gap, double closing, double step) {
    return gap < kSlop + kSpeculation * step * std::max(0.0, closing);
  }

  // A contact joint between robots a and b (b = -1: the static world) for this step.
  void add(int a, int b, const dContact& c) {
    dJointID j = dJointCreateContact(world_, joints_, &c);
    dJointAttach(j, bodies_[a], b >= 0 ? bodies_[b] : nullptr);
    ++stats_.contacts;
  }

  // An ODE contact from a closed-form one, speculative (set_gap), with a hull's surface.
  dContact hull_contact(const ContactPoint& p, double step) const {
    dContact c{};
    c.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    c.surface.mu = model_.config.physics.hull_friction;
    c.surface.soft_erp = kHullErp;
    c.surface.soft_cfm = kContactCfm;
    set_geom(c, p, step);
    return c;
  }
  static void set_geom(dContact& c, const ContactPoint& p, double step) {
    for (int k = 0; k < 3; ++k) {
      c.geom.pos[k] = p.pos[k];
      c.geom.normal[k] = p.normal[k];
    }
    set_gap(c, p.gap, step);
  }

  // The treels against the floor plane: wheels (traction, at the treel's surface speed along
  // the heading) and track ends (frictionless supports), as spheres.
  void floor_contacts(int i, double step) {
    dBodyID b = bodies_[i];
    const dReal* R = dBodyGetRotation(b);
    double fx = R[0], fy = R[4];  // the heading in the floor plane
    const double fn = std::hypot(fx, fy);
    fx /= fn;
    fy /= fn;
    const double ty = g_.treel_y, tx = g_.track_x;
    struct Foot {
      double x, y, radius;
      int treel;  // 0 left, 1 right
      bool wheel;
    };
    // every sphere's centre is wheel_radius above the floor in the level pose
    const Foot feet[] = {{0, ty, g_.wheel_radius, 0, true},       {0, -ty, g_.wheel_radius, 1, true},
                         {tx, ty, g_.track_radius, 0, false},     {-tx, ty, g_.track_radius, 0, false},
                         {tx, -ty, g_.track_radius, 1, false},    {-tx, -ty, g_.track_radius, 1, false}};
    const double zc = g_.wheel_radius;
    for (const Foot& f : feet) {
      const ContactPoint p = sphere_on_floor(geo_point(b, f.x, f.y, zc), f.radius);
      dVector3 v;
      dBodyGetRelPointVel(b, f.x - g_.com_x, f.y, zc - g_.com_z, v);
      if (!may_touch(p.gap, -v[2], step)) continue;
      dContact c{};
      c.surface.mode = dContactSoftERP | dContactSoftCFM;
      c.surface.soft_erp = kFloorErp;
      c.surface.soft_cfm = kContactCfm;
      if (f.wheel) {
        c.surface.mode |= dContactApprox1 | dContactFDir1 | dContactMotion1;
        c.surface.mu = model_.config.physics.friction;
        // the body's material point under the wheel moves at the treel's surface speed relative
        // to the floor (body 2): the robot drives at that speed when nothing slips
        c.surface.motion1 = treel_speed_[2 * i + f.treel];
        c.fdir1[0] = fx;
        c.fdir1[1] = fy;
      }
      set_geom(c, p, step);
      add(i, -1, c);
    }
  }

  void wall_contacts(int i, double step) {
    const double sx = model_.config.arena.size_x, sy = model_.config.arena.size_y;
    const Hull& h = hull_[i];
    const Eigen::Vector3d a(h.x, h.y, h.z), v(h.vx, h.vy, 0);
    const Eigen::Vector3d walls[4][2] = {{{0, 0, 0}, {1, 0, 0}},   {{sx, 0, 0}, {-1, 0, 0}},
                                         {{0, 0, 0}, {0, 1, 0}},   {{0, sy, 0}, {0, -1, 0}}};
    for (const auto& w : walls) {
      const ContactPoint p = hull_on_wall(a, g_.hull_radius, w[0], w[1]);
      // walls are static and join no island, so a robot near one always gets the contact, as
      // if it were closing at full speed (another robot may push it there)
      const double closing = std::max(-v.dot(w[1]), 0.0) + model_.config.robot.max_wheel_speed;
      if (may_touch(p.gap, closing, step))
        add(i, -1, hull_contact(p, step));
    }
  }

  // Upright hulls, pairs from the grid. Within a step a robot's velocity can go from what it is
  // to what its treels command (speeding up, turning): a pair gets a contact if either velocity
  // of either robot would close the gap within the step.
  void pair_contacts(double step) {
    const int n = int(bodies_.size());
    const double near2 = grid_.cell() * grid_.cell();
    for (int i = 0; i < n; ++i)
      grid_.for_each_near(hull_[i].x, hull_[i].y, [&](int j) {
        if (j <= i || (frozen_[i] && frozen_[j])) return;
        const Hull &p = hull_[i], &q = hull_[j];
        const double dx = p.x - q.x, dy = p.y - q.y;
        if (dx * dx + dy * dy >= near2) return;
        const ContactPoint c = hull_on_hull({p.x, p.y, p.z}, {q.x, q.y, q.z}, g_.hull_radius);
        const double nx = c.normal.x(), ny = c.normal.y();
        const double vi[2] = {p.vx * nx + p.vy * ny, p.ux * nx + p.uy * ny};
        const double vj[2] = {q.vx * nx + q.vy * ny, q.ux * nx + q.uy * ny};
        double closing = 0;
        for (double a : vi)
          for (double b : vj) closing = std::max(closing, b - a);
        if (may_touch(c.gap, closing, step)) add(i, j, hull_contact(c, step));
      });
  }

  // Every contact of this step, from the poses and velocities now.
  void collect(double step) {
    const int n = int(bodies_.size());
    for (int i = 0; i < n; ++i) {
      Hull& p = hull_[i];
      const Eigen::Vector3d c = geo_point(bodies_[i], 0, 0, g_.hull_z);
      dVector3 v;
      dBodyGetRelPointVel(bodies_[i], -g_.com_x, 0, g_.hull_z - g_.com_z, v);
      // the commanded forward speed along the heading the commanded turn gives by the step's end
      const double l = treel_speed_[2 * i], r = treel_speed_[2 * i + 1];
      const dReal* R = dBodyGetRotation(bodies_[i]);
      const double yaw = std::atan2(R[4], R[0]) + (r - l) / (2 * g_.treel_y) * step;
      const double u = 0.5 * (l + r);
      p = {c.x(), c.y(), c.z(), v[0], v[1], u * std::cos(yaw), u * std::sin(yaw)};
    }
    for (int i = 0; i < n; ++i) {
      gx_[i] = hull_[i].x;
      gy_[i] = hull_[i].y;
    }
    grid_.build(gx_.data(), gy_.data(), n);
    pair_contacts(step);
    for (int i = 0; i < n; ++i) {
      if (frozen_[i]) continue;
      floor_contacts(i, step);
      wall_contacts(i, step);
    }
  }

  // One ODE step: the exact LCP solver, island by island of robots joined by contacts.
  void substep() {
    collect(h_);
    ++stats_.solves;
    dWorldStep(world_, h_);
    dJointGroupEmpty(joints_);
  }

  void check_faults() {
    const double sx = model_.config.arena.size_x, sy = model_.config.arena.size_y;
    for (size_t i = 0; i < bodies_.size(); ++i) {
      const dReal* p = dBodyGetPosition(bodies_[i]);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || p[0] < 0 ||
          p[0] > sx || p[1] < 0 || p[1] > sy || p[2] < 0 || p[2] > 0.5)
        ++faults_;
    }
  }

  const Model& model_;
  const SbotGeometry g_;
  double h_ = 0.1;
  dWorldID world_{};
  dJointGroupID joints_{};
  std::vector<dBodyID> bodies_;
  std::vector<double> treel_speed_;  // m/s, left then right treel of each robot
  std::vector<char> frozen_;
  std::vector<Hull> hull_;
  std::vector<double> gx_, gy_;  // m, hull centres for the grid
  SpatialGrid grid_;
  PhysicsStats stats_;
  int faults_ = 0;
};

}  // namespace

std::unique_ptr<Physics> make_sbot_physics(const Model& model, const std::vector<Pose2>& start) {
  return std::make_unique<SbotPhysics>(model, start);
}

}  // namespace battswarm
