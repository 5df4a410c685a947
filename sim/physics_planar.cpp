// Planar fidelity: each robot a disc of the robot's radius on the floor plane, driven by setting
// its velocity from the differential-drive kinematics every substep. Contacts between discs and
// against the four walls are found with a uniform grid and resolved by our own projected
// Gauss-Seidel solver on soft contact rows, the formulation of ODE's QuickStep (ERP and CFM,
// over-relaxation 1.3, physics.quickstep_iterations sweeps) restricted to what a disc in the
// plane needs. Hulls are frictionless and contacts act through the centres, so no contact makes
// a torque and a robot's heading is its own drive's integral. ODE itself is not used here: per
// body it cost more than all of this (docs/method.md, "The planar solver").
#include <cmath>
#include <numbers>

#include "sim/physics.h"
#include "sim/spatial_grid.h"

namespace battswarm {
namespace {

// Contact softness, as the ODE contact joints this solver replaced had them.
constexpr double kSoftErp = 0.5;
constexpr double kSoftCfm = 1e-4;
constexpr double kSor = 1.3;  // QuickStep's default over-relaxation

class PlanarPhysics final : public Physics {
 public:
  PlanarPhysics(const Model& model, const std::vector<Pose2>& start) : model_(model) {
    const RunConfig& c = model.config;
    radius_ = c.robot.radius;
    h_ = model.dt / model.substeps;
    const int n = int(start.size());
    x_.resize(n);
    y_.resize(n);
    yaw_.resize(n);
    vx_.assign(n, 0.0);
    vy_.assign(n, 0.0);
    drive_v_.assign(n, 0.0);
    drive_w_.assign(n, 0.0);
    inv_mass_.assign(n, 1.0 / c.robot.mass);
    for (int i = 0; i < n; ++i) {
      x_[i] = start[i].x;
      y_[i] = start[i].y;
      yaw_[i] = start[i].yaw;
    }
    // contact cells down to one diameter (at least 5 cm), up to 16 per robot: the 3x3 block
    // around a robot then holds few robots it cannot touch, however crowded the nest
    grid_.reset(c.arena.size_x, c.arena.size_y, std::max(model.contact_distance, 0.05), n, 16);
  }

  void set_drive(int i, double vl, double vr) override {
    if (inv_mass_[i] == 0) return;
    drive_v_[i] = 0.5 * (vl + vr);
    drive_w_[i] = (vr - vl) / model_.controller.wheel_base;
  }
  // A frozen robot is immovable (infinite mass): the others push against it, it never moves.
  void freeze(int i) override {
    inv_mass_[i] = 0;
    drive_v_[i] = drive_w_[i] = 0;
  }

  void step() override {
    for (int s = 0; s < model_.substeps; ++s) substep();
  }

  Pose2 pose(int i) const override { return {x_[i], y_[i], yaw_[i]}; }
  Eigen::Vector3d position3(int i) const override {
    return {x_[i], y_[i], model_.config.robot.height / 2};
  }
  Eigen::Quaterniond orientation(int i) const override {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_[i], Eigen::Vector3d::UnitZ()));
  }
  int numerical_faults() const override { return faults_; }
  PhysicsStats stats() const override { return stats_; }

 private:
  // One soft contact row: a pushed along n, b (or the wall, b < 0) against it.
  struct Row {
    int a, b;
    double nx, ny;
    double target;  // m/s: the separating speed ERP asks for, depth * erp / h
    double inv_k;   // 1 / (the row's inverse effective mass + cfm / h)
    double impulse = 0;
  };

  void add_row(int a, int b, double nx, double ny, double depth) {
    const double k = inv_mass_[a] + (b >= 0 ? inv_mass_[b] : 0.0);
    rows_.push_back({a, b, nx, ny, kSoftErp * depth / h_, 1.0 / (k + kSoftCfm / h_)});
  }

