// The chart strip under a video's arena panels: a live plot with a moving cursor of
//   r = resources collected / resources that existed so far,
//   robots per state (stacked areas in the state colours, one row per run),
//   energy put in (battery fractions; energy used when the run has no timeseries.csv),
//   the followed robot's battery with its E^L and E^U = E^L + C thresholds.
// In a comparison every run's curve has its panel's colour, line style and label. Drawn with
// Cairo in the figures' look (DejaVu Sans, black axes, white ground), from recorded files only.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/config.h"
#include "sim/robot_state.h"
#include "sim/state_palette.h"

namespace battswarm {

// A run's curves over the rendered window, read once before the video is drawn.
struct RunSeries {
  std::string label;   // the panel's label, e.g. "baseline, 16 robots, seed 0"
  Srgb8 color;         // the panel's colour (panel_color)
  int dash = 0;        // the panel's line style index (0 solid, 1 dashed, 2 dotted, 3 dash-dot)
  int follow = 0;      // the followed robot's index
  double end_s = 0;    // s, the run's last sample
  int swarm = 0;       // robots
  std::vector<double> t;                               // s, per trajectory sample
  std::vector<double> r;                               // collected / existed, 0 when none existed
  std::vector<std::array<int, kNumStates>> states;     // robots per state
  std::vector<double> battery, eu;                     // followed robot: battery, E^U (fractions)
  std::vector<double> energy_t, energy;                // s, battery fractions (energy put in)
  bool energy_in = true;                               // false: `energy` is energy used
  std::vector<double> el_t, el;                        // s, E^L steps from rounds.csv (may be empty)
};

// Reads RUN_DIR/trajectory.bin (state counts, r, the followed robot), timeseries.csv (energy
// put in) and rounds.csv (E^L), keeping samples in [from_s, to_s]. "Resources that existed"
// at a sample = collected + those on the field or carried (summary.csv's resources_existed
// is the final value of the same count). Throws TrajectoryError / std::runtime_error.
RunSeries read_run_series(const std::filesystem::path& run_dir, const RunConfig& cfg, int follow,
                          double from_s, double to_s);

// The colour and style of panel i (Okabe-Ito blue, vermillion, bluish green, reddish purple).
Srgb8 panel_color(int i);

class ChartStrip {
 public:
  // A strip of width x height px over simulated time [t0_s, t1_s].
  ChartStrip(std::vector<RunSeries> runs, double t0_s, double t1_s, int width, int height);
  ~ChartStrip();
  ChartStrip(const ChartStrip&) = delete;
  ChartStrip& operator=(const ChartStrip&) = delete;
  // Draws the strip with the curves up to time_s and the cursor at it into `out` (BGR,
  // width x height).
  void draw(double time_s, cv::Mat& out);
  // The x pixel (in the strip) of time t in the first plot; for tests and the layout.
  double x_of(double t_s) const;
  const std::vector<RunSeries>& runs() const { return runs_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<RunSeries> runs_;
};

}  // namespace battswarm
