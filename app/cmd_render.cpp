// battswarm render RUN_DIR [RUN_DIR ...] [-o FILE] [--force] [key=value ...]: re-renders 1-4
// recorded runs (config.yaml + trajectory.bin) without simulating, side by side on one
// simulated clock, with a chart strip under them. Bare render keys are shorthand (camera=top
// means render.camera=top); from=, to=, speed=, crf=, strip=, trail_s= control the render
// itself. The video never replaces an existing file unless --force is given; every file is
// staged (LiveRenderer) and moved into place only when whole; a stop signal leaves nothing.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/batch_select.h"
#include "sim/nearest_name.h"
#include "app/commands.h"
#include "sim/message_text.h"
#include "app/stop_signals.h"
#include "render/chart_strip.h"
#include "render/compose.h"
#include "render/live_renderer.h"
#include "sim/config_yaml.h"
#include "sim/trajectory.h"
#include "sim/count_text.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

// render's own keys (parse_control), each with the value it takes and a doc line for its help
struct ControlKey {
  const char* key;
  const char* value;
  const char* doc;
};
const ControlKey kControl[] = {
    {"from", "S", "start of the window, simulated s (default: the recording's start)"},
    {"to", "S", "end of the window, simulated s (default: the recording's end)"},
    {"speed", "X", "simulated seconds per video second (default: render.stride_s x render.fps)"},
    {"crf", "N", "H.264 quality, 0 (lossless) to 51 (default: the encoder's)"},
    {"strip", "BOOL", "the chart strip under the panels (default: on for a video)"},
    {"trail_s", "S", "length of the robots' trails, s (default 5)"},
};
// the render.* keys, which render takes bare as shorthand (camera=top)
const std::vector<std::string>& render_shorthand() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (const ConfigKey& k : config_keys())
      if (k.path.rfind("render.", 0) == 0 && !k.is_section && k.path.find('.', 7) == std::string::npos)
        out.push_back(k.path.substr(7));
    return out;
  }();
  return keys;
}
std::vector<std::string> control_keys() {
  std::vector<std::string> out;
  for (const ControlKey& c : kControl) out.push_back(c.key);
  return out;
}

// "camera=top" -> "render.camera=top" for every key of the render section.
std::string expand_shorthand(const std::string& arg) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos) return arg;
  const std::string key = arg.substr(0, eq);
  for (const std::string& k : render_shorthand())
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
  std::fprintf(stderr,
               "battswarm render: no run folder given (usage: battswarm render RUN_DIR... | BATCH_DIR --where K=V,... "
               "--by KEY [-o FILE.mp4] [--force] [key=value ...]; battswarm render --help)\n");
  return 2;
}

// The render's own keys (not the run's config).
struct RenderControl {
  std::optional<double> from, to, speed;  // s, s, simulated s per video s
  int crf = -1;
  std::optional<bool> strip;
  std::optional<double> trail_s;
};

// Parses one of the render's own keys; false when `arg` is not one. Throws RenderRefused.
bool parse_control(const std::string& arg, RenderControl& c) {
  const size_t eq = arg.find('=');
  const std::string key = arg.substr(0, eq), val = arg.substr(eq + 1);
  const std::vector<std::string> keys = control_keys();
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) return false;  // the table says which keys exist
  const auto number = [&](double lo, double hi, const char* expected) {
    char* end = nullptr;
    const double v = std::strtod(val.c_str(), &end);
    if (val.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
      throw RenderRefused(key + ": not " + expected + " (got '" + val + "')");
    return v;
  };
  if (key == "from") c.from = number(0, 1e12, "a time in seconds >= 0");
  else if (key == "to") c.to = number(0, 1e12, "a time in seconds >= 0");
  else if (key == "speed") {
    c.speed = number(1e-6, 1e9, "a speed factor > 0 (simulated seconds per video second)");
    if (*c.speed <= 0) throw RenderRefused("speed: not a speed factor > 0 (got '" + val + "')");
  } else if (key == "crf") {
    const double v = number(0, 51, "a constant rate factor 0-51");
    if (v != std::floor(v)) throw RenderRefused("crf: not a whole number 0-51 (got '" + val + "')");
    c.crf = int(v);
  } else if (key == "trail_s") c.trail_s = number(0, 1e6, "a trail length in seconds >= 0");
  else if (key == "strip") {
    if (val != "true" && val != "false") throw RenderRefused("strip: not true or false (got '" + val + "')");
    c.strip = val == "true";
  } else {
    throw std::logic_error("parse_control: " + key + " is in kControl but not parsed");
  }
  return true;
}

