#include "sim/placement.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <queue>
#include <stdexcept>

#include "sim/world.h"

namespace battswarm {
namespace {

// The box robot centres may start in, and their lattice spacing.
struct StartBox {
  double spacing, x0, y0, x1, y1;
};

StartBox start_box(const RunConfig& c) {
  const double r = c.robot.radius, gap = 0.04;  // m of free space between neighbours
  const double spacing = 2 * r + gap, margin = r + 0.02;
  if (c.swarm.placement == "scatter")
    return {spacing, std::max(margin, c.swarm.scatter_min.x), std::max(margin, c.swarm.scatter_min.y),
            std::min(c.arena.size_x - margin, c.swarm.scatter_max.x),
            std::min(c.arena.size_y - margin, c.swarm.scatter_max.y)};
  return {spacing, margin, margin, c.arena.size_x - margin, c.arena.size_y - margin};
}

// Visits the hexagonal lattice of robot centres in the box, row by row: row() before each row and
// point(x, y) at each point; either returning false ends the walk. Laying out and counting share
// it, so that both see the same points.
template <class Row, class Point> void walk_lattice(const StartBox& b, Row&& row, Point&& point) {
  const double step = b.spacing * std::sqrt(3.0) / 2;
  int r = 0;
  for (double y = b.y0; y <= b.y1 + 1e-12; y += step, ++r) {
    if (!row()) return;
    for (double x = b.x0 + (r % 2 ? b.spacing / 2 : 0); x <= b.x1 + 1e-12; x += b.spacing)
      if (!point(x, y)) return;
  }
}

double nest_distance(const ArenaConfig& a, double x, double y) {
  const double dx = std::max(0.0, std::abs(x - a.nest_center.x) - a.nest_size.x / 2);
  const double dy = std::max(0.0, std::abs(y - a.nest_center.y) - a.nest_size.y / 2);
  return std::hypot(dx, dy);
}

void poll(StopPoll stop) {
  if (stop && stop()) throw BuildStopped();
}

// Points (free resources: on the floor, not carried; or robots) in cells at least as wide as the
// keep-out distance, so the clearance test reads the 3x3 cells around a draw instead of every point.
class PointGrid {
 public:
  PointGrid(const ArenaConfig& a, double clearance, size_t expected) {
    // a hair wider than the clearance, so rounding never puts a point within it two cells away
    cell_ = std::max(clearance * 1.001, std::sqrt(a.size_x * a.size_y / double(std::max<size_t>(1, expected))));
    nx_ = std::max(1, int(std::ceil(a.size_x / cell_)));
    ny_ = std::max(1, int(std::ceil(a.size_y / cell_)));
    head_.assign(size_t(nx_) * ny_, -1);
  }
  void add(int k, double x, double y) {
    if (size_t(k) >= next_.size()) next_.resize(size_t(k) + 1, -1);
    const size_t c = size_t(to_cell(x, nx_)) + size_t(nx_) * to_cell(y, ny_);
    next_[k] = head_[c];
    head_[c] = k;
  }
  // Whether any point in the 3x3 cells around (x, y) satisfies near(k).
  template <class F> bool any_near(double x, double y, F&& near) const {
    const int cx = to_cell(x, nx_), cy = to_cell(y, ny_);
    for (int gy = std::max(0, cy - 1); gy <= std::min(ny_ - 1, cy + 1); ++gy)
      for (int gx = std::max(0, cx - 1); gx <= std::min(nx_ - 1, cx + 1); ++gx)
        for (int k = head_[size_t(gy) * nx_ + gx]; k >= 0; k = next_[k])
          if (near(k)) return true;
    return false;
  }

 private:
  // as SpatialGrid: clamped into the grid, NaN to a valid cell
  int to_cell(double v, int n) const { return int(std::fmin(std::fmax(v / cell_, 0.0), n - 1.0)); }
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> head_, next_;
};

// The robots for the clearance test: the world's neighbour grid, whose 3x3 cells span the
// clearance, or (cubes wider than the sensing range) a grid of their own with cells that wide.
class RobotsNear {
 public:
  RobotsNear(const Model& model, const World& w)
      : w_(w), clear_(model.config.robot.radius + model.config.resources.size) {
    if (clear_ * 1.001 <= w.grid.cell()) return;
    own_.emplace(model.config.arena, clear_, w.xs.size());
    for (size_t i = 0; i < w.xs.size(); ++i) own_->add(int(i), w.xs[i], w.ys[i]);
  }
  bool any_within(double x, double y) const {
    auto near = [&](int j) { return std::hypot(w_.xs[j] - x, w_.ys[j] - y) < clear_; };
    if (own_) return own_->any_near(x, y, near);
    bool found = false;
    w_.grid.for_each_near(x, y, [&](int j) { found = found || near(j); });
    return found;
  }

