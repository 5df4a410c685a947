// battswarm render RUN_DIR [key=value ...]: re-renders a recorded run from RUN_DIR/config.yaml
// and RUN_DIR/trajectory.bin, without simulating. Bare render keys are shorthand: camera=top
// means render.camera=top.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.h"
#include "render/live_renderer.h"
#include "sim/config_yaml.h"
#include "sim/trajectory.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

// "camera=top" -> "render.camera=top" for every key of the render section.
std::string expand_shorthand(const std::string& arg) {
  static const char* const kRenderKeys[] = {"video", "camera", "follow_robot", "width", "height",
                                            "fps", "stride_s", "frames_at_s", "battery_bars",
                                            "msaa", "dir"};
  const size_t eq = arg.find('=');
  if (eq == std::string::npos) return arg;
  const std::string key = arg.substr(0, eq);
  for (const char* k : kRenderKeys)
    if (key == k) return "render." + arg;
  return arg;
}

int usage() {
  std::fprintf(stderr, "usage: battswarm render RUN_DIR [camera=top|overview|follow] [key=value ...]\n");
  return 2;
}

}  // namespace

int cmd_render(const Args& args) {
  if (args.empty() || args[0] == "-h" || args[0] == "--help") return usage();
  const fs::path run_dir = args[0];
  std::vector<std::string> overrides = {"render.video=true"};  // a later render.video=false wins
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i].find('=') == std::string::npos) {
      std::fprintf(stderr, "battswarm render: unexpected argument '%s' (expected key=value)\n", args[i].c_str());
      return usage();
    }
    overrides.push_back(expand_shorthand(args[i]));
  }
  const fs::path config_file = run_dir / "config.yaml";
  const fs::path traj_file = run_dir / "trajectory.bin";
  if (!fs::exists(config_file)) {
    std::fprintf(stderr, "battswarm render: %s: no such file (is %s a run folder?)\n",
                 config_file.c_str(), run_dir.c_str());
    return 2;
  }
  if (!fs::exists(traj_file)) {
    std::fprintf(stderr, "battswarm render: %s: no such file (record it with output.trajectory=true)\n",
                 traj_file.c_str());
    return 2;
  }
  RunConfig cfg;
  try {
    cfg = load_run_config(config_file.string(), overrides);
    parse_camera(cfg.render.camera);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm render: %s\n", e.what());
    return 2;
  }

  // stream the trajectory into the renderer; a bad record still leaves a playable video
  int exit_code = 0;
  int samples = 0;
  LiveRenderer live(cfg, run_dir);
  try {
    TrajectoryReader reader(traj_file);
    if (cfg.render.stride_s < reader.header().stride_s - 1e-9)
      std::fprintf(stderr,
                   "battswarm render: render.stride_s=%g is finer than the trajectory's %g s: one "
                   "frame per recorded sample\n",
                   cfg.render.stride_s, reader.header().stride_s);
    Snapshot snap;
    while (reader.next(snap)) {
      ++samples;
      if (live.due(snap.time_s)) live.add(snap);
    }
  } catch (const TrajectoryError& e) {
    std::fprintf(stderr, "battswarm render: %s\n", e.what());
    exit_code = 2;
  }
  live.finish();
  if (cfg.render.video)
    std::printf("%s: %d frames from %d samples (%s, %dx%d, %g fps)\n", live.video_path().c_str(),
                live.frames_written(), samples, cfg.render.camera.c_str(), cfg.render.width,
                cfg.render.height, cfg.render.fps);
  if (live.stills_written() > 0)
    std::printf("%s: %d stills\n", live.out_dir().c_str(), live.stills_written());
  if (samples == 0 && exit_code == 0) {
    std::fprintf(stderr, "battswarm render: %s: no samples\n", traj_file.c_str());
    exit_code = 1;
  }
  return exit_code;
}

}  // namespace battswarm
