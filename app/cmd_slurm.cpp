// battswarm slurm BATCH.yaml --array N [-o DIR] [-j C] [--time T]: writes DIR/slurm.sbatch, a
// job array whose task K runs shard K/N of the batch into DIR/shard-K (docs/cluster.md).
#include <cstdio>
#include <filesystem>

#include "app/batch_files.h"
#include "app/batch_spec.h"
#include "app/commands.h"
#include "app/slurm_script.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

bool positive_int(const std::string& s, int& out) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  out = std::stoi(s);
  return out >= 1;
}

constexpr char kUsage[] = "usage: battswarm slurm BATCH.yaml --array N [-o DIR] [-j C] [--time T]\n";

}  // namespace

int cmd_slurm(const Args& args) {
  std::string batch_path, time_limit;
  fs::path out;
  int array = 0, cpus = 4;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size() && !args[i + 1].empty();  // "" would mean the default
    // -j as in `battswarm batch`; --cpus is its older name
    if ((a == "--array" || a == "--cpus" || a == "-j" || a == "--jobs") && has_value) {
      int& target = a == "--array" ? array : cpus;
      if (!positive_int(args[++i], target)) {
        std::fprintf(stderr, "battswarm slurm: %s: expected an integer >= 1 (got \"%s\")\n", a.c_str(),
                     args[i].c_str());
        return 2;
      }
    } else if ((a == "-o" || a == "--out") && has_value) {
      out = args[++i];
    } else if (a == "--time" && has_value) {
      time_limit = args[++i];
      if (!valid_slurm_time(time_limit)) {
        std::fprintf(stderr,
                     "battswarm slurm: --time: expected a Slurm time limit, e.g. 90, 2:00:00 or 1-12:00:00 "
                     "(got \"%s\")\n",
                     time_limit.c_str());
        return 2;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "battswarm slurm: unknown option or missing value '%s'\n", a.c_str());
      return 2;
    } else if (batch_path.empty()) {
      batch_path = a;
    } else {
      std::fprintf(stderr, "battswarm slurm: unexpected argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (batch_path.empty() || array == 0) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  BatchSpec spec;
  try {
    spec = load_batch(batch_path);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (out.empty()) out = fs::path("out") / fs::path(batch_path).stem();
  try {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw std::runtime_error("cannot create " + out.string() + ": " + ec.message());
    SlurmScript s;
    s.out_dir = fs::absolute(out).lexically_normal();
    s.binary = fs::read_symlink("/proc/self/exe");
    s.batch_file = fs::absolute(batch_path).lexically_normal();
    s.batch_name = spec.name;
    s.runs = spec.runs.size();
    s.tasks = array;
    s.cpus = cpus;
    const double worst = worst_case_task_seconds(spec, array, cpus);
    char note[160];
    std::snprintf(note, sizeof note, "%s; worst case %.0f s per task at -j %d", time_limit.empty() ? "estimated" : "--time",
                  worst, cpus);
    s.time_limit = time_limit.empty() ? slurm_time_limit(worst) : time_limit;
    s.time_note = s.time_limit + " (" + note + ")";
    const fs::path script = s.out_dir / "slurm.sbatch";
    write_text_atomic(script, slurm_script_text(s));
    std::printf("wrote %s (%zu runs, %d array tasks, -j %d, time limit %s)\n", script.c_str(), spec.runs.size(), array,
                cpus, s.time_note.c_str());
    std::printf("submit:   sbatch %s\n", shell_word(script.string()).c_str());
    std::printf("resubmit: %s   (task K alone, after it failed or timed out)\n",
                slurm_resubmit_command(script, "K").c_str());
    std::printf("then:     battswarm merge -o %s", shell_word(s.out_dir.string()).c_str());
    for (int i = 0; i < array; ++i) std::printf(" %s", shell_word((s.out_dir / ("shard-" + std::to_string(i))).string()).c_str());
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace battswarm
