// The Slurm job-array script of a batch (`battswarm slurm`): its worst-case time limit, its
// text, and what `battswarm merge` reads back from it (the shard count, the resubmit command).
#pragma once

#include <filesystem>
#include <string>

#include "app/batch_spec.h"
#include "sim/config.h"

namespace battswarm {

// s of one core, worst case: the run goes to its time limit (ticks x robots at its fidelity's
// robot-ticks/s), plus its video frames and a fixed per-run overhead.
double worst_case_run_seconds(const RunConfig& config);

// s: the longest array task when task K runs the runs with index % tasks == K on `cpus` workers
// (Graham's bound: a task's run seconds / cpus + its longest run).
double worst_case_task_seconds(const BatchSpec& spec, int tasks, int cpus);

// The `--time` a task gets: a safety factor over the worst case plus start-up, rounded up to
// whole minutes, as H:MM:SS (D-HH:MM:SS from one day on).
std::string slurm_time_limit(double task_seconds);

// True for Slurm's time forms: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, UNLIMITED.
bool valid_slurm_time(const std::string& text);

struct SlurmScript {
  std::filesystem::path binary, batch_file, out_dir;  // absolute
  std::string batch_name;
  size_t runs = 0;
  int tasks = 1;  // array size = shard count
  int cpus = 1;   // --cpus-per-task and the batch's -j
  std::string time_limit;
  std::string time_note;  // one line on how the limit was chosen
};
std::string slurm_script_text(const SlurmScript& s);

// The shard count of a script slurm_script_text wrote, or 0 when the text is not one.
int slurm_script_shards(const std::string& script_text);

// `sbatch --array=TASK SCRIPT`: runs array task TASK alone (a failed or timed-out task again).
std::string slurm_resubmit_command(const std::filesystem::path& script, const std::string& task);

// s quoted for a POSIX shell when it holds anything but [A-Za-z0-9_./=:,+-].
std::string shell_word(const std::string& s);

}  // namespace battswarm
