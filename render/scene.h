// A plain scene description: what a frame shows, as a list of primitives with pose, size and
// colour, plus camera, lights and overlay text. Built from (const RunConfig&, const Snapshot&)
// with no GL, so it is unit-tested on its own; render/gl_osmesa.h draws it (style.md, 10).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/config.h"
#include "sim/robot_state.h"
#include "sim/snapshot.h"

namespace battswarm {

// Shapes the backend knows; every one is a unit shape scaled by Primitive::size.
enum class Shape : uint8_t {
  Box,       // size = full extents (x, y, z), centred on the pose origin
  Cylinder,  // size = (radius, radius, height), axis = local z, centred on the pose origin
  Disc,      // size = (radius, radius, -), flat in the local xy plane, facing +z
  SoftDisc,  // as Disc, alpha falling from colour.a at the centre to 0 at the rim (blob shadow)
  Sphere,    // size = (radius, radius, radius)
};

// What a primitive stands for; tests and the legend look primitives up by role.
enum class Role : uint8_t {
  Floor, Grid, Nest, NestLight, Wall, Resource,
  Chassis, Treel, Turret, Led, Gripper, Shadow, BatteryBack, BatteryFill,
};

// Faces of a unit shape that a neighbouring part always covers (bits): the backend leaves them
// out. A box's sides by their outward axis, a cylinder's top cap.
enum Face : uint8_t { kFaceXNeg = 1, kFaceXPos = 2, kFaceYNeg = 4, kFaceYPos = 8, kFaceTop = 16 };

struct Primitive {
  Shape shape = Shape::Box;
  Role role = Role::Floor;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // m, local -> world
  Eigen::Vector3d size = Eigen::Vector3d::Ones();          // m, see Shape
  Eigen::Vector4f color{1, 1, 1, 1};                       // linear RGBA in [0, 1]
  bool emissive = false;  // drawn unlit at full colour (LEDs, the nest light, battery bars)
  int robot = -1;         // owning robot index, -1 for the world
  uint8_t hidden = 0;     // Face bits never seen from any camera above the floor: not drawn
};

// A look-at view and a projection, both as OpenGL-convention 4x4 matrices (column-major, as
// glLoadMatrixd wants): clip = projection * view * world.
struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  // m
};

struct Light {
  Eigen::Vector4d position{0, 0, 1, 0};  // world; w = 0 directional (towards the light), 1 point
  Eigen::Vector3f diffuse{1, 1, 1};
  Eigen::Vector3f ambient{0, 0, 0};
};

struct Scene {
  std::vector<Primitive> primitives;  // drawn in order; translucent ones (alpha < 1) last-ish
  std::vector<Light> lights;
  Camera camera;
  Eigen::Vector3f background{0.16f, 0.17f, 0.20f};
  std::vector<std::string> overlay;  // overlay text lines, top-left, drawn after downsampling
  bool legend = true;                // draw the LED colour legend (bottom-left)
};

// LED ring colour: the state's colour from sim/state_palette.h (Okabe-Ito, as the figures):
//   searching  sky blue   collecting  yellow    retreating  vermillion
//   charging   orange     resting     green     retired     reddish purple
//   lost       black (LEDs off), and the whole robot drawn dark grey
Eigen::Vector4f led_color(RobotState state);

// The s-bot model's proportions, in multiples of robot.radius (r) and robot.height (h).
struct SbotModel {
  double r = 0.058;  // m
  double h = 0.10;   // m
  // The carried resource's centre in the robot's frame (x forward, z up), in m.
  Eigen::Vector3d gripper_point(double resource_size) const;
  double battery_bar_length() const { return 2.2 * r; }  // m, full battery
  double battery_bar_height() const { return h + 0.08; } // m above the floor
  double battery_bar_offset() const { return 1.5 * r; }  // m, towards +y from the robot centre
};

// Which camera: parsed from render.camera ("top" | "overview" | "follow"). Throws
// std::invalid_argument on another name.
enum class CameraKind : uint8_t { Top, Overview, Follow };
CameraKind parse_camera(const std::string& name);

// The camera for a frame of width x height px. Follow uses snapshot robot render.follow_robot
// (clamped to the swarm); top and overview frame the whole arena.
Camera make_camera(const RunConfig& cfg, const Snapshot& snap, int width, int height);

// Look-at view and projections (OpenGL conventions), built with Eigen.
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up);
Eigen::Matrix4d perspective(double fovy_rad, double aspect, double near_m, double far_m);
Eigen::Matrix4d orthographic(double left, double right, double bottom, double top,
                             double near_m, double far_m);

// Pixel position (x right, y down, origin at the top-left corner of the image) of a world
// point, and its normalised depth; for tests and labels.
Eigen::Vector2d project(const Camera& camera, const Eigen::Vector3d& world, int width, int height);

// Fills `scene` (clearing it first, keeping its capacity) for one frame.
void build_scene(const RunConfig& cfg, const Snapshot& snap, int width, int height, Scene& scene);

// The overlay text lines for a snapshot (time, collected, alive, energy used, method).
std::vector<std::string> overlay_lines(const RunConfig& cfg, const Snapshot& snap);

}  // namespace battswarm
