#include "app/run_simulation.h"

#include <cstdio>
#include <memory>
#include <optional>

#include "app/progress.h"
#include "app/provenance.h"
#include "sim/plugin.h"
#include "app/stop_signals.h"
#include "render/live_renderer.h"
#include "sim/config_yaml.h"
#include "sim/model.h"
#include "sim/trajectory.h"
#include "sim/world.h"

namespace battswarm {
namespace {

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) throw std::runtime_error(file.string() + ": cannot open for writing");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(file.string() + ": write failed (disk full?)");
}

}  // namespace

RunInterrupted::RunInterrupted(int sig)
    : std::runtime_error(std::string("interrupted by ") + signal_name(sig)), signal(sig) {}

namespace {

// Every step before the first tick and after the last polls the stop flag, as the ticks do.
void check_stop() {
  if (const int sig = stop_signal()) throw RunInterrupted(sig);
}

// The world, built with the stop flag polled between its placements.
World build_world(const Model& model) {
  try {
    return make_world(model, [] { return stop_signal() != 0; });
  } catch (const BuildStopped&) {
    throw RunInterrupted(stop_signal());
  }
}

}  // namespace

RunSummary run_simulation(const RunConfig& config, const std::filesystem::path& dir,
                          const RunOptions& options) {
  check_stop();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create folder (" + ec.message() + ")");
  Provenance prov;
  prov.kind = "run";
  prov.command = options.command;
  prov.has_seed = true;
  prov.seed = config.seed;
  prov.started_at = utc_now();
  if (config.method.is_plugin()) {
    const LoadedPlugin& lib = load_plugin(config.method.plugin.path);
    prov.plugins.push_back({config.method, lib.path, lib.sha256, lib.version});
  }
  write_text(dir / "config.yaml", dump_run_config(config));
  write_provenance(prov, dir);

  check_stop();
  const Model model = make_model(config);
  World world = build_world(model);
  check_stop();
  Recorder recorder(model, dir);
  std::optional<TrajectoryWriter> trajectory;
  if (config.output.trajectory) trajectory.emplace(dir / "trajectory.bin", config);
  check_stop();
  std::optional<LiveRenderer> renderer;
  if (config.render.video || !config.render.frames_at_s.empty()) renderer.emplace(config, dir);
  check_stop();

  std::optional<Progress> progress;
  if (options.progress) progress.emplace("run", config.stop.time_limit_s, "s");
  // snapshots are built only when a trajectory sample or a frame is due, and then once
  auto sample = [&] {
    const double t = double(world.tick) * model.dt;
    const bool traj_due = trajectory && trajectory->due(t);
    const bool frame_due = renderer && renderer->due(t);
    if (!traj_due && !frame_due) return;
    const Snapshot snap = snapshot(model, world);
    if (traj_due) trajectory->add(snap);
    if (frame_due) renderer->add(snap);
  };
  recorder.begin(world);
  sample();
  while (world.stop == StopReason::None && !world.monitor.fault) {
    check_stop();
    step(model, world);
    recorder.after_tick(world);
    sample();
    if (progress && (world.tick & 255) == 0) progress->update(double(world.tick) * model.dt);
  }
  // a physics fault fails the run loudly: the monitor's line names the tick, robot and value
  if (world.monitor.fault) throw std::runtime_error(world.monitor.fault->message);
  if (progress) {
    // a stop before the time limit says so, at the time it stopped (a \r line would keep its ETA)
    if (world.stop != StopReason::TimeLimit) progress->finish_early(double(world.tick) * model.dt, stop_reason_name(world.stop));
    else progress->finish(double(world.tick) * model.dt);
  }
  check_stop();
  if (trajectory) {
    // the run's last tick too, off the stride: a render can then show (and take stills up to) its end
    if (trajectory->last_tick() != world.tick) trajectory->add(snapshot(model, world));
    trajectory->close();
  }
  check_stop();
  if (renderer) {
    renderer->finish();
    check_stop();
    if (config.render.video) renderer->verify_video();
    // a still after the run's end (it stopped before stop.time_limit_s) is not silently skipped
    for (double t : renderer->stills_missed())
      std::fprintf(stderr, "battswarm run: render.frames_at_s: no still at %s s: the run ended at %s s\n",
                   format_double(t).c_str(), format_double(double(world.tick) * model.dt).c_str());
  }
  check_stop();
  const RunSummary summary = recorder.finish(world);
  check_stop();
  prov.ended_at = utc_now();
  write_provenance(prov, dir);
  // last: the video and stills replace an earlier render in render.dir only once the run is whole
  if (renderer) renderer->commit();
  return summary;
}

}  // namespace battswarm
