// Placement at a cost linear in the counts, with the very draws and decisions of the linear-scan
// placement it replaced (kept here as the reference), and counts checked at load against the
// room they are placed in.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "sim/config_yaml.h"
#include "sim/model.h"
#include "sim/placement.h"
#include "sim/world.h"

namespace battswarm {
namespace {

// ---- the reference: placement as it was, a stable sort and a scan of every robot and resource
// (the robots were read from the neighbour grid, which is the same while its cells span the
// clearance: the one difference, for cubes wider than that, was a bug) ----

double ref_nest_distance(const ArenaConfig& a, double x, double y) {
  const double dx = std::max(0.0, std::abs(x - a.nest_center.x) - a.nest_size.x / 2);
  const double dy = std::max(0.0, std::abs(y - a.nest_center.y) - a.nest_size.y / 2);
  return std::hypot(dx, dy);
}

std::vector<Pose2> ref_lattice(double spacing, double x0, double y0, double x1, double y1) {
  std::vector<Pose2> pts;
  const double row = spacing * std::sqrt(3.0) / 2;
  int r = 0;
  for (double y = y0; y <= y1 + 1e-12; y += row, ++r)
    for (double x = x0 + (r % 2 ? spacing / 2 : 0); x <= x1 + 1e-12; x += spacing) pts.push_back({x, y, 0});
  return pts;
}

std::vector<Pose2> ref_place_robots(const Model& model, Rng& rng) {
  const RunConfig& c = model.config;
  const double r = c.robot.radius, gap = 0.04;
  const double spacing = 2 * r + gap, margin = r + 0.02;
  std::vector<Pose2> pts;
  if (c.swarm.placement == "scatter") {
    pts = ref_lattice(spacing, std::max(margin, c.swarm.scatter_min.x), std::max(margin, c.swarm.scatter_min.y),
                      std::min(c.arena.size_x - margin, c.swarm.scatter_max.x),
                      std::min(c.arena.size_y - margin, c.swarm.scatter_max.y));
    for (size_t i = pts.size(); i > 1; --i) std::swap(pts[i - 1], pts[rng.below(i)]);
  } else {
    pts = ref_lattice(spacing, margin, margin, c.arena.size_x - margin, c.arena.size_y - margin);
    auto key = [&](const Pose2& p) {
      return std::pair{ref_nest_distance(c.arena, p.x, p.y),
                       std::hypot(p.x - c.arena.nest_center.x, p.y - c.arena.nest_center.y)};
    };
    std::stable_sort(pts.begin(), pts.end(), [&](const Pose2& a, const Pose2& b) { return key(a) < key(b); });
  }
  if (int(pts.size()) < model.robots) throw std::invalid_argument("do not fit");
  pts.resize(model.robots);
  for (Pose2& p : pts) p.yaw = rng.uniform(-M_PI, M_PI);
  return pts;
}

int ref_spawn_resource(const Model& model, World& w) {
  const RunConfig& c = model.config;
  const ResourcesConfig& rc = c.resources;
  const ArenaConfig& a = c.arena;
  const double lo_x = rc.wall_margin, hi_x = a.size_x - rc.wall_margin;
  const double lo_y = rc.wall_margin, hi_y = a.size_y - rc.wall_margin;
  const double clear_robot = c.robot.radius + rc.size, clear_res = rc.size * 1.5;
  auto draw = [&]() -> Vec2 {
    switch (model.distribution) {
      case Distribution::SingleSource:
        return {w.env_rng.uniform(std::max(lo_x, rc.band_x_min), std::min(hi_x, rc.band_x_max)),
                w.env_rng.uniform(lo_y, hi_y)};
      case Distribution::Uniform:
        return {w.env_rng.uniform(lo_x, hi_x), w.env_rng.uniform(lo_y, hi_y)};
      case Distribution::Clusters:
      case Distribution::PowerLaw: {
        const double u = w.env_rng.uniform();
        size_t k = 0;
        while (k + 1 < w.cluster_weights.size() && u >= w.cluster_weights[k]) ++k;
        const Vec2& ctr = w.cluster_centres[k];
        return {w.env_rng.normal(ctr.x, rc.cluster_sigma), w.env_rng.normal(ctr.y, rc.cluster_sigma)};
      }
    }
    return {};
  };
  auto acceptable = [&](const Vec2& p) {
    if (p.x < lo_x || p.x > hi_x || p.y < lo_y || p.y > hi_y) return false;
    if (ref_nest_distance(a, p.x, p.y) < rc.size) return false;
    bool clear = true;
    for (size_t j = 0; j < w.xs.size(); ++j)
      if (std::hypot(w.xs[j] - p.x, w.ys[j] - p.y) < clear_robot) clear = false;
    for (const Resource& r : w.resources)
      if (r.active && r.carrier < 0 && std::hypot(r.x - p.x, r.y - p.y) < clear_res) clear = false;
    return clear;
  };
  Vec2 p = draw();
  for (int tries = 0; tries < 10000 && !acceptable(p); ++tries) p = draw();
  p.x = std::clamp(p.x, lo_x, hi_x);
  p.y = std::clamp(p.y, lo_y, hi_y);
  Resource res;
  res.x = p.x;
  res.y = p.y;
  res.active = true;
  for (size_t k = 0; k < w.resources.size(); ++k)
    if (!w.resources[k].active) {
      w.resources[k] = res;
      ++w.spawned;
      return int(k);
    }
  w.resources.push_back(res);
  ++w.spawned;
  return int(w.resources.size()) - 1;
}

// The reference world's robots and resources (no physics: placement alone).
World ref_world(const Model& model) {
  const RunConfig& c = model.config;
  World w;
  w.env_rng = Rng(c.seed, kEnvironmentStream);
  w.pose = ref_place_robots(model, w.env_rng);
  for (const Pose2& p : w.pose) w.xs.push_back(p.x), w.ys.push_back(p.y);
  const double query = std::max(model.proximity_centre, model.encounter_centre);
  w.grid.reset(c.arena.size_x, c.arena.size_y, std::max(query, 0.1), model.robots);
  w.grid.build(w.xs.data(), w.ys.data(), model.robots);
  init_resource_layout(model, w);
  for (int k = 0; k < c.resources.on_field && w.spawned < model.total_resources; ++k) ref_spawn_resource(model, w);
  return w;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_resources(const std::vector<Resource>& a, const std::vector<Resource>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(same_bits(a[k].x, b[k].x) && same_bits(a[k].y, b[k].y)) << what << " resource " << k;
    EXPECT_EQ(a[k].active, b[k].active) << what << " resource " << k;
  }
}

RunConfig config(const std::string& yaml, uint64_t seed) {
  RunConfig c = parse_run_config(yaml, "<test>");
  c.seed = seed;
  return c;
}

// The configs compared: every distribution and placement, crowded fields where draws miss often,
// and big resources (wider than the robots' grid cells).
std::vector<std::string> kConfigs = {
    "swarm: {size: 16}\n",
    "swarm: {size: 256}\nresources: {on_field: 47}\n",
    "swarm: {size: 64, placement: scatter}\nresources: {distribution: uniform, on_field: 400}\n",
    "swarm: {size: 100, placement: scatter, scatter_min: {x: 8, y: 0.5}, scatter_max: {x: 11.5, y: 5.5}}\n"
    "resources: {on_field: 47}\n",
    "resources: {distribution: clusters, clusters: 4, cluster_sigma: 0.3, on_field: 40}\n",
    "resources: {distribution: powerlaw, clusters: 8, cluster_sigma: 0.5, on_field: 60}\n",
    "swarm: {size: 40, placement: scatter}\nresources: {distribution: uniform, size: 0.4, on_field: 24}\n",
    "arena: {size_x: 40, size_y: 30, nest_center: {x: 20, y: 15}}\nswarm: {size: 500}\n"
    "resources: {distribution: uniform, on_field: 3000}\n",
    // cubes wider than the robots' grid cells (see CubesWiderThanTheSensingRangeKeepClearOfRobots)
    "swarm: {size: 400, placement: scatter}\nresources: {distribution: uniform, size: 0.45, on_field: 15}\n",
};

TEST(PlacementCost, CubesWiderThanTheSensingRangeKeepClearOfRobots) {
  // 0.5 m cubes keep 0.558 m from robot centres, wider than a 0.266 m cell of the robots' grid
  // (as a dense swarm's grid has): a robot two cells away was once missed, and cubes appeared on it
  const Model model = make_model(parse_run_config(
      "swarm: {size: 16, placement: scatter}\nresources: {distribution: uniform, size: 0.5, on_field: 10}\n", "<test>"));
  World w = make_world(model);
  w.grid.reset(model.config.arena.size_x, model.config.arena.size_y, 0.266, 100000);
  w.grid.build(w.xs.data(), w.ys.data(), model.robots);
  const double clear = model.config.robot.radius + model.config.resources.size;
  ASSERT_GT(clear, w.grid.cell());
  Rng pick(5, 1);
  int near = 0;
  for (int round = 0; round < 500; ++round) {
    w.resources[pick.below(w.resources.size())].active = false;  // delivered
    const Resource& r = w.resources[spawn_resource(model, w)];
    for (int i = 0; i < model.robots; ++i) near += std::hypot(r.x - w.xs[i], r.y - w.ys[i]) < clear;
  }
  EXPECT_EQ(near, 0);
}

TEST(PlacementCost, RobotsAndResourcesAreThoseOfTheLinearScan) {
  for (const std::string& yaml : kConfigs)
    for (uint64_t seed : {0ull, 1ull, 7ull}) {
      const Model model = make_model(config(yaml, seed));
      const World got = make_world(model);
      const World want = ref_world(model);
      const std::string what = yaml + " seed " + std::to_string(seed);
      ASSERT_EQ(got.pose.size(), want.pose.size()) << what;
      for (size_t i = 0; i < got.pose.size(); ++i)
        EXPECT_TRUE(same_bits(got.pose[i].x, want.pose[i].x) && same_bits(got.pose[i].y, want.pose[i].y) &&
                    same_bits(got.pose[i].yaw, want.pose[i].yaw))
            << what << " robot " << i;
      expect_same_resources(got.resources, want.resources, what);
      Rng a = got.env_rng, b = want.env_rng;
      EXPECT_EQ(a.next(), b.next()) << what << ": the environment stream moved on differently";
    }
}

TEST(PlacementCost, RespawnsAreThoseOfTheLinearScan) {
  // deliveries free slots, pick-ups take resources off the floor, and each respawn must draw and
  // decide as before, from the same state
  for (const std::string& yaml : kConfigs) {
    const Model model = make_model(config(yaml, 3));
    World w = make_world(model);
    Rng pick(99, 1);
    const int rounds = yaml == kConfigs.back() ? 10 : 300;  // its robots crowd out every draw: 10 000 tries each
    for (int round = 0; round < rounds && !w.resources.empty(); ++round) {
      Resource& r = w.resources[pick.below(w.resources.size())];
      if (pick.below(3) == 0) r.carrier = 0;  // carried: not an obstacle
      else r.active = false, r.carrier = -1;  // delivered: its slot is free
      const Rng rng0 = w.env_rng;
      const std::vector<Resource> before = w.resources;
      const int spawned0 = w.spawned;
      const int got = spawn_resource(model, w);
      const std::vector<Resource> after = w.resources;
      const Rng rng1 = w.env_rng;
      w.env_rng = rng0, w.resources = before, w.spawned = spawned0;
      const int want = ref_spawn_resource(model, w);
      EXPECT_EQ(got, want) << yaml << " round " << round;
      expect_same_resources(after, w.resources, yaml + " round " + std::to_string(round));
      Rng a = rng1, b = w.env_rng;
      EXPECT_EQ(a.next(), b.next()) << yaml << " round " << round;
    }
  }
}

TEST(PlacementCost, AFullFieldOfOneHundredThousandBuildsInLinearTime) {
  // the most on_field allows, on a floor that takes them: the linear scan needed 5e9 distance
  // tests for this, the grid a few per draw
  const RunConfig c = config(
      "arena: {size_x: 140, size_y: 140, nest_center: {x: 70, y: 70}}\n"
      "resources: {distribution: uniform, on_field: 100000, respawn_until: 0}\nswarm: {size: 16}\n", 0);
  EXPECT_GE(resource_room(c).max_on_field, 100000);
  const auto t0 = std::chrono::steady_clock::now();
  const World w = make_world(make_model(c));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(w.resources.size(), 100000u);
  EXPECT_LT(s, 10.0) << "building took " << s << " s";
  // and they really keep clear of each other: no fallbacks onto another cube
  std::vector<std::pair<double, double>> pts;
  for (const Resource& r : w.resources) pts.push_back({r.x, r.y});
  std::sort(pts.begin(), pts.end());
  int close = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size() && pts[j].first - pts[i].first < 0.15; ++j)
      close += std::hypot(pts[j].first - pts[i].first, pts[j].second - pts[i].second) < 0.15;
  EXPECT_EQ(close, 0);
}

TEST(PlacementCost, StartSpotsAreThoseThePlacementLaysOut) {
  // scatter boxes (x0, y0, x1, y1), the last narrower than the wall margin; then nest placement
  const double boxes[][4] = {{1, 1, 1.3, 3}, {0, 0, 0.2, 6}, {3, 2, 9, 5}, {0, 1, 0.07, 5}};
  std::vector<RunConfig> configs;
  for (const auto& b : boxes) {
    RunConfig c;
    c.swarm.placement = "scatter";
    c.swarm.scatter_min = {b[0], b[1]};
    c.swarm.scatter_max = {b[2], b[3]};
    configs.push_back(c);
  }
  RunConfig small;
  small.arena.size_x = small.arena.size_y = 2;
  small.arena.nest_center = {1, 1};
  small.arena.nest_size = {1, 1};
  small.resources.distribution = "uniform";
  small.resources.on_field = 1;
  configs.push_back(small);
  for (RunConfig c : configs) {
    const std::string what = c.swarm.placement + " " + std::to_string(c.swarm.scatter_max.x);
    const size_t spots = robot_start_spots(c, 1000000);
    if (spots > 0) {
      c.swarm.size = int(spots);  // exactly full: placed
      Rng rng(0, kEnvironmentStream);
      EXPECT_EQ(place_robots(make_model(c), rng).size(), spots) << what;
    }
    c.swarm.size = int(spots) + 1;  // one more: refused at load and by placement alike
    Rng rng(0, kEnvironmentStream);
    EXPECT_THROW(place_robots(make_model(c), rng), std::invalid_argument) << what;
    EXPECT_THROW(validate_run_config(c, "<test>"), ConfigError) << what;
    EXPECT_EQ(robot_start_spots(c, 3), std::min<size_t>(spots, 3)) << what;  // counting stops at the limit
  }
  EXPECT_EQ(robot_start_spots(configs[3], 1000000), 0u);
}

TEST(PlacementCost, TheBuildPollsTheStopFlag) {
  const Model model = make_model(config("resources: {distribution: uniform, on_field: 400}\nswarm: {size: 64}\n", 0));
  EXPECT_THROW(make_world(model, [] { return true; }), BuildStopped);
  // asked later, between lattice rows, it stops as well
  static int calls;
  calls = 0;
  EXPECT_THROW(make_world(model, [] { return ++calls > 12; }), BuildStopped);
  EXPECT_GT(calls, 12);
  EXPECT_NO_THROW(make_world(model, [] { return false; }));
}

}  // namespace
}  // namespace battswarm
