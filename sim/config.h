// Run configuration: plain structs with defaults, and one function per struct that lists its
// fields (Drake style). Every loader, printer and override goes through visit_fields(), so a
// field is declared exactly once. Defaults follow docs/paper-reading.md; units are in the
// field comments and in the config keys' documentation (docs/config.md).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace battswarm {

// A field's allowed range, checked by the loader; code past loading never re-checks.
// Every number has a finite range that a run can reach (a test enforces it), so no value
// overflows a tick count or asks for an arena-sized allocation.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};
inline constexpr Range kAny{};  // strings, bools, seeds (bounded by their type)
inline constexpr Range kUnit{0.0, 1.0};

// Limits several keys share.
inline constexpr double kMaxSeconds = 1e6;    // s, any duration: 50x the paper's 20000 s run
inline constexpr double kMaxMetres = 1000.0;  // m, any arena side or position
inline constexpr double kMaxControlHz = 1000.0;
inline constexpr Range kSeconds{0.0, kMaxSeconds};
inline constexpr Range kPosition{0.0, kMaxMetres};
// Items in any list-valued key (render.frames_at_s: PNG stills per run), refused at load
// before any is read, so the reader's memory is bounded by the limit, not by the file.
inline constexpr size_t kMaxListItems = 10000;
// a run has at most kMaxSeconds * kMaxControlHz = 1e9 ticks: int64 with 9e9 times to spare
static_assert(kMaxSeconds * kMaxControlHz <= 1e9);

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Vec2&) const = default;
};

struct ArenaConfig {
  double size_x = 12.0;          // m, arena spans x in [0, size_x]
  double size_y = 6.0;           // m, arena spans y in [0, size_y]
  double wall_height = 0.2;      // m
  double wall_thickness = 0.05;  // m
  Vec2 nest_center{2.0, 3.0};    // m
  Vec2 nest_size{1.0, 4.0};      // m, full extents of the nest floor patch
  double light_height = 1.0;     // m, the nest light above the nest centre
};

struct ResourcesConfig {
  // single_source | uniform | clusters | powerlaw
  std::string distribution = "single_source";
  int on_field = 25;               // resources on the floor at any time
  int respawn_until = 100;         // respawn after each collection until this many collected
  double size = 0.1;               // m, cube edge
  double band_x_min = 9.6;         // m, single_source band
  double band_x_max = 10.8;        // m
  double wall_margin = 0.2;        // m, no resource closer than this to a wall
  int clusters = 3;                // clusters / powerlaw: number of cluster centres
  double cluster_sigma = 0.4;      // m, Gaussian spread around a cluster centre
  double powerlaw_exponent = 2.0;  // powerlaw: cluster weight ~ rank^-exponent
};

struct SwarmConfig {
  int size = 16;                    // robots
  std::string placement = "nest";   // nest (nest first, then nearest free space) | scatter
  Vec2 scatter_min{1.0, 1.0};       // m, scatter placement box (authors' code)
  Vec2 scatter_max{10.0, 5.0};      // m
  std::string fidelity = "planar";  // planar (one body held to the plane) | full (3D s-bot)
};

struct RobotConfig {
  double radius = 0.058;            // m, body 0.116 m across
  double height = 0.10;             // m
  double mass = 0.7;                // kg
  double speed = 0.15;              // m/s, cruise speed
  double max_wheel_speed = 0.3;     // m/s, actuator limit
  double proximity_range = 0.15;    // m, hull to hull, the IR sensors' range
  int proximity_sensors = 8;        // IR ring size
  double pickup_range = 0.1;        // m, hull to resource centre
  double resource_sensor_range = 0.5;  // m, resource detector range (centre to centre)
  double heading_noise = 0.1;       // rad per tick, std of correlated random walk
  double encounter_range = 0.15;    // m, hull to hull, onset range of an encounter (v)
  double encounter_reset = 0.4;     // m, centre distance that re-arms a pair's encounter
  double avoid_gain = 1.0;          // obstacle avoidance turn gain
};

