// The page of `battswarm view`: one self-contained HTML file that replays a recorded run in a
// browser, offline. A run's trajectory.bin, timeseries.csv and rounds.csv are packed into typed
// arrays (trajectory.bin's own quantisation: float32 positions, 1e-4 rad headings, batteries in
// 1/65535) and inlined as base64 beside the bundled script (app.js with three.js). Format of the
// data and the page's limits: docs/view.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/config.h"

namespace battswarm::viewer {

// Bad view options found once the recording is open (a window past its end): exit 2.
class ViewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The baked-in assets (assets.cpp, generated); script_bundle() is empty in a build without npm.
std::string_view page_template();
std::string_view script_bundle();
// three.js's version in the bundle ("0.187.0"), "" in a build without npm.
const char* three_version();
inline bool available() { return !script_bundle().empty(); }

struct Options {
  double stride_s = 0.0;  // s between kept samples, 0 = every recorded one (unless over max_bytes)
  double from_s = 0.0;    // s, the time window kept
  double to_s = std::numeric_limits<double>::infinity();
  bool window_given = false;
  std::vector<int> robots;  // ids kept, ascending; empty = all
  size_t max_bytes = 20'000'000;  // the page's size; over it, a coarser stride is chosen
  std::string title;              // shown in the page (the run folder's name)
};

struct Page {
  std::string html;
  std::vector<std::string> notes;  // what was left out to fit, one line each (empty: nothing)
  int robots = 0;                  // robots in the page
  int samples = 0;                 // trajectory samples in the page
  int recorded_samples = 0;        // in trajectory.bin
  double stride_s = 0.0;           // s between the page's samples
};

// Builds the page of the run in run_dir, whose resolved config is `cfg`. Throws TrajectoryError
// (a trajectory cut short, damaged or not the config's, located), analysis::InputError (a bad
// timeseries.csv or rounds.csv, located) or ViewError (options the recording cannot meet).
Page build_page(const std::filesystem::path& run_dir, const RunConfig& cfg, const Options& opt);

}  // namespace battswarm::viewer