// summary.csv's stop_reason, "" when unknown.
std::string stop_reason(const fs::path& run_dir) {
  std::ifstream in(run_dir / "summary.csv");
  std::string head, row;
  if (!std::getline(in, head) || !std::getline(in, row)) return "";
  size_t col = 0, start = 0;
  for (size_t pos = 0;; ++col) {
    const size_t comma = head.find(',', pos);
    if (head.substr(pos, comma - pos) == "stop_reason") break;
    if (comma == std::string::npos) return "";
    pos = comma + 1;
  }
  for (size_t i = 0; i < col; ++i) {
    start = row.find(',', start);
    if (start == std::string::npos) return "";
    ++start;
  }
  return row.substr(start, row.find(',', start) - start);
}

// A terminal progress line (frames, fps, ETA), rewritten in place; nothing when stderr is not
// a terminal, so logs stay quiet.
class FrameProgress {
 public:
  explicit FrameProgress(int total) : total_(total), tty_(::isatty(2) == 1), start_(std::chrono::steady_clock::now()) {}
  ~FrameProgress() { finish(); }
  // Ends the live line, so what follows starts on a line of its own.
  void finish() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
  }
  void update(int done) {
    if (!tty_) return;
    const double now = seconds();
    if (done < total_ && now - last_ < 0.25) return;
    last_ = now;
    const double fps = now > 0 ? done / now : 0;
    char eta[32] = "";
    if (fps > 0 && done < total_) std::snprintf(eta, sizeof eta, ", ETA %.0f s", (total_ - done) / fps);
    std::fprintf(stderr, "\rrender: %d/%d frames, %.1f fps%s\033[K", done, total_, fps, eta);
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  int total_;
  bool tty_, shown_ = false;
  std::chrono::steady_clock::time_point start_;
  double last_ = -1e9;
};

// One run being replayed: its reader and the sample shown at the clock.
struct Replay {
  fs::path dir;
  RunConfig cfg;
  std::unique_ptr<TrajectoryReader> reader;
  Snapshot cur, next;
  bool have_cur = false, have_next = false;
  double end_s = 0;
  // moves to the first sample at or after t (the last one after the end): a trajectory's
  // samples are the first ticks at or after each stride, so a frame on that stride shows its own
  void advance(double t) {
    if (!have_cur) {
      have_cur = reader->next(cur);
      have_next = have_cur && reader->next(next);
    }
    while (have_next && cur.time_s < t - 1e-9) {
      std::swap(cur, next);
      have_next = reader->next(next);
    }
  }
};

}  // namespace

