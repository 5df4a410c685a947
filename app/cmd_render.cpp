// battswarm render RUN_DIR [key=value ...]: re-renders a recorded run from RUN_DIR/config.yaml
// and RUN_DIR/trajectory.bin, without simulating. Bare render keys are shorthand: camera=top
// means render.camera=top. The video and stills replace an earlier render's only when all of
// them are whole (LiveRenderer stages them); a stop signal ends it with nothing replaced.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/stop_signals.h"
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

// Bad input found once the trajectory is open (a still the recording does not reach): exit 2.
struct RenderRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A stop signal (SIGINT, SIGTERM, SIGHUP) while rendering.
struct RenderInterrupted : std::runtime_error {
  explicit RenderInterrupted(int sig)
      : std::runtime_error(std::string("interrupted by ") + signal_name(sig)), signal(sig) {}
  int signal;
};

void poll_stop() {
  if (const int sig = stop_signal()) throw RenderInterrupted(sig);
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
  // all of them are whole: a bad trajectory, a full disk or a signal leaves the earlier one
  const fs::path out_dir = render_output_dir(cfg, run_dir);
  install_stop_handlers();
  int samples = 0;
  try {
    // the header, the end record and their agreement with the config are checked before any
    // file is created; a file cut short fails here
    TrajectoryReader reader(traj_file, cfg);
    const double last = reader.end().last_time_s;
    for (size_t i = 0; i < cfg.render.frames_at_s.size(); ++i)
      if (cfg.render.frames_at_s[i] > last + 1e-9)
        throw RenderRefused("render.frames_at_s[" + std::to_string(i) + "]: a still after the end of the recording (got " +
                              format_double(cfg.render.frames_at_s[i]) + " s, expected <= " + format_double(last) +
                              " s, the last sample of " + traj_file.string() + ")");
    if (cfg.render.stride_s < reader.header().stride_s - 1e-9)
      std::fprintf(stderr,
                   "battswarm render: render.stride_s=%g is finer than the trajectory's %g s: one "
                   "frame per recorded sample\n",
                   cfg.render.stride_s, reader.header().stride_s);
    poll_stop();
    LiveRenderer live(cfg, run_dir);
    Snapshot snap;
    while (reader.next(snap)) {
      poll_stop();
      ++samples;
      if (live.due(snap.time_s)) live.add(snap);
    }
    live.finish();
    if (cfg.render.video) live.verify_video();
    poll_stop();
    live.commit();
    if (cfg.render.video)
      std::printf("%s: %d frames from %d samples (%s, %dx%d, %g fps)\n", live.video_path().c_str(),
                  live.frames_written(), samples, cfg.render.camera.c_str(), cfg.render.width,
                  cfg.render.height, cfg.render.fps);
    if (live.stills_written() > 0)
      std::printf("%s: %d stills\n", live.out_dir().c_str(), live.stills_written());
  } catch (const RenderInterrupted& e) {
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), out_dir.c_str());
    return stopped_exit_code(e.signal);
  } catch (const TrajectoryError& e) {
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), out_dir.c_str());
    return 2;
  } catch (const RenderRefused& e) {
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), out_dir.c_str());
    return 2;
  } catch (const std::exception& e) {
    // a write cut by the signal fails as such: the signal is what happened
    if (const int sig = stop_signal()) {
      std::fprintf(stderr, "battswarm render: interrupted by %s; nothing rendered (%s left as it was)\n",
                   signal_name(sig), out_dir.c_str());
      return stopped_exit_code(sig);
    }
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), out_dir.c_str());
    return 1;
  }
  return 0;
}

}  // namespace battswarm
