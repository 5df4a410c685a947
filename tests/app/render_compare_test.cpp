// `battswarm render` through the binary: comparison videos (real OSMesa frames, real H.264,
// decoded here), the chart strip's cursor and curves, a frozen panel, time windows, and never
// replacing a video without --force.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app_test_util.h"
#include "render/chart_strip.h"
#include "render/compose.h"
#include "sim/config_yaml.h"

namespace battswarm::testing {
namespace {

constexpr int kW = 640, kH = 360;

std::vector<cv::Mat> decode_all(const fs::path& file) {
  cv::VideoCapture v(file.string(), cv::CAP_FFMPEG);
  std::vector<cv::Mat> frames;
  cv::Mat f;
  while (v.read(f)) frames.push_back(f.clone());
  return frames;
}

int container_frames(const fs::path& file) {
  cv::VideoCapture v(file.string(), cv::CAP_FFMPEG);
  return v.isOpened() ? int(v.get(cv::CAP_PROP_FRAME_COUNT)) : -1;
}

double mean_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3;
}

double brightness(const cv::Mat& roi) {
  const cv::Scalar m = cv::mean(roi);
  return (m[0] + m[1] + m[2]) / 3;
}

// pixels of a panel's hue: blue (B well above R) or vermillion (R well above B)
cv::Mat hue_mask(const cv::Mat& roi, bool blue) {
  cv::Mat mask(roi.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < roi.rows; ++y)
    for (int x = 0; x < roi.cols; ++x) {
      const cv::Vec3b p = roi.at<cv::Vec3b>(y, x);
      const int b = p[0], r = p[2];
      mask.at<uint8_t>(y, x) = (blue ? (b > r + 70 && b > 110) : (r > b + 90 && r > 150)) ? 255 : 0;
    }
  return mask;
}

// the share of a region's pixels in mid grey (neither the dark box nor its white text)
double mid_grey_share(const cv::Mat& roi) {
  cv::Mat grey, mid;
  cv::cvtColor(roi, grey, cv::COLOR_BGR2GRAY);
  cv::inRange(grey, 60, 190, mid);
  return double(cv::countNonZero(mid)) / double(mid.total());
}

// the largest x of a non-zero mask pixel, -1 when none
int max_x(const cv::Mat& mask) {
  for (int x = mask.cols - 1; x >= 0; --x)
    if (cv::countNonZero(mask.col(x)) > 0) return x;
  return -1;
}

// the x of the chart cursor (a dark vertical line) within [x0, x1) of the strip's plot rows:
// the darkest column, skipping the plot's frame lines (found in `axes`, the frame at the start)
int cursor_x(const cv::Mat& frame, const cv::Rect& strip, int x0, int x1) {
  const cv::Rect rows(0, strip.y + strip.height / 3, frame.cols, strip.height / 4);
  int best = -1;
  double dark = 1e9;
  for (int x = x0; x < x1; ++x) {
    const double m = brightness(frame(cv::Rect(x, rows.y, 1, rows.height)));
    if (m < dark) {
      dark = m;
      best = x;
    }
  }
  return dark < 110 ? best : -1;
}

class RenderCompare : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 40}\noutput: {trajectory: true}\nrender: {stride_s: 1}\n");
    ASSERT_EQ(run_battswarm({"run", "base.yaml", "-o", "a", "--quiet"}, dir.path()).exit_code, 0);
    // b ends at 20 s, with another swarm size (its energy curve lies elsewhere)
    ASSERT_EQ(run_battswarm({"run", "base.yaml", "-o", "b", "--quiet", "stop.time_limit_s=20", "swarm.size=6", "method=null"},
                            dir.path())
                  .exit_code,
              0);
  }
  TempDir dir;
};

