// battswarm slurm BATCH.yaml --array N [-o DIR] [-j C] [--time T]: writes DIR/slurm.sbatch, a
// job array whose task K runs shard K/N of the batch into DIR/shard-K (docs/cluster.md).
#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <spawn.h>
#include <sys/wait.h>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <vector>

#include "app/batch_files.h"
#include "app/batch_spec.h"
#include "app/commands.h"
#include "app/folder_lock.h"
#include "app/slurm_query.h"
#include "app/slurm_script.h"
#include "sim/config_yaml.h"
#include "sim/message_text.h"
#include "sim/count_text.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

// An error message as one line: paths from the command line may hold line breaks.
// Bad input found while writing: a one-line error and exit code 2.
struct SlurmRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

fs::path shard_dir(const fs::path& out, int k) { return out / ("shard-" + std::to_string(k)); }

// Tasks from the run count on have no run: no folder is written for them, and none is merged.
int shards_with_runs(const BatchSpec& spec, int array) {
  return static_cast<int>(std::min(spec.runs.size(), static_cast<size_t>(array)));
}

// What a folder of this batch must hold, as read and resolved at submission.
struct Snapshot {
  std::string batch_path, batch_text, manifest, resolved;
};

// `dir` may be written by slurm: absent (created), empty, or a batch folder of this batch.
void prepare_batch_folder(const fs::path& dir, const std::string& what, bool create) {
  switch (folder_kind(dir)) {
    case FolderKind::Absent: {
      if (!create) return;
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
      return;
    }
    case FolderKind::Empty:
      return;
    case FolderKind::Batch:
      if (const std::string problem = batch_parts_problem(dir); !problem.empty()) throw SlurmRefused(problem);
      return;
    case FolderKind::NotFolder:
      throw SlurmRefused(dir.string() + ": not a folder (expected a new or empty folder for " + what + ")");
    case FolderKind::Other:
      throw SlurmRefused(dir.string() + ": the folder is not empty and holds no batch (expected a new or empty folder for " +
                         what + ", or one written for this batch; give -o another folder)");
  }
}

// A file the folder must hold with exactly this text: refused if different, else written if
// absent (temp, then rename) unless only checking.
void ensure_same(const fs::path& file, const std::string& text, const std::string& what, bool write, bool sync = true) {
  std::string old;
  if (read_text_if_exists(file, old)) {
    if (old != text) throw SlurmRefused(file.string() + ": " + what + "; use another -o folder");
    return;
  }
  if (write) write_text_atomic(file, text, sync);
}

// The batch as submitted: the build, the digest of the resolved configs, the batch file's text,
// the manifest, and (for a shard) the resolved config of each of its runs, which is what its
// task's workers run; `battswarm batch` refuses a folder whose files differ. With write=false
// only checks what the folder already holds (before its lock is taken, so a refusal writes nothing).
void write_snapshot(const fs::path& dir, const Snapshot& snap, const BatchSpec& spec, const Shard* shard, bool write) {
  if (write) {
    ensure_version_record(dir);
  } else if (std::string found; read_text_if_exists(dir / "version.yaml", found)) {
    check_same_version(dir / "version.yaml", found, version_record(),
                       "this build's; submit with the build that wrote the folder, or use another -o folder");
  }
  ensure_same(dir / kResolvedFile, snap.resolved,
              "the folder holds this batch resolved to other configs (did its base change since?)", write);
  ensure_same(dir / "batch.yaml", snap.batch_text,
              "the folder holds a different batch (batch.yaml differs from " + snap.batch_path + ")", write);
  ensure_same(dir / "manifest.csv", snap.manifest, "the folder holds a different batch's manifest", write);
  if (!shard) return;
  std::error_code ec;
  if (write) fs::create_directories(dir / "configs", ec);
  if (ec) throw std::runtime_error("cannot create " + (dir / "configs").string() + ": " + ec.message());
  for (const BatchRun& r : spec.runs) {
    if (!shard->contains(r.index)) continue;
    char name[32];
    std::snprintf(name, sizeof name, "%06d.yaml", r.index);  // as `batch` names it
    ensure_same(dir / "configs" / name, dump_run_config(r.config),
                "run " + r.id + "'s resolved config differs (did the base change since the folder was written?)", write,
                false);
  }
}