 private:
  const World& w_;
  double clear_;
  std::optional<PointGrid> own_;
};

// One spawn's draws by the configured distribution, until a point clear of the nest, the robots
// and the free resources; after 10 000 misses (a crowded band) the last draw clamped to the floor.
Vec2 draw_clear_point(const Model& model, World& w, const RobotsNear& robots, const PointGrid& free) {
  const RunConfig& c = model.config;
  const ResourcesConfig& rc = c.resources;
  const ArenaConfig& a = c.arena;
  const double lo_x = rc.wall_margin, hi_x = a.size_x - rc.wall_margin;
  const double lo_y = rc.wall_margin, hi_y = a.size_y - rc.wall_margin;
  const double clear_res = rc.size * 1.5;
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
    if (robots.any_within(p.x, p.y)) return false;
    return !free.any_near(p.x, p.y, [&](int k) {
      return std::hypot(w.resources[k].x - p.x, w.resources[k].y - p.y) < clear_res;
    });
  };
  Vec2 p = draw();
  for (int tries = 0; tries < 10000 && !acceptable(p); ++tries) p = draw();
  // never lose a spawn
  p.x = std::clamp(p.x, lo_x, hi_x);
  p.y = std::clamp(p.y, lo_y, hi_y);
  return p;
}

}  // namespace

bool in_nest(const ArenaConfig& a, double x, double y) {
  return std::abs(x - a.nest_center.x) <= a.nest_size.x / 2 &&
         std::abs(y - a.nest_center.y) <= a.nest_size.y / 2;
}

size_t robot_start_spots(const RunConfig& c, size_t limit) {
  const StartBox b = start_box(c);
  // a row's first point is its leftmost: none fits, then no row holds one (and a walk over empty
  // rows would cost their number); otherwise every other row holds one, so the walk stops soon
  if (!(b.x0 <= b.x1 + 1e-12) || limit == 0) return 0;
  size_t n = 0;
  walk_lattice(b, [] { return true; }, [&](double, double) { return ++n < limit; });
  return n;
}

std::vector<Pose2> place_robots(const Model& model, Rng& rng, StopPoll stop) {
  const RunConfig& c = model.config;
  const StartBox b = start_box(c);
  const size_t want = size_t(model.robots);
  std::vector<Pose2> pts;
  auto row = [&] { return poll(stop), true; };
  if (c.swarm.placement == "scatter") {
    walk_lattice(b, row, [&](double x, double y) { return pts.push_back({x, y, 0}), true; });
    for (size_t i = pts.size(); i > 1; --i) {
      if ((i & 0xffff) == 0) poll(stop);
      std::swap(pts[i - 1], pts[rng.below(i)]);
    }
    if (pts.size() > want) pts.resize(want);
  } else {
    // nest first (distance 0), then nearest free space; ties by distance to the nest centre, then
    // lattice order: the `want` least of all points, kept in a heap so memory stays O(want)
    struct Spot {
      double d, centre;
      size_t order;
      Pose2 p;
      bool operator<(const Spot& o) const {
        return d != o.d ? d < o.d : (centre != o.centre ? centre < o.centre : order < o.order);
      }
    };
    std::priority_queue<Spot> best;  // the largest on top
    size_t order = 0;
    walk_lattice(b, row, [&](double x, double y) {
      const Spot s{nest_distance(c.arena, x, y), std::hypot(x - c.arena.nest_center.x, y - c.arena.nest_center.y),
                   order++, {x, y, 0}};
      if (best.size() < want) best.push(s);
      else if (s < best.top()) best.pop(), best.push(s);
      return true;
    });
    pts.resize(best.size());
    for (size_t i = best.size(); i-- > 0; best.pop()) pts[i] = best.top().p;
  }
  if (pts.size() < want)
    throw std::invalid_argument("swarm.size: " + std::to_string(model.robots) +
                                " robots do not fit in the arena (room for " +
                                std::to_string(pts.size()) + ")");
  for (Pose2& p : pts) p.yaw = rng.uniform(-M_PI, M_PI);
  return pts;
}