int cmd_render(const Args& args) {
  if (args.empty() || args[0] == "-h" || args[0] == "--help") return usage();
  std::vector<fs::path> run_dirs;
  std::vector<std::string> overrides;
  fs::path out_file;
  bool force = false, video_given = false, where_given = false, by_given = false;
  std::string where, by;
  std::vector<std::string> labels;  // a batch's panels: "KEY=value" first
  RenderControl ctl;
  try {
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "-o") {
        if (i + 1 >= args.size()) throw RenderRefused("-o: expected a video file name (FILE.mp4)");
        out_file = args[++i];
        if (out_file.extension() != ".mp4") throw RenderRefused("-o " + out_file.string() + ": expected a file name ending in .mp4");
      } else if (a == "--force") {
        force = true;
      } else if (a == "--where" || a == "--by") {
        if (i + 1 >= args.size()) throw RenderRefused(a + ": expected " + (a == "--by" ? "a swept key" : "KEY=VALUE,..."));
        (a == "--by" ? by : where) = args[++i];
        (a == "--by" ? by_given : where_given) = true;
      } else if (!a.empty() && a[0] == '-') {
        std::fprintf(stderr, "battswarm render: unknown option '%s' (see battswarm render --help)%s\n", a.c_str(),
                     option_hint("render", a).c_str());
        return 2;
      } else if (a.find('=') == std::string::npos || fs::is_directory(a)) {
        // a folder is a run folder even with '=' in its name, as a batch's runs/<id> has
        run_dirs.push_back(a);
      } else if (!parse_control(a, ctl)) {
        // the trajectory was recorded under the run's own config: only how it is drawn may change
        if (const std::string o = expand_shorthand(a); o.rfind("render.", 0) != 0) {
          const std::vector<std::string> near = render_bare_keys();
          throw RenderRefused(message_text(a.substr(0, a.find('=')), 200) +
                              ": only render keys may change at render time (the run was recorded with its own " +
                              "config; expected render.KEY or one of " + [&] {
                                std::string s;
                                for (const std::string& k : near) s += (s.empty() ? "" : ", ") + k;
                                return s;
                              }() + ")" + did_you_mean(a.substr(0, a.find('=')), near));
        }
        overrides.push_back(expand_shorthand(a));
        video_given = video_given || overrides.back().rfind("render.video=", 0) == 0;
      }
    }
    if (run_dirs.empty()) throw RenderRefused("no run folder given");
    if (where_given || by_given) {
      // a batch folder: its finished runs matching --where, one panel per value of --by
      if (run_dirs.size() != 1) throw RenderRefused("--where and --by take one batch folder (got " + std::to_string(run_dirs.size()) + " folders)");
      const fs::path batch = run_dirs[0];
      std::vector<SelectedRun> sel;
      try {
        sel = select_runs(batch, where, "render");
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
      }
      if (sel.empty()) throw RenderRefused(batch.string() + ": no finished run matches --where " + where);
      if (by_given && !sel.empty() && !sel[0].values.count(by)) {
        std::vector<std::string> keys;
        for (const auto& [k, v] : sel[0].values) keys.push_back(k);
        const std::string near = nearest_name(by, keys);
        std::string list;
        for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
        throw RenderRefused("--by " + by + ": not a key of the batch (expected one of " + list + ")" +
                            (near.empty() ? "" : "; did you mean " + near + "?"));
      }
      run_dirs.clear();
      std::vector<std::string> seen;
      for (const SelectedRun& r : sel) {
        const std::string v = by_given ? r.values.at(by) : r.run_id;
        if (std::find(seen.begin(), seen.end(), v) != seen.end())
          throw RenderRefused("--where " + where + ": several runs have " + by + "=" + v + " (" + r.run_id +
                              ", ...): add terms to --where so that each value of --by is one run");
        seen.push_back(v);
        run_dirs.push_back(r.dir);
        labels.push_back(by_given ? by + "=" + v : r.run_id);
      }
      if (run_dirs.size() > 4)
        throw RenderRefused("--where " + where + ": " + std::to_string(run_dirs.size()) +
                            " runs match, at most 4 go side by side: add terms to --where");
    }
    if (run_dirs.size() > 4) throw RenderRefused("at most 4 runs side by side (got " + std::to_string(run_dirs.size()) + ")");
    if (run_dirs.size() > 1 && out_file.empty()) throw RenderRefused("a comparison of " + std::to_string(run_dirs.size()) + " runs needs -o FILE.mp4");
    if (ctl.from && ctl.to && *ctl.to <= *ctl.from)
      throw RenderRefused("to: not after from= (got from=" + format_double(*ctl.from) + ", to=" + format_double(*ctl.to) + ")");
  } catch (const RenderRefused& e) {
    std::fprintf(stderr, "battswarm render: %s\n", message_line(e.what()).c_str());
    return 2;
  }
  // a video unless render.video=false is given; added last, so that errors number the user's
  // overrides as given (<override>:1 is the first)
  if (!video_given) overrides.push_back("render.video=true");

  std::vector<Replay> runs(run_dirs.size());
  for (size_t i = 0; i < run_dirs.size(); ++i) {
    Replay& r = runs[i];
    r.dir = run_dirs[i];
    const fs::path config_file = r.dir / "config.yaml", traj_file = r.dir / "trajectory.bin";
    if (!fs::exists(config_file)) {
      std::fprintf(stderr, "battswarm render: %s: no such file (is %s a run folder?)\n", config_file.c_str(), r.dir.c_str());
      return 2;
    }
    if (!fs::exists(traj_file)) {
      std::fprintf(stderr, "battswarm render: %s: no such file (record it with output.trajectory=true)\n", traj_file.c_str());
      return 2;
    }
    // the stills are of the whole frame, on the first run's clock: the other runs' configs
    // need not reach them
    std::vector<std::string> own = overrides;
    if (i > 0) own.erase(std::remove_if(own.begin(), own.end(), [](const std::string& o) { return o.rfind("render.frames_at_s=", 0) == 0; }), own.end());
    try {
      r.cfg = load_run_config(config_file.string(), own);
      parse_camera(r.cfg.render.camera);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "battswarm render: %s\n", message_line(e.what()).c_str());
      return 2;
    }
  }
  RunConfig cfg = runs[0].cfg;  // the video's settings: the first run's, with the overrides
  const bool stills_given = std::any_of(overrides.begin(), overrides.end(),
                                        [](const std::string& o) { return o.rfind("render.frames_at_s=", 0) == 0; });
  // a comparison's stills are of the whole frame, beside the video, and only when asked for
  if (runs.size() > 1 && !stills_given) cfg.render.frames_at_s.clear();
  if (!cfg.render.video && cfg.render.frames_at_s.empty()) {
    std::fprintf(stderr, "battswarm render: nothing to render (render.video=false and no render.frames_at_s)\n");
    return 2;
  }
  const fs::path out_dir = render_output_dir(cfg, runs[0].dir);
  VideoOutput vout;
  vout.replace = force;
  vout.crf = ctl.crf;
  // beside the run's own video under a name of its own, unless -o says where
  vout.file = !out_file.empty() ? out_file : out_dir / ("render_" + cfg.render.camera + ".mp4");
  if (runs.size() > 1) {
    vout.stills_dir = vout.file.parent_path().empty() ? fs::path(".") : vout.file.parent_path();
    vout.stills_prefix = vout.file.stem().string() + "_";
  }
  const std::string left_as_is = out_file.empty() ? out_dir.string() : out_file.string();

  install_stop_handlers();
  int samples = 0;
  try {
    // the headers, end records and their agreement with the configs are checked before any
    // file is created; a file cut short fails here
    double last = 0;
    for (Replay& r : runs) {
      r.reader = std::make_unique<TrajectoryReader>(r.dir / "trajectory.bin", r.cfg);
      r.end_s = r.reader->end().last_time_s;
      last = std::max(last, r.end_s);
      if (cfg.render.stride_s < r.reader->header().stride_s - 1e-9 && !ctl.speed)
        std::fprintf(stderr,
                     "battswarm render: render.stride_s=%g is finer than the trajectory's %g s: frames repeat "
                     "recorded samples\n",
                     cfg.render.stride_s, r.reader->header().stride_s);
    }
    for (size_t i = 0; i < cfg.render.frames_at_s.size(); ++i)
      if (cfg.render.frames_at_s[i] > last + 1e-9)
        throw RenderRefused("render.frames_at_s[" + std::to_string(i) + "]: a still after the end of the recording (got " +
                            format_double(cfg.render.frames_at_s[i]) + " s, expected <= " + format_double(last) +
                            " s, the last sample of " + (runs[0].dir / "trajectory.bin").string() + ")");
    const double t0 = ctl.from.value_or(0.0);
    if (t0 > last + 1e-9)
      throw RenderRefused("from: after the end of the recording (got " + format_double(t0) + " s, expected <= " +
                          format_double(last) + " s)");
    const double t1 = std::min(ctl.to.value_or(last), last);
    // one frame per step of simulated time: speed / fps when a speed is given
    const double step = ctl.speed ? *ctl.speed / cfg.render.fps : cfg.render.stride_s;
    std::vector<double> times;
    for (int64_t k = 0;; ++k) {
      const double t = t0 + double(k) * step;
      if (t > t1 + 1e-9) break;
      times.push_back(t);
    }
    if (times.empty() || times.back() < t1 - 1e-9) times.push_back(t1);  // the window's end is shown
    poll_stop();

    // the chart strip's curves, read before the first frame
    const bool strip = ctl.strip.value_or(cfg.render.video);
    std::vector<PanelSpec> panels;
    std::vector<RunSeries> series;
    for (size_t i = 0; i < runs.size(); ++i) {
      PanelSpec p;
      p.cfg = runs[i].cfg;
      p.cfg.render.width = cfg.render.width;
      p.cfg.render.height = cfg.render.height;
      p.label = i < labels.size() && by_given ? labels[i] + ": " + panel_label(p.cfg) : panel_label(p.cfg);
      p.ended_note = stop_reason(runs[i].dir);
      p.color = panel_color(int(i));
      panels.push_back(p);
      if (strip) {
        RunSeries s = read_run_series(runs[i].dir, runs[i].cfg, runs[i].cfg.render.follow_robot, t0, t1);
        s.label = p.label;
        s.color = p.color;
        s.dash = int(i);
        series.push_back(std::move(s));
      }
      poll_stop();
    }
    ComposeOptions opt;
    opt.width = cfg.render.width;
    opt.height = cfg.render.height;
    opt.msaa = cfg.render.msaa;
    opt.trail_s = ctl.trail_s.value_or(5.0);
    opt.highlight = strip;  // the strip plots the followed robot's battery
    double finest = 1e300;
    for (const Replay& r : runs) finest = std::min(finest, r.reader->header().stride_s);
    opt.reuse_views = step < finest - 1e-9;  // frames repeat samples: draw each sample once
    std::unique_ptr<ChartStrip> chart;
    if (strip) {
      const Layout lay = make_layout(int(panels.size()), opt.width, opt.height, true, true);
      chart = std::make_unique<ChartStrip>(std::move(series), t0, t1, lay.strip.width, lay.strip.height);
    }
    Compositor comp(panels, opt, std::move(chart));

    LiveRenderer live(cfg, runs[0].dir, vout);
    FrameProgress progress(int(times.size()));
    std::vector<const Snapshot*> snaps(runs.size());
    std::vector<bool> ended(runs.size());
    int frame = 0;
    // a video's frames are pipelined (frame k drawn while frame k-1 is finished and encoded);
    // stills alone are drawn one by one, each when the clock says it is due
    double pushed_t = 0;
    for (double t : times) {
      poll_stop();
      for (size_t i = 0; i < runs.size(); ++i) {
        runs[i].advance(t);
        snaps[i] = &runs[i].cur;
        ended[i] = t > runs[i].end_s + 1e-9;
      }
      if (cfg.render.video) {
        if (const cv::Mat* done = comp.push(t, snaps, ended)) live.add_frame(*done, pushed_t, true);
        pushed_t = t;
      } else if (live.due(t)) {
        live.add_frame(comp.draw(t, snaps, ended), t, false);
      }
      progress.update(++frame);
    }
    if (const cv::Mat* done = comp.flush()) live.add_frame(*done, pushed_t, true);
    progress.finish();
    for (Replay& r : runs) {
      // every record is checked to the end, as before: a damaged tail fails the render
      while (r.have_next) {
        poll_stop();
        std::swap(r.cur, r.next);
        r.have_next = r.reader->next(r.next);
      }
      samples += int(r.reader->end().samples);
    }
    live.finish();
    if (cfg.render.video) live.verify_video();
    poll_stop();
    live.commit();
    if (cfg.render.video) {
      std::string runs_text, window;
      if (runs.size() > 1) runs_text = " of " + std::to_string(runs.size()) + " runs";
      if (ctl.from || ctl.to) window = ", t " + format_double(t0) + "-" + format_double(t1) + " s";
      std::printf("%s: %s from %s%s (%s, %dx%d, %g fps%s)\n", live.video_path().c_str(),
                  count_text(live.frames_written(), "frame").c_str(), count_text(samples, "sample").c_str(), runs_text.c_str(), cfg.render.camera.c_str(), cfg.render.width, cfg.render.height,
                  cfg.render.fps, window.c_str());
    }
    if (live.stills_written() > 0)
      std::printf("%s: %d stills\n", live.stills_dir().c_str(), live.stills_written());
    // after the render, so that a failure stays one line
    // (not for thumbnails under 320x180, small by choice, where no robot could be read)
    if (const std::string w = comp.size_warning(); cfg.render.video && cfg.render.width >= 320 && cfg.render.height >= 180 && !w.empty()) std::fprintf(stderr, "battswarm render: warning: %s\n", w.c_str());
  } catch (const RenderInterrupted& e) {
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), left_as_is.c_str());
    return stopped_exit_code(e.signal);
  } catch (const TrajectoryError& e) {
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), left_as_is.c_str());
    return 2;
  } catch (const RenderRefused& e) {
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), left_as_is.c_str());
    return 2;
  } catch (const OutputExists& e) {
    std::fprintf(stderr, "battswarm render: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    // a write cut by the signal fails as such: the signal is what happened
    if (const int sig = stop_signal()) {
      std::fprintf(stderr, "battswarm render: interrupted by %s; nothing rendered (%s left as it was)\n",
                   signal_name(sig), left_as_is.c_str());
      return stopped_exit_code(sig);
    }
    std::fprintf(stderr, "battswarm render: %s; nothing rendered (%s left as it was)\n", e.what(), left_as_is.c_str());
    return 1;
  }
  return 0;
}

std::vector<std::string> render_bare_keys() {
  std::vector<std::string> out = control_keys();
  for (const std::string& k : render_shorthand()) out.push_back(k);
  return out;
}

std::string render_keys_help() {
  std::string out = "render's own keys:\n";
  for (const ControlKey& c : kControl) {
    char line[200];
    std::snprintf(line, sizeof line, "  %-14s %s\n", (std::string(c.key) + "=" + c.value).c_str(), c.doc);
    out += line;
  }
  out += "render.* keys, also bare as shorthand (camera=top is render.camera=top; docs/config.md):\n ";
  size_t width = 1;
  for (const std::string& k : render_shorthand()) {
    if (width + k.size() + 2 > 96) out += "\n ", width = 1;
    out += " " + k + "=";
    width += k.size() + 2;
  }
  return out + "\n";
}

}  // namespace battswarm