// Refuses, before anything is written, a layout the folders cannot take.
void check_layout(const fs::path& out, const Snapshot& snap, const BatchSpec& spec, int array) {
  prepare_batch_folder(out, "the output folder of `battswarm slurm`", false);
  std::string old_script;
  const fs::path script = out / "slurm.sbatch";
  if (read_text_if_exists(script, old_script))
    if (const int old = slurm_script_shards(old_script); old > 0 && old != array)
      throw SlurmRefused(script.string() + " lays the batch out in " + std::to_string(old) + " shards (got --array " +
                         std::to_string(array) + ", expected " + std::to_string(old) +
                         ": its shard folders hold runs by that layout; or use another -o folder)");
  write_snapshot(out, snap, spec, nullptr, false);
  for (int k = 0; k < shards_with_runs(spec, array); ++k) {
    const fs::path dir = shard_dir(out, k);
    prepare_batch_folder(dir, "a shard folder", false);
    const Shard shard{k, array};
    write_snapshot(dir, snap, spec, &shard, false);
  }
}

// Writes the folders of `tasks` shards at `out`: checked (before and again under the output
// folder's lock, so a refusal writes nothing), the output folder's snapshot, then each shard's with
// the resolved configs of its runs; `then` runs while the lock is still held (the scripts).
void write_layout(const fs::path& out, const Snapshot& snap, const BatchSpec& spec, int tasks,
                  const std::function<void()>& then) {
  check_layout(out, snap, spec, tasks);
  // the output folder becomes a batch folder of this batch (merge's default output)
  prepare_batch_folder(out, "the output folder of `battswarm slurm`", true);
  FolderLock lock(out, "slurm");
  check_layout(out, snap, spec, tasks);  // again, now that nobody else writes here
  write_snapshot(out, snap, spec, nullptr, true);
  for (int k = 0; k < shards_with_runs(spec, tasks); ++k) {
    const fs::path dir = shard_dir(out, k);
    prepare_batch_folder(dir, "a shard folder", true);
    FolderLock shard_lock(dir, "slurm");
    const Shard shard{k, tasks};
    write_snapshot(dir, snap, spec, &shard, true);
  }
  then();
}

// The number in environment variable `name`, or 0 when it is unset or not a plain count.
int env_count(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v || std::strlen(v) > 6 || std::strspn(v, "0123456789") != std::strlen(v)) return 0;
  return std::atoi(v);
}

// `slurm --inside-allocation`: the shards run now, one `srun` step each, spread over the current
// allocation (what SIERRA does with GNU parallel, for clusters that prefer one big job to an
// array): as many shards as the allocation has tasks (SLURM_NTASKS), each step on one node with
// its CPUs, then the merge into the output folder. Steps write exactly the shard folders an array
// would, from the same snapshot, so a failed step is resumed by running the same command again.
int run_inside_allocation(const BatchSpec& spec, const std::string& batch_path, const std::string& batch_text,
                          fs::path out, const SlurmOptions& opts) {
  if (!std::getenv("SLURM_JOB_ID")) {
    std::fprintf(stderr, "battswarm slurm: --inside-allocation: not inside a Slurm allocation (no SLURM_JOB_ID; run it "
                 "under salloc or in an sbatch script)\n");
    return 2;
  }
  const int steps = std::max(1, env_count("SLURM_NTASKS"));
  const int shards = static_cast<int>(std::min<size_t>(spec.runs.size(), static_cast<size_t>(steps)));
  const int cpus = opts.cpus.value_or(std::max(1, env_count("SLURM_CPUS_PER_TASK")));
  if (out.empty()) out = fs::path("out") / fs::path(batch_path).stem();
  out = fs::absolute(out).lexically_normal();
  const std::string binary = fs::read_symlink("/proc/self/exe").string();
  const std::string batch_file = fs::absolute(batch_path).lexically_normal().string();
  try {
    write_layout(out, Snapshot{batch_path, batch_text, manifest_csv(spec), resolved_digest_text(spec)}, spec, steps,
                 [] {});
  } catch (const SlurmRefused& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
    return 1;
  }
  std::fprintf(stderr, "slurm %s: %s in %s of %s in job %s -> %s\n", spec.name.c_str(),
               count_text(long(spec.runs.size()), "run").c_str(), count_text(shards, "srun step").c_str(),
               count_text(cpus, "CPU").c_str(), std::getenv("SLURM_JOB_ID"), out.c_str());
  std::vector<pid_t> pids;
  for (int k = 0; k < shards; ++k) {
    const std::string c = std::to_string(cpus);
    std::vector<std::string> argv = {"srun", "--exclusive", "--nodes=1", "--ntasks=1", "--cpus-per-task=" + c,
                                     "--job-name=" + spec.name + "-" + std::to_string(k), binary, "batch", batch_file,
                                     "-o", shard_dir(out, k).string(), "--shard",
                                     std::to_string(k) + "/" + std::to_string(steps), "-j", c};
    std::vector<char*> cargv;
    for (std::string& s : argv) cargv.push_back(s.data());
    cargv.push_back(nullptr);
    pid_t pid = 0;
    if (const int err = ::posix_spawnp(&pid, "srun", nullptr, nullptr, cargv.data(), environ); err != 0) {
      std::fprintf(stderr, "battswarm slurm: cannot start srun: %s\n", std::strerror(err));
      for (pid_t p : pids) ::waitpid(p, nullptr, 0);
      return 1;
    }
    pids.push_back(pid);
  }
  int failed_steps = 0;
  for (pid_t p : pids) {
    int status = 0;
    ::waitpid(p, &status, 0);
    failed_steps += !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  if (failed_steps > 0)
    std::fprintf(stderr, "slurm %s: %d of %d steps failed; merging what finished (run the same command again to "
                 "resume the rest)\n", spec.name.c_str(), failed_steps, shards);
  Args merge = {"-o", out.string()};
  for (int k = 0; k < shards; ++k) merge.push_back(shard_dir(out, k).string());
  return cmd_merge(merge);
}

constexpr char kUsage[] =
    "battswarm slurm: no batch file given (usage: battswarm slurm BATCH.yaml --array N [-o DIR] [-j C] [--time T] "
    "[cluster options]; battswarm slurm --help)\n";

}  // namespace

