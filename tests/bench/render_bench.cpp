// Render speed: frames/s for scene build + GL draw + read-back + overlay (+ H.264 encode), at
// 1280x720 and 1920x1080 with 16 and 256 robots. Targets (issue 20), 256 robots with H.264 on
// 2 cores: 60 frames/s at 720p and 30 at 1080p for one run (about 33 and 66 ms of CPU a frame),
// 30 at 720p for a two-run comparison with its strip.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/videoio.hpp>

#include "render/av_encoder.h"
#include "render/chart_strip.h"
#include "render/compose.h"
#include "render/demo_scene.h"
#include "render/gl_osmesa.h"
#include "render/live_renderer.h"
#include "render/scene.h"

namespace battswarm {
namespace {

RunConfig bench_config(const benchmark::State& state) {
  RunConfig cfg;
  cfg.method = "well";
  cfg.render.width = int(state.range(0));
  cfg.render.height = int(state.range(1));
  cfg.render.camera = "overview";
  cfg.render.msaa = int(state.range(3));
  return cfg;
}

// Robots move a little every frame so nothing is cached between frames.
void step(Snapshot& s, int frame) {
  for (size_t i = 0; i < s.robots.size(); ++i)
    s.robots[i].position.x() += ((frame + int(i)) % 2 ? 0.01 : -0.01);
  s.time_s += 0.5;
}

// CPU seconds of the whole process (every thread: llvmpipe's, the encoder's, x264's), so
// ratios hold on a shared machine where wall time does not.
double process_cpu_s() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Scene + GL + read-back + overlay, no encoding.
void BM_RenderFrame(benchmark::State& state) {
  RunConfig cfg = bench_config(state);
  Snapshot snap = demo_snapshot(cfg, int(state.range(2)));
  GlRenderer gl(cfg.render.width, cfg.render.height, cfg.render.msaa);
  Scene scene;
  int frame = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    step(snap, frame++);
    build_scene(cfg, snap, cfg.render.width, cfg.render.height, scene);
    benchmark::DoNotOptimize(gl.render(scene).data);
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1000.0 * (process_cpu_s() - cpu0) / double(std::max(1, frame));
  state.counters["supersample"] = gl.supersample();
}

// The whole live path: LiveRenderer::add, i.e. scene + GL + read-back + overlay + H.264 encode
// (two frames at once: one drawn while the one before it is finished and encoded).
void BM_RenderEncode(benchmark::State& state) {
  RunConfig cfg = bench_config(state);
  cfg.render.video = true;
  cfg.render.stride_s = 0.5;
  const char* dir = std::getenv("BATTSWARM_BENCH_DIR");
  const std::filesystem::path out = std::filesystem::path(dir ? dir : ".") / "render_bench_out";
  Snapshot snap = demo_snapshot(cfg, int(state.range(2)));
  int frame = 0;
  const double cpu0 = process_cpu_s();
  {
    LiveRenderer live(cfg, out);
    for (auto _ : state) {
      step(snap, frame++);
      live.add(snap);
    }
    live.finish();  // flushes the encoder's delayed frames: part of the cost
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1000.0 * (process_cpu_s() - cpu0) / double(std::max(1, frame));
  std::filesystem::remove_all(out);
}

// H.264 alone on two alternating rendered frames: OpenCV's writer (x264 at its default preset,
// what the video used before) against libx264 through libavcodec (preset veryfast, CRF 23).
void BM_EncodeOnly(benchmark::State& state) {
  RunConfig cfg = bench_config(state);
  Snapshot snap = demo_snapshot(cfg, int(state.range(2)));
  GlRenderer gl(cfg.render.width, cfg.render.height, cfg.render.msaa);
  Scene scene;
  cv::Mat frames[2];
  for (cv::Mat& f : frames) {
    step(snap, 1);
    build_scene(cfg, snap, cfg.render.width, cfg.render.height, scene);
    gl.render(scene).copyTo(f);
  }
  const char* dir = std::getenv("BATTSWARM_BENCH_DIR");
  const std::filesystem::path out = std::filesystem::path(dir ? dir : ".") / "render_bench_encode.mp4";
  const bool libav = state.range(4) == 1;
  const double cpu0 = process_cpu_s();
  int64_t n = 0;
  {
    cv::VideoWriter cvw;
    std::unique_ptr<AvEncoder> av;
    if (libav) av = std::make_unique<AvEncoder>(out, out, cfg.render.width, cfg.render.height, 30, AvEncoderOptions{});
    else cvw.open(out.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), 30, frames[0].size(), true);
    for (auto _ : state) {
      if (av) av->write(frames[n % 2]);
      else cvw.write(frames[n % 2]);
      ++n;
    }
    if (av) av->close();
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1000.0 * (process_cpu_s() - cpu0) / double(std::max<int64_t>(1, n));
  std::filesystem::remove(out);
}

// `panels` runs composed and encoded (Compositor + LiveRenderer::add_frame), as `render` does:
// each panel of `robots` with trails and the followed robot, the chart strip over 1000 s of curves.
void compose_encode(benchmark::State& state, int n_panels) {
  RunConfig cfg = bench_config(state);
  cfg.render.video = true;
  std::vector<Snapshot> snaps(size_t(n_panels), demo_snapshot(cfg, int(state.range(2))));
  std::vector<RunSeries> series(static_cast<size_t>(n_panels));
  std::vector<PanelSpec> panels(static_cast<size_t>(n_panels));
  for (int i = 0; i < n_panels; ++i) {
    RunSeries& s = series[size_t(i)];
    s.label = panels[size_t(i)].label = i ? "null, 256 robots, seed 0" : "baseline, 256 robots, seed 0";
    s.color = panels[size_t(i)].color = panel_color(i);
    s.dash = i;
    s.swarm = int(state.range(2));
    s.end_s = 1000;
    for (int k = 0; k <= 2000; ++k) {
      const double t = 0.5 * k;
      s.t.push_back(t);
      s.r.push_back(t / 1000.0);
      std::array<int, kNumStates> n{};
      n[0] = s.swarm / 2 + (k % 7);
      n[2] = s.swarm / 4;
      n[3] = s.swarm - n[0] - n[2];
      s.states.push_back(n);
      s.battery.push_back(0.5 + 0.4 * std::sin(t / 50));
      s.eu.push_back(0.8);
      s.energy_t.push_back(t);
      s.energy.push_back(s.swarm * (1 + t / 500));
    }
    panels[size_t(i)].cfg = cfg;
  }
  ComposeOptions opt;
  opt.width = cfg.render.width;
  opt.height = cfg.render.height;
  opt.msaa = cfg.render.msaa;
  opt.trail_s = 5;
  opt.highlight = true;
  const Layout lay = make_layout(n_panels, opt.width, opt.height, true, true);
  Compositor comp(panels, opt, std::make_unique<ChartStrip>(series, 0, 1000, lay.strip.width, lay.strip.height));
  const char* dir = std::getenv("BATTSWARM_BENCH_DIR");
  const std::filesystem::path out = std::filesystem::path(dir ? dir : ".") / "render_bench_out";
  int frame = 0;
  const double cpu0 = process_cpu_s();
  {
    LiveRenderer live(cfg, out, VideoOutput{out / "cmp.mp4", true, -1, {}, {}});
    // pipelined as `render` does: frame k drawn while frame k-1 is finished and encoded
    double pushed_t = 0;
    std::vector<const Snapshot*> shown;
    for (const Snapshot& s : snaps) shown.push_back(&s);
    const std::vector<bool> ended(size_t(n_panels), false);
    for (auto _ : state) {
      for (int i = 0; i < n_panels; ++i) step(snaps[size_t(i)], frame + i);
      ++frame;
      if (const cv::Mat* done = comp.push(std::fmod(snaps[0].time_s, 1000.0), shown, ended))
        live.add_frame(*done, pushed_t);
      pushed_t = snaps[0].time_s;
    }
    if (const cv::Mat* done = comp.flush()) live.add_frame(*done, pushed_t);
    live.finish();
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1000.0 * (process_cpu_s() - cpu0) / double(std::max(1, frame));
  std::filesystem::remove_all(out);
}

// A two-run comparison with its chart strip, as `render A B -o`.
void BM_RenderCompare(benchmark::State& state) { compose_encode(state, 2); }
// One run as `battswarm render RUN` draws it (trails, the followed robot, its header and the
// strip): the end-to-end render's like-for-like benchmark, where BM_RenderEncode is `run`'s video.
void BM_RenderOne(benchmark::State& state) { compose_encode(state, 1); }

// msaa 4 (the default) for every size; 2 and 1 at 256 robots to show what anti-aliasing costs.
void sizes(benchmark::internal::Benchmark* b) {
  for (int robots : {16, 256}) {
    b->Args({1280, 720, robots, 4});
    b->Args({1920, 1080, robots, 4});
  }
  for (int msaa : {2, 1}) {
    b->Args({1280, 720, 256, msaa});
    b->Args({1920, 1080, 256, msaa});
  }
  b->ArgNames({"w", "h", "robots", "msaa"})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
}

BENCHMARK(BM_RenderFrame)->Apply(sizes);
BENCHMARK(BM_RenderEncode)->Apply(sizes);
// encoder: 0 = OpenCV's writer (before), 1 = libavcodec (now)
BENCHMARK(BM_EncodeOnly)
    ->ArgNames({"w", "h", "robots", "msaa", "libav"})
    ->Args({1280, 720, 256, 4, 0})
    ->Args({1280, 720, 256, 4, 1})
    ->Args({1920, 1080, 256, 4, 0})
    ->Args({1920, 1080, 256, 4, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
// the compositor's cases: 256 robots a panel at 720p and 1080p, msaa 4
void composed_sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"w", "h", "robots", "msaa"})->Args({1280, 720, 256, 4})->Args({1920, 1080, 256, 4});
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
}
BENCHMARK(BM_RenderCompare)->Apply(composed_sizes);
BENCHMARK(BM_RenderOne)->Apply(composed_sizes);

}  // namespace
}  // namespace battswarm
