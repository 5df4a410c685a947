// World snapshot -> plain scene description (no GL here).
#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "sim/state_palette.h"

namespace battswarm {
namespace {

using Eigen::Vector3d;
using Eigen::Vector4f;

const Vector4f kFloor{0.55f, 0.55f, 0.52f, 1};
const Vector4f kGrid{0.43f, 0.43f, 0.41f, 1};
const Vector4f kNest{0.93f, 0.85f, 0.52f, 1};
const Vector4f kLightBulb{1.0f, 0.96f, 0.75f, 1};
const Vector4f kWall{0.70f, 0.71f, 0.76f, 1};
const Vector4f kResource{0.78f, 0.42f, 0.14f, 1};
const Vector4f kChassis{0.62f, 0.63f, 0.66f, 1};
const Vector4f kTreel{0.20f, 0.20f, 0.22f, 1};
const Vector4f kTurret{0.86f, 0.86f, 0.88f, 1};
const Vector4f kTurretCap{0.30f, 0.30f, 0.33f, 1};
const Vector4f kGripper{0.25f, 0.25f, 0.28f, 1};
const Vector4f kDead{0.36f, 0.36f, 0.36f, 1};       // a lost robot's body: flat dark grey
const Vector4f kDeadTreel{0.20f, 0.20f, 0.20f, 1};
const Vector4f kShadow{0, 0, 0, 0.6f};
const Vector4f kBarBack{0.08f, 0.08f, 0.08f, 1};

Eigen::Isometry3d at(const Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  return t;
}

void add(Scene& s, Shape shape, Role role, const Eigen::Isometry3d& pose, const Vector3d& size,
         const Vector4f& color, int robot = -1, bool emissive = false) {
  Primitive& p = s.primitives.emplace_back();
  p.shape = shape;
  p.role = role;
  p.pose = pose;
  p.size = size;
  p.color = color;
  p.emissive = emissive;
  p.robot = robot;
}

// Red at empty, yellow at half, green at full.
Vector4f battery_color(double b) {
  const float f = float(std::clamp(b, 0.0, 1.0));
  if (f < 0.5f) return {0.95f, 0.15f + 1.5f * f, 0.1f, 1};
  return {0.95f - 1.6f * (f - 0.5f), 0.9f, 0.1f, 1};
}

// Heading unit vector in the floor plane from a robot's orientation (x forward).
Vector3d heading(const Eigen::Quaterniond& q) {
  Vector3d f = q * Vector3d::UnitX();
  f.z() = 0;
  const double n = f.norm();
  return n > 1e-9 ? Vector3d(f / n) : Vector3d::UnitX();
}

// World pose of a robot's model origin (chassis centre); never drawn sunk into the floor.
Eigen::Isometry3d robot_pose(const RobotSnapshot& r, const SbotModel& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r.orientation.normalized().toRotationMatrix();
  Vector3d p = r.position;
  p.z() = std::max(p.z(), 0.5 * m.h);
  t.translation() = p;
  return t;
}

void add_robot(Scene& s, const RunConfig& cfg, const SbotModel& m, const RobotSnapshot& r, int i) {
  const bool dead = r.state == RobotState::Lost;
  const Eigen::Isometry3d T = robot_pose(r, m);
  const double R = m.r, H = m.h, zf = -0.5 * H;  // zf: floor level in the robot frame
  const auto part = [&](Shape shape, Role role, const Vector3d& c, const Vector3d& size,
                        const Vector4f& color, bool emissive = false) {
    add(s, shape, role, T * at(c), size, color, i, emissive);
  };
  const Vector4f body = dead ? kDead : kChassis;
  // treels left and right, chassis between them
  for (double side : {-1.0, 1.0})
    part(Shape::Box, Role::Treel, {0, side * 0.78 * R, zf + 0.21 * H}, {1.9 * R, 0.38 * R, 0.42 * H},
         dead ? kDeadTreel : kTreel);
  part(Shape::Box, Role::Chassis, {0, 0, zf + 0.27 * H}, {1.5 * R, 1.2 * R, 0.30 * H}, body);
  s.primitives.back().hidden = kFaceYNeg | kFaceYPos;  // its sides lie inside the treels
  // turret, LED ring on top of it, dark cap in the middle of the ring
  part(Shape::Cylinder, Role::Turret, {0, 0, zf + 0.58 * H}, {0.82 * R, 0.82 * R, 0.32 * H},
       dead ? kDead : kTurret);
  s.primitives.back().hidden = kFaceTop;  // the wider LED ring stands on it
  part(Shape::Cylinder, Role::Led, {0, 0, zf + 0.80 * H}, {0.92 * R, 0.92 * R, 0.12 * H},
       led_color(r.state), !dead);
  part(Shape::Cylinder, Role::Turret, {0, 0, zf + 0.93 * H}, {0.5 * R, 0.5 * R, 0.14 * H},
       dead ? kDeadTreel : kTurretCap);
  // gripper: an arm forward out of the turret and two jaws
  part(Shape::Box, Role::Gripper, {1.05 * R, 0, zf + 0.47 * H}, {0.6 * R, 0.28 * R, 0.12 * H},
       dead ? kDeadTreel : kGripper);
  for (double side : {-1.0, 1.0})
    part(Shape::Box, Role::Gripper, {1.32 * R, side * 0.22 * R, zf + 0.40 * H},
         {0.16 * R, 0.08 * R, 0.26 * H}, dead ? kDeadTreel : kGripper);
  if (r.carrying) {
    const double a = cfg.resources.size;
    part(Shape::Box, Role::Resource, m.gripper_point(a), {a, a, a}, kResource);
  }
  // battery bar: world-aligned along x so it reads the same from every camera
  if (cfg.render.battery_bars) {
    const double L = m.battery_bar_length(), b = std::clamp(r.battery, 0.0, 1.0);
    // beside the robot (+y) rather than over it, so the top view still shows the LED ring
    const Vector3d c(T.translation().x(), T.translation().y() + m.battery_bar_offset(),
                     m.battery_bar_height());
    add(s, Shape::Box, Role::BatteryBack, at(c), {L + 0.012, 0.035, 0.012}, kBarBack, i, true);
    if (b > 0)
      add(s, Shape::Box, Role::BatteryFill, at(c + Vector3d(-0.5 * L + 0.5 * L * b, 0, 0)),
          {L * b, 0.039, 0.016}, battery_color(b), i, true);
  }
}

// Arena bounds including the walls, m.
struct Bounds {
  double x0, x1, y0, y1, z1;
};
Bounds arena_bounds(const RunConfig& cfg) {
  const double t = cfg.arena.wall_thickness;
  return {-t, cfg.arena.size_x + t, -t, cfg.arena.size_y + t, cfg.arena.wall_height};
}

Camera top_camera(const RunConfig& cfg, double aspect) {
  const Bounds b = arena_bounds(cfg);
  const double margin = 0.02 * std::max(b.x1 - b.x0, b.y1 - b.y0);
  double w = b.x1 - b.x0 + 2 * margin, h = b.y1 - b.y0 + 2 * margin;
  if (w / h > aspect) h = w / aspect; else w = h * aspect;
  const Vector3d c(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1), 0);
  const double height = 10.0 + 2.0 * cfg.arena.light_height;
  Camera cam;
  cam.eye = c + Vector3d(0, 0, height);
  cam.view = look_at(cam.eye, c, Vector3d::UnitY());
  cam.projection = orthographic(-w / 2, w / 2, -h / 2, h / 2, 1.0, height + 5.0);
  return cam;
}

Camera overview_camera(const RunConfig& cfg, double aspect) {
  const Bounds b = arena_bounds(cfg);
  const Vector3d c(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1), 0);
  // from beyond the (0, 0) corner, mostly from the long side, about 40 degrees down
  const Vector3d dir = Vector3d(-0.35, -1.0, 0.95).normalized();
  const double fovy = 35.0 * std::numbers::pi / 180.0;
  const double extent = std::hypot(b.x1 - b.x0, b.y1 - b.y0);
  const auto make = [&](double dist) {
    Camera cam;
    cam.eye = c + dist * dir;
    cam.view = look_at(cam.eye, c, Vector3d::UnitZ());
    cam.projection = perspective(fovy, aspect, 0.1, dist + 2.0 * extent);
    return cam;
  };
  const Vector3d corners[] = {{b.x0, b.y0, 0},    {b.x1, b.y0, 0},    {b.x0, b.y1, 0},
                              {b.x1, b.y1, 0},    {b.x0, b.y0, b.z1}, {b.x1, b.y0, b.z1},
                              {b.x0, b.y1, b.z1}, {b.x1, b.y1, b.z1}};
  // shortest distance that keeps every arena corner inside 92% of the frame
  const auto fits = [&](double dist) {
    const Camera cam = make(dist);
    for (const Vector3d& p : corners) {
      const Eigen::Vector4d q = cam.projection * cam.view * p.homogeneous();
      if (q.w() <= 0 || std::abs(q.x() / q.w()) > 0.92 || std::abs(q.y() / q.w()) > 0.92)
        return false;
    }
    return true;
  };
  double lo = 0.1, hi = 10.0 * extent;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? hi : lo) = mid;
  }
  // then centre the arena's projected box and zoom it to fill 96% of the frame's limiting axis
  // (seen from a corner the far side is smaller, and the box sat low and left of the middle)
  Camera cam = make(hi);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Vector3d& p : corners) {
    const Eigen::Vector4d q = cam.projection * cam.view * p.homogeneous();
    x0 = std::min(x0, q.x() / q.w());
    x1 = std::max(x1, q.x() / q.w());
    y0 = std::min(y0, q.y() / q.w());
    y1 = std::max(y1, q.y() / q.w());
  }
  const double zoom = 0.96 / std::max(0.5 * (x1 - x0), 0.5 * (y1 - y0));
  // x_ndc' = zoom * (x_ndc - cx): on clip rows, row0' = zoom * (row0 - cx * row3)
  const Eigen::Matrix4d P = cam.projection;
  cam.projection.row(0) = zoom * (P.row(0) - 0.5 * (x0 + x1) * P.row(3));
  cam.projection.row(1) = zoom * (P.row(1) - 0.5 * (y0 + y1) * P.row(3));
  return cam;
}

