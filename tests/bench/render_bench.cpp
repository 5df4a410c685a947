// Render speed: frames/s for scene build + GL draw + read-back + overlay (+ H.264 encode), at
// 1280x720 and 1920x1080 with 16 and 256 robots. Target (issue 6): 256 robots with encoding,
// >= 30 frames/s at 720p and >= 15 at 1080p on a 2-core machine.
#include <cstdlib>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/videoio.hpp>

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

// Scene + GL + read-back + overlay, no encoding.
void BM_RenderFrame(benchmark::State& state) {
  RunConfig cfg = bench_config(state);
  Snapshot snap = demo_snapshot(cfg, int(state.range(2)));
  GlRenderer gl(cfg.render.width, cfg.render.height, cfg.render.msaa);
  Scene scene;
  int frame = 0;
  for (auto _ : state) {
    step(snap, frame++);
    build_scene(cfg, snap, cfg.render.width, cfg.render.height, scene);
    benchmark::DoNotOptimize(gl.render(scene).data);
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["supersample"] = gl.supersample();
}

// The whole live path: LiveRenderer::add, i.e. scene + GL + read-back + overlay + H.264 encode.
void BM_RenderEncode(benchmark::State& state) {
  RunConfig cfg = bench_config(state);
  cfg.render.video = true;
  cfg.render.stride_s = 0.5;
  const char* dir = std::getenv("BATTSWARM_BENCH_DIR");
  const std::filesystem::path out = std::filesystem::path(dir ? dir : ".") / "render_bench_out";
  Snapshot snap = demo_snapshot(cfg, int(state.range(2)));
  int frame = 0;
  {
    LiveRenderer live(cfg, out);
    for (auto _ : state) {
      step(snap, frame++);
      live.add(snap);
    }
    live.finish();  // flushes the encoder's delayed frames: part of the cost
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(out);
}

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

}  // namespace
}  // namespace battswarm