ResourceRoom resource_room(const RunConfig& c) {
  const ResourcesConfig& rc = c.resources;
  const ArenaConfig& a = c.arena;
  ResourceRoom room;
  room.keys = {"arena.size_x", "arena.size_y", "arena.nest_center", "arena.nest_size",
               "resources.wall_margin", "resources.size", "resources.on_field"};
  double lo_x = rc.wall_margin, hi_x = a.size_x - rc.wall_margin;
  const double lo_y = rc.wall_margin, hi_y = a.size_y - rc.wall_margin;
  if (rc.distribution == "single_source") {
    lo_x = std::max(lo_x, rc.band_x_min);
    hi_x = std::min(hi_x, rc.band_x_max);
    room.keys.insert(room.keys.begin() + 5, {"resources.band_x_min", "resources.band_x_max"});
  }
  const auto overlap = [](double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
  };
  // no resource lies within `size` of the nest: less the nest grown by that much
  const double nx0 = a.nest_center.x - a.nest_size.x / 2 - rc.size, nx1 = a.nest_center.x + a.nest_size.x / 2 + rc.size;
  const double ny0 = a.nest_center.y - a.nest_size.y / 2 - rc.size, ny1 = a.nest_center.y + a.nest_size.y / 2 + rc.size;
  room.floor_m2 = std::max(0.0, hi_x - lo_x) * std::max(0.0, hi_y - lo_y) -
                  overlap(lo_x, hi_x, nx0, nx1) * overlap(lo_y, hi_y, ny0, ny1);
  if (rc.distribution == "clusters" || rc.distribution == "powerlaw") {
    // draws gather in the clusters: their 3-sigma disks (99% of the draws) times the effective
    // number of clusters, 1 / sum of squared weights (all of them when weights are equal)
    double sum = 0, sq = 0;
    for (int k = 0; k < rc.clusters; ++k) {
      const double wk = rc.distribution == "powerlaw" ? std::pow(double(k + 1), -rc.powerlaw_exponent) : 1.0;
      sum += wk;
      sq += wk * wk;
    }
    const double effective = sq > 0 ? sum * sum / sq : 1.0;
    room.floor_m2 = std::min(room.floor_m2, effective * M_PI * std::pow(3 * rc.cluster_sigma, 2));
    room.keys.insert(room.keys.begin() + 5, {"resources.distribution", "resources.clusters", "resources.cluster_sigma"});
    if (rc.distribution == "powerlaw") room.keys.insert(room.keys.begin() + 8, "resources.powerlaw_exponent");
  }
  room.floor_m2 = std::max(0.0, room.floor_m2);
  const double per = M_PI * std::pow(1.5 * rc.size, 2);
  room.need_m2 = rc.on_field * per;
  room.max_on_field = int(std::min(1e9, std::floor(room.floor_m2 / per)));
  return room;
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
  PointGrid free(model.config.arena, model.config.resources.size * 1.5, w.resources.size());
  for (size_t k = 0; k < w.resources.size(); ++k)
    if (w.resources[k].active && w.resources[k].carrier < 0) free.add(int(k), w.resources[k].x, w.resources[k].y);
  const Vec2 p = draw_clear_point(model, w, RobotsNear(model, w), free);
  Resource res;
  res.x = p.x;
  res.y = p.y;
  res.active = true;
  ++w.spawned;
  // reuse a delivered slot so the array stays as small as the field
  for (size_t k = 0; k < w.resources.size(); ++k)
    if (!w.resources[k].active) {
      w.resources[k] = res;
      return int(k);
    }
  w.resources.push_back(res);
  return int(w.resources.size()) - 1;
}

void spawn_initial_resources(const Model& model, World& w, StopPoll stop) {
  const ResourcesConfig& rc = model.config.resources;
  PointGrid free(model.config.arena, rc.size * 1.5, size_t(std::max(0, rc.on_field)));
  const RobotsNear robots(model, w);  // the robots stay where they were placed meanwhile
  // nothing is delivered yet, so every spawn appends (spawn_resource would find no slot to reuse)
  for (int k = 0; k < rc.on_field && w.spawned < model.total_resources; ++k) {
    if ((k & 1023) == 0) poll(stop);
    const Vec2 p = draw_clear_point(model, w, robots, free);
    Resource res;
    res.x = p.x;
    res.y = p.y;
    res.active = true;
    w.resources.push_back(res);
    ++w.spawned;
    free.add(int(w.resources.size()) - 1, p.x, p.y);
  }
}

}  // namespace battswarm