struct EnergyConfig {
  double alpha_s = 0.00125;   // battery fraction per second while Searching
  double alpha_r = 0.001;     // battery fraction per second while Retreating
  double p = 0.005;           // battery fraction per successful collection
  double nest_delay_s = 20.0; // s, wait in the nest before charging
  // battery fraction every robot starts with (counted as energy put in); -1: each method's own
  // E^U (EL_init + C_init for the adaptive methods, 1 for baseline, Labella and Liu)
  double initial_battery = -1.0;
  // how initial_battery is read: auto (-1 own E^U, a level: every method at it) | own (each method
  // at initial_battery x its own E^U, so own at 1 is the spec) | same (every method at initial_battery)
  std::string initial_rule = "auto";
};

struct AdaptiveConfig {
  double EL_init = 0.3;
  double C_init = 0.5;
  double w1 = 0.3;
  double w2 = 0.1;
  double w3 = 0.005;
  double w1C = 0.2;
  double w2C = 0.1;
  double w3C = 0.005;
  double tau_s = 10.0;     // s, nest-delay growth per round in the endgame
  double EL_min = 0.1;
  double C_min = 0.05;
  int v_cap = -1;          // max encounters counted per round; -1 means no cap
  double collect_s = 1.0;  // s, time Collecting takes
  double collect_success = 1.0;  // probability a collection succeeds
};

struct BaselineConfig {
  double retreat_below = 0.3;  // battery fraction: retreat when E < this
};

struct LabellaConfig {
  double P_min = 0.0015;
  double P_max = 0.05;
  double P_init = 0.033;
  double delta = 0.005;
};

struct LiuConfig {
  double Ts_init_s = 800.0;   // s
  double Ts_min_s = 100.0;    // s
  double Ts_max_s = 800.0;    // s
  double step_v_s = 20.0;     // s per encounter, subtracted
  double step_f_s = 40.0;     // s, added after a success
  double step_nf_s = 80.0;    // s, subtracted after a failure
};

struct StopConfig {
  double time_limit_s = 20000.0;  // s
};

struct PhysicsConfig {
  double control_hz = 5.0;  // control ticks per simulated second
  int substeps = 2;         // physics steps per control tick, planar fidelity
  int full_substeps = 2;    // physics steps per control tick, full 3D s-bot fidelity (SbotStability test)
  double friction = 0.8;    // Coulomb friction (full fidelity, treel-floor)
  double hull_friction = 0.3;  // Coulomb friction (full fidelity, hull-hull and hull-wall)
  int quickstep_iterations = 10;  // Gauss-Seidel sweeps of the planar contact solver
};

struct OutputConfig {
  bool timeseries = true;     // timeseries.csv, one row per simulated second
  bool rounds = true;         // rounds.csv
  bool trajectory = false;    // trajectory.bin at render.stride_s, for `battswarm render`
  int equal_work_resources = 100;  // resources: the summary's equal-work view stops counting here
};

struct RenderConfig {
  bool video = false;                 // write video.mp4 live while running
  std::string camera = "overview";    // top | overview | follow
  int follow_robot = 0;               // robot index for camera=follow
  int width = 1280;                   // px
  int height = 720;                   // px
  double fps = 30.0;                  // video frames per second
  double stride_s = 0.5;              // s of simulated time per video frame / trajectory sample
  std::vector<double> frames_at_s;    // s, PNG stills at these simulated times
  bool battery_bars = true;
  int msaa = 4;                       // multisample factor (supersampling)
  std::string dir = "";               // folder for frames/video; "" = the run's output folder
};

// A method from a plugin (docs/extending.md): `method: {plugin: PATH, name: NAME, params: {..}}`.
struct MethodPlugin {
  std::string path;    // absolute path of the shared library
  std::string sha256;  // of the library's bytes as loaded; part of the resolved config
  std::vector<std::pair<std::string, double>> params;  // every declared parameter, in its order
  bool operator==(const MethodPlugin&) const = default;
};

// The method's name (what summary.csv, runs.csv and the analysis group by), and for a plugin
// method where it comes from. A string, so the many readers of the name stay as they are;
// assigning a name makes it a built-in again.
struct MethodName : std::string {
  MethodName() = default;
  MethodName(const char* s) : std::string(s) {}
  MethodName(const std::string& s) : std::string(s) {}
  MethodName& operator=(const std::string& s) {
    std::string::operator=(s);
    plugin = {};
    return *this;
  }
  MethodName& operator=(const char* s) { return *this = std::string(s); }
  bool is_plugin() const { return !plugin.path.empty(); }
  MethodPlugin plugin;  // path empty: a built-in method
};

