#include "sim/placement.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "sim/world.h"

namespace battswarm {
namespace {

// Hexagonal lattice of robot centres over the arena, at least `margin` from the walls.
std::vector<Pose2> lattice(double spacing, double x0, double y0, double x1, double y1) {
  std::vector<Pose2> pts;
  const double row = spacing * std::sqrt(3.0) / 2;
  int r = 0;
  for (double y = y0; y <= y1 + 1e-12; y += row, ++r)
    for (double x = x0 + (r % 2 ? spacing / 2 : 0); x <= x1 + 1e-12; x += spacing)
      pts.push_back({x, y, 0});
  return pts;
}

double nest_distance(const ArenaConfig& a, double x, double y) {
  const double dx = std::max(0.0, std::abs(x - a.nest_center.x) - a.nest_size.x / 2);
  const double dy = std::max(0.0, std::abs(y - a.nest_center.y) - a.nest_size.y / 2);
  return std::hypot(dx, dy);
}

}  // namespace

bool in_nest(const ArenaConfig& a, double x, double y) {
  return std::abs(x - a.nest_center.x) <= a.nest_size.x / 2 &&
         std::abs(y - a.nest_center.y) <= a.nest_size.y / 2;
}

std::vector<Pose2> place_robots(const Model& model, Rng& rng) {
  const RunConfig& c = model.config;
  const double r = c.robot.radius, gap = 0.04;  // m of free space between neighbours
  const double spacing = 2 * r + gap, margin = r + 0.02;
  std::vector<Pose2> pts;
  if (c.swarm.placement == "scatter") {
    pts = lattice(spacing, std::max(margin, c.swarm.scatter_min.x),
                  std::max(margin, c.swarm.scatter_min.y),
                  std::min(c.arena.size_x - margin, c.swarm.scatter_max.x),
                  std::min(c.arena.size_y - margin, c.swarm.scatter_max.y));
    for (size_t i = pts.size(); i > 1; --i) std::swap(pts[i - 1], pts[rng.below(i)]);
  } else {
    pts = lattice(spacing, margin, margin, c.arena.size_x - margin, c.arena.size_y - margin);
    // nest first (distance 0), then nearest free space; ties by distance to the nest centre
    auto key = [&](const Pose2& p) {
      return std::pair{nest_distance(c.arena, p.x, p.y),
                       std::hypot(p.x - c.arena.nest_center.x, p.y - c.arena.nest_center.y)};
    };
    std::stable_sort(pts.begin(), pts.end(),
                     [&](const Pose2& a, const Pose2& b) { return key(a) < key(b); });
  }
  if (int(pts.size()) < model.robots)
    throw std::invalid_argument("swarm.size: " + std::to_string(model.robots) +
                                " robots do not fit in the arena (room for " +
                                std::to_string(pts.size()) + ")");
  pts.resize(model.robots);
  for (Pose2& p : pts) p.yaw = rng.uniform(-M_PI, M_PI);
  return pts;
}

void init_resource_layout(const Model& model, World& w) {
  const ResourcesConfig& rc = model.config.resources;
  if (model.distribution != Distribution::Clusters && model.distribution != Distribution::PowerLaw)
    return;
  const ArenaConfig& a = model.config.arena;
  const double m = rc.wall_margin + rc.cluster_sigma;
  for (int k = 0; k < rc.clusters; ++k) {
    Vec2 p;
    for (int tries = 0; tries < 1000; ++tries) {
      p = {w.env_rng.uniform(m, a.size_x - m), w.env_rng.uniform(m, a.size_y - m)};
      if (nest_distance(a, p.x, p.y) > rc.cluster_sigma) break;
    }
    w.cluster_centres.push_back(p);
    // powerlaw: weight of the k-th cluster ~ (k+1)^-exponent; clusters: equal weights
    w.cluster_weights.push_back(model.distribution == Distribution::PowerLaw
                                    ? std::pow(double(k + 1), -rc.powerlaw_exponent)
                                    : 1.0);
  }
  std::partial_sum(w.cluster_weights.begin(), w.cluster_weights.end(), w.cluster_weights.begin());
  for (double& x : w.cluster_weights) x /= w.cluster_weights.back();
}

int spawn_resource(const Model& model, World& w) {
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
    if (nest_distance(a, p.x, p.y) < rc.size) return false;
    bool clear = true;
    w.grid.for_each_near(p.x, p.y, [&](int j) {
      if (std::hypot(w.xs[j] - p.x, w.ys[j] - p.y) < clear_robot) clear = false;
    });
    for (const Resource& r : w.resources)
      if (r.active && r.carrier < 0 && std::hypot(r.x - p.x, r.y - p.y) < clear_res) clear = false;
    return clear;
  };
  Vec2 p = draw();
  for (int tries = 0; tries < 10000 && !acceptable(p); ++tries) p = draw();
  // after many misses (a crowded band) fall back to the band's clamped point: never lose a spawn
  p.x = std::clamp(p.x, lo_x, hi_x);
  p.y = std::clamp(p.y, lo_y, hi_y);
  Resource res;
  res.x = p.x;
  res.y = p.y;
  res.active = true;
  // reuse a delivered slot so the array stays as small as the field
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

}  // namespace battswarm