Camera follow_camera(const RunConfig& cfg, const Snapshot& snap, double aspect) {
  const int k = std::clamp(cfg.render.follow_robot, 0, int(snap.robots.size()) - 1);
  const RobotSnapshot& r = snap.robots[size_t(k)];
  const Vector3d f = heading(r.orientation);
  const Vector3d p(r.position.x(), r.position.y(), 0.0);
  Camera cam;
  cam.eye = p - 0.9 * f + Vector3d(0, 0, 0.55);
  cam.view = look_at(cam.eye, p + 0.5 * f, Vector3d::UnitZ());
  const double extent = std::hypot(cfg.arena.size_x, cfg.arena.size_y);
  cam.projection = perspective(55.0 * std::numbers::pi / 180.0, aspect, 0.05, 2.0 * extent);
  return cam;
}

}  // namespace

Eigen::Vector4f led_color(RobotState state) {
  // the one palette (sim/state_palette.h); emissive, so the pixel is these sRGB numbers
  const Srgb8 c = state_color(state);
  return {float(c.r) / 255.0f, float(c.g) / 255.0f, float(c.b) / 255.0f, 1};
}

Eigen::Vector3d SbotModel::gripper_point(double resource_size) const {
  // just past the jaws, lifted 1 cm off the floor
  return {1.22 * r + 0.5 * resource_size, 0.0, -0.5 * h + 0.5 * resource_size + 0.01};
}