struct RunConfig {
  uint64_t seed = 0;
  // baseline | well | ill | null | labella | liu | labella+null | liu+null | random_walk, or a
  // plugin's method as a mapping {plugin, name, params}
  MethodName method = "baseline";
  ArenaConfig arena;
  ResourcesConfig resources;
  SwarmConfig swarm;
  RobotConfig robot;
  EnergyConfig energy;
  AdaptiveConfig adaptive;
  BaselineConfig baseline;
  LabellaConfig labella;
  LiuConfig liu;
  StopConfig stop;
  PhysicsConfig physics;
  OutputConfig output;
  RenderConfig render;
};

// The field lists. A visitor V provides:
//   v(const char* key, T& value, Range range = kAny)   for scalars, strings, Vec2, vectors
//   v.section(const char* key, S& sub)                  for nested structs (calls visit_fields)
template <class V> void visit_fields(V& v, Vec2& c) {
  v("x", c.x);
  v("y", c.y);
}
// A Vec2 key's range applies to both x and y.
template <class V> void visit_fields(V& v, ArenaConfig& c) {
  v("size_x", c.size_x, Range{0.1, kMaxMetres});
  v("size_y", c.size_y, Range{0.1, kMaxMetres});
  v("wall_height", c.wall_height, Range{0.01, 10});
  v("wall_thickness", c.wall_thickness, Range{0.001, 10});
  v("nest_center", c.nest_center, kPosition);
  v("nest_size", c.nest_size, Range{0.01, kMaxMetres});
  v("light_height", c.light_height, Range{0.01, 100});
}
template <class V> void visit_fields(V& v, ResourcesConfig& c) {
  v("distribution", c.distribution);
  v("on_field", c.on_field, Range{0, 100000});
  v("respawn_until", c.respawn_until, Range{0, 100000000});
  v("size", c.size, Range{0.01, 1.0});
  v("band_x_min", c.band_x_min, kPosition);
  v("band_x_max", c.band_x_max, kPosition);
  v("wall_margin", c.wall_margin, Range{0, kMaxMetres / 2});
  v("clusters", c.clusters, Range{1, 10000});
  v("cluster_sigma", c.cluster_sigma, Range{0.001, kMaxMetres});
  v("powerlaw_exponent", c.powerlaw_exponent, Range{0, 100});
}
template <class V> void visit_fields(V& v, SwarmConfig& c) {
  v("size", c.size, Range{1, 100000});
  v("placement", c.placement);
  v("scatter_min", c.scatter_min, kPosition);
  v("scatter_max", c.scatter_max, kPosition);
  v("fidelity", c.fidelity);
}
template <class V> void visit_fields(V& v, RobotConfig& c) {
  v("radius", c.radius, Range{0.01, 1.0});
  v("height", c.height, Range{0.01, 1.0});
  v("mass", c.mass, Range{0.01, 1000});
  v("speed", c.speed, Range{0.001, 10});
  v("max_wheel_speed", c.max_wheel_speed, Range{0.001, 10});
  v("proximity_range", c.proximity_range, Range{0.001, 10});
  v("proximity_sensors", c.proximity_sensors, Range{1, 64});
  v("pickup_range", c.pickup_range, Range{0.001, 10});
  v("resource_sensor_range", c.resource_sensor_range, Range{0.001, 100});
  v("heading_noise", c.heading_noise, Range{0, 10});
  v("encounter_range", c.encounter_range, Range{0.001, 1.0});
  v("encounter_reset", c.encounter_reset, Range{0.001, 100});
  v("avoid_gain", c.avoid_gain, Range{0, 100});
}
template <class V> void visit_fields(V& v, EnergyConfig& c) {
  v("alpha_s", c.alpha_s, kUnit);
  v("alpha_r", c.alpha_r, kUnit);
  v("p", c.p, kUnit);
  v("nest_delay_s", c.nest_delay_s, kSeconds);
  v("initial_battery", c.initial_battery, Range{-1.0, 1.0});
  v("initial_rule", c.initial_rule);
}
template <class V> void visit_fields(V& v, AdaptiveConfig& c) {
  v("EL_init", c.EL_init, kUnit);
  v("C_init", c.C_init, kUnit);
  v("w1", c.w1, Range{0, 100});
  v("w2", c.w2, Range{0, 100});
  v("w3", c.w3, Range{0, 100});
  v("w1C", c.w1C, Range{0, 100});
  v("w2C", c.w2C, Range{0, 100});
  v("w3C", c.w3C, Range{0, 100});
  v("tau_s", c.tau_s, kSeconds);
  v("EL_min", c.EL_min, kUnit);
  v("C_min", c.C_min, kUnit);
  v("v_cap", c.v_cap, Range{-1, 1e9});
  v("collect_s", c.collect_s, kSeconds);
  v("collect_success", c.collect_success, kUnit);
}
template <class V> void visit_fields(V& v, BaselineConfig& c) {
  v("retreat_below", c.retreat_below, kUnit);
}
template <class V> void visit_fields(V& v, LabellaConfig& c) {
  v("P_min", c.P_min, kUnit);
  v("P_max", c.P_max, kUnit);
  v("P_init", c.P_init, kUnit);
  v("delta", c.delta, kUnit);
}
template <class V> void visit_fields(V& v, LiuConfig& c) {
  v("Ts_init_s", c.Ts_init_s, Range{0.001, kMaxSeconds});
  v("Ts_min_s", c.Ts_min_s, Range{0.001, kMaxSeconds});
  v("Ts_max_s", c.Ts_max_s, Range{0.001, kMaxSeconds});
  v("step_v_s", c.step_v_s, kSeconds);
  v("step_f_s", c.step_f_s, kSeconds);
  v("step_nf_s", c.step_nf_s, kSeconds);
}
template <class V> void visit_fields(V& v, StopConfig& c) {
  v("time_limit_s", c.time_limit_s, Range{0.001, kMaxSeconds});
}
template <class V> void visit_fields(V& v, PhysicsConfig& c) {
  v("control_hz", c.control_hz, Range{0.1, kMaxControlHz});
  v("substeps", c.substeps, Range{1, 100});
  v("full_substeps", c.full_substeps, Range{1, 1000});
  v("friction", c.friction, Range{0, 100});
  v("hull_friction", c.hull_friction, Range{0, 100});
  v("quickstep_iterations", c.quickstep_iterations, Range{1, 1000});
}
template <class V> void visit_fields(V& v, OutputConfig& c) {
  v("timeseries", c.timeseries);
  v("rounds", c.rounds);
  v("trajectory", c.trajectory);
  v("equal_work_resources", c.equal_work_resources, Range{1, 100000000});
}
template <class V> void visit_fields(V& v, RenderConfig& c) {
  v("video", c.video);
  v("camera", c.camera);
  v("follow_robot", c.follow_robot, Range{0, 99999});
  v("width", c.width, Range{16, 7680});
  v("height", c.height, Range{16, 4320});
  v("fps", c.fps, Range{1, 240});
  v("stride_s", c.stride_s, Range{0.001, kMaxSeconds});
  v("frames_at_s", c.frames_at_s, kSeconds);
  v("battery_bars", c.battery_bars);
  v("msaa", c.msaa, Range{1, 8});
  v("dir", c.dir);
}
template <class V> void visit_fields(V& v, RunConfig& c) {
  v("seed", c.seed);
  v("method", c.method);
  v.section("arena", c.arena);
  v.section("resources", c.resources);
  v.section("swarm", c.swarm);
  v.section("robot", c.robot);
  v.section("energy", c.energy);
  v.section("adaptive", c.adaptive);
  v.section("baseline", c.baseline);
  v.section("labella", c.labella);
  v.section("liu", c.liu);
  v.section("stop", c.stop);
  v.section("physics", c.physics);
  v.section("output", c.output);
  v.section("render", c.render);
}

// The method names a config may give, in the paper's order.
inline const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names = {"baseline", "well",         "ill",
                                                 "null",     "labella",      "liu",
                                                 "labella+null", "liu+null", "random_walk"};
  return names;
}

}  // namespace battswarm
