// battswarm batch --reuse DIR...: a run whose fully resolved config (its config.yaml) is identical
// to a run already finished in another batch folder, made by the same build, is copied from there
// instead of simulated again. Runs are byte-deterministic, so the copy holds exactly the bytes a
// new run would write; only its provenance.json differs, and says where the run came from.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/batch_spec.h"

namespace battswarm {

class RunReuse {
 public:
  // Indexes the finished runs (runs/<id>/ of a manifest id, holding config.yaml and a whole
  // summary.csv) of each batch folder in `dirs` (folder_kind Batch), skipping `own` (the batch's
  // own folder); damaged runs are counted, never indexed. Throws std::invalid_argument naming a
  // folder that is not a batch folder or cannot be read (bad input). Once `stop` returns true it
  // indexes no more (the caller then stops too).
  RunReuse(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& own,
           const std::function<bool()>& stop = {});

  // The folder of a finished run whose config.yaml is exactly `config_text` and whose
  // provenance.json records this build (version, git commit and dirty flag, libraries,
  // compiler); empty if there is none.
  std::filesystem::path find(const std::string& config_text) const;

  // Copies every file of run folder `from` into `tmp` (created afresh) and writes its
  // provenance.json: the original's, plus "reused_from" and "reused_at". Throws
  // std::runtime_error naming the file on failure.
  static void copy_run(const std::filesystem::path& from, const std::filesystem::path& tmp);

  size_t indexed() const { return indexed_; }
  // Runs with the config asked for that find() refused because another build made them.
  size_t other_build() const { return other_build_; }
  // Finished runs left out because finished_run_problem found them damaged.
  size_t damaged() const { return damaged_; }

 private:
  std::multimap<uint64_t, std::filesystem::path> by_hash_;  // FNV-1a of config.yaml -> run folder
  size_t indexed_ = 0, damaged_ = 0;
  mutable size_t other_build_ = 0;
};

// Copies each run of `todo` that `reuse` finds into out/runs/<id> (under <id>.tmp-<pid>, checked
// with run_result_problem, then renamed, as a worker's run is) and calls log("reused <id> from
// <folder>"); returns the runs left to simulate, in order. Once `stop` returns true, it copies
// no more and returns the rest.
std::vector<const BatchRun*> reuse_runs(const RunReuse& reuse, const std::vector<const BatchRun*>& todo,
                                        const std::filesystem::path& out,
                                        const std::function<void(const std::string&)>& log,
                                        const std::function<bool()>& stop = {});

// The build fields of a provenance.json text as version.yaml writes them, the one reading of them
// (--reuse's same-build check and merge's and resume's run_build_problem) ("battswarm_version: V"
// a line, then git_commit, git_dirty, compiler and each library), without its comment; "" when
// a field is missing.
std::string build_record_of(const std::string& provenance_json);

// "" when run folder `run_dir`'s provenance.json records the build that `version_yaml` (a batch
// folder's version.yaml) names, else why not, in one line naming the file and the first field
// that differs.
std::string run_build_problem(const std::filesystem::path& run_dir, const std::string& version_yaml);

}  // namespace battswarm
