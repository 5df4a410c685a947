// battswarm render RUN_DIR [key=value ...]: re-renders a recorded run from RUN_DIR/config.yaml
// and RUN_DIR/trajectory.bin, without simulating. Bare render keys are shorthand: camera=top
// means render.camera=top. The video and stills replace an earlier render's only when all of
// them are whole (see LiveRenderer's temp_tag).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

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
  std::vector<std::string> overrides;
  bool video_given = false;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i].find('=') == std::string::npos) {
      std::fprintf(stderr, "battswarm render: unexpected argument '%s' (expected key=value)\n", args[i].c_str());
      return usage();
    }
    overrides.push_back(expand_shorthand(args[i]));
    video_given = video_given || overrides.back().rfind("render.video=", 0) == 0;
  }
  // a video unless render.video=false is given; added last, so that errors number the user's
  // overrides as given (<override>:1 is the first after RUN_DIR)
  if (!video_given) overrides.push_back("render.video=true");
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
  if (!cfg.render.video && cfg.render.frames_at_s.empty()) {
    std::fprintf(stderr, "battswarm render: nothing to render (render.video=false and no render.frames_at_s)\n");
    return 2;
  }

  // the new files are staged under temporary names and replace the earlier render only once
  // all of them are whole: a bad trajectory or a full disk leaves the earlier one as it was
  const fs::path out_dir = render_output_dir(cfg, run_dir);
  int samples = 0;
  try {
    TrajectoryReader reader(traj_file);  // a bad header fails before any file is created
    if (cfg.render.stride_s < reader.header().stride_s - 1e-9)
      std::fprintf(stderr,
                   "battswarm render: render.stride_s=%g is finer than the trajectory's %g s: one "
                   "frame per recorded sample\n",
                   cfg.render.stride_s, reader.header().stride_s);
    LiveRenderer live(cfg, run_dir, ".tmp-" + std::to_string(::getpid()));
    Snapshot snap;
    while (reader.next(snap)) {
      ++samples;
      if (live.due(snap.time_s)) live.add(snap);
    }
    if (samples == 0) throw TrajectoryError(traj_file.string() + ": no samples");
    live.finish();
    if (cfg.render.video) live.verify_video();
    live.commit();
    if (cfg.render.video)
      std::printf("%s: %d frames from %d samples (%s, %dx%d, %g fps)\n", live.video_path().c_str(),
                  live.frames_written(), samples, cfg.render.camera.c_str(), cfg.render.width,
                  cfg.render.height, cfg.render.fps);
    if (live.stills_written() > 0)
      std::printf("%s: %d stills\n", live.out_dir().c_str(), live.stills_written());
  } catch (const TrajectoryError& e) {
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), out_dir.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), out_dir.c_str());
    return 1;
  }
  return 0;
}

}  // namespace battswarm
