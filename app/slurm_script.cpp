// The job-array script, its time limit from the batch's worst-case run cost, and the two facts
// `merge` reads back from it.
#include "app/slurm_script.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/model.h"

namespace battswarm {
namespace {

// The speeds --time is derived from, per core, in one place. Planar: scripts/bench.sh measures
// 0.8-1.05M robot-ticks/s on this 2-core machine (docs/method.md), rounded down to 600k for
// slower cluster cores. Full: whole runs of the full-fidelity Fig. 1 batch went at 53k-208k
// robot-ticks/s per worker (docs/method.md, "The 3D s-bot"; the slowest, 256 Null-informed robots
// ending in a packed nest), rounded down to 40k. Both are at the default substeps; more substeps
// cost proportionally more.
constexpr double kPlanarRobotTicksPerS = 600'000;
constexpr double kFullRobotTicksPerS = 40'000;
// Video: rendered and H.264-encoded pixels per s (41 frames/s at 1280x720 measured, 38M px/s).
constexpr double kVideoPixelsPerS = 30e6;
constexpr double kRunOverheadS = 1.0;   // s per run: the worker's start, writing its CSVs
constexpr double kSafetyFactor = 2.0;   // for slower or shared cores; Slurm kills at the limit
constexpr double kTaskStartS = 60.0;    // s per task: the binary loading from a shared filesystem

// The text before N in the script's `battswarm batch` line; merge finds N after it.
constexpr char kShardArg[] = "--shard \"${SLURM_ARRAY_TASK_ID}/";

}  // namespace

double worst_case_run_seconds(const RunConfig& config) {
  const Model m = make_model(config);
  const PhysicsConfig defaults;
  const bool planar = m.fidelity == Fidelity::Planar;
  const double default_substeps = planar ? defaults.substeps : defaults.full_substeps;
  const double rate = (planar ? kPlanarRobotTicksPerS : kFullRobotTicksPerS) *
                      std::min(1.0, default_substeps / std::max(1, m.substeps));
  double s = static_cast<double>(m.time_limit_ticks) * m.robots / rate + kRunOverheadS;
  if (config.render.video) {
    const double frames = std::ceil(config.stop.time_limit_s / config.render.stride_s);
    s += frames * config.render.width * config.render.height / kVideoPixelsPerS;
  }
  return s;
}

double worst_case_task_seconds(const BatchSpec& spec, int tasks, int cpus) {
  std::vector<double> sum(tasks, 0.0), longest(tasks, 0.0);
  // task K runs shard K/tasks: the runs with index % tasks == K (Shard::contains)
  for (const BatchRun& r : spec.runs) {
    const double s = worst_case_run_seconds(r.config);
    sum[r.index % tasks] += s;
    longest[r.index % tasks] = std::max(longest[r.index % tasks], s);
  }
  double worst = 0.0;
  for (int k = 0; k < tasks; ++k) worst = std::max(worst, sum[k] / cpus + longest[k]);
  return worst;
}

std::string slurm_time_limit(double task_seconds) {
  const long long minutes = static_cast<long long>(std::ceil((kSafetyFactor * task_seconds + kTaskStartS) / 60.0));
  const long long days = minutes / 1440, hours = minutes % 1440 / 60, mins = minutes % 60;
  char buf[64];
  if (days > 0) std::snprintf(buf, sizeof buf, "%lld-%02lld:%02lld:00", days, hours, mins);
  else std::snprintf(buf, sizeof buf, "%lld:%02lld:00", hours, mins);
  return buf;
}

// UNLIMITED | D(:D){0,2} | D-D(:D){0,2}, D = digits: by hand, since std::regex recurses once per
// character and a long argument overflowed the stack (a crash)
bool valid_slurm_time(const std::string& text) {
  if (text == "UNLIMITED") return true;
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  };
  const size_t dash = text.find('-');
  if (dash != std::string::npos && !digits(text.substr(0, dash))) return false;
  const std::string clock = dash == std::string::npos ? text : text.substr(dash + 1);
  int parts = 0;
  for (size_t start = 0;; ++parts) {
    const size_t colon = clock.find(':', start);
    if (!digits(clock.substr(start, colon == std::string::npos ? std::string::npos : colon - start))) return false;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return parts <= 2;
}

std::string shell_word(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./=:,+-") ==
                        std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurm_script_text(const SlurmScript& s) {
  const std::string n = std::to_string(s.tasks), cpus = std::to_string(s.cpus);
  const std::string script = (s.out_dir / "slurm.sbatch").string();
  std::string t = "#!/bin/bash\n";
  t += "# battswarm batch " + s.batch_name + ": " + std::to_string(s.runs) + " runs in " + n + " shards. Task K runs shard K/" +
       n + " into shard-K; merge the shards afterwards.\n";
  t += "# Time limit: " + s.time_note + "\n";
  t += "# A failed or timed-out task K again, alone: " + slurm_resubmit_command(script, "K") + "\n";
  t += "#SBATCH --job-name=battswarm-" + s.batch_name + "\n";
  t += "#SBATCH --array=0-" + std::to_string(s.tasks - 1) + "\n";
  t += "#SBATCH --cpus-per-task=" + cpus + "\n";
  t += "#SBATCH --time=" + s.time_limit + "\n";
  // the shared filesystem, not the submitting folder, which a compute node may not have
  t += "#SBATCH --chdir=" + s.out_dir.string() + "\n";
  t += "#SBATCH --output=" + (s.out_dir / "slurm-%A_%a.out").string() + "\n";
  t += "set -euo pipefail\n";
  t += ": \"${SLURM_ARRAY_TASK_ID:?run this script with sbatch (or set SLURM_ARRAY_TASK_ID)}\"\n";
  t += "exec " + shell_word(s.binary.string()) + " batch " + shell_word(s.batch_file.string()) + " -o " +
       shell_word(s.out_dir.string()) + "/shard-\"${SLURM_ARRAY_TASK_ID}\" " + kShardArg + n + "\" -j \"${SLURM_CPUS_PER_TASK:-" +
       cpus + "}\"\n";
  return t;
}

int slurm_script_shards(const std::string& script_text) {
  const size_t at = script_text.find(kShardArg);
  if (at == std::string::npos) return 0;
  const size_t from = at + sizeof kShardArg - 1;
  const size_t end = script_text.find_first_not_of("0123456789", from);
  if (end == from || end == std::string::npos || script_text[end] != '"' || end - from > 6) return 0;
  return std::stoi(script_text.substr(from, end - from));
}

std::string slurm_resubmit_command(const std::filesystem::path& script, const std::string& task) {
  return "sbatch --array=" + task + " " + shell_word(script.string());
}

}  // namespace battswarm
