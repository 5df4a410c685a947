// The worst-case cost of a run and the longest-first order of a batch's runs.
#include "app/run_cost.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "sim/model.h"

namespace battswarm {

namespace {

// The speeds --time is derived from, per core, in one place. Planar: whole runs of the paper's
// Fig. 1 and Fig. 2 batches went at 1.85-1.94M robot-ticks/s per worker on this 2-core machine
// (docs/method.md, "The planar solver"), rounded down to 1.2M for slower cluster cores. Full: whole runs of the full-fidelity Fig. 1 batch went at 53k-208k
// robot-ticks/s per worker (docs/method.md, "The 3D s-bot"; the slowest, 256 Null-informed robots
// ending in a packed nest), rounded down to 40k. Both are at the default substeps; more substeps
// cost proportionally more.
constexpr double kPlanarRobotTicksPerS = 1'200'000;
constexpr double kFullRobotTicksPerS = 40'000;
// Video: rendered and H.264-encoded pixels per s (41 frames/s at 1280x720 measured, 38M px/s).
constexpr double kVideoPixelsPerS = 30e6;
constexpr double kRunOverheadS = 1.0;   // s per run: the worker's start, writing its CSVs

}  // namespace

double worst_case_run_seconds(const RunConfig& config) {
  const Model m = make_model(config);
  const PhysicsConfig defaults;
  const bool planar = m.fidelity == Fidelity::Planar;
  const double default_substeps = planar ? defaults.substeps : defaults.full_substeps;
  const double rate = (planar ? kPlanarRobotTicksPerS : kFullRobotTicksPerS) *
                      std::min(1.0, default_substeps / std::max(1, m.substeps));
  double s = static_cast<double>(m.time_limit_ticks) * m.robots / rate + kRunOverheadS;
  if (config.render.video) {
    const double frames = std::ceil(config.stop.time_limit_s / config.render.stride_s);
    s += frames * config.render.width * config.render.height / kVideoPixelsPerS;
  }
  return s;
}

void order_longest_first(std::vector<const BatchRun*>& runs) {
  std::unordered_map<const BatchRun*, double> cost;
  for (const BatchRun* r : runs) cost[r] = worst_case_run_seconds(r->config);
  std::stable_sort(runs.begin(), runs.end(), [&](const BatchRun* a, const BatchRun* b) { return cost[a] > cost[b]; });
}

}  // namespace battswarm
