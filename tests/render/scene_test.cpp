// The scene description for a known snapshot, without GL.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "render/demo_scene.h"
#include "render/scene.h"
#include "sim/state_palette.h"

namespace battswarm {
namespace {

int count(const Scene& s, Role role, int robot = -2) {
  return int(std::count_if(s.primitives.begin(), s.primitives.end(), [&](const Primitive& p) {
    return p.role == role && (robot == -2 || p.robot == robot);
  }));
}

const Primitive& find(const Scene& s, Role role, int robot) {
  for (const Primitive& p : s.primitives)
    if (p.role == role && p.robot == robot) return p;
  throw std::runtime_error("primitive not found");
}

RunConfig small_config() {
  RunConfig cfg;
  cfg.method = "well";
  cfg.resources.on_field = 4;
  return cfg;
}

TEST(Scene, PrimitiveCountsForAKnownSnapshot) {
  const RunConfig cfg = small_config();
  const Snapshot snap = demo_snapshot(cfg, 10);
  Scene s;
  build_scene(cfg, snap, 640, 360, s);
  // 12 x 6 m arena: 11 + 5 interior grid lines, 4 walls, one floor, one nest, one light
  EXPECT_EQ(count(s, Role::Floor), 1);
  EXPECT_EQ(count(s, Role::Grid), 11 + 5);
  EXPECT_EQ(count(s, Role::Wall), 4);
  EXPECT_EQ(count(s, Role::Nest), 1);
  EXPECT_EQ(count(s, Role::NestLight), 1);
  EXPECT_EQ(count(s, Role::Led), 10);
  EXPECT_EQ(count(s, Role::Shadow), 10);
  EXPECT_EQ(count(s, Role::Treel), 20);
  EXPECT_EQ(count(s, Role::Chassis), 10);
  EXPECT_EQ(count(s, Role::Gripper), 30);
  EXPECT_EQ(count(s, Role::BatteryBack), 10);
  // robots 1 and 6 carry: their cubes are drawn at the gripper, plus the 4 free ones
  int carrying = 0;
  for (const RobotSnapshot& r : snap.robots) carrying += r.carrying;
  EXPECT_EQ(carrying, 2);
  EXPECT_EQ(count(s, Role::Resource), 4 + carrying);
  EXPECT_EQ(count(s, Role::Resource, 1), 1);
  EXPECT_EQ(count(s, Role::Resource, 0), 0);
  // a battery at exactly 0 (robot 3, lost) has no fill
  EXPECT_EQ(count(s, Role::BatteryFill, 3), 0);
  ASSERT_EQ(s.overlay.size(), 5u);
  EXPECT_EQ(s.overlay[0], "t = 1200.0 s");
  EXPECT_EQ(s.overlay[2], "alive  9 / 10");
  EXPECT_EQ(s.overlay[4], "method  well");
}

TEST(Scene, LedColourFollowsState) {
  const RunConfig cfg = small_config();
  Snapshot snap = demo_snapshot(cfg, kNumStates);
  for (int i = 0; i < kNumStates; ++i) snap.robots[size_t(i)].state = RobotState(i);
  Scene s;
  build_scene(cfg, snap, 320, 240, s);
  for (int i = 0; i < kNumStates; ++i) {
    const Primitive& led = find(s, Role::Led, i);
    EXPECT_TRUE(led.color.isApprox(led_color(RobotState(i)))) << state_name(RobotState(i));
    EXPECT_EQ(led.emissive, RobotState(i) != RobotState::Lost) << state_name(RobotState(i));
  }
  // the one palette: the LED is the state's colour from sim/state_palette.h (its
  // distinctness, also for colour-blind viewers, is palette_test.cpp's)
  for (int i = 0; i < kNumStates; ++i) {
    const Srgb8 c = state_color(RobotState(i));
    EXPECT_TRUE(led_color(RobotState(i)).isApprox(Eigen::Vector4f(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1)))
        << state_name(RobotState(i));
  }
}

TEST(Scene, LostRobotLooksDead) {
  const RunConfig cfg = small_config();
  const Snapshot snap = demo_snapshot(cfg, 6);
  ASSERT_EQ(snap.robots[3].state, RobotState::Lost);
  Scene s;
  build_scene(cfg, snap, 320, 240, s);
  const Eigen::Vector4f alive_chassis = find(s, Role::Chassis, 0).color;
  const Eigen::Vector4f dead_chassis = find(s, Role::Chassis, 3).color;
  EXPECT_LT(dead_chassis.head<3>().maxCoeff(), 0.4f);
  EXPECT_GT(alive_chassis.head<3>().minCoeff(), 0.5f);
  // grey, not tinted
  EXPECT_NEAR(dead_chassis[0], dead_chassis[2], 1e-6);
  const Primitive& led = find(s, Role::Led, 3);
  EXPECT_FALSE(led.emissive);
  EXPECT_LT(led.color.head<3>().maxCoeff(), 0.15f);
}

TEST(Scene, CarriedResourceSitsAtTheGripper) {
  RunConfig cfg = small_config();
  Snapshot snap;
  RobotSnapshot r;
  r.position = {3.0, 2.0, 0.05};
  const double yaw = 0.7;
  r.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  r.carrying = true;
  snap.robots.push_back(r);
  ResourceSnapshot c;
  c.position = r.position;
  c.carried = true;
  snap.resources.push_back(c);
  Scene s;
  build_scene(cfg, snap, 320, 240, s);
  ASSERT_EQ(count(s, Role::Resource), 1);
  const Primitive& cube = find(s, Role::Resource, 0);
  const Eigen::Vector3d p = cube.pose.translation();
  // in front of the robot along its heading, past the hull, the cube resting just off the floor
  const double ahead = (p - r.position).head<2>().dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw)));
  const double side = (p - r.position).head<2>().dot(Eigen::Vector2d(-std::sin(yaw), std::cos(yaw)));
  EXPECT_NEAR(ahead, 1.22 * cfg.robot.radius + 0.5 * cfg.resources.size, 1e-9);
  EXPECT_NEAR(side, 0.0, 1e-9);
  EXPECT_NEAR(p.z(), 0.5 * cfg.resources.size + 0.01, 1e-9);
  EXPECT_GT(ahead - 0.5 * cfg.resources.size, cfg.robot.radius);
  EXPECT_TRUE(cube.size.isApprox(Eigen::Vector3d::Constant(cfg.resources.size)));
}