CameraKind parse_camera(const std::string& name) {
  if (name == "top") return CameraKind::Top;
  if (name == "overview") return CameraKind::Overview;
  if (name == "follow") return CameraKind::Follow;
  throw std::invalid_argument("render.camera: unknown camera '" + name +
                              "' (expected top, overview or follow)");
}

Camera make_camera(const RunConfig& cfg, const Snapshot& snap, int width, int height) {
  const double aspect = double(width) / double(height);
  switch (parse_camera(cfg.render.camera)) {
    case CameraKind::Top: return top_camera(cfg, aspect);
    case CameraKind::Follow:
      if (!snap.robots.empty()) return follow_camera(cfg, snap, aspect);
      return overview_camera(cfg, aspect);
    case CameraKind::Overview: break;
  }
  return overview_camera(cfg, aspect);
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Vector3d f = (target - eye).normalized();
  Vector3d s = f.cross(up);
  if (s.norm() < 1e-9) s = f.cross(Vector3d::UnitY());  // looking along `up`
  s.normalize();
  const Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fovy_rad, double aspect, double n, double f) {
  const double t = 1.0 / std::tan(0.5 * fovy_rad);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d orthographic(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / (r - l);
  m(1, 1) = 2.0 / (t - b);
  m(2, 2) = -2.0 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

Eigen::Vector2d project(const Camera& camera, const Eigen::Vector3d& world, int width, int height) {
  const Eigen::Vector4d q = camera.projection * camera.view * world.homogeneous();
  const double x = q.x() / q.w(), y = q.y() / q.w();
  return {0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height};
}

std::vector<std::string> overlay_lines(const RunConfig& cfg, const Snapshot& snap) {
  char buf[5][96];
  std::snprintf(buf[0], sizeof buf[0], "t = %.1f s", snap.time_s);
  std::snprintf(buf[1], sizeof buf[1], "collected  %d", snap.resources_collected);
  std::snprintf(buf[2], sizeof buf[2], "alive  %d / %zu", snap.robots_alive, snap.robots.size());
  std::snprintf(buf[3], sizeof buf[3], "energy used  %.3f", snap.energy_used);
  std::snprintf(buf[4], sizeof buf[4], "method  %s",
                (snap.method.empty() ? cfg.method : snap.method).c_str());
  return {buf[0], buf[1], buf[2], buf[3], buf[4]};
}

void build_scene(const RunConfig& cfg, const Snapshot& snap, int width, int height, Scene& s) {
  s.primitives.clear();
  s.lights.clear();
  const ArenaConfig& A = cfg.arena;
  const double t = A.wall_thickness, sx = A.size_x, sy = A.size_y;
  const SbotModel m{cfg.robot.radius, cfg.robot.height};

  // floor, 1 m grid, nest patch (above the grid), walls
  add(s, Shape::Box, Role::Floor, at({sx / 2, sy / 2, -0.01}), {sx + 2 * t, sy + 2 * t, 0.02}, kFloor);
  const double lw = 0.012;  // m, grid line width
  for (int i = 1; i < int(std::ceil(sx)); ++i)
    add(s, Shape::Box, Role::Grid, at({double(i), sy / 2, 0.0005}), {lw, sy, 0.001}, kGrid);
  for (int j = 1; j < int(std::ceil(sy)); ++j)
    add(s, Shape::Box, Role::Grid, at({sx / 2, double(j), 0.0005}), {sx, lw, 0.001}, kGrid);
  add(s, Shape::Box, Role::Nest, at({A.nest_center.x, A.nest_center.y, 0.001}),
      {A.nest_size.x, A.nest_size.y, 0.002}, kNest);
  const double wh = A.wall_height;
  add(s, Shape::Box, Role::Wall, at({sx / 2, -t / 2, wh / 2}), {sx + 2 * t, t, wh}, kWall);
  add(s, Shape::Box, Role::Wall, at({sx / 2, sy + t / 2, wh / 2}), {sx + 2 * t, t, wh}, kWall);
  add(s, Shape::Box, Role::Wall, at({-t / 2, sy / 2, wh / 2}), {t, sy, wh}, kWall);
  add(s, Shape::Box, Role::Wall, at({sx + t / 2, sy / 2, wh / 2}), {t, sy, wh}, kWall);

  // free resources on the floor; carried ones are drawn at their robot's gripper
  const double a = cfg.resources.size;
  for (const ResourceSnapshot& r : snap.resources) {
    if (r.carried) continue;
    add(s, Shape::Box, Role::Resource,
        at({r.position.x(), r.position.y(), std::max(r.position.z(), 0.5 * a)}), {a, a, a},
        kResource);
  }

  // blob shadows first (translucent, on the floor), then the robots
  for (size_t i = 0; i < snap.robots.size(); ++i) {
    const Vector3d& p = snap.robots[i].position;
    add(s, Shape::SoftDisc, Role::Shadow, at({p.x() + 0.012, p.y() - 0.012, 0.003}),
        {1.55 * m.r, 1.55 * m.r, 0}, kShadow, int(i));
  }
  for (size_t i = 0; i < snap.robots.size(); ++i) add_robot(s, cfg, m, snap.robots[i], int(i));

  // the nest light: a small emissive bulb above the nest centre
  add(s, Shape::Sphere, Role::NestLight, at({A.nest_center.x, A.nest_center.y, A.light_height}),
      {0.07, 0.07, 0.07}, kLightBulb, -1, true);

  // key light from above and behind the camera's usual side, and a weak fill
  s.lights.push_back({{0.35, -0.55, 1.0, 0}, {0.72f, 0.72f, 0.70f}, {0.34f, 0.34f, 0.36f}});
  s.lights.push_back({{-0.5, 0.7, 0.5, 0}, {0.22f, 0.22f, 0.25f}, {0, 0, 0}});
  s.camera = make_camera(cfg, snap, width, height);
  s.overlay = overlay_lines(cfg, snap);
}

}  // namespace battswarm
