// The cached static scene and the one-pass downsample: the same pixels as drawing it all, a
// cache that follows every change, and anti-aliased edges that stay as smooth as 2x2 supersampling.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "render/demo_scene.h"
#include "render/gl_osmesa.h"
#include "render/scene.h"

namespace battswarm {
namespace {

const bool kNoDisplay = [] { return unsetenv("DISPLAY") == 0; }();

// 64 robots spread over the default arena, and four more pressed against its walls (half hidden
// behind the near ones from the overview camera), as the live video shows them.
Snapshot crowded(const RunConfig& cfg) {
  Snapshot s = demo_snapshot(cfg, 64);
  const double sx = cfg.arena.size_x, sy = cfg.arena.size_y, r = cfg.robot.radius;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.5 * sx, r), Eigen::Vector2d(0.5 * sx, sy - r),
                                   Eigen::Vector2d(r, 0.5 * sy), Eigen::Vector2d(sx - r, 0.5 * sy)}) {
    RobotSnapshot q = s.robots[0];
    q.position = {p.x(), p.y(), 0.5 * cfg.robot.height};
    s.robots.push_back(q);
  }
  return s;
}

RunConfig overview() {
  RunConfig cfg;
  cfg.method = "well";
  cfg.render.camera = "overview";
  return cfg;
}

struct Diff {
  double mean = 0;  // grey levels, over every pixel and channel
  int max = 0;
  double share_over_8 = 0;  // pixels with a channel off by more than 8 levels
};
Diff diff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  Diff r;
  const cv::Scalar m = cv::mean(d);
  r.mean = (m[0] + m[1] + m[2]) / 3.0;
  double mx = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &mx);
  r.max = int(mx);
  cv::Mat big;
  cv::inRange(d, cv::Scalar(0, 0, 0), cv::Scalar(8, 8, 8), big);
  r.share_over_8 = 1.0 - double(cv::countNonZero(big)) / double(big.total());
  return r;
}

TEST(StaticCache, SamePixelsAsAFullRedraw) {
  ASSERT_TRUE(kNoDisplay);
  const RunConfig cfg = overview();
  const int W = 640, H = 360;
  for (int msaa : {4, 2, 1}) {  // 2x2, 1.41x1.41 (bilinear), none
  Snapshot snap = crowded(cfg);
  Scene scene;
  GlRenderer cached(W, H, msaa), whole(W, H, msaa);
  whole.set_cache_static(false);
  for (int frame = 0; frame < 3; ++frame) {
    for (RobotSnapshot& r : snap.robots) r.position.x() += 0.02;  // robots move, the arena does not
    build_scene(cfg, snap, W, H, scene);
    const cv::Mat a = cached.render(scene).clone(), b = whole.render(scene).clone();
    EXPECT_EQ(cached.last_frame_cached(), frame > 0) << frame;  // the static part is kept once seen twice
    EXPECT_FALSE(whole.last_frame_cached());
    const Diff d = diff(a, b);
    std::printf("msaa %d, cached against whole: mean %.4f, max %d, share over 8 %.5f\n", msaa, d.mean, d.max, d.share_over_8);
    // the only differences: a robot's edge over a grid line within one 2x2 block (the static
    // image is laid under the block's mean coverage), and the lowest row of a robot on the nest,
    // which the whole draw hides behind the nest patch's top 2 mm above the floor
    EXPECT_LT(d.mean, 0.02) << "msaa " << msaa << ", frame " << frame;
    EXPECT_LT(d.share_over_8, 3e-4) << "msaa " << msaa << ", frame " << frame;
  }
  // most robots gone: what the last frames drew outside this frame's robots must not show
  Snapshot few = snap;
  few.robots.resize(3);
  build_scene(cfg, few, W, H, scene);
  const Diff fd = diff(cached.render(scene), whole.render(scene));
  EXPECT_TRUE(cached.last_frame_cached());
  EXPECT_LT(fd.share_over_8, 1e-4) << "msaa " << msaa << ", 3 robots left";
  // and the test can fail: a frame with the robots elsewhere differs from it
  Snapshot moved = snap;
  for (RobotSnapshot& r : moved.robots) r.position.y() += 0.1;
  build_scene(cfg, moved, W, H, scene);
  const cv::Mat c = whole.render(scene).clone();
  build_scene(cfg, snap, W, H, scene);
  EXPECT_GT(diff(cached.render(scene), c).share_over_8, 1e-3);
  }
}

TEST(StaticCache, FollowsEveryChangeOfTheStaticScene) {
  const RunConfig cfg = overview();
  const int W = 320, H = 180;
  const Snapshot snap = crowded(cfg);
  Scene scene;
  GlRenderer cached(W, H, 4), whole(W, H, 4);
  whole.set_cache_static(false);
  build_scene(cfg, snap, W, H, scene);
  cached.render(scene);
  cached.render(scene);
  ASSERT_TRUE(cached.last_frame_cached());
  // a nest that changes colour, a camera that moves, another background: never a stale picture
  const auto check = [&](const Scene& s, const char* what) {
    for (int k = 0; k < 2; ++k) {
      const Diff d = diff(cached.render(s), whole.render(s));
      std::printf("%s: mean %.4f, max %d, share over 8 %.5f\n", what, d.mean, d.max, d.share_over_8);
      EXPECT_LT(d.mean, 0.05) << what << ", frame " << k;
      EXPECT_LT(d.share_over_8, 5e-4) << what << ", frame " << k;
    }
    EXPECT_TRUE(cached.last_frame_cached()) << what;
  };
  Scene nest = scene;
  for (Primitive& p : nest.primitives)
    if (p.role == Role::Nest) p.color = {0.2f, 0.3f, 0.9f, 1};
  check(nest, "nest colour");
  RunConfig top = cfg;
  top.render.camera = "top";
  Scene top_scene;
  build_scene(top, snap, W, H, top_scene);
  check(top_scene, "top camera");
  Scene dark = scene;
  dark.background = {0.0f, 0.0f, 0.0f};
  check(dark, "background");
  // two panels of one comparison alternate on one renderer: both stay cached
  for (int k = 0; k < 3; ++k) {
    cached.render(scene);
    EXPECT_TRUE(cached.last_frame_cached());
    cached.render(top_scene);
    EXPECT_TRUE(cached.last_frame_cached());
  }
}

