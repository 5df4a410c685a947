// battswarm slurm BATCH.yaml --array N [-o DIR] [--cpus C] [--time HH:MM:SS]: writes an
// sbatch job-array script whose task i runs shard i/N of the batch into DIR/shard-i.
#include <cstdio>
#include <filesystem>

#include "app/batch_files.h"
#include "app/batch_spec.h"
#include "app/commands.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool positive_int(const std::string& s, int& out) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  out = std::stoi(s);
  return out >= 1;
}

}  // namespace

int cmd_slurm(const Args& args) {
  std::string batch_path, time_limit;
  fs::path out;
  int array = 0, cpus = 4;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if ((a == "--array" || a == "--cpus") && has_value) {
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
    std::fprintf(stderr, "usage: battswarm slurm BATCH.yaml --array N [-o DIR] [--cpus C] [--time HH:MM:SS]\n");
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
    const fs::path dir = fs::absolute(out).lexically_normal();
    const fs::path self = fs::read_symlink("/proc/self/exe");
    const std::string n = std::to_string(array);
    std::string s = "#!/bin/bash\n";
    s += "# battswarm batch " + spec.name + ": " + std::to_string(spec.runs.size()) + " runs in " + n +
         " shards. Task i runs shard i/" + n + " into shard-i; merge the shards afterwards.\n";
    s += "#SBATCH --job-name=battswarm-" + spec.name + "\n";
    s += "#SBATCH --array=0-" + std::to_string(array - 1) + "\n";
    s += "#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
    s += "#SBATCH --output=" + (dir / "slurm-%A_%a.out").string() + "\n";
    if (!time_limit.empty()) s += "#SBATCH --time=" + time_limit + "\n";
    s += "set -euo pipefail\n";
    s += ": \"${SLURM_ARRAY_TASK_ID:?run this script with sbatch (or set SLURM_ARRAY_TASK_ID)}\"\n";
    s += "exec " + sh_quote(self.string()) + " batch " + sh_quote(fs::absolute(batch_path).lexically_normal().string()) +
         " -o " + sh_quote(dir.string()) + "/shard-\"${SLURM_ARRAY_TASK_ID}\" --shard \"${SLURM_ARRAY_TASK_ID}/" + n +
         "\" -j \"${SLURM_CPUS_PER_TASK:-" + std::to_string(cpus) + "}\"\n";
    write_text_atomic(out / "slurm.sbatch", s);
    std::printf("wrote %s (%zu runs, %d array tasks)\n", (out / "slurm.sbatch").c_str(), spec.runs.size(), array);
    std::printf("submit:   sbatch %s\n", (dir / "slurm.sbatch").c_str());
    std::printf("then:     battswarm merge -o %s", dir.c_str());
    for (int i = 0; i < array; ++i) std::printf(" %s/shard-%d", dir.c_str(), i);
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace battswarm
