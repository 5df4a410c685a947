// A video frame made of 1-4 arena panels (side by side, or 2x2) and an optional chart strip
// under them. Each panel has a header band above its arena view with its label and its numbers
// (time, collected, alive, energy), so no text covers the arena; a run that ended before the
// frame's time is shown frozen, dimmed and marked "ended". Trails (the last trail_s seconds of
// each robot's path, fading) and the followed robot's ring and id are drawn onto the view.
#pragma once

#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/chart_strip.h"
#include "render/gl_osmesa.h"
#include "render/scene.h"
#include "sim/config.h"
#include "sim/snapshot.h"

namespace battswarm {

struct PanelSpec {
  RunConfig cfg;      // the run's config (camera, follow_robot, battery_bars, arena)
  std::string label;  // e.g. "baseline, 16 robots, seed 0"
  std::string ended_note;  // shown on a frozen panel after "ended at T s", e.g. "all_lost"
  Srgb8 color{255, 255, 255};  // the panel's colour (its border, its curves); unused for one panel
};

struct ComposeOptions {
  int width = 1280, height = 720;  // px, the whole frame
  int msaa = 4;
  double trail_s = 0;     // s of path drawn behind each robot; 0 = none
  bool highlight = false;  // ring and id on each panel's followed robot
  bool legend = true;      // the state legend band, when there is no chart strip
  bool reuse_views = false;  // keep each panel's view and reuse it while its sample is the same
                             // (frames finer than the recording repeat samples)
};

// Pixel rectangles of a frame's parts.
struct Layout {
  std::vector<cv::Rect> panel;  // a panel: header band + view
  std::vector<cv::Rect> header;
  std::vector<cv::Rect> view;   // the arena view, GL-rendered
  cv::Rect strip;               // empty without a chart strip
  cv::Rect legend;              // empty with a chart strip (the strip has the legend)
};
Layout make_layout(int panels, int width, int height, bool strip, bool legend);

// "method, N robots, seed S": a panel's label.
std::string panel_label(const RunConfig& cfg);

// Robot diameter on screen, px, at the arena's centre (for the size warning and the battery rule).
double robot_pixels(const RunConfig& cfg, int view_width, int view_height);
// Below this a robot's state is hard to see: a warning is printed.
constexpr double kMinRobotPixels = 6.0;
// Battery bars are drawn only when a robot is at least this wide on screen (readable there).
constexpr double kBatteryBarPixels = 16.0;

class Compositor {
 public:
  // Throws std::runtime_error (OSMesa) or std::invalid_argument (a camera name).
  Compositor(std::vector<PanelSpec> panels, const ComposeOptions& opt, std::unique_ptr<ChartStrip> strip = nullptr);
  ~Compositor();
  Compositor(const Compositor&) = delete;
  Compositor& operator=(const Compositor&) = delete;

  // Draws the frame at time_s: snaps[i] is panel i's sample shown (its first at or after
  // time_s); ended[i] whether its run ended before time_s. The Mat is reused by the next call.
  const cv::Mat& draw(double time_s, const std::vector<const Snapshot*>& snaps, const std::vector<bool>& ended);
  // draw() in a pipeline: starts the frame at time_s (its arena views are drawn on a thread of
  // their own, frames taking turns between two such threads, each with its own renderer) and
  // returns the frame pushed before it, finished, or nullptr for the first. The snapshots are
  // copied: the caller may change them after the call. flush() returns the last frame pushed
  // (nullptr when none is waiting). Frames come out in order and equal draw()'s, byte for byte:
  // draw() is push() and flush(). The Mat returned is reused by the next call.
  const cv::Mat* push(double time_s, const std::vector<const Snapshot*>& snaps, const std::vector<bool>& ended);
  const cv::Mat* flush();

  const Layout& layout() const { return layout_; }
  // One line per panel whose robots are smaller than kMinRobotPixels on screen ("" when none).
  std::string size_warning() const;
  const std::vector<PanelSpec>& panels() const { return panels_; }

 private:
  struct Trail {
    std::deque<std::pair<double, std::vector<Eigen::Vector2f>>> samples;  // (time, robot xy)
    std::deque<std::vector<RobotState>> states;
  };
  enum class View : uint8_t { Draw, Frozen, Kept };
  // A frame on its way: what push() decided and copied, what its drawing thread made.
  struct Job {
    double time_s = 0;
    std::vector<Snapshot> snaps;
    std::vector<bool> ended;
    std::vector<View> views;
    std::vector<cv::Mat> images;     // per panel, its arena view (View::Draw)
    std::vector<Camera> cameras;     // per panel, the camera it was drawn with
    bool drawn = false;
    std::exception_ptr error;
  };
  // One drawing thread: a renderer of its own, one job at a time.
  struct Drawer;
  void draw_views(Job& job, std::unique_ptr<GlRenderer>& gl, Scene& scene) const;
  const cv::Mat& finish_frame(int64_t k);  // waits for frame k's views, then finish()
  void finish(Job& job);
  void finish_view(size_t i, Job& job);

  std::vector<PanelSpec> panels_;
  ComposeOptions opt_;
  std::unique_ptr<ChartStrip> strip_;
  Layout layout_;
  std::unique_ptr<Drawer> drawers_[2];  // frame k is drawn by drawers_[k % 2]
  Job jobs_[2];
  int64_t pushed_ = 0;        // frames pushed so far
  bool waiting_ = false;      // frame pushed_ - 1 is not yet returned
  std::vector<bool> will_freeze_;    // push(): a view drawn ended, to be kept as frozen_
  std::vector<double> will_keep_;    // push(): the sample time kept_ will hold
  std::vector<Trail> trails_;
  std::vector<cv::Mat> frozen_;  // a panel's last view, kept once its run has ended
  std::vector<cv::Mat> kept_;    // reuse_views: the view of the sample at will_keep_
  std::vector<double> robot_px_;
  cv::Mat frame_, strip_img_;
};

}  // namespace battswarm
