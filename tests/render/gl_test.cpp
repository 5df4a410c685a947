// The OSMesa backend: a golden image, colours at projected pixels, the video and stills.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "render/demo_scene.h"
#include "render/gl_osmesa.h"
#include "render/live_renderer.h"
#include "render/png.h"
#include "render/scene.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

// Everything here must work with no X server.
const bool kNoDisplay = [] { return unsetenv("DISPLAY") == 0; }();

fs::path out_dir(const std::string& name) {
  const fs::path d = fs::current_path() / "render_test_out" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A small arena with three robots in known states, two free resources: the golden scene.
RunConfig small_arena() {
  RunConfig cfg;
  cfg.method = "well";
  cfg.arena.size_x = 2.0;
  cfg.arena.size_y = 1.5;
  cfg.arena.nest_center = {0.4, 0.75};
  cfg.arena.nest_size = {0.5, 1.2};
  cfg.arena.light_height = 0.6;
  cfg.render.camera = "top";
  return cfg;
}

Snapshot small_snapshot() {
  Snapshot s;
  s.time_s = 42.5;
  s.resources_collected = 3;
  s.robots_alive = 2;
  s.energy_used = 0.125;
  s.method = "well";
  const auto robot = [&](double x, double y, double yaw, RobotState st, double b, bool carry) {
    RobotSnapshot r;
    r.position = {x, y, 0.05};
    r.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    r.state = st;
    r.battery = b;
    r.carrying = carry;
    s.robots.push_back(r);
  };
  robot(1.0, 0.75, 0.0, RobotState::Searching, 0.8, false);
  robot(1.5, 1.1, 2.0, RobotState::Retreating, 0.4, true);
  robot(1.5, 0.4, -1.0, RobotState::Lost, 0.0, false);
  ResourceSnapshot q;
  q.position = {1.75, 0.75, 0.05};
  s.resources.push_back(q);
  q.position = {0.95, 1.25, 0.05};
  s.resources.push_back(q);
  q.carried = true;
  q.position = s.robots[1].position;
  s.resources.push_back(q);
  return s;
}

cv::Vec3b pixel(const cv::Mat& img, const Eigen::Vector2d& p) {
  return img.at<cv::Vec3b>(int(p.y()), int(p.x()));
}

cv::Vec3b expected_bgr(const Eigen::Vector4f& c) {
  return {uchar(std::lround(255 * c[2])), uchar(std::lround(255 * c[1])), uchar(std::lround(255 * c[0]))};
}

int max_abs_diff(cv::Vec3b a, cv::Vec3b b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
  return d;
}

TEST(Gl, ContextIsLlvmpipeWithoutDisplay) {
  ASSERT_TRUE(kNoDisplay);
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
  GlRenderer gl(64, 48, 4);
  EXPECT_NE(gl.gl_renderer().find("llvmpipe"), std::string::npos) << gl.gl_renderer();
  EXPECT_DOUBLE_EQ(gl.supersample(), 2.0);
  GlRenderer ms(64, 48, 4, Antialias::MultisampleFbo);
  EXPECT_TRUE(ms.samples() >= 2 || ms.supersample() >= 2);
}

TEST(Gl, BothAntialiasModesAgree) {
  // the same scene through the multisample FBO and through supersampling: nearly the same image
  const RunConfig cfg = small_arena();
  Scene scene;
  build_scene(cfg, small_snapshot(), 320, 240, scene);
  GlRenderer ss(320, 240, 4), ms(320, 240, 4, Antialias::MultisampleFbo);
  const cv::Mat a = ss.render(scene).clone(), b = ms.render(scene).clone();
  const cv::Scalar d = cv::mean(cv::abs(a - b) + cv::abs(b - a));
  EXPECT_LT((d[0] + d[1] + d[2]) / 3.0, 2.0);
  GlRenderer two(320, 240, 2);  // 2 samples per pixel: 1.41x per axis
  EXPECT_NEAR(two.supersample(), std::sqrt(2.0), 1e-12);
  const cv::Mat c = two.render(scene).clone();
  ASSERT_EQ(c.size(), a.size());
  const cv::Scalar d2 = cv::mean(cv::abs(a - c) + cv::abs(c - a));
  EXPECT_LT((d2[0] + d2[1] + d2[2]) / 3.0, 3.0);
  GlRenderer none(320, 240, 1);
  EXPECT_DOUBLE_EQ(none.supersample(), 1.0);
  EXPECT_EQ(none.samples(), 0);
}

TEST(Gl, ColoursAtProjectedPixels) {
  const RunConfig cfg = small_arena();
  const Snapshot snap = small_snapshot();
  const int W = 640, H = 480;
  GlRenderer gl(W, H, 4);
  Scene scene;
  build_scene(cfg, snap, W, H, scene);
  scene.overlay.clear();
  scene.legend = false;
  const cv::Mat& img = gl.render(scene);
  ASSERT_EQ(img.cols, W);
  ASSERT_EQ(img.rows, H);
  cv::imwrite((out_dir("pixels") / "actual.png").string(), img);
  const Camera& cam = scene.camera;
  const double r = cfg.robot.radius;
  const double top = cfg.robot.height * 0.86;  // m, the LED ring's top face height

  // the LED ring's top face, halfway across the ring, beside the turret cap: the state colour
  // exactly (LEDs are emissive)
  const auto led_px = [&](int i) {
    const Eigen::Vector3d p = snap.robots[size_t(i)].position;
    return project(cam, {p.x(), p.y() + 0.72 * r, top}, W, H);
  };
  EXPECT_LE(max_abs_diff(pixel(img, led_px(0)), expected_bgr(led_color(RobotState::Searching))), 3);
  EXPECT_LE(max_abs_diff(pixel(img, led_px(1)), expected_bgr(led_color(RobotState::Retreating))), 3);
  // the lost robot: LEDs off, dark grey all over
  const cv::Vec3b dead = pixel(img, led_px(2));
  const cv::Vec3b dead_turret = pixel(img, project(cam, snap.robots[2].position + Eigen::Vector3d(0, 0, 0.5), W, H));
  for (const cv::Vec3b& d : {dead, dead_turret}) {
    EXPECT_LT(std::max({d[0], d[1], d[2]}), 70) << d;
    EXPECT_LE(std::max({d[0], d[1], d[2]}) - std::min({d[0], d[1], d[2]}), 4) << d;  // grey
  }

  // a free resource (lit orange: red > green > blue), the nest (yellowish), the floor (grey)
  const cv::Vec3b res = pixel(img, project(cam, {1.75, 0.75, 0.1}, W, H));
  EXPECT_GT(res[2], res[1] + 30);
  EXPECT_GT(res[1], res[0] + 20);
  const cv::Vec3b nest = pixel(img, project(cam, {0.4, 0.3, 0.0}, W, H));
  EXPECT_GT(nest[2], nest[0] + 60);
  EXPECT_GT(nest[1], nest[0] + 40);
  const cv::Vec3b floor = pixel(img, project(cam, {1.25, 0.25, 0.0}, W, H));
  EXPECT_LT(max_abs_diff(floor, {floor[1], floor[1], floor[1]}), 12);
  EXPECT_GT(floor[1], 60);
  // the carried cube, in front of the retreating robot's gripper
  const SbotModel m{cfg.robot.radius, cfg.robot.height};
  const Eigen::Vector3d g = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()) * m.gripper_point(0.1);
  const cv::Vec3b carried = pixel(img, project(cam, snap.robots[1].position + Eigen::Vector3d(g.x(), g.y(), 0.1), W, H));
  EXPECT_GT(carried[2], carried[0] + 50) << carried;
  // the background outside the walls
  const cv::Vec3b bg = img.at<cv::Vec3b>(2, 2);
  EXPECT_LE(max_abs_diff(bg, expected_bgr({0.16f, 0.17f, 0.20f, 1})), 2);
}

