// A batch: a base run config, a sweep grid (with zipped groups), seeds and video selectors,
// expanded into runs with stable ids. Loading is strict like run configs (sim/config_yaml.h).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/slurm_options.h"
#include "sim/config.h"

namespace battswarm {

class YamlDoc;

struct BatchRun {
  int index = 0;                    // position in the manifest (grid order, seeds innermost)
  std::string id;                   // "method=null,swarm.size=16,seed=3", filesystem-safe
  std::vector<std::string> values;  // swept values as dumped, one per BatchSpec::swept_keys
  uint64_t seed = 0;
  RunConfig config;                 // resolved and validated
};

struct BatchSpec {
  std::string path;                     // the batch file as given
  std::string text;                     // the batch as run: its bytes as read (once: a FIFO gives
                                        // them only once), with command-line overrides appended
                                        // as an `overrides:` list (recorded as the folder's batch.yaml)
  std::vector<std::string> overrides;   // every override applied to the base, the file's then the command line's
  std::string base_file, base_sha256;   // the `base:` file found (absolute) and its bytes' hash; "" without base
  std::string name;                     // `name:` or the file stem
  std::vector<std::string> swept_keys;  // in sweep order, zip groups in place
  std::vector<BatchRun> runs;           // manifest order
  SlurmOptions slurm;                   // `slurm:`: only `battswarm slurm` reads it; no run changes
};

// A batch file expands to at most this many runs: loading and validating them all takes about
// 2 s and 230 MB here, and the paper's figures need 1280. Larger studies use several files.
inline constexpr size_t kMaxBatchRuns = 100000;
// `videos:` selectors per batch (each is matched against every run).
inline constexpr size_t kMaxVideoSelectors = 1000;
// The expanded runs held in memory (configs with their lists, ids, swept values), estimated
// before expansion: 100 000 runs of the default config take about 0.2 GB.
inline constexpr double kMaxBatchBytes = double(size_t(1) << 30);

// Thrown by load_batch when a stop signal (SIGINT, SIGTERM, SIGHUP; app/stop_signals.h) arrived
// while it read or expanded the runs: nothing was written, and the caller stops as it would
// mid-batch (exit 128 + signal). Not a ConfigError: the input was not at fault.
struct BatchStopped : std::runtime_error {
  explicit BatchStopped(int sig);
  int signal;
};

// Loads, expands and validates every run; throws ConfigError (FILE:LINE:COL: key: ...), or
// BatchStopped as soon as a stop signal was received (polled once per swept value and per run).
// `max_runs` lowers the run limit (the fuzz target keeps each input fast under ASan with it).
BatchSpec load_batch(const std::string& path, size_t max_runs = kMaxBatchRuns);
// The same from a file already read and parsed (YamlDoc::from_file).
BatchSpec load_batch(const YamlDoc& doc, size_t max_runs = kMaxBatchRuns);
// With command-line overrides ("stop.time_limit_s=100"), applied to the base after the file's
// `run:` and `overrides:`; a key the sweep (or `seeds:`) sets is refused. They join spec.text.
BatchSpec load_batch(const YamlDoc& doc, const std::vector<std::string>& overrides, size_t max_runs = kMaxBatchRuns);

// Where `base: NAME` is looked for, in order: the batch file's folder, the install's configs/
// (share/battswarm/configs beside the binary's bin/, else the source tree's configs/), then each
// folder of BATTSWARM_CONFIG_PATH (colon-separated). An absolute NAME is used as it is.
std::vector<std::string> config_search_path(const std::string& batch_path);
// The file a `base: NAME` node names (a non-empty string, or a ConfigError), found on config_search_path(doc's file); a missing one is a
// ConfigError at the node naming every place looked in.
std::string find_base(const YamlDoc& doc, const YAML::Node& n);

// A batch with no file (`battswarm run CONFIG -m key=a,b ...`): the batch text that sweeps each
// `key=a,b` (split at top-level commas) over the config as base, with plain `key=v` as overrides
// and `seeds` (0 = the config's own seed) seeds. Throws ConfigError for a bad override.
std::string multirun_batch_text(const std::string& config_path, const std::vector<std::string>& overrides,
                                uint64_t seeds);
// "4,16" -> {"4", "16"}; commas inside [], {} or quotes do not split.
std::vector<std::string> split_sweep_values(const std::string& text);

// A batch file's top-level keys, in the order docs/config.md gives them.
const std::vector<std::string>& batch_keys();

// True when a parsed YAML file is a batch (has a top-level base, run, sweep or seeds key).
bool is_batch_file(const std::string& path);
bool is_batch(const YamlDoc& doc);
// A file given to the wrong verb, refused with a ConfigError that names the right one:
// "FILE:L:C: sweep: a batch key: this is a batch file, not a run config; run it with battswarm
// batch FILE" (a batch given to run), or "FILE:1:1: a run config, not a batch (...); run it with
// battswarm run FILE" (a mapping of run config keys only, given to batch).
void refuse_batch_for_run(const YamlDoc& doc);
void refuse_run_for_batch(const YamlDoc& doc);

// The id of one run: "key=value" per swept key then "seed=N", unsafe characters as '_'.
std::string make_run_id(const std::vector<std::string>& keys,
                        const std::vector<std::string>& values, uint64_t seed);

// manifest.csv: run_id, one column per swept key, then seed.
std::string manifest_csv(const BatchSpec& spec);

// --shard K/N: run i belongs to shard K when i % N == K.
struct Shard {
  int k = 0;
  int n = 1;
  bool contains(int index) const { return index % n == k; }
};
Shard parse_shard(const std::string& text);  // throws ConfigError naming "--shard"

}  // namespace battswarm
