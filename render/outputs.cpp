// Output folder, still names and the batch's check that no two runs write one file.
#include "render/outputs.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace battswarm {

namespace fs = std::filesystem;

fs::path render_output_dir(const RunConfig& cfg, const fs::path& run_dir) {
  if (cfg.render.dir.empty()) return run_dir;
  const fs::path d(cfg.render.dir);
  return d.is_absolute() ? d : run_dir / d;
}

std::string still_name(double time_s) {
  const double t = time_s + 0.0;  // -0 is 0
  char buf[96];
  // fixed notation with the fewest decimals (at least 2) that read back as t: one name per time
  for (int decimals = 2; decimals <= 24; ++decimals) {
    std::snprintf(buf, sizeof buf, "frame_%0*.*f.png", 7 + decimals, decimals, t);
    if (std::strtod(buf + 6, nullptr) == t) return buf;
  }
  // tinier than fixed notation can hold in a file name: 17 significant digits always read back
  std::snprintf(buf, sizeof buf, "frame_%.17g.png", t);
  return buf;
}

std::vector<double> still_times(const RunConfig& cfg) {
  std::vector<double> t = cfg.render.frames_at_s;
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

std::optional<std::string> RenderOutputClaims::claim(const RunConfig& cfg, const std::string& id) {
  if (!cfg.render.video && cfg.render.frames_at_s.empty()) return std::nullopt;
  // relative to the batch folder, so that a render.dir leaving runs/<id> is seen for what it is
  fs::path dir = render_output_dir(cfg, fs::path("runs") / id).lexically_normal();
  if (!dir.has_filename() && dir.has_parent_path()) dir = dir.parent_path();  // "a/b/" is "a/b"
  auto [it, fresh] = folders_.try_emplace(dir.string());
  Folder& f = it->second;
  if (fresh) {
    f.first_id = id;
    f.first_video = cfg.render.video;
    f.first_stills = still_times(cfg);
    return std::nullopt;
  }
  // a second run in the folder: from now on every file name there is claimed one by one
  auto take = [&](const std::string& name, const std::string& run) -> std::optional<std::string> {
    const auto [at, ok] = f.owner.emplace(name, run);
    if (ok) return std::nullopt;
    const fs::path file = dir / name;
    return "two runs would write the same file, and only the last would be kept (got " + file.string() +
           (dir.is_absolute() ? "" : " in the batch folder") + " from runs " + at->second + " and " + run +
           ", expected a render folder per run: a relative render.dir inside the run's folder, or none)";
  };
  if (!f.first_id.empty()) {
    if (f.first_video) take("video.mp4", f.first_id);
    for (double t : f.first_stills) take(still_name(t), f.first_id);
    f.first_id.clear();
    f.first_stills = {};
  }
  if (cfg.render.video)
    if (auto clash = take("video.mp4", id)) return clash;
  for (double t : still_times(cfg))
    if (auto clash = take(still_name(t), id)) return clash;
  return std::nullopt;
}

}  // namespace battswarm
