// The compositor's pipeline (push/flush: frame k drawn on a thread while frame k-1 is finished)
// gives the frames draw() gives, in order and byte for byte, with the state frames carry from one
// to the next: trails, a panel frozen once its run ended, and views reused for a repeated sample.
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "render/compose.h"
#include "render/demo_scene.h"

namespace battswarm {
namespace {

const bool kNoDisplay = [] { return unsetenv("DISPLAY") == 0; }();

struct Frame {
  double t;
  Snapshot a, b;
  bool b_ended;
};

// 14 frames of two runs: robots move every frame, run b ends at frame 6 (its last sample is
// shown frozen after), and frames 9-10 repeat frame 8's sample of run a (a speed finer than the
// recording: its view is reused).
std::vector<Frame> frames(const RunConfig& cfg) {
  std::vector<Frame> out;
  Snapshot a = demo_snapshot(cfg, 24, 1), b = demo_snapshot(cfg, 24, 2);
  for (int k = 0; k < 14; ++k) {
    const bool repeat = k == 9 || k == 10;
    if (!repeat) {
      a.time_s = 0.5 * k;
      for (size_t i = 0; i < a.robots.size(); ++i) a.robots[i].position.x() += 0.04 * double(1 + i % 3);
    }
    const bool b_ended = k > 6;
    if (!b_ended) {
      b.time_s = 0.5 * k;
      for (size_t i = 0; i < b.robots.size(); ++i) b.robots[i].position.y() += 0.05;
    }
    out.push_back({0.5 * k, a, b, b_ended});
  }
  return out;
}

std::unique_ptr<Compositor> compositor(const RunConfig& cfg) {
  std::vector<PanelSpec> panels(2);
  for (int i = 0; i < 2; ++i) {
    panels[size_t(i)].cfg = cfg;
    panels[size_t(i)].label = i ? "run b" : "run a";
    panels[size_t(i)].color = panel_color(i);
  }
  ComposeOptions o;
  o.width = 640;
  o.height = 360;
  o.trail_s = 2.0;
  o.highlight = true;
  o.reuse_views = true;
  return std::make_unique<Compositor>(panels, o);
}

TEST(ComposePipeline, PushedFramesEqualDrawnOnesInOrder) {
  ASSERT_TRUE(kNoDisplay);
  RunConfig cfg;
  cfg.method = "null";
  cfg.render.camera = "top";
  const std::vector<Frame> fs = frames(cfg);

  std::vector<cv::Mat> drawn;
  {
    auto comp = compositor(cfg);
    for (const Frame& f : fs) drawn.push_back(comp->draw(f.t, {&f.a, &f.b}, {false, f.b_ended}).clone());
  }

  std::vector<cv::Mat> pushed;
  {
    auto comp = compositor(cfg);
    for (size_t k = 0; k < fs.size(); ++k) {
      // the caller's snapshots change after each push: the compositor keeps its own copies
      Frame f = fs[k];
      const cv::Mat* done = comp->push(f.t, {&f.a, &f.b}, {false, f.b_ended});
      EXPECT_EQ(done == nullptr, k == 0) << k;  // each push gives back the frame before it
      if (done) pushed.push_back(done->clone());
      f.a.robots.clear();
      f.b.robots.clear();
    }
    const cv::Mat* last = comp->flush();
    ASSERT_NE(last, nullptr);
    pushed.push_back(last->clone());
    EXPECT_EQ(comp->flush(), nullptr);  // nothing left
  }

  ASSERT_EQ(pushed.size(), drawn.size());
  for (size_t k = 0; k < drawn.size(); ++k) {
    cv::Mat d;
    cv::absdiff(drawn[k], pushed[k], d);
    EXPECT_EQ(cv::countNonZero(d.reshape(1)), 0) << "frame " << k;
  }
  // and the frames differ from each other (robots move, trails grow): the comparison can fail
  cv::Mat d;
  cv::absdiff(drawn[3], drawn[4], d);
  EXPECT_GT(cv::countNonZero(d.reshape(1)), 100);
  // the frozen panel b stays the same from frame 8 on, the live panel a does not
  const Layout L = compositor(cfg)->layout();
  cv::absdiff(drawn[8](L.view[1]), drawn[12](L.view[1]), d);
  EXPECT_EQ(cv::countNonZero(d.reshape(1)), 0);
  cv::absdiff(drawn[8](L.view[0]), drawn[12](L.view[0]), d);
  EXPECT_GT(cv::countNonZero(d.reshape(1)), 100);
}

TEST(ComposePipeline, DrawRefusesWhileAPushedFrameWaits) {
  ASSERT_TRUE(kNoDisplay);
  RunConfig cfg;
  cfg.render.camera = "top";
  const std::vector<Frame> fs = frames(cfg);
  auto comp = compositor(cfg);
  EXPECT_EQ(comp->push(fs[0].t, {&fs[0].a, &fs[0].b}, {false, false}), nullptr);
  EXPECT_THROW(comp->draw(fs[1].t, {&fs[1].a, &fs[1].b}, {false, false}), std::logic_error);
  EXPECT_NE(comp->flush(), nullptr);
  EXPECT_NO_THROW(comp->draw(fs[1].t, {&fs[1].a, &fs[1].b}, {false, false}));
}

}  // namespace
}  // namespace battswarm
