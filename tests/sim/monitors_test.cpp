// The physics monitors on real worlds: each fires at the tick, robot and value of a fault put in
// through a test-only wrapper around the real physics, and normal runs of both fidelities never
// trip them (with the margins they keep printed).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sim/model.h"
#include "sim/monitors.h"
#include "sim/scenarios.h"
#include "sim/world.h"

namespace battswarm {
namespace {

using Kind = MonitorFault::Kind;

// The real physics, with what one robot reports changed from the `from`-th step on: the test-only
// path to a fault (the physics itself stays untouched).
class TamperedPhysics final : public Physics {
 public:
  using Tamper = std::function<void(const Physics& real, int64_t steps, Eigen::Vector3d& pos, Eigen::Quaterniond& q)>;
  TamperedPhysics(std::unique_ptr<Physics> real, int robot, int64_t from, Tamper tamper)
      : real_(std::move(real)), robot_(robot), from_(from), tamper_(std::move(tamper)) {}
  void set_drive(int i, double vl, double vr) override { real_->set_drive(i, vl, vr); }
  void freeze(int i) override { real_->freeze(i); }
  void step() override {
    real_->step();
    ++steps_;
  }
  Pose2 pose(int i) const override {
    Pose2 p = real_->pose(i);
    const Eigen::Vector3d c = position3(i);
    p.x = c.x();
    p.y = c.y();
    return p;
  }
  Eigen::Vector3d position3(int i) const override {
    Eigen::Vector3d pos = real_->position3(i);
    Eigen::Quaterniond q = real_->orientation(i);
    if (i == robot_ && steps_ >= from_) tamper_(*real_, steps_ - from_, pos, q);
    return pos;
  }
  Eigen::Quaterniond orientation(int i) const override {
    Eigen::Vector3d pos = real_->position3(i);
    Eigen::Quaterniond q = real_->orientation(i);
    if (i == robot_ && steps_ >= from_) tamper_(*real_, steps_ - from_, pos, q);
    return q;
  }
  int numerical_faults() const override { return real_->numerical_faults() + extra_faults; }
  const Physics& real() const { return *real_; }
  int extra_faults = 0;

