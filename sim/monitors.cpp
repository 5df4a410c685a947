// The physics monitors: one pass over the robots (NaN, arena, floor, tilt, energy), one over
// neighbour pairs (overlap), then the physics' own count.
#include "sim/monitors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/world.h"

namespace battswarm {

const char* monitor_kind_name(MonitorFault::Kind k) {
  switch (k) {
    case MonitorFault::Kind::NaN: return "nan";
    case MonitorFault::Kind::OutsideArena: return "outside_arena";
    case MonitorFault::Kind::OffFloor: return "off_floor";
    case MonitorFault::Kind::Tipped: return "tipped";
    case MonitorFault::Kind::Overlap: return "overlap";
    case MonitorFault::Kind::Energy: return "energy";
    case MonitorFault::Kind::PhysicsCount: return "physics_count";
  }
  return "?";
}

void start_monitors(const Model& model, World& w) {
  w.monitor.rest_z.resize(model.robots);
  for (int i = 0; i < model.robots; ++i) w.monitor.rest_z[i] = w.physics->position3(i).z();
  w.monitor.x.resize(model.robots);
  w.monitor.y.resize(model.robots);
}

namespace {

// Records the first fault; `what` is the text after "robot i: ".
void fault(const Model& model, World& w, MonitorFault::Kind kind, int robot, int other, double value,
           const char* what) {
  MonitorFault f;
  f.kind = kind;
  f.tick = w.tick;
  f.robot = robot;
  f.other = other;
  f.value = value;
  char head[96];
  if (robot >= 0)
    std::snprintf(head, sizeof head, "physics monitor: tick %lld (%.1f s), robot %d: ", (long long)w.tick,
                  double(w.tick) * model.dt, robot);
  else
    std::snprintf(head, sizeof head, "physics monitor: tick %lld (%.1f s): ", (long long)w.tick,
                  double(w.tick) * model.dt);
  f.message = std::string(head) + what;
  w.monitor.fault = std::move(f);
}

bool all_finite(std::initializer_list<double> v) {
  return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}

// NaN (or infinity) anywhere in a robot's body or controller state.
bool check_finite(const Model& model, World& w, int i, const Eigen::Vector3d& c, const Eigen::Quaterniond& q) {
  const ControllerState& s = w.ctrl[i];
  char what[256];
  if (!all_finite({c.x(), c.y(), c.z(), q.w(), q.x(), q.y(), q.z()})) {
    std::snprintf(what, sizeof what, "not a number in its body (x %g, y %g, z %g m; quaternion %g %g %g %g)",
                  c.x(), c.y(), c.z(), q.w(), q.x(), q.y(), q.z());
    fault(model, w, MonitorFault::Kind::NaN, i, -1, std::nan(""), what);
    return false;
  }
  if (!all_finite({s.EL, s.C, s.EU, s.P, s.Ts_s})) {
    std::snprintf(what, sizeof what, "not a number in its controller (EL %g, C %g, EU %g, P %g, Ts %g s)", s.EL,
                  s.C, s.EU, s.P, s.Ts_s);
    fault(model, w, MonitorFault::Kind::NaN, i, -1, std::nan(""), what);
    return false;
  }
  return true;
}

// The robot's own checks; false at the first fault. Pose2 is derived from the same body state
// (position3, orientation), so it is not read again.
bool check_robot(const Model& model, World& w, int i, const MonitorLimits& lim) {
  const RunConfig& c = model.config;
  const Eigen::Vector3d pos = w.physics->position3(i);
  const Eigen::Quaterniond q = w.physics->orientation(i);
  if (!check_finite(model, w, i, pos, q)) return false;
  MonitorState& m = w.monitor;
  m.x[i] = pos.x();
  m.y[i] = pos.y();
  char what[192];
  // arena: how far the body reaches into (or through) the nearest wall
  const double r = c.robot.radius;
  const double into = std::max({r - pos.x(), pos.x() - (c.arena.size_x - r), r - pos.y(), pos.y() - (c.arena.size_y - r)});
  m.worst_wall = std::max(m.worst_wall, into);
  if (into > lim.wall * r) {
    std::snprintf(what, sizeof what,
                  "outside the arena: centre at (%.3f, %.3f) m, %.3f m into a wall (tolerance %.3f m, arena %g x %g m)",
                  pos.x(), pos.y(), into, lim.wall * r, c.arena.size_x, c.arena.size_y);
    fault(model, w, MonitorFault::Kind::OutsideArena, i, -1, into, what);
    return false;
  }
  // floor: the chassis at its resting height, and upright
  const double dz = pos.z() - m.rest_z[i];
  m.worst_height = std::max(m.worst_height, std::abs(dz));
  if (std::abs(dz) > lim.height) {
    std::snprintf(what, sizeof what,
                  "off the floor: chassis at z = %.4f m, %+.4f m from its resting height %.4f m (tolerance %.3f m)",
                  pos.z(), dz, m.rest_z[i], lim.height);
    fault(model, w, MonitorFault::Kind::OffFloor, i, -1, dz, what);
    return false;
  }
  // the body's z axis in the world has z component 1 - 2 (qx^2 + qy^2) for a unit quaternion
  const double cos_tilt = 1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y()) / q.squaredNorm();
  if (cos_tilt < m.worst_cos_tilt) {  // acos only when a new worst is seen
    m.worst_cos_tilt = cos_tilt;
    m.worst_tilt = std::acos(std::clamp(cos_tilt, -1.0, 1.0));
    if (m.worst_tilt > lim.tilt) {
      std::snprintf(what, sizeof what, "tipped: body z axis %.1f deg from vertical (limit %.1f deg)",
                    m.worst_tilt * 180 / M_PI, lim.tilt * 180 / M_PI);
      fault(model, w, MonitorFault::Kind::Tipped, i, -1, m.worst_tilt, what);
      return false;
    }
  }
  // energy: E_d + E_b == E_in exactly, in nano-batteries
  const Energy off = w.energy_used[i] + w.battery[i] - w.energy_in[i];
  if (off != 0) {
    std::snprintf(what, sizeof what,
                  "energy does not add up: E_d + E_b - E_in = %lld nano-batteries (E_d %lld, E_b %lld, E_in %lld)",
                  (long long)off, (long long)w.energy_used[i], (long long)w.battery[i], (long long)w.energy_in[i]);
    fault(model, w, MonitorFault::Kind::Energy, i, -1, double(off), what);
    return false;
  }
  return true;
}

// Records an interpenetration of robots i and j deeper than the tolerance; false if it is one.
bool overlap_fault(const Model& model, World& w, int i, int j, double dd, const MonitorLimits& lim) {
  MonitorState& m = w.monitor;
  const double depth = model.contact_distance - std::sqrt(dd);
  m.worst_overlap = std::max(m.worst_overlap, depth);
  const double tolerance = lim.overlap * model.config.robot.radius;
  if (depth <= tolerance) return true;
  char what[160];
  std::snprintf(what, sizeof what,
                "inside robot %d: centres %.4f m apart, %.4f m closer than 2 r = %.4f m (tolerance %.3f m)",
                std::max(i, j), std::sqrt(dd), depth, model.contact_distance, tolerance);
  fault(model, w, MonitorFault::Kind::Overlap, std::min(i, j), std::max(i, j), depth, what);
  return false;
}

bool check_overlaps(const Model& model, World& w, const MonitorLimits& lim) {
  const int n = model.robots;
  MonitorState& m = w.monitor;
  const double touch2 = model.contact_distance * model.contact_distance;
  auto pair_ok = [&](int i, int j) {
    const double dx = m.x[i] - m.x[j], dy = m.y[i] - m.y[j], dd = dx * dx + dy * dy;
    return dd >= touch2 || overlap_fault(model, w, i, j, dd, lim);
  };
  // the grid indexes where the sensors saw each robot at the start of this tick; a 3x3 cell
  // query finds every robot within one cell of a point, so a pair closer than 2 r now is found
  // unless one of them moved more than (cell - 2 r) since then: those are checked against all
  const double reach = w.grid.cell() - model.contact_distance;
  for (int i = 0; i < n; ++i) {
    bool ok = true;
    w.grid.for_each_near(m.x[i], m.y[i], [&](int j) { ok = ok && (j <= i || pair_ok(i, j)); });
    if (!ok) return false;
  }
  for (int j = 0; j < n; ++j) {
    const double mx = m.x[j] - w.xs[j], my = m.y[j] - w.ys[j];
    if (mx * mx + my * my < reach * reach) continue;
    for (int i = 0; i < n; ++i)
      if (i != j && !pair_ok(i, j)) return false;
  }
  return true;
}

}  // namespace

void check_monitors(const Model& model, World& w, const MonitorLimits& lim) {
  if (w.monitor.fault) return;  // the first fault is the one reported
  if (w.monitor.rest_z.size() != size_t(model.robots)) start_monitors(model, w);
  for (int i = 0; i < model.robots; ++i)
    if (!check_robot(model, w, i, lim)) return;
  for (size_t k = 0; k < w.resources.size(); ++k) {
    const Resource& res = w.resources[k];
    if (all_finite({res.x, res.y})) continue;
    char what[128];
    std::snprintf(what, sizeof what, "resource %zu: not a number in its position (%g, %g)", k, res.x, res.y);
    fault(model, w, MonitorFault::Kind::NaN, -1, -1, std::nan(""), what);
    return;
  }
  if (w.tick % lim.overlap_every == 0 && !check_overlaps(model, w, lim)) return;
  if (const int count = w.physics->numerical_faults(); count > 0) {
    char what[160];
    std::snprintf(what, sizeof what,
                  "the physics counted %d numerical fault%s (a NaN or a body outside the arena within a substep)",
                  count, count == 1 ? "" : "s");
    fault(model, w, MonitorFault::Kind::PhysicsCount, -1, -1, count, what);
  }
}

}  // namespace battswarm