int cmd_slurm(const Args& args) {
  std::string batch_path;
  fs::path out;
  std::vector<size_t> flag_at;  // where each cluster flag starts: applied over the batch's slurm: section
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    try {
      SlurmOptions probe;
      const size_t at = i;
      if (read_slurm_flag(args, i, probe)) {
        flag_at.push_back(at);
        continue;
      }
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
      return 2;
    }
    const bool has_value = i + 1 < args.size() && !args[i + 1].empty();  // "" would mean the default
    if ((a == "-o" || a == "--out") && has_value) {
      out = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "battswarm slurm: unknown option or missing value '%s' (see battswarm slurm --help)%s\n",
                   message_line(a).c_str(), option_hint("slurm", a).c_str());
      return 2;
    } else if (batch_path.empty()) {
      batch_path = a;
    } else {
      std::fprintf(stderr, "battswarm slurm: unexpected argument '%s'\n", message_line(a).c_str());
      return 2;
    }
  }
  if (batch_path.empty()) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  // each task reads the batch file again when it runs: a pipe or <(...) would be gone by then
  if (std::error_code ec; fs::exists(batch_path, ec) && !fs::is_regular_file(batch_path, ec)) {
    std::fprintf(stderr, "battswarm slurm: %s: not a regular file (the array's tasks read the batch file again when they "
                 "run; give a file)\n", message_line(batch_path).c_str());
    return 2;
  }
  BatchSpec spec;
  std::string batch_text;
  try {
    // the file is read once (a FIFO or <(...) gives its bytes once): the snapshot is of the very
    // bytes that were loaded
    spec = load_batch(batch_path);
    batch_text = spec.text;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const SlurmRefused& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
    return 1;
  }
  SlurmOptions opts = spec.slurm;
  for (size_t at : flag_at) read_slurm_flag(args, at, opts);  // checked above: cannot throw
  if (opts.inside_allocation) return run_inside_allocation(spec, batch_path, batch_text, out, opts);
  if (!opts.array) {
    std::fprintf(stderr, "battswarm slurm: expected --array N (or slurm.array in %s; battswarm slurm --help)\n",
                 message_line(batch_path).c_str());
    return 2;
  }
  const int array = *opts.array;
  const int runs = static_cast<int>(spec.runs.size());
  const int per_shard = (runs + array - 1) / array;
  // the cluster's own limits, where its commands answer: a script it would reject or never start
  // is refused here, not discovered in the queue
  if (const std::optional<int> max_array = slurm_max_array_size(); max_array && array > *max_array) {
    std::fprintf(stderr, "battswarm slurm: --array %d: above this cluster's MaxArraySize %d (sbatch would reject the "
                 "script; use --array %d or less, each task then runs more runs)\n", array, *max_array, *max_array);
    return 2;
  }
  const std::optional<int> node_cpus = slurm_max_node_cpus();
  int cpus = opts.cpus.value_or(std::max(1, std::min({4, per_shard, node_cpus.value_or(4)})));
  if (node_cpus && cpus > *node_cpus) {
    std::fprintf(stderr, "battswarm slurm: -j %d: no node of this cluster has more than %d CPUs (the tasks would pend "
                 "for ever with Reason=PartitionConfig; use -j %d or less)\n", cpus, *node_cpus, *node_cpus);
    return 2;
  }
  // said once the script is written: a refusal stays one line
  std::vector<std::string> warnings;
  char line[256];
  if (array > runs) {
    std::snprintf(line, sizeof line, "--array %d is above the batch's %s: tasks %d-%d have no run and end at once",
                  array, count_text(runs, "run").c_str(), runs, array - 1);
    warnings.push_back(line);
  }
  if (opts.cpus && cpus > per_shard) {
    std::snprintf(line, sizeof line, "-j %d is above the %s of a shard: %d of each task's CPUs %s idle", cpus,
                  count_text(per_shard, "run").c_str(), cpus - per_shard, cpus - per_shard == 1 ? "stays" : "stay");
    warnings.push_back(line);
  }
  const std::string time_limit = opts.time;
  if (out.empty()) out = fs::path("out") / fs::path(batch_path).stem();
  SlurmScript s;
  std::string script_text, merge_text;
  std::vector<ShellWord> merge_words;
  ShellLine submit, resubmit, submit_both;
  try {
    // the whole script and every printed line first: a string that cannot go into them is
    // refused before anything is written
    s.out_dir = fs::absolute(out).lexically_normal();
    if (!s.out_dir.has_filename() && s.out_dir != s.out_dir.root_path()) s.out_dir = s.out_dir.parent_path();  // "x/"
    s.binary = fs::read_symlink("/proc/self/exe");
    s.batch_file = fs::absolute(batch_path).lexically_normal();
    s.batch_name = spec.name;
    s.runs = spec.runs.size();
    s.tasks = array;
    s.cpus = cpus;
    s.options = opts;
    const double worst = worst_case_task_seconds(spec, array, cpus);
    char note[160];
    std::snprintf(note, sizeof note, "%s; worst case %.0f s per task at -j %d", time_limit.empty() ? "estimated" : "--time",
                  worst, cpus);
    // the grace signal comes this long before the limit: an estimated limit adds it on top, so
    // the work still gets its whole estimate; a given limit keeps at least half for the work
    const double grace = opts.signal_grace_s;
    s.time_limit = time_limit.empty() ? slurm_time_limit(worst + grace / 2.0) : time_limit;
    if (const std::optional<long long> minutes = slurm_time_minutes(s.time_limit);
        minutes && opts.signal_grace_s > 0 && 2.0 * opts.signal_grace_s > *minutes * 60.0) {
      s.options.signal_grace_s = static_cast<int>(*minutes * 30);
      warnings.push_back("the grace signal comes " + std::to_string(s.options.signal_grace_s) + " s before the limit (not " +
                         std::to_string(opts.signal_grace_s) + " s: half of " + s.time_limit + ")");
    }
    s.time_note = s.time_limit + " (" + note + ")";
    script_text = slurm_script_text(s);
    if (opts.merge_job) merge_text = slurm_merge_script_text(s);
    const fs::path script = s.out_dir / "slurm.sbatch";
    submit = slurm_submit_command(script);
    submit_both = slurm_submit_with_merge_command(script, s.out_dir / "merge.sbatch");
    resubmit = slurm_resubmit_command(script, "K");
    const std::string out_what = "the output folder (-o)";
    // the binary by its path: `battswarm` is seldom on PATH (a build folder)
    merge_words = {shell_word(s.binary.string(), "the battswarm binary"), shell_word("merge", "the verb"), shell_word("-o", "-o"),
                   shell_word(s.out_dir.string(), out_what)};
    for (int i = 0; i < shards_with_runs(spec, array); ++i) merge_words.push_back(shell_word(shard_dir(s.out_dir, i).string(), out_what));
  } catch (const ScriptRefused& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
    return 1;
  }
  try {
    const fs::path script = s.out_dir / "slurm.sbatch";
    write_layout(s.out_dir, Snapshot{batch_path, batch_text, manifest_csv(spec), resolved_digest_text(spec)}, spec, array,
                 [&] {
                   write_text_atomic(script, script_text);
                   if (opts.merge_job) write_text_atomic(s.out_dir / "merge.sbatch", merge_text);
                 });
    std::printf("wrote %s (%s, %s, -j %d, time limit %s)\n", script.c_str(),
                count_text(long(spec.runs.size()), "run").c_str(), count_text(array, "array task").c_str(), cpus, s.time_note.c_str());
    for (const std::string& w : warnings) std::fprintf(stderr, "battswarm slurm: warning: %s\n", w.c_str());
    if (opts.merge_job) {
      std::printf("wrote %s (merge, plot and report, after the array)\n", (s.out_dir / "merge.sbatch").c_str());
      std::printf("submit:   %s\n", submit_both.text().c_str());
    } else {
      std::printf("submit:   %s\n", submit.text().c_str());
    }
    std::printf("resubmit: %s   # task K alone, after it failed or timed out\n", resubmit.text().c_str());
    std::printf("then:     %s\n", ShellLine::command(merge_words).text().c_str());
  } catch (const SlurmRefused& e) {
    std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const ConfigError& e) {  // a folder of another build (version.yaml)
    std::fprintf(stderr, "%s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {  // FolderBusy, a full disk, an unwritable folder
    std::fprintf(stderr, "battswarm slurm: %s\n", message_line(e.what()).c_str());
    return 1;
  }
  return 0;
}

}  // namespace battswarm
