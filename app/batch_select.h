// Picking runs of a batch folder by their swept values, for the verbs that show one run or a few
// (`render BATCH --where swarm.size=64,seed=0 --by method`, `view BATCH --where ...`).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace battswarm {

// One finished run of a batch: its manifest id, its folder (BATCH/runs/<id>) and its manifest
// values (swept keys and seed) as manifest.csv writes them.
struct SelectedRun {
  std::string run_id;
  std::filesystem::path dir;
  std::map<std::string, std::string> values;
};

// A where-text's terms: "swarm.size=64,seed=0" -> {swarm.size: 64, seed: 0}. A comma starts a new
// term only when a '=' follows before the next comma, so a value may hold commas ("a=[1,2]").
// Throws std::invalid_argument "battswarm VERB: --where: ..." for a term without '=' or a key given
// twice.
std::map<std::string, std::string> parse_where(const std::string& where, const std::string& verb);

// The finished runs of batch folder `batch_dir` (manifest order) whose manifest values equal every
// term of `where` (empty: all of them). Values compare as text, or as numbers when both sides read
// as numbers ("64" = "64.0"). Throws std::invalid_argument "battswarm VERB: ..." for a key that is
// not a manifest column (naming them, and the nearest one), and std::runtime_error for a folder that
// is not a batch folder or a manifest that cannot be read. Runs not finished (failed, missing or
// damaged) are left out; `skipped` (when given) receives how many matching runs were.
std::vector<SelectedRun> select_runs(const std::filesystem::path& batch_dir, const std::string& where,
                                     const std::string& verb, int* skipped = nullptr);

}  // namespace battswarm
