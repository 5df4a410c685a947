// The full fidelity's 3D s-bot: its closed-form contacts against ODE's own colliders, its
// calibration against the commanded (v, omega), physical collisions, and the stability test that
// chose the physics step (physics.full_substeps).
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>
#include <vector>

#include "sim/model.h"
#include "sim/physics.h"
#include "sim/rng.h"
#include "sim/sbot_contacts.h"
#include "sim/scenarios.h"
#include "sim/sensors.h"

namespace battswarm {
namespace {

using Eigen::Vector3d;

// The angle between a robot's up axis and the vertical, rad.
double tilt(const Physics& p, int i) {
  const Vector3d up = p.orientation(i) * Vector3d::UnitZ();
  return std::acos(std::clamp(up.z(), -1.0, 1.0));
}

// ODE's collider for two geoms, as a ContactPoint (the deepest of the points it returns).
ContactPoint ode_contact(dGeomID a, dGeomID b) {
  dContactGeom g[8];
  const int n = dCollide(a, b, 8, g, sizeof(dContactGeom));
  EXPECT_GT(n, 0);
  int k = 0;
  for (int i = 1; i < n; ++i)
    if (g[i].depth > g[k].depth) k = i;
  return {{g[k].pos[0], g[k].pos[1], g[k].pos[2]}, {g[k].normal[0], g[k].normal[1], g[k].normal[2]},
          -g[k].depth};
}

TEST(SbotContacts, SphereOnFloorIsOdesSpherePlane) {
  dInitODE2(0);
  Rng rng(1, 0);
  dGeomID plane = dCreatePlane(nullptr, 0, 0, 1, 0);
  for (int t = 0; t < 50; ++t) {
    const double r = 0.01 + 0.02 * rng.uniform();
    const Vector3d c(10 * rng.uniform(), 5 * rng.uniform(), r - 0.005 * rng.uniform());
    dGeomID s = dCreateSphere(nullptr, r);
    dGeomSetPosition(s, c.x(), c.y(), c.z());
    const ContactPoint ode = ode_contact(s, plane), ours = sphere_on_floor(c, r);
    EXPECT_NEAR(ours.gap, ode.gap, 1e-12);
    EXPECT_LT((ours.normal - ode.normal).norm(), 1e-12);
    EXPECT_LT((ours.pos - ode.pos).head<2>().norm(), 1e-12);
    dGeomDestroy(s);
  }
  dGeomDestroy(plane);
}

TEST(SbotContacts, UprightHullsAreOdesCylinderCylinder) {
  dInitODE2(0);
  Rng rng(2, 0);
  const double r = 0.058, h = 0.1;
  for (int t = 0; t < 50; ++t) {
    const Vector3d a(5, 3, 0.05);
    const double ang = 2 * M_PI * rng.uniform(), d = 2 * r - 0.01 * rng.uniform() - 1e-4;
    const Vector3d b = a + Vector3d(d * std::cos(ang), d * std::sin(ang), 0);
    dGeomID ga = dCreateCylinder(nullptr, r, h), gb = dCreateCylinder(nullptr, r, h);
    dGeomSetPosition(ga, a.x(), a.y(), a.z());
    dGeomSetPosition(gb, b.x(), b.y(), b.z());
    const ContactPoint ode = ode_contact(ga, gb), ours = hull_on_hull(a, b, r);
    // libccd's penetration search converges to about a micrometre
    EXPECT_NEAR(ours.gap, ode.gap, 1e-5) << "trial " << t;
    EXPECT_LT((ours.normal - ode.normal).norm(), 1e-3) << "trial " << t;
    dGeomDestroy(ga);
    dGeomDestroy(gb);
  }
}

TEST(SbotContacts, HullOnWallIsOdesCylinderBox) {
  dInitODE2(0);
  const double r = 0.058, h = 0.1;
  dGeomID wall = dCreateBox(nullptr, 0.05, 6, 0.2);  // the x = 0 wall, as a box outside the arena
  dGeomSetPosition(wall, -0.025, 3, 0.1);
  for (double x : {0.057, 0.05, 0.04}) {
    const Vector3d a(x, 2.5, 0.05);
    dGeomID cyl = dCreateCylinder(nullptr, r, h);
    dGeomSetPosition(cyl, a.x(), a.y(), a.z());
    const ContactPoint ode = ode_contact(cyl, wall);
    const ContactPoint ours = hull_on_wall(a, r, Vector3d::Zero(), Vector3d::UnitX());
    EXPECT_NEAR(ours.gap, ode.gap, 1e-9);
    EXPECT_LT((ours.normal - ode.normal).norm(), 1e-9);
    dGeomDestroy(cyl);
  }
  dGeomDestroy(wall);
}

// A full-fidelity world of robots at the given poses, without controllers.
struct Rig {
  Model model;
  std::unique_ptr<Physics> physics;
  Rig(std::vector<Pose2> start, int substeps = 0, double sx = 12, double sy = 6) {
    RunConfig c = scenario_arena(int(start.size()), Fidelity::Full, 1);
    c.arena.size_x = sx;
    c.arena.size_y = sy;
    if (substeps > 0) c.physics.full_substeps = substeps;
    model = make_model(c);
    physics = make_physics(model, start, 1);
  }
  // Commands robot i's differential drive as a controller does: (v, omega) on the wheel base.
  void drive(int i, double v, double w) {
    const double b = model.controller.wheel_base;
    physics->set_drive(i, v - w * b / 2, v + w * b / 2);
  }
};

// Speed and turn rate measured over `secs` after one second of acceleration.
struct Measured {
  double v = 0, w = 0, max_tilt = 0;
};
Measured drive_and_measure(double v, double w, double secs, int substeps = 0) {
  Rig rig({{6, 3, 0.3}}, substeps);
  Measured m;
  const int ticks_per_s = int(std::lround(1 / rig.model.dt));
  auto tick = [&] {
    rig.drive(0, v, w);
    rig.physics->step();
    m.max_tilt = std::max(m.max_tilt, tilt(*rig.physics, 0));
  };
  for (int t = 0; t < ticks_per_s; ++t) tick();
  Pose2 prev = rig.physics->pose(0);
  double path = 0, turned = 0;
  for (int t = 0; t < int(secs * ticks_per_s); ++t) {
    tick();
    const Pose2 p = rig.physics->pose(0);
    // chord of each tick's arc, lengthened to the arc
    const double dth = wrap_angle(p.yaw - prev.yaw), chord = std::hypot(p.x - prev.x, p.y - prev.y);
    path += std::abs(dth) > 1e-9 ? chord * (dth / 2) / std::sin(dth / 2) : chord;
    turned += dth;
    prev = p;
  }
  m.v = path / secs;
  m.w = turned / secs;
  return m;
}

TEST(SbotCalibration, CommandedSpeedAndTurnRateWithinFivePercent) {
  // every (v, omega) the controllers use: cruise, approach, avoidance and phototaxis turns, and
  // turning on the spot; treel speeds stay within the 0.3 m/s actuator limit
  const double vs[] = {0.0, 0.05, 0.1, 0.15, 0.25};
  const double ws[] = {0.0, 0.3, -0.8, 1.5, -2.5};
  const double half_base = 0.116 / 2;
  for (double v : vs)
    for (double w : ws) {
      if (v + std::abs(w) * half_base > 0.3) continue;
      const Measured m = drive_and_measure(v, w, 5);
      if (v > 0) {
        EXPECT_NEAR(m.v, v, 0.05 * v) << "v " << v << " omega " << w;
      }
      // a turn rate within 5 %; no turning at all when none is commanded
      EXPECT_NEAR(m.w, w, w != 0 ? 0.05 * std::abs(w) : 1e-4) << "v " << v << " omega " << w;
      EXPECT_LT(m.max_tilt, 0.01) << "v " << v << " omega " << w;
    }
}

TEST(SbotCalibration, StraightDrivingDoesNotDrift) {
  Rig rig({{1, 3, 0}});
  for (int t = 0; t < 5 * 60; ++t) {  // 60 s at cruise speed: 9 m
    rig.drive(0, 0.15, 0);
    rig.physics->step();
  }
  const Pose2 p = rig.physics->pose(0);
  EXPECT_NEAR(p.x, 1 + 9, 0.01);
  EXPECT_NEAR(p.y, 3, 1e-3);       // sideways drift over 9 m
  EXPECT_NEAR(p.yaw, 0, 1e-4);     // heading drift
  EXPECT_NEAR(rig.physics->position3(0).z(), 0.05, 1e-3);  // on its treels, not sinking
}

TEST(SbotCollisions, WallStopsRobot) {
  Rig rig({{0.5, 3, M_PI}});
  double worst = 0;
  for (int t = 0; t < 5 * 10; ++t) {  // 10 s at the actuator limit into the x = 0 wall
    rig.drive(0, 0.3, 0);
    rig.physics->step();
    worst = std::max(worst, tilt(*rig.physics, 0));
  }
  const Pose2 p = rig.physics->pose(0);
  EXPECT_NEAR(p.x, rig.model.config.robot.radius, 2e-3);
  EXPECT_NEAR(p.yaw, M_PI, 1e-3);
  EXPECT_LT(worst, 0.02);
  EXPECT_EQ(rig.physics->numerical_faults(), 0);
}

TEST(SbotCollisions, HeadOnRobotsStopAtContactAndStayUpright) {
  Rig rig({{5, 3, 0}, {5.6, 3, M_PI}});
  double worst = 0;
  for (int t = 0; t < 5 * 8; ++t) {
    rig.drive(0, 0.3, 0);
    rig.drive(1, 0.3, 0);
    rig.physics->step();
    worst = std::max({worst, tilt(*rig.physics, 0), tilt(*rig.physics, 1)});
  }
  const Pose2 a = rig.physics->pose(0), b = rig.physics->pose(1);
  const double d = std::hypot(a.x - b.x, a.y - b.y);
  EXPECT_NEAR(d, 2 * rig.model.config.robot.radius, 3e-3);  // touching, not inside each other
  EXPECT_NEAR(0.5 * (a.x + b.x), 5.3, 0.01);                // equal robots: a stalemate midway
  EXPECT_LT(worst, 0.02);
}

TEST(SbotCollisions, PushedRobotMoves) {
  // two robots drive into a third whose treels are braked: two treels' traction beats one's
  Rig rig({{5, 3, 0}, {5.12, 3, 0}, {5.24, 3, 0}});
  for (int t = 0; t < 5 * 5; ++t) {
    rig.drive(0, 0.15, 0);
    rig.drive(1, 0.15, 0);
    rig.drive(2, 0, 0);
    rig.physics->step();
  }
  EXPECT_GT(rig.physics->pose(2).x - 5.24, 0.5);  // at about the pushers' speed for 5 s
  for (int i = 0; i < 3; ++i) EXPECT_LT(tilt(*rig.physics, i), 0.02) << "robot " << i;
}

TEST(SbotCollisions, FrozenRobotIsAnImmovableObstacle) {
  Rig rig({{5, 3, 0}, {5.3, 3, 0}});
  rig.physics->freeze(1);
  for (int t = 0; t < 5 * 5; ++t) {
    rig.drive(0, 0.3, 0);
    rig.physics->step();
  }
  EXPECT_NEAR(rig.physics->pose(1).x, 5.3, 1e-9);
  EXPECT_NEAR(rig.physics->pose(0).x, 5.3 - 2 * rig.model.config.robot.radius, 3e-3);
}

// The stability test behind physics.full_substeps: a crowd of random walkers in a small arena,
// driven hard (full speed, sharp random turns), must never tip (> 0.1 rad), climb or sink
// (axis point more than 5 mm from its resting height), leave the arena or sink into another
// robot (> 1 cm). Returns the number of violations.
struct Stress {
  int violations = 0;
  double worst_tilt = 0, worst_height = 0, worst_overlap = 0;
};
Stress stress(int substeps) {
  const int n = 64;
  std::vector<Pose2> start;
  for (int k = 0; k < n; ++k) start.push_back({0.3 + 0.3 * (k % 8), 0.3 + 0.3 * (k / 8), 0.7 * k});
  Rig rig(start, substeps, 2.7, 2.7);
  Rng rng(7, 0);
  std::vector<double> v(n), w(n);
  Stress s;
  const double r = rig.model.config.robot.radius;
  for (int t = 0; t < 5 * 120; ++t) {
    for (int i = 0; i < n; ++i) {
      if (t % 5 == 0) {  // a new random command every second
        v[i] = 0.15 * rng.uniform() + 0.1;
        w[i] = 4 * (rng.uniform() - 0.5);
      }
      rig.drive(i, v[i], w[i]);
    }
    rig.physics->step();
    for (int i = 0; i < n; ++i) {
      const Vector3d p = rig.physics->position3(i);
      s.worst_tilt = std::max(s.worst_tilt, tilt(*rig.physics, i));
      s.worst_height = std::max(s.worst_height, std::abs(p.z() - 0.05));
      for (int j = i + 1; j < n; ++j) {
        const Vector3d q = rig.physics->position3(j);
        s.worst_overlap = std::max(s.worst_overlap, 2 * r - (p - q).head<2>().norm());
      }
      const bool out = p.x() < r - 0.01 || p.x() > 2.7 - r + 0.01 || p.y() < r - 0.01 || p.y() > 2.7 - r + 0.01;
      s.violations += out ? 1 : 0;
    }
  }
  s.violations += (s.worst_tilt > 0.1) + (s.worst_height > 0.005) + (s.worst_overlap > 0.01);
  s.violations += rig.physics->numerical_faults();
  return s;
}

TEST(SbotStability, DefaultStepIsTheLongestThatPassesTheStressTest) {
  const RunConfig defaults;
  ASSERT_EQ(defaults.physics.control_hz, 5.0);
  const int chosen = defaults.physics.full_substeps;
  const Stress at_default = stress(chosen);
  EXPECT_EQ(at_default.violations, 0)
      << chosen << " substeps: tilt " << at_default.worst_tilt << " rad, height "
      << at_default.worst_height << " m, overlap " << at_default.worst_overlap << " m";
  // one step longer (fewer substeps) fails: the default is not shorter than it must be
  if (chosen > 1) {
    const Stress longer = stress(chosen - 1);
    EXPECT_GT(longer.violations, 0) << chosen - 1 << " substeps pass too: lower physics.full_substeps";
  }
}

TEST(SbotStability, CalibrationHoldsAtEveryStepTried) {
  // the same command gives the same motion whatever the step: the default is not tuned to it
  for (int substeps : {1, 2, 4}) {
    const Measured m = drive_and_measure(0.1, 1.0, 3, substeps);
    EXPECT_NEAR(m.v, 0.1, 0.005) << substeps << " substeps";
    EXPECT_NEAR(m.w, 1.0, 0.05) << substeps << " substeps";
  }
}

}  // namespace
}  // namespace battswarm