TEST(Gl, GoldenImage) {
  const RunConfig cfg = [] {
    RunConfig c = small_arena();
    c.render.camera = "overview";
    return c;
  }();
  const int W = 160, H = 120;
  GlRenderer gl(W, H, 4);
  Scene scene;
  build_scene(cfg, small_snapshot(), W, H, scene);
  const cv::Mat& img = gl.render(scene);
  const fs::path golden = fs::path(BATTSWARM_SOURCE_DIR) / "tests/render/golden/small_overview.png";
  const fs::path actual = out_dir("golden") / "small_overview_actual.png";
  cv::imwrite(actual.string(), img);
  if (std::getenv("BATTSWARM_UPDATE_GOLDEN")) {
    fs::create_directories(golden.parent_path());
    ASSERT_TRUE(cv::imwrite(golden.string(), img));
  }
  const cv::Mat ref = cv::imread(golden.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(ref.empty()) << golden << " missing; run with BATTSWARM_UPDATE_GOLDEN=1 once";
  ASSERT_EQ(ref.size(), img.size());
  const cv::Scalar mad = cv::mean(cv::abs(cv::Mat(ref) - img) + cv::abs(cv::Mat(img) - ref));
  const double mean_abs = (mad[0] + mad[1] + mad[2]) / 3.0;
  std::printf("golden: mean absolute difference %.3f\n", mean_abs);
  EXPECT_LT(mean_abs, 0.6) << "mean absolute difference " << mean_abs << "; actual image: " << actual;
  // and the comparison is not vacuous: a robot moved by 20 cm changes the picture
  Snapshot moved = small_snapshot();
  moved.robots[0].position.x() += 0.2;
  build_scene(cfg, moved, W, H, scene);
  const cv::Mat& img2 = gl.render(scene);
  const cv::Scalar d2 = cv::mean(cv::abs(cv::Mat(ref) - img2) + cv::abs(cv::Mat(img2) - ref));
  EXPECT_GT(d2[0] + d2[1] + d2[2], 0.0);
  EXPECT_GT(cv::norm(ref, img2, cv::NORM_INF), 60.0);
}

TEST(Gl, OverlayStaysProportionalToHeight) {
  // the text box grows with the image height: its dark area covers the same fraction
  const RunConfig cfg = small_arena();
  double frac[2];
  int k = 0;
  for (int h : {360, 1080}) {
    cv::Mat img(h, h * 16 / 9, CV_8UC3, cv::Scalar(200, 200, 200));
    draw_overlay(img, overlay_lines(cfg, small_snapshot()), false);
    cv::Mat dark;
    cv::inRange(img, cv::Scalar(0, 0, 0), cv::Scalar(100, 100, 100), dark);
    frac[k++] = double(cv::countNonZero(dark)) / double(img.total());
  }
  EXPECT_GT(frac[0], 0.01);
  EXPECT_NEAR(frac[0], frac[1], 0.25 * frac[1]);
}

TEST(Gl, VideoAndStillsFromLiveRenderer) {
  RunConfig cfg = small_arena();
  cfg.render.video = true;
  cfg.render.width = 160;
  cfg.render.height = 120;
  cfg.render.fps = 10;
  cfg.render.stride_s = 0.5;
  cfg.render.frames_at_s = {2.3, 1.0};
  cfg.render.dir = "media";
  const fs::path run = out_dir("video");
  Snapshot s = small_snapshot();
  int frames_expected = 0;
  {
    LiveRenderer live(cfg, run);
    double next = 0;
    // 5 Hz ticks over 4.8 s: a frame at the first tick at or after each 0.5 s
    for (int tick = 0; tick <= 24; ++tick) {
      s.time_s = tick * 0.2;
      s.robots[0].position.x() = 0.5 + 0.04 * tick;
      if (s.time_s >= next - 1e-9) {
        ++frames_expected;
        next += 0.5;
        while (next <= s.time_s + 1e-9) next += 0.5;
      }
      if (live.due(s.time_s)) live.add(s);
    }
    live.finish();
    live.verify_video();
    EXPECT_EQ(live.frames_written(), frames_expected);
    EXPECT_EQ(live.stills_written(), 2);
    EXPECT_FALSE(fs::exists(run / "media" / "video.mp4")) << "staged until commit()";
    live.commit();
  }
  EXPECT_EQ(frames_expected, 10);
  const fs::path video = run / "media" / "video.mp4";
  ASSERT_TRUE(fs::exists(video));
  EXPECT_TRUE(fs::exists(run / "media" / "frame_000001.00.png"));
  EXPECT_TRUE(fs::exists(run / "media" / "frame_000002.30.png"));
  const cv::Mat still = cv::imread((run / "media" / "frame_000001.00.png").string());
  EXPECT_EQ(still.cols, 160);
  EXPECT_EQ(still.rows, 120);

  cv::VideoCapture cap(video.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(int(cap.get(cv::CAP_PROP_FRAME_WIDTH)), 160);
  EXPECT_EQ(int(cap.get(cv::CAP_PROP_FRAME_HEIGHT)), 120);
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 10.0, 1e-6);
  const int fourcc = int(cap.get(cv::CAP_PROP_FOURCC));
  const std::string cc{char(fourcc & 255), char((fourcc >> 8) & 255), char((fourcc >> 16) & 255),
                       char((fourcc >> 24) & 255)};
  EXPECT_TRUE(cc == "avc1" || cc == "h264" || cc == "H264") << cc;
  int decoded = 0;
  cv::Mat f;
  while (cap.read(f)) ++decoded;
  EXPECT_EQ(decoded, frames_expected);
  EXPECT_EQ(int(cap.get(cv::CAP_PROP_FRAME_COUNT)), frames_expected);

  // ffprobe, when installed, agrees on codec and frame count
  const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                          "stream=codec_name,nb_read_frames -of csv=p=0 '" + video.string() + "' 2>/dev/null";
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char line[128] = {0};
    const bool got = std::fgets(line, sizeof line, p) != nullptr;
    pclose(p);
    if (got) {
      EXPECT_EQ(std::string(line), "h264," + std::to_string(frames_expected) + "\n");
    }
  }
}

// The stills' PNG (Cairo's writer) read back by an independent decoder (OpenCV's imgcodecs):
// every pixel and channel as written, in an odd size whose rows Cairo pads
TEST(Gl, StillPngReadsBackExactlyInItsChannels) {
  cv::Mat bgr(37, 53, CV_8UC3);
  cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(256));
  bgr.at<cv::Vec3b>(0, 0) = cv::Vec3b(255, 0, 0);  // pure blue, stored B first
  std::vector<unsigned char> png;
  ASSERT_TRUE(encode_png(bgr, png));
  const cv::Mat back = cv::imdecode(png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_8UC3);  // RGB, no alpha
  ASSERT_EQ(back.size(), bgr.size());
  EXPECT_EQ(cv::norm(back, bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0));
  EXPECT_FALSE(encode_png(cv::Mat(4, 4, CV_8UC1), png));  // not a BGR image
}

TEST(Gl, UnknownCameraFailsBeforeRendering) {
  RunConfig cfg = small_arena();
  cfg.render.camera = "fisheye";
  EXPECT_THROW(LiveRenderer(cfg, out_dir("badcam")), std::invalid_argument);
}

}  // namespace
}  // namespace battswarm