  void find_contacts() {
    const int n = int(x_.size());
    const double sx = model_.config.arena.size_x, sy = model_.config.arena.size_y;
    const double cd = model_.contact_distance, d2 = cd * cd, r = radius_;
    rows_.clear();
    grid_.build(x_.data(), y_.data(), n);
    for (int i = 0; i < n; ++i) {
      const bool fixed_i = inv_mass_[i] == 0;
      const double xi = x_[i], yi = y_[i];
      grid_.for_each_near(xi, yi, [&](int j) {
        if (j <= i || (fixed_i && inv_mass_[j] == 0)) return;
        const double dx = xi - x_[j], dy = yi - y_[j];
        const double dd = dx * dx + dy * dy;
        if (dd >= d2) return;
        const double d = std::sqrt(dd);
        // the normal points from j towards i: moving i along it separates them
        if (d > 1e-9) add_row(i, j, dx / d, dy / d, cd - d);
        else add_row(i, j, 1.0, 0.0, cd - d);
      });
      if (fixed_i) continue;
      if (xi < r) add_row(i, -1, 1, 0, r - xi);
      if (xi > sx - r) add_row(i, -1, -1, 0, xi - (sx - r));
      if (yi < r) add_row(i, -1, 0, 1, r - yi);
      if (yi > sy - r) add_row(i, -1, 0, -1, yi - (sy - r));
    }
  }

  // Projected Gauss-Seidel on the rows: each row's accumulated impulse stays >= 0, and at the
  // fixed point J v = target - (cfm / h) * impulse (ODE's soft constraint).
  void solve() {
    const double cfm_h = kSoftCfm / h_;
    const int sweeps = model_.config.physics.quickstep_iterations;
    for (int it = 0; it < sweeps; ++it)
      for (Row& row : rows_) {
        const int a = row.a, b = row.b;
        double vn = row.nx * vx_[a] + row.ny * vy_[a];
        if (b >= 0) vn -= row.nx * vx_[b] + row.ny * vy_[b];
        const double delta = (row.target - vn - cfm_h * row.impulse) * row.inv_k;
        const double next = std::max(0.0, row.impulse + kSor * delta);
        const double dp = next - row.impulse;
        row.impulse = next;
        vx_[a] += inv_mass_[a] * dp * row.nx;
        vy_[a] += inv_mass_[a] * dp * row.ny;
        if (b >= 0) {
          vx_[b] -= inv_mass_[b] * dp * row.nx;
          vy_[b] -= inv_mass_[b] * dp * row.ny;
        }
      }
  }

  void substep() {
    const int n = int(x_.size());
    const double sx = model_.config.arena.size_x, sy = model_.config.arena.size_y;
    // actuate: velocity from the differential-drive command, along the current heading
    for (int i = 0; i < n; ++i) {
      const double v = drive_v_[i];
      if (v == 0) {  // frozen, or turning on the spot: no heading to resolve
        vx_[i] = vy_[i] = 0;
        continue;
      }
      vx_[i] = v * std::cos(yaw_[i]);
      vy_[i] = v * std::sin(yaw_[i]);
    }
    find_contacts();
    solve();
    stats_.contacts += int64_t(rows_.size());
    ++stats_.solves;
    // integrate (semi-implicit Euler, as ODE's step): positions from the solved velocities
    for (int i = 0; i < n; ++i) {
      if (inv_mass_[i] == 0) continue;
      x_[i] += h_ * vx_[i];
      y_[i] += h_ * vy_[i];
      double yaw = yaw_[i] + h_ * drive_w_[i];
      if (yaw > std::numbers::pi) yaw -= 2 * std::numbers::pi;
      else if (yaw <= -std::numbers::pi) yaw += 2 * std::numbers::pi;
      yaw_[i] = yaw;
      if (!std::isfinite(x_[i]) || !std::isfinite(y_[i]) || x_[i] < -0.01 || x_[i] > sx + 0.01 ||
          y_[i] < -0.01 || y_[i] > sy + 0.01)
        ++faults_;
    }
  }

  const Model& model_;
  double radius_ = 0.058;
  double h_ = 0.05;
  std::vector<double> x_, y_, yaw_;      // m, m, rad in (-pi, pi]
  std::vector<double> vx_, vy_;          // m/s, this substep's velocity
  std::vector<double> drive_v_, drive_w_;  // m/s and rad/s from the last command
  std::vector<double> inv_mass_;         // 1/kg; 0 for a frozen robot
  std::vector<Row> rows_;
  SpatialGrid grid_;
  PhysicsStats stats_;
  int faults_ = 0;
};

}  // namespace

std::unique_ptr<Physics> make_planar_physics(const Model& model, const std::vector<Pose2>& start) {
  return std::make_unique<PlanarPhysics>(model, start);
}

}  // namespace battswarm