TEST_F(RenderCompare, PanelsLabelsCursorCurvesAndAFrozenPanel) {
  const Result r = run_battswarm({"render", "a", "b", "-o", "cmp.mp4", "camera=top", "width=640", "height=360", "fps=10"},
                                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("cmp.mp4: 41 frames from 62 samples of 2 runs (top, 640x360, 10 fps)"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "no progress line when stderr is not a terminal";
  const std::vector<cv::Mat> f = decode_all(dir / "cmp.mp4");
  ASSERT_EQ(f.size(), 41u);  // t = 0, 1, ..., 40 s on one clock
  ASSERT_EQ(f[0].cols, kW);
  ASSERT_EQ(f[0].rows, kH);
  const Layout L = make_layout(2, kW, kH, true, true);
  ASSERT_EQ(L.panel.size(), 2u);

  // panels side by side, each framed in its colour: blue (a), vermillion (b)
  const cv::Scalar left = cv::mean(f[10](cv::Rect(L.panel[0].x, L.view[0].y + 10, 2, L.view[0].height - 20)));
  const cv::Scalar right = cv::mean(f[10](cv::Rect(L.panel[1].x + L.panel[1].width - 2, L.view[1].y + 10, 2, L.view[1].height - 20)));
  EXPECT_GT(left[0], left[2] + 40) << "a's panel border is blue";
  EXPECT_GT(right[2], right[0] + 40) << "b's panel border is vermillion";
  // each header band holds its label: bright text on the dark band, and the arena is not under it
  for (int i = 0; i < 2; ++i) {
    cv::Mat grey, text;
    cv::cvtColor(f[10](L.header[i]), grey, cv::COLOR_BGR2GRAY);
    cv::threshold(grey, text, 170, 255, cv::THRESH_BINARY);
    EXPECT_GT(cv::countNonZero(text), 150) << "panel " << i << " has its label and numbers";
    EXPECT_LT(brightness(f[10](L.header[i])), 70) << "the header band is dark, the arena is not under it";
  }
  // the arena fills its view: the floor's grey in the view's middle
  EXPECT_GT(brightness(f[10](cv::Rect(L.view[0].x + L.view[0].width / 2 - 5, L.view[0].y + L.view[0].height / 2 - 5, 10, 10))), 90);

  // the chart strip's cursor moves across the first plot at a steady pace
  const int x0 = 0, x1 = kW / 4;
  const int c10 = cursor_x(f[10], L.strip, x0 + 3, x1), c20 = cursor_x(f[20], L.strip, x0 + 3, x1),
            c30 = cursor_x(f[30], L.strip, x0 + 3, x1);
  ASSERT_GT(c10, 0);
  EXPECT_GT(c20, c10 + 10);
  EXPECT_GT(c30, c20 + 10);
  EXPECT_NEAR(c30 - c20, c20 - c10, 2) << "one clock: the cursor moves in proportion to time";

  // curves end where the runs end: in the energy plot (the third), b's vermillion curve stops
  // at its end (20 s), a's blue one goes on to the cursor at 40 s
  const cv::Rect energy(2 * kW / 4, L.strip.y, kW / 4, int(L.strip.height * 0.7));  // the plot, not the legend row
  const int shift = energy.x - x0;  // the plots share their geometry
  const int end_b = cursor_x(f[20], L.strip, x0 + 3, x1) + shift, end_a = cursor_x(f[40], L.strip, x0 + 3, x1 - 1) + shift;
  const cv::Mat last = f[40](energy);
  const int verm = max_x(hue_mask(last, false)) + energy.x;
  const int blue = max_x(hue_mask(last, true)) + energy.x;
  EXPECT_NEAR(verm, end_b, 7) << "b's curve ends at 20 s";
  EXPECT_NEAR(blue, end_a, 7) << "a's curve reaches 40 s";
  // and at 10 s neither has gone past the cursor
  EXPECT_LE(max_x(hue_mask(f[10](energy), false)) + energy.x, cursor_x(f[10], L.strip, x0 + 3, x1) + shift + 7);

  // b ended at 20 s: from then on its panel is frozen (the same image), dimmed and marked;
  // a's panel goes on changing
  EXPECT_LT(mean_abs_diff(f[25](L.view[1]), f[40](L.view[1])), 1.5) << "b's panel is frozen";
  EXPECT_GT(mean_abs_diff(f[25](L.view[0]), f[40](L.view[0])), 0.05) << "a's panel goes on";
  EXPECT_LT(brightness(f[30](L.view[1])), 0.75 * brightness(f[15](L.view[1]))) << "a frozen panel is dimmed";
  // the "ended at" box: dark with white text in the middle of the view, where the floor was
  const cv::Rect middle(L.view[1].x + L.view[1].width / 2 - 20, L.view[1].y + L.view[1].height / 2 - 4, 40, 8);
  EXPECT_LT(mid_grey_share(f[30](middle)), 0.3) << "the 'ended at' box is on b's panel";
  EXPECT_GT(mid_grey_share(f[15](middle)), 0.5) << "and not before b ended";
}

TEST_F(RenderCompare, TimeWindowAndSpeedGiveTheFrameCount) {
  // stride 1 s: 10, 11, ..., 20
  Result r = run_battswarm({"render", "a", "-o", "w1.mp4", "from=10", "to=20", "width=320", "height=180"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("w1.mp4: 11 frames from 41 samples (overview, 320x180, 30 fps, t 10-20 s)"), std::string::npos)
      << r.output;
  EXPECT_EQ(container_frames(dir / "w1.mp4"), 11);
  EXPECT_EQ(decode_all(dir / "w1.mp4").size(), 11u);
  // speed=5 simulated s per video s at 10 fps: a frame every 0.5 s, 10 to 20 s
  r = run_battswarm({"render", "a", "-o", "w2.mp4", "from=10", "to=20", "speed=5", "fps=10", "width=320", "height=180"},
                    dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(decode_all(dir / "w2.mp4").size(), 21u);
  // to= past the end stops at the end (40 s); a window after the end is refused
  r = run_battswarm({"render", "a", "-o", "w3.mp4", "from=35", "to=1000", "width=320", "height=180"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(decode_all(dir / "w3.mp4").size(), 6u);
  r = run_battswarm({"render", "a", "-o", "w4.mp4", "from=50"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "battswarm render: from: after the end of the recording (got 50 s, expected <= 40 s); nothing rendered (w4.mp4 left as it was)\n");
  EXPECT_FALSE(fs::exists(dir / "w4.mp4"));
}

TEST_F(RenderCompare, NeverReplacesAVideoUnlessForced) {
  const std::vector<std::string> small = {"width=160", "height=90", "stride_s=5"};
  auto args = [&](std::vector<std::string> a) {
    a.insert(a.end(), small.begin(), small.end());
    return a;
  };
  // the run's own video is never the default target: render writes beside it
  ASSERT_EQ(run_battswarm({"run", "base.yaml", "-o", "v", "--quiet", "render.video=true", "render.width=160", "render.height=90"},
                          dir.path())
                .exit_code,
            0);
  const std::string own = read_file(dir / "v/video.mp4");
  Result r = run_battswarm(args({"render", "v"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(dir / "v/video.mp4"), own);
  const std::string first = read_file(dir / "v/render_overview.mp4");
  ASSERT_FALSE(first.empty());
  // again: refused, one line, exit 2, nothing changed, nothing left behind
  r = run_battswarm(args({"render", "v", "camera=overview", "width=320", "height=180"}), dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "battswarm render: v/render_overview.mp4: exists; a render does not replace a video (give -o another file, or --force)\n");
  EXPECT_EQ(read_file(dir / "v/render_overview.mp4"), first);
  EXPECT_EQ(temp_files(dir / "v"), std::vector<std::string>{});
  // -o onto an existing file: the same
  write_file(dir / "mine.mp4", "my talk\n");
  r = run_battswarm(args({"render", "a", "b", "-o", "mine.mp4"}), dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_file(dir / "mine.mp4"), "my talk\n");
  // --force replaces it, whole
  r = run_battswarm(args({"render", "a", "b", "-o", "mine.mp4", "--force"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(container_frames(dir / "mine.mp4"), 9);  // 0, 5, ..., 40 s
  EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});
}

TEST_F(RenderCompare, EachFrameShowsItsOwnSampleWhenTheTickDoesNotDivideTheStride) {
  // ticks of 0.2 s, a stride of 0.5 s: samples at 0, 0.6, 1.0, 1.6, 2.0, ... (the first tick at
  // or after each stride); the frame at 0.5 s must show 0.6, not repeat 0 and skip 0.6
  ASSERT_EQ(run_battswarm({"run", "base.yaml", "-o", "h", "--quiet", "render.stride_s=0.5", "stop.time_limit_s=6"}, dir.path())
                .exit_code,
            0);
  const Result r = run_battswarm({"render", "h", "-o", "h.mp4", "camera=top", "width=640", "height=360", "strip=false",
                                  "trail_s=0"},
                                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<cv::Mat> f = decode_all(dir / "h.mp4");
  ASSERT_EQ(f.size(), 13u);  // 0, 0.5, ..., 6 s
  const Layout L = make_layout(1, 640, 360, false, true);
  // what two frames of one sample differ by after H.264: frames at 0.25 and 0.5 s both show 0.6
  ASSERT_EQ(run_battswarm({"render", "h", "-o", "same.mp4", "camera=top", "width=640", "height=360", "strip=false",
                           "trail_s=0", "stride_s=0.25", "to=1"},
                          dir.path())
                .exit_code,
            0);
  const std::vector<cv::Mat> g = decode_all(dir / "same.mp4");
  ASSERT_EQ(g.size(), 5u);
  const double same = mean_abs_diff(g[1](L.view[0]), g[2](L.view[0]));
  for (size_t k = 0; k + 1 < f.size(); ++k)
    EXPECT_GT(mean_abs_diff(f[k](L.view[0]), f[k + 1](L.view[0])), 3 * same + 0.005)
        << "frames " << k << " and " << k + 1 << " show one sample (" << same << " between two frames of one sample)";
}

TEST_F(RenderCompare, ProgressOnATerminalOnly) {
  // a pseudo-terminal through script(1): the live line with frames, fps and ETA, ended before
  // the result line; without a terminal (every other test here) there is none
  if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "script(1) is not installed";
  const std::string cmd = "cd '" + dir.path().string() + "' && script -qfec \"" + std::string(BATTSWARM_BINARY) +
                          " render a -o tty.mp4 width=320 height=180\" /dev/null > tty.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(dir / "tty.log");
  const std::string out = read_file(dir / "tty.log");
  EXPECT_NE(out.find("\rrender: 41/41 frames, "), std::string::npos) << out;
  EXPECT_NE(out.find(" fps"), std::string::npos) << out;
  EXPECT_NE(out.find("\ntty.mp4: 41 frames from 41 samples"), std::string::npos) << "the result on a line of its own: " << out;
  EXPECT_EQ(container_frames(dir / "tty.mp4"), 41);
}

TEST_F(RenderCompare, CrfReachesX264) {
  // the same frames at two qualities: a lower CRF keeps more detail in more bytes
  for (const char* crf : {"18", "40"}) {
    const Result r = run_battswarm({"render", "a", "b", "-o", std::string("q") + crf + ".mp4", std::string("crf=") + crf,
                                    "width=640", "height=360", "camera=top"},
                                   dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto size18 = fs::file_size(dir / "q18.mp4"), size40 = fs::file_size(dir / "q40.mp4");
  EXPECT_GT(size18, 2 * size40) << size18 << " vs " << size40;
  cv::VideoCapture v((dir / "q18.mp4").string(), cv::CAP_FFMPEG);
  EXPECT_EQ(int(v.get(cv::CAP_PROP_FOURCC)), cv::VideoWriter::fourcc('a', 'v', 'c', '1'));  // H.264 in MP4
  EXPECT_EQ(container_frames(dir / "q40.mp4"), 41);
}

TEST_F(RenderCompare, ABatchByItsSweptValues) {
  write_file(dir / "b.yaml", "base: base.yaml\nrun: {stop: {time_limit_s: 10}}\nsweep: {method: [baseline, \"null\"], swarm.size: [4, 6]}\nseeds: 1\n");
  ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-o", "bt"}, dir.path()).exit_code, 0);
  const Result r = run_battswarm({"render", "bt", "--where", "swarm.size=6", "--by", "method", "-o", "by.mp4", "width=320",
                                  "height=180", "camera=top"},
                                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("by.mp4: 11 frames from 22 samples of 2 runs"), std::string::npos) << r.output;
  EXPECT_EQ(decode_all(dir / "by.mp4").size(), 11u);
}

// the strip's "resources that existed" at the last sample is summary.csv's resources_existed
TEST_F(RenderCompare, ResourcesThatExistedAgreeWithTheSummary) {
  // long enough to collect some, and for resources to be put in again
  ASSERT_EQ(run_battswarm({"run", "base.yaml", "-o", "c", "--quiet", "stop.time_limit_s=400"}, dir.path()).exit_code, 0);
  const std::string summary = read_file(dir / "c/summary.csv");
  const size_t nl = summary.find('\n');
  std::vector<std::string> head, row;
  std::stringstream h(summary.substr(0, nl)), v(summary.substr(nl + 1));
  for (std::string f; std::getline(h, f, ',');) head.push_back(f);
  for (std::string f; std::getline(v, f, ',');) row.push_back(f);
  const auto col = std::find(head.begin(), head.end(), "resources_existed");
  ASSERT_NE(col, head.end()) << summary;
  const RunSeries s = read_run_series(dir / "c", load_run_config((dir / "c/config.yaml").string()), 0, 0, 1e9);
  ASSERT_FALSE(s.t.empty());
  const int collected = std::stoi(row[size_t(std::find(head.begin(), head.end(), "resources_collected") - head.begin())]);
  const int existed = std::stoi(row[size_t(col - head.begin())]);
  ASSERT_GT(collected, 0) << summary;
  EXPECT_NEAR(s.r.back(), existed > 0 ? double(collected) / existed : 0.0, 1e-12);
}

}  // namespace
}  // namespace battswarm::testing