TEST(Scene, BatteryBarLengthIsProportionalToBattery) {
  RunConfig cfg = small_config();
  Snapshot snap = demo_snapshot(cfg, 3);
  snap.robots[0].battery = 1.0;
  snap.robots[1].battery = 0.25;
  snap.robots[2].battery = 0.6;
  Scene s;
  build_scene(cfg, snap, 320, 240, s);
  const SbotModel m{cfg.robot.radius, cfg.robot.height};
  const double L = m.battery_bar_length();
  for (int i = 0; i < 3; ++i) {
    const Primitive& fill = find(s, Role::BatteryFill, i);
    const Primitive& back = find(s, Role::BatteryBack, i);
    const double b = snap.robots[size_t(i)].battery;
    EXPECT_NEAR(fill.size.x(), b * L, 1e-12);
    // left-aligned with the (full-length) back bar
    const double fill_left = fill.pose.translation().x() - 0.5 * fill.size.x();
    const double back_left = back.pose.translation().x() - 0.5 * L;
    EXPECT_NEAR(fill_left, back_left, 1e-12);
    EXPECT_GT(fill.pose.translation().z(), cfg.robot.height);
  }
  cfg.render.battery_bars = false;
  build_scene(cfg, snap, 320, 240, s);
  EXPECT_EQ(count(s, Role::BatteryFill), 0);
  EXPECT_EQ(count(s, Role::BatteryBack), 0);
}

TEST(Scene, CamerasFrameTheArena) {
  RunConfig cfg = small_config();
  const Snapshot snap = demo_snapshot(cfg, 16);
  const int W = 1280, H = 720;
  for (const char* name : {"top", "overview"}) {
    cfg.render.camera = name;
    const Camera cam = make_camera(cfg, snap, W, H);
    for (double x : {0.0, cfg.arena.size_x})
      for (double y : {0.0, cfg.arena.size_y}) {
        const Eigen::Vector2d px = project(cam, {x, y, 0.0}, W, H);
        EXPECT_GE(px.x(), 0) << name;
        EXPECT_LE(px.x(), W) << name;
        EXPECT_GE(px.y(), 0) << name;
        EXPECT_LE(px.y(), H) << name;
      }
  }
  // top: +x to the right, +y up the image, the arena centre at the image centre
  cfg.render.camera = "top";
  Camera cam = make_camera(cfg, snap, W, H);
  const Eigen::Vector2d c = project(cam, {6, 3, 0}, W, H);
  EXPECT_NEAR(c.x(), W / 2.0, 1e-6);
  EXPECT_NEAR(c.y(), H / 2.0, 1e-6);
  EXPECT_GT(project(cam, {7, 3, 0}, W, H).x(), c.x());
  EXPECT_LT(project(cam, {6, 4, 0}, W, H).y(), c.y());
  // follow: the followed robot is in the middle third of the picture, in front of the camera
  cfg.render.camera = "follow";
  cfg.render.follow_robot = 5;
  cam = make_camera(cfg, snap, W, H);
  const Eigen::Vector2d f = project(cam, snap.robots[5].position, W, H);
  EXPECT_GT(f.x(), W / 3.0);
  EXPECT_LT(f.x(), 2 * W / 3.0);
  EXPECT_GT(f.y(), H / 3.0);
  EXPECT_LT(f.y(), H);
  cfg.render.camera = "fisheye";
  EXPECT_THROW(make_camera(cfg, snap, W, H), std::invalid_argument);
}

TEST(Scene, LookAtMapsEyeToOriginAndTargetDownMinusZ) {
  const Eigen::Vector3d eye(1, 2, 3), target(4, -1, 0);
  const Eigen::Matrix4d v = look_at(eye, target, Eigen::Vector3d::UnitZ());
  EXPECT_LT((v * eye.homogeneous()).head<3>().norm(), 1e-12);
  const Eigen::Vector3d t = (v * target.homogeneous()).head<3>();
  EXPECT_NEAR(t.x(), 0, 1e-12);
  EXPECT_NEAR(t.y(), 0, 1e-12);
  EXPECT_NEAR(t.z(), -(target - eye).norm(), 1e-12);
  // rotation part orthonormal
  EXPECT_TRUE((v.topLeftCorner<3, 3>() * v.topLeftCorner<3, 3>().transpose())
                  .isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

}  // namespace
}  // namespace battswarm
