// What a cluster needs in a job script beyond the array itself: partition, account, QOS, memory,
// constraints, GRES, mail, extra #SBATCH directives, set-up lines (module load, a conda env, an
// Apptainer wrapper), requeue, a throttle and the grace signal. Given in a batch file's `slurm:`
// section or as `battswarm slurm` flags (flags win), and written into the script, so every
// resubmit keeps them (docs/cluster.md). Names follow Hydra's submitit launcher where it has one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/config_yaml.h"

namespace battswarm {

class YamlDoc;

struct SlurmOptions {
  // #SBATCH --partition/--account/--qos/--mem/--constraint/--gres/--mail-user/--mail-type
  std::string partition, account, qos, mem, constraint, gres, mail_user, mail_type;
  std::vector<std::string> extra;  // more directives, each "--option=value" or "--flag"
  std::vector<std::string> setup;  // shell lines run before battswarm, as written (one line each)
  std::optional<int> cpus;         // --cpus-per-task and the task's batch -j (default: chosen)
  std::optional<int> array;        // the array size (= shard count)
  std::string time;                // --time; empty: estimated from the runs' cost
  int max_running = 0;             // --array=0-N%max_running; 0: no throttle
  bool requeue = false;            // #SBATCH --requeue: a preempted or failed node's task is requeued
  int signal_grace_s = 120;        // SIGTERM to the task this long before its limit; 0: none
  bool merge_job = true;           // write merge.sbatch, to run with --dependency=afterany on the array
  bool inside_allocation = false;  // run the shards now, one srun step each, in the current allocation
};

// The `slurm:` section of a batch file, strictly: unknown keys, wrong types and values that
// cannot go into an #SBATCH line are ConfigErrors at their FILE:LINE:COL.
SlurmOptions read_slurm_section(const YamlDoc& doc, const YAML::Node& section);

// The slurm section's keys: what each holds, its limits and a doc line. The loader reads by it,
// and `battswarm show --schema` and `completion` list it.
struct SlurmKey {
  enum Kind { Text, List, Flag, Count };  // a string; a list of strings; true/false; an integer
  const char* name;
  Kind kind;
  int min = 0, max = 0;  // a Count's range
  const char* doc;
};
const std::vector<SlurmKey>& slurm_keys();
// Their names, for messages and docs.
const std::vector<std::string>& slurm_section_keys();

// Reads a `battswarm slurm` flag at args[i] into `o` (advancing i past its value): true when it was
// one. Throws std::invalid_argument("--flag: ...") for a bad or missing value. The flags:
// --partition --account --qos --mem --constraint --gres --mail-user --mail-type VALUE,
// --sbatch "--opt=value" and --setup "LINE" (each repeatable), -j/--jobs/--cpus C, --array N,
// --time T, --max-running N, --requeue, --signal-grace S, --no-merge-job, --inside-allocation.
bool read_slurm_flag(const std::vector<std::string>& args, size_t& i, SlurmOptions& o);

}  // namespace battswarm
