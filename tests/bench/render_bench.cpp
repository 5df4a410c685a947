// Render speed: frames/s for scene build + GL draw + read-back + overlay (+ H.264 encode), at
// 1280x720 and 1920x1080 with 16 and 256 robots. Targets (issue 20), 256 robots with H.264 on
// 2 cores: 60 frames/s at 720p and 30 at 1080p for one run (about 33 and 66 ms of CPU a frame),
// 30 at 720p for a two-run comparison with its strip.
#include <stdlib.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/videoio.hpp>

#include "app/run_simulation.h"
#include "render/av_encoder.h"
#include "render/chart_strip.h"
#include "render/compose.h"
#include "render/demo_scene.h"
#include "render/gl_osmesa.h"
#include "render/live_renderer.h"
#include "render/scene.h"
#include "sim/config_yaml.h"
#include "sim/trajectory.h"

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

// A recorded run, made once per process and kept in memory: what `battswarm render RUN`
// replays. configs/paper.yaml, planar, seed 0, 240 s, a trajectory sample every 0.5 s (481),
// the strip's curves read back from its folder as `render` reads them.
struct Recording {
  RunConfig cfg;
  std::vector<Snapshot> samples;
  RunSeries series;
};

const Recording& recording(const std::string& method, int robots) {
  static std::map<std::pair<std::string, int>, Recording> made;
  if (const auto it = made.find({method, robots}); it != made.end()) return it->second;
  Recording rec;  // kept only once whole
  rec.cfg = load_run_config(BATTSWARM_SOURCE_DIR "/configs/paper.yaml",
                            {"method=" + method, "swarm.size=" + std::to_string(robots), "seed=0",
                             "stop.time_limit_s=240", "output.trajectory=true"});
  const char* base = std::getenv("BATTSWARM_BENCH_DIR");
  const std::filesystem::path parent = base ? std::filesystem::path(base) : std::filesystem::temp_directory_path();
  std::string tmpl = (parent / "render_bench_rec.XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error(tmpl + ": cannot create a folder");
  struct Gone {  // the run's folder goes however this ends
    std::filesystem::path dir;
    ~Gone() { std::error_code ec; std::filesystem::remove_all(dir, ec); }
  } gone{tmpl};
  const std::filesystem::path dir = gone.dir / "run";
  run_simulation(rec.cfg, dir, RunOptions{});
  rec.samples = read_trajectory(dir / "trajectory.bin");
  rec.series = read_run_series(dir, rec.cfg, rec.cfg.render.follow_robot, 0, rec.samples.back().time_s);
  return made.emplace(std::make_pair(method, robots), std::move(rec)).first->second;
}

// Sample k of a recording played forwards, then backwards, then forwards again, so that every
// frame moves as much as a real one (no jump back to the start) and the clock keeps going.
Snapshot recorded_frame(const Recording& rec, int64_t k, double stride_s) {
  const int64_t n = int64_t(rec.samples.size()), period = 2 * (n - 1);
  int64_t i = k % period;
  if (i >= n) i = period - i;
  Snapshot s = rec.samples[size_t(i)];
  s.time_s = double(k) * stride_s;
  return s;
}

// `panels` runs composed and encoded (Compositor + LiveRenderer::add_frame), as `render` does:
// each panel a recorded run of `robots` (baseline, then Null-informed) with its trails, its
// followed robot and its curves in the chart strip, replayed at the recordings' 0.5 s stride.
void compose_encode(benchmark::State& state, int n_panels) {
  const RunConfig size = bench_config(state);
  const char* methods[] = {"baseline", "null"};
  // one run: the Null-informed run `scripts/render-end-to-end.sh` renders
  std::vector<const Recording*> recs;
  for (int i = 0; i < n_panels; ++i) recs.push_back(&recording(methods[n_panels == 1 ? 1 : i], int(state.range(2))));
  const RunConfig& cfg0 = recs[0]->cfg;
  const double stride = cfg0.render.stride_s, end_s = recs[0]->samples.back().time_s;
  std::vector<RunSeries> series;
  std::vector<PanelSpec> panels(static_cast<size_t>(n_panels));
  for (int i = 0; i < n_panels; ++i) {
    PanelSpec& p = panels[size_t(i)];
    p.cfg = recs[size_t(i)]->cfg;
    p.cfg.render.width = size.render.width;
    p.cfg.render.height = size.render.height;
    p.cfg.render.msaa = size.render.msaa;
    p.label = panel_label(p.cfg);
    p.color = panel_color(i);
    RunSeries s = recs[size_t(i)]->series;
    s.label = p.label;
    s.color = p.color;
    s.dash = i;
    series.push_back(std::move(s));
  }
  RunConfig cfg = panels[0].cfg;
  cfg.render.video = true;
  ComposeOptions opt;
  opt.width = cfg.render.width;
  opt.height = cfg.render.height;
  opt.msaa = cfg.render.msaa;
  opt.trail_s = 5;
  opt.highlight = true;
  const Layout lay = make_layout(n_panels, opt.width, opt.height, true, true);
  Compositor comp(panels, opt, std::make_unique<ChartStrip>(series, 0, end_s, lay.strip.width, lay.strip.height));
  const char* dir = std::getenv("BATTSWARM_BENCH_DIR");
  const std::filesystem::path out = std::filesystem::path(dir ? dir : ".") / "render_bench_out";
  int frame = 0;
  const double cpu0 = process_cpu_s();
  {
    LiveRenderer live(cfg, out, VideoOutput{out / "cmp.mp4", true, -1, {}, {}});
    // pipelined as `render` does: frame k drawn while frame k-1 is finished and encoded
    double pushed_t = 0;
    std::vector<Snapshot> snaps(static_cast<size_t>(n_panels));
    std::vector<const Snapshot*> shown;
    for (const Snapshot& s : snaps) shown.push_back(&s);
    const std::vector<bool> ended(size_t(n_panels), false);
    for (auto _ : state) {
      for (int i = 0; i < n_panels; ++i) snaps[size_t(i)] = recorded_frame(*recs[size_t(i)], frame, stride);
      ++frame;
      if (const cv::Mat* done = comp.push(std::fmod(snaps[0].time_s, end_s), shown, ended))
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

// A two-run comparison with its chart strip, as `render A B -o`: baseline and Null-informed runs.
void BM_RenderCompare(benchmark::State& state) { compose_encode(state, 2); }
// One run as `battswarm render RUN` draws it (trails, the followed robot, its header and the
// strip), of the recording scripts/render-end-to-end.sh renders (256 Null-informed robots, 240 s):
// the end-to-end render's like-for-like benchmark, where BM_RenderEncode is `run`'s video. Until
// 2026-12-18 its robots only jittered in place (demo_snapshot), which x264 and the trails found
// cheaper than a real run's moving robots (docs/render.md).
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
