// A uniform grid over the arena for neighbour queries in O(N): counting sort of points into
// cells, stable in index order so that every pass over neighbours is deterministic.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace battswarm {

class SpatialGrid {
 public:
  // Cells over [0, size_x] x [0, size_y] (points outside are clamped in): at least `min_cell`
  // metres (the query radius), and no more than `cells_per_point` cells per point for `points`
  // points, so that clearing and scanning cells never costs much more than the points themselves.
  // Short queries among crowded points (the planar contacts) want several cells per point: cells
  // sized to the mean density would make a robot in a packed nest visit far more robots than it
  // can touch.
  void reset(double size_x, double size_y, double min_cell, int points, int cells_per_point = 1) {
    const double sparse = std::sqrt(size_x * size_y / (double(std::max(1, points)) * cells_per_point));
    cell_ = std::max(min_cell, sparse);
    nx_ = std::max(1, int(std::ceil(size_x / cell_)));
    ny_ = std::max(1, int(std::ceil(size_y / cell_)));
    start_.assign(size_t(nx_) * ny_ + 1, 0);
  }
  // Rebuilds from point coordinates (x[i], y[i]) for i in [0, n).
  void build(const double* x, const double* y, int n) {
    cell_of_.resize(n);
    items_.resize(n);
    std::fill(start_.begin(), start_.end(), 0);
    for (int i = 0; i < n; ++i) {
      cell_of_[i] = cell_index(x[i], y[i]);
      ++start_[cell_of_[i] + 1];
    }
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    fill_.assign(start_.begin(), start_.end() - 1);
    for (int i = 0; i < n; ++i) items_[fill_[cell_of_[i]]++] = i;
  }
  // Calls f(j) for every point j in the 3x3 cells around (x, y), in a fixed order.
  template <class F> void for_each_near(double x, double y, F&& f) const {
    const int cx = to_cell(x, nx_), cy = to_cell(y, ny_);
    for (int gy = std::max(0, cy - 1); gy <= std::min(ny_ - 1, cy + 1); ++gy)
      for (int gx = std::max(0, cx - 1); gx <= std::min(nx_ - 1, cx + 1); ++gx) {
        const int c = gy * nx_ + gx;
        for (int k = start_[c]; k < start_[c + 1]; ++k) f(items_[k]);
      }
  }
  double cell() const { return cell_; }

 private:
  // fmax/fmin also map NaN to a valid cell, so a faulty body cannot index out of range
  int to_cell(double v, int n) const { return int(std::fmin(std::fmax(v / cell_, 0.0), n - 1.0)); }
  int cell_index(double x, double y) const { return to_cell(x, nx_) + nx_ * to_cell(y, ny_); }
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, fill_, cell_of_, items_;
};

}  // namespace battswarm
