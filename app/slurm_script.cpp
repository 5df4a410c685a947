// The job-array script, its time limit from the batch's worst-case run cost, and the two facts
// `merge` reads back from it.
#include "app/slurm_script.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <vector>

#include "sim/message_text.h"
#include "sim/model.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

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

namespace {

// "WHAT cannot go into CONTEXT (got "TEXT", expected EXPECTED)", TEXT with its control bytes escaped
[[noreturn]] void refuse(std::string_view what, const char* context, std::string_view s, const char* expected) {
  throw ScriptRefused(std::string(what) + " cannot go into " + context + " (got \"" + message_text(std::string(s), 120) +
                      "\", expected " + expected + ")");
}

bool in_set(std::string_view s, std::string_view set) {
  for (char c : s)
    if (set.find(c) == std::string_view::npos) return false;
  return true;
}

constexpr std::string_view kAlnum = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";

// No C0 control byte, no DEL, valid UTF-8 without C1 controls (a terminal acts on U+009B).
bool printable_utf8(std::string_view s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) return false;
    if (c < 0x80) {
      ++i;
      continue;
    }
    const int len = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
    if (len == 0 || c > 0xf4 || i + len > s.size()) return false;
    uint32_t cp = c & (len == 2 ? 0x1f : len == 3 ? 0x0f : 0x07);
    for (int k = 1; k < len; ++k) {
      const unsigned char t = static_cast<unsigned char>(s[i + k]);
      if ((t & 0xc0) != 0x80) return false;
      cp = cp << 6 | (t & 0x3f);
    }
    // overlong forms, surrogates, past U+10FFFF, C1 controls
    if ((len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || (cp >= 0xd800 && cp <= 0xdfff) || cp > 0x10ffff ||
        (cp >= 0x80 && cp <= 0x9f))
      return false;
    i += len;
  }
  return true;
}

}  // namespace

SbatchValue sbatch_value(std::string_view s, std::string_view what) {
  // sbatch reads these lines itself: no quoting, % expanded in --output, # may start a comment
  if (s.empty() || s[0] == '-' || !in_set(s, std::string(kAlnum) + "_./+,:=-"))
    refuse(what, "an #SBATCH line", s, "only letters, digits and _ . / + , : = -, and no - first");
  return SbatchValue(std::string(s));
}

SbatchValue sbatch_value(long long n) { return SbatchValue(std::to_string(n)); }

ShellWord shell_word(std::string_view s, std::string_view what) {
  if (!printable_utf8(s)) refuse(what, "a shell line", s, "no control characters and valid UTF-8");
  if (!s.empty() && in_set(s, std::string(kAlnum) + "_./=:,+@%-")) return ShellWord(std::string(s));
  // in single quotes nothing is special but the quote itself, which ends, escapes and reopens
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return ShellWord(out + "'");
}

ShellLine ShellLine::command(const std::vector<ShellWord>& words) {
  ShellLine line;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i) line.add(Lit(" "));
    line.add(words[i]);
  }
  return line;
}

CommentText comment_text(std::string_view s, std::string_view what) {
  if (!printable_utf8(s)) refuse(what, "a comment line", s, "no control characters and valid UTF-8");
  return CommentText(std::string(s));
}

std::string slurm_script_text(const SlurmScript& s) {
  const fs::path script = s.out_dir / "slurm.sbatch";
  const std::string out_what = "the output folder (-o)";
  const SbatchValue out = sbatch_value(s.out_dir.string(), out_what);
  ScriptText t;
  t.comment(Lit("battswarm batch "), comment_text(s.batch_name, "the batch name"), Lit(": "),
            sbatch_value(static_cast<long long>(s.runs)), Lit(" runs in "), sbatch_value(s.tasks),
            Lit(" shards. Task K runs shard K/"), sbatch_value(s.tasks), Lit(" into shard-K; merge the shards afterwards."));
  t.comment(Lit("Each task runs the resolved configs that `battswarm slurm` wrote into shard-K/configs, and refuses"));
  t.comment(Lit("to start if the batch file or its base no longer resolve to them."));
  t.comment(Lit("Time limit: "), comment_text(s.time_note, "the time note"));
  t.comment(Lit("A failed or timed-out task K again, alone: "), slurm_resubmit_command(script, "K"));
  t.sbatch(Lit("--job-name"), Lit("battswarm-"), sbatch_value(s.batch_name, "the batch name"));
  t.sbatch(Lit("--array"), Lit("0-"), sbatch_value(s.tasks - 1));
  t.sbatch(Lit("--cpus-per-task"), sbatch_value(s.cpus));
  t.sbatch(Lit("--time"), sbatch_value(s.time_limit, "--time"));
  // the shared filesystem, not the submitting folder, which a compute node may not have
  t.sbatch(Lit("--chdir"), out);
  t.sbatch(Lit("--output"), out, Lit("/slurm-%A_%a.out"));
  t.shell(ShellLine(Lit("set -euo pipefail")));
  t.shell(ShellLine(Lit(": \"${SLURM_ARRAY_TASK_ID:?run this script with sbatch (or set SLURM_ARRAY_TASK_ID)}\"")));
  // the task id becomes a folder name and a shard: a plain number below the array size, or nothing runs
  t.shell(ShellLine(Lit("if [[ ! \"$SLURM_ARRAY_TASK_ID\" =~ ^(0|[1-9][0-9]{0,8})$ ]] || [ \"$SLURM_ARRAY_TASK_ID\" -ge "),
                    shell_word(s.tasks), Lit(" ]; then")));
  t.shell(ShellLine(Lit("  printf 'slurm.sbatch: SLURM_ARRAY_TASK_ID: expected a task of 0-%d (got %q)\\n' "),
                    shell_word(s.tasks - 1), Lit(" \"$SLURM_ARRAY_TASK_ID\" >&2")));
  t.shell(ShellLine(Lit("  exit 2")));
  t.shell(ShellLine(Lit("fi")));
  t.shell(ShellLine(Lit("exec "), shell_word(s.binary.string(), "the battswarm binary"),
                    Lit(" batch "), shell_word(s.batch_file.string(), "the batch file"),
                    Lit(" -o "), shell_word((s.out_dir / "shard-").string(), out_what),
                    Lit("\"${SLURM_ARRAY_TASK_ID}\" --shard \"${SLURM_ARRAY_TASK_ID}/"), shell_word(s.tasks),
                    Lit("\" -j \"${SLURM_CPUS_PER_TASK:-"), shell_word(s.cpus), Lit("}\"")));
  return t.text();
}

int slurm_script_shards(const std::string& script_text) {
  const size_t at = script_text.find(kShardArg);
  if (at == std::string::npos) return 0;
  const size_t from = at + sizeof kShardArg - 1;
  const size_t end = script_text.find_first_not_of("0123456789", from);
  if (end == from || end == std::string::npos || script_text[end] != '"' || end - from > 6) return 0;
  return std::stoi(script_text.substr(from, end - from));
}

ShellLine slurm_submit_command(const fs::path& script) {
  return ShellLine(Lit("sbatch "), shell_word(script.string(), "the script path"));
}

ShellLine slurm_resubmit_command(const fs::path& script, const std::string& task) {
  return ShellLine(Lit("sbatch --array="), shell_word(task, "the task"), Lit(" "),
                   shell_word(script.string(), "the script path"));
}

}  // namespace battswarm