TEST(StaticCache, AMovingCameraIsDrawnWhole) {
  RunConfig cfg = overview();
  cfg.render.camera = "follow";
  Snapshot snap = crowded(cfg);
  Scene scene;
  GlRenderer gl(320, 180, 4);
  for (int frame = 0; frame < 4; ++frame) {
    snap.robots[0].position.x() += 0.05;  // the followed robot drives: the camera moves
    build_scene(cfg, snap, 320, 180, scene);
    gl.render(scene);
    EXPECT_FALSE(gl.last_frame_cached()) << frame;
  }
}

TEST(HiddenFaces, LeavingThemOutChangesNoPixel) {
  // the chassis' sides (inside the treels) and the turret's top (under the LED ring), from every
  // camera, robots turned every way: the same picture with and without them
  for (const char* camera : {"overview", "top", "follow"}) {
    RunConfig cfg = overview();
    cfg.render.camera = camera;
    Snapshot snap = crowded(cfg);
    for (size_t i = 0; i < snap.robots.size(); ++i)
      snap.robots[i].orientation = Eigen::AngleAxisd(0.37 * double(i), Eigen::Vector3d::UnitZ());
    Scene scene;
    build_scene(cfg, snap, 640, 360, scene);
    int marked = 0;
    for (const Primitive& p : scene.primitives) marked += p.hidden != 0;
    EXPECT_EQ(marked, 2 * int(snap.robots.size()));
    GlRenderer lean(640, 360, 4), full(640, 360, 4);
    full.set_draw_hidden_faces(true);
    const Diff d = diff(lean.render(scene), full.render(scene));
    std::printf("%s: mean %.4f, max %d\n", camera, d.mean, d.max);
    EXPECT_LT(d.mean, 1e-3) << camera;
    EXPECT_LE(d.max, 8) << camera;
  }
}

// Edge steps: for each pixel on a robot's edge, how many distinct grey levels the 3x3
// neighbourhood holds. An aliased edge jumps from floor to robot (2 levels); a supersampled one
// has the steps in between.
double mean_edge_levels(const cv::Mat& bgr) {
  cv::Mat g, edges;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  cv::Canny(g, edges, 40, 120);
  double sum = 0;
  int n = 0;
  for (int y = 1; y + 1 < g.rows; ++y)
    for (int x = 1; x + 1 < g.cols; ++x) {
      if (!edges.at<uint8_t>(y, x)) continue;
      uint8_t v[9];
      int k = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) v[k++] = uint8_t(g.at<uint8_t>(y + dy, x + dx) / 8);
      std::sort(v, v + 9);
      sum += double(std::unique(v, v + 9) - v);
      ++n;
    }
  return n ? sum / n : 0;
}

TEST(StaticCache, EdgesAsSmoothAsTwoByTwoSupersampling) {
  // the one-pass resolve against the reference: a 1x render at twice the size, downsampled by
  // OpenCV's INTER_AREA (the filter the resolve replaces), and an aliased 1x render
  const RunConfig cfg = overview();
  const int W = 480, H = 270;
  Snapshot snap = crowded(cfg);
  Scene scene, big;
  GlRenderer aa(W, H, 4), ref(2 * W, 2 * H, 1), aliased(W, H, 1);
  for (int frame = 0; frame < 2; ++frame) {  // the second frame comes from the cache
    build_scene(cfg, snap, W, H, scene);
    build_scene(cfg, snap, 2 * W, 2 * H, big);
    for (Scene* s : {&scene, &big}) {  // text is drawn after the downsample, at the final size
      s->overlay.clear();
      s->legend = false;
    }
    const cv::Mat a = aa.render(scene).clone();
    cv::Mat r;
    cv::resize(ref.render(big), r, a.size(), 0, 0, cv::INTER_AREA);
    const cv::Mat hard = aliased.render(scene).clone();
    const Diff d = diff(a, r);
    std::printf("resolve against INTER_AREA: mean %.4f, max %d, share over 8 %.5f\n", d.mean, d.max, d.share_over_8);
    EXPECT_LT(d.mean, 0.1) << frame;  // robots pick their level of detail by the size drawn
    EXPECT_LT(d.share_over_8, 2e-3) << frame;
    const double smooth = mean_edge_levels(a), reference = mean_edge_levels(r), jagged = mean_edge_levels(hard);
    std::printf("edge levels: resolve %.2f, reference %.2f, no anti-aliasing %.2f\n", smooth, reference, jagged);
    EXPECT_GT(smooth, 0.92 * reference) << frame;
    EXPECT_GT(smooth, jagged + 0.3) << frame;  // and the measure tells the two apart
  }
}

}  // namespace
}  // namespace battswarm