 private:
  std::unique_ptr<Physics> real_;
  int robot_;
  int64_t from_, steps_ = 0;
  Tamper tamper_;
};

struct Tampered {
  Model model;
  World world;
  TamperedPhysics* physics = nullptr;
};

// A random-walk swarm of 12 whose robot `robot` is tampered with from tick `from` on.
Tampered tampered_world(Fidelity fidelity, int robot, int64_t from, TamperedPhysics::Tamper tamper) {
  Tampered t{make_model(scenario_arena(12, fidelity, 7)), {}, nullptr};
  t.world = make_world(t.model);
  auto p = std::make_unique<TamperedPhysics>(std::move(t.world.physics), robot, from, std::move(tamper));
  t.physics = p.get();
  t.world.physics = std::move(p);
  return t;
}

// Steps until the first fault (or `limit` ticks) and returns it.
MonitorFault run_to_fault(Tampered& t, int64_t limit = 2000) {
  while (!t.world.monitor.fault && t.world.tick < limit) step(t.model, t.world);
  EXPECT_TRUE(t.world.monitor.fault.has_value()) << "no fault in " << limit << " ticks";
  return t.world.monitor.fault.value_or(MonitorFault{});
}

class MonitorFires : public ::testing::TestWithParam<Fidelity> {};

TEST_P(MonitorFires, OnANaNInARobotsBody) {
  Tampered t = tampered_world(GetParam(), 3, 40, [](const Physics&, int64_t, Eigen::Vector3d& pos, Eigen::Quaterniond&) {
    pos.y() = std::nan("");
  });
  const MonitorFault f = run_to_fault(t);
  EXPECT_EQ(f.kind, Kind::NaN);
  EXPECT_EQ(f.tick, 40);
  EXPECT_EQ(f.robot, 3);
  EXPECT_TRUE(std::isnan(f.value));
  EXPECT_NE(f.message.find("physics monitor: tick 40 (8.0 s), robot 3: not a number in its body"), std::string::npos)
      << f.message;
  // run_to_end stops at a fault, with no stop reason
  EXPECT_EQ(run_to_end(t.model, t.world), StopReason::None);
  EXPECT_EQ(t.world.tick, 40);
}

TEST_P(MonitorFires, OnARobotThroughAWall) {
  // from tick 60, robot 5 appears 0.3 m beyond the x = 0 wall
  Tampered t = tampered_world(GetParam(), 5, 60, [](const Physics&, int64_t, Eigen::Vector3d& pos, Eigen::Quaterniond&) {
    pos.x() = -0.3;
  });
  const MonitorFault f = run_to_fault(t);
  EXPECT_EQ(f.kind, Kind::OutsideArena);
  EXPECT_EQ(f.tick, 60);
  EXPECT_EQ(f.robot, 5);
  EXPECT_DOUBLE_EQ(f.value, t.model.config.robot.radius + 0.3);  // r - x: how far into the wall
  EXPECT_NE(f.message.find("outside the arena: centre at (-0.300, "), std::string::npos) << f.message;
}

TEST_P(MonitorFires, OnARobotLiftedOffTheFloor) {
  Tampered t = tampered_world(GetParam(), 2, 25, [](const Physics&, int64_t, Eigen::Vector3d& pos, Eigen::Quaterniond&) {
    pos.z() += 0.05;
  });
  const double rest = t.world.physics->position3(2).z();
  const MonitorFault f = run_to_fault(t);
  EXPECT_EQ(f.kind, Kind::OffFloor);
  EXPECT_EQ(f.tick, 25);
  EXPECT_EQ(f.robot, 2);
  EXPECT_DOUBLE_EQ(f.value, t.physics->real().position3(2).z() + 0.05 - rest);
  EXPECT_NEAR(f.value, 0.05, 0.01);  // the real chassis itself barely moves vertically
}

TEST_P(MonitorFires, OnATippedRobot) {
  // robot 7 rolls 2 degrees further each tick from tick 10: past 30 degrees at the 16th tilted tick
  Tampered t = tampered_world(GetParam(), 7, 10, [](const Physics&, int64_t k, Eigen::Vector3d&, Eigen::Quaterniond& q) {
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd((k + 1) * 2.0 * M_PI / 180, Eigen::Vector3d::UnitX()));
  });
  const MonitorFault f = run_to_fault(t);
  EXPECT_EQ(f.kind, Kind::Tipped);
  EXPECT_EQ(f.robot, 7);
  const Eigen::Vector3d up = t.world.physics->orientation(7) * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(f.value, std::acos(up.z()), 1e-9);
  EXPECT_GT(f.value, MonitorLimits{}.tilt);
  if (GetParam() == Fidelity::Planar) {
    EXPECT_EQ(f.tick, 10 + 15);  // upright bodies: 16 x 2 = 32 degrees
    EXPECT_NEAR(f.value, 32 * M_PI / 180, 1e-9);
  }
}

TEST_P(MonitorFires, OnTwoRobotsCreepingIntoEachOther) {
  // from tick 200, robot 5 is reported 0.2 m east of robot 4, then 5 mm closer every tick: the
  // overlap passes the tolerance r = 0.058 m when they are 0.055 m apart (2 r = 0.116 m), 29
  // ticks on. The creep is slower than a grid cell per tick: found through the sensors' grid.
  Tampered t = tampered_world(GetParam(), 5, 200, [](const Physics& real, int64_t k, Eigen::Vector3d& pos, Eigen::Quaterniond&) {
    pos = real.position3(4) + Eigen::Vector3d(0.2 - 0.005 * k, 0, 0);
  });
  const MonitorFault f = run_to_fault(t);
  EXPECT_EQ(f.kind, Kind::Overlap);
  EXPECT_EQ(f.robot, 4);
  EXPECT_EQ(f.other, 5);
  // overlaps are checked every overlap_every ticks: the first check at or after that tick
  const int64_t every = MonitorLimits{}.overlap_every, k = (200 + 29 + every - 1) / every * every - 200;
  EXPECT_EQ(f.tick, 200 + k);
  EXPECT_NEAR(f.value, 2 * t.model.config.robot.radius - (0.2 - 0.005 * k), 1e-9);
}

TEST_P(MonitorFires, OnARobotTeleportedIntoAnother) {
  // a jump of metres in one tick: the grid of the tick's start cannot see it, every pair is checked
  Tampered t = tampered_world(GetParam(), 9, 150, [](const Physics& real, int64_t, Eigen::Vector3d& pos, Eigen::Quaterniond&) {
    pos = real.position3(1) + Eigen::Vector3d(0, 0.03, 0);
  });
  const MonitorFault f = run_to_fault(t);
  EXPECT_EQ(f.kind, Kind::Overlap);
  EXPECT_EQ(f.tick, 150);
  EXPECT_EQ(f.robot, 1);
  EXPECT_EQ(f.other, 9);
  EXPECT_NEAR(f.value, 2 * t.model.config.robot.radius - 0.03, 1e-9);
}

TEST_P(MonitorFires, OnEnergyThatDoesNotAddUp) {
  Tampered t = tampered_world(GetParam(), 0, 1 << 30, nullptr);
  while (t.world.tick < 30) step(t.model, t.world);
  ASSERT_FALSE(t.world.monitor.fault);
  t.world.battery[6] += 7;  // 7 nano-batteries from nowhere
  const MonitorFault f = run_to_fault(t);
  EXPECT_EQ(f.kind, Kind::Energy);
  EXPECT_EQ(f.tick, 31);
  EXPECT_EQ(f.robot, 6);
  EXPECT_EQ(f.value, 7);
}

TEST_P(MonitorFires, OnFaultsThePhysicsCounted) {
  Tampered t = tampered_world(GetParam(), 0, 1 << 30, nullptr);
  while (t.world.tick < 12) step(t.model, t.world);
  t.physics->extra_faults = 2;
  const MonitorFault f = run_to_fault(t);
  EXPECT_EQ(f.kind, Kind::PhysicsCount);
  EXPECT_EQ(f.tick, 13);
  EXPECT_EQ(f.robot, -1);
  EXPECT_EQ(f.value, 2);
  EXPECT_NE(f.message.find("tick 13 (2.6 s): the physics counted 2 numerical faults"), std::string::npos) << f.message;
}

INSTANTIATE_TEST_SUITE_P(Fidelities, MonitorFires, ::testing::Values(Fidelity::Planar, Fidelity::Full),
                         [](const auto& info) { return info.param == Fidelity::Planar ? "Planar" : "Full"; });

// Normal runs: foraging with every robot busy, crowded nests, walls; nothing trips.
void expect_clean_run(const RunConfig& c, int64_t ticks) {
  const Model model = make_model(c);
  World w = make_world(model);
  while (w.tick < ticks && w.stop == StopReason::None && !w.monitor.fault) step(model, w);
  ASSERT_FALSE(w.monitor.fault) << w.monitor.fault->message;
  const MonitorState& m = w.monitor;
  const MonitorLimits lim;
  std::printf("%s, %d robots, %lld ticks: worst overlap %.4f m, wall %.4f m, height %.4f m, tilt %.2f deg\n",
              c.swarm.fidelity.c_str(), model.robots, (long long)w.tick, m.worst_overlap, m.worst_wall,
              m.worst_height, m.worst_tilt * 180 / M_PI);
  // the limits are not just barely met: normal runs keep at least a third of each in reserve
  const double r = c.robot.radius;
  EXPECT_LT(m.worst_overlap, lim.overlap * r * 2 / 3);
  EXPECT_LT(m.worst_wall, lim.wall * r * 2 / 3);
  EXPECT_LT(m.worst_height, lim.height * 2 / 3);
  EXPECT_LT(m.worst_tilt, lim.tilt * 2 / 3);
}

TEST(MonitorsStayQuiet, PlanarForagingOf256) {
  // to its stop rule: 256 robots crowding a 1 m x 4 m nest, the deepest soft contacts seen
  expect_clean_run(scenario_foraging("null", 256, Fidelity::Planar, 21, 2000), 10000);
}

TEST(MonitorsStayQuiet, PlanarRandomWalkOf64) { expect_clean_run(scenario_arena(64, Fidelity::Planar, 22), 3000); }

TEST(MonitorsStayQuiet, FullForagingOf16) {
  expect_clean_run(scenario_foraging("well", 16, Fidelity::Full, 23, 400), 1000);
}

TEST(MonitorsStayQuiet, FullRandomWalkOf64) { expect_clean_run(scenario_arena(64, Fidelity::Full, 24), 150); }

}  // namespace
}  // namespace battswarm
