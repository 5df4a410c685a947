// battswarm merge [-o OUT] DIR...: combines shard folders of one batch into OUT (by default the
// folder that holds them), refusing folders of different batches, writes runs.csv over the union,
// and names the shards still unfinished with the command that runs each one again.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "app/batch_files.h"
#include "app/commands.h"
#include "app/provenance.h"
#include "app/slurm_script.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

struct MergeRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

// Copies a run folder under a temporary name, then renames it: OUT never holds half a run.
void copy_run(const fs::path& from, const fs::path& to) {
  const fs::path tmp = to.string() + ".tmp-merge";
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::copy(from, tmp, fs::copy_options::recursive);
  fs::rename(tmp, to);
}

// The slurm.sbatch that laid the shards out (beside them, or in OUT) and its shard count.
std::pair<fs::path, int> find_slurm_script(const fs::path& out, const std::vector<fs::path>& dirs) {
  std::vector<fs::path> candidates = {out / "slurm.sbatch"};
  for (const fs::path& d : dirs) candidates.push_back(fs::absolute(d).lexically_normal().parent_path() / "slurm.sbatch");
  for (const fs::path& c : candidates) {
    std::string text;
    if (!read_text_if_exists(c, text)) continue;
    if (const int shards = slurm_script_shards(text); shards > 0) return {fs::absolute(c).lexically_normal(), shards};
  }
  return {{}, 0};
}

// Lists the shards whose runs are not all done, each with its resubmit command; without a
// `battswarm slurm` script, the runs themselves.
void report_unfinished(const fs::path& out, const std::vector<fs::path>& dirs, const Manifest& manifest,
                       const RunsTable& table) {
  if (table.failed_rows.empty() && table.missing_rows.empty()) return;
  const auto [script, shards] = find_slurm_script(out, dirs);
  if (shards == 0) {
    std::vector<std::pair<int, const char*>> rows;
    for (int r : table.failed_rows) rows.push_back({r, "failed"});
    for (int r : table.missing_rows) rows.push_back({r, "missing"});
    std::sort(rows.begin(), rows.end());
    std::fprintf(stderr, "runs not done (no slurm.sbatch beside the shards, so no resubmit command):\n");
    for (size_t i = 0; i < rows.size() && i < 10; ++i)
      std::fprintf(stderr, "  %s: %s\n", manifest.rows[rows[i].first][0].c_str(), rows[i].second);
    if (rows.size() > 10) std::fprintf(stderr, "  ... and %zu more (see runs.csv)\n", rows.size() - 10);
    return;
  }
  // run i is in shard i % shards (Shard::contains)
  std::vector<int> total(shards), failed(shards), missing(shards);
  for (size_t i = 0; i < manifest.rows.size(); ++i) ++total[i % shards];
  for (int r : table.failed_rows) ++failed[r % shards];
  for (int r : table.missing_rows) ++missing[r % shards];
  int resubmits = 0;
  for (int k = 0; k < shards; ++k) {
    if (failed[k] + missing[k] == 0) continue;
    const fs::path folder = script.parent_path() / ("shard-" + std::to_string(k));
    bool given = false;
    for (const fs::path& d : dirs) given = given || same_folder(d, folder);
    std::error_code ec;
    if (!fs::exists(folder / "batch.yaml", ec)) {
      std::fprintf(stderr, "shard %d: missing: %s does not exist (its task never ran); %d runs\n", k, folder.c_str(),
                   total[k]);
    } else if (!given) {
      std::fprintf(stderr, "shard %d: not merged: %s was not given to merge; %d runs\n", k, folder.c_str(), total[k]);
      continue;
    } else {
      std::fprintf(stderr, "shard %d: incomplete: %d failed, %d not finished of %d runs in %s\n", k, failed[k],
                   missing[k], total[k], folder.c_str());
    }
    std::fprintf(stderr, "  resubmit: %s\n", slurm_resubmit_command(script, std::to_string(k)).c_str());
    ++resubmits;
  }
  if (resubmits > 0) std::fprintf(stderr, "when the resubmitted tasks have ended, run this merge again\n");
}

}  // namespace

int cmd_merge(const Args& args) {
  fs::path out;
  std::vector<fs::path> dirs;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" || args[i] == "--out") {
      if (i + 1 >= args.size() || args[i + 1].empty()) {
        std::fprintf(stderr, "battswarm merge: -o: expected a folder after it\n");
        return 2;
      }
      out = args[++i];
    } else if (!args[i].empty() && args[i][0] == '-') {
      std::fprintf(stderr, "battswarm merge: unknown option '%s'\n", args[i].c_str());
      return 2;
    } else {
      dirs.push_back(args[i]);
    }
  }
  if (dirs.empty()) {
    std::fprintf(stderr, "usage: battswarm merge [-o OUT] DIR...\n");
    return 2;
  }
  if (out.empty()) {
    // shards side by side (as `battswarm slurm` lays them out: OUT/shard-K) merge into their parent
    const fs::path parent = fs::absolute(dirs[0]).lexically_normal().parent_path();
    for (const fs::path& d : dirs)
      if (fs::absolute(d).lexically_normal().parent_path() != parent) {
        std::fprintf(stderr, "battswarm merge: %s and %s are not in one folder; name the output with -o OUT\n",
                     dirs[0].c_str(), d.c_str());
        return 2;
      }
    out = parent;
  }
  try {
    // every folder must come from the same batch and build: same batch.yaml, manifest.csv and
    // version.yaml
    std::string batch, manifest, version;
    for (const fs::path& d : dirs) {
      std::string b, m, v;
      if (!read_text_if_exists(d / "batch.yaml", b) || !read_text_if_exists(d / "manifest.csv", m))
        throw MergeRefused(d.string() + ": not a batch folder (expected batch.yaml and manifest.csv)");
      if (!read_text_if_exists(d / "version.yaml", v))
        config_fail({(d / "version.yaml").string(), 1, 1}, "",
                    "no such file: the folder was written by a battswarm that recorded no version "
                    "(expected shards that name their build)");
      if (version.empty()) version = v;
      else check_same_version(d / "version.yaml", v, version,
                              "as in " + (dirs[0] / "version.yaml").string() + "; merge shards of one build only");
      if (batch.empty()) {
        batch = b;
        manifest = m;
      } else if (b != batch) {
        throw MergeRefused(d.string() + "/batch.yaml differs from " + dirs[0].string() +
                           "/batch.yaml (expected shards of one batch)");
      } else if (m != manifest) {
        throw MergeRefused(d.string() + "/manifest.csv differs from " + dirs[0].string() + "/manifest.csv");
      }
    }
    std::string old;
    if (read_text_if_exists(out / "batch.yaml", old) && old != batch)
      throw MergeRefused((out / "batch.yaml").string() + " differs from the merged folders' batch.yaml");
    if (read_text_if_exists(out / "version.yaml", old))
      check_same_version(out / "version.yaml", old, version,
                         "as in the merged folders' version.yaml; merge into a folder of the same build");
    fs::create_directories(out / "runs");
    fs::create_directories(out / "configs");
    write_text_atomic(out / "version.yaml", version);
    write_text_atomic(out / "batch.yaml", batch);
    write_text_atomic(out / "manifest.csv", manifest);
    const Manifest parsed = parse_manifest(manifest);
    std::set<std::string> ids;
    for (const auto& row : parsed.rows) ids.insert(row[0]);

    int copied = 0;
    for (const fs::path& d : dirs) {
      if (same_folder(d, out)) continue;
      if (fs::is_directory(d / "configs"))
        for (const auto& e : fs::directory_iterator(d / "configs")) {
          const fs::path to = out / "configs" / e.path().filename();
          if (!fs::exists(to)) fs::copy_file(e.path(), to);
        }
      if (!fs::is_directory(d / "runs")) continue;
      for (const auto& e : fs::directory_iterator(d / "runs")) {
        const std::string name = e.path().filename().string();
        if (e.is_directory() && ids.count(name)) {
          if (fs::is_directory(out / "runs" / name)) continue;
          copy_run(e.path(), out / "runs" / name);
          fs::remove(out / "runs" / (name + ".failed"));
          ++copied;
        } else if (name.ends_with(".failed") && ids.count(name.substr(0, name.size() - 7))) {
          // a failure counts only while no shard has the run finished
          const std::string id = name.substr(0, name.size() - 7);
          if (!fs::is_directory(out / "runs" / id) && !fs::exists(out / "runs" / name))
            fs::copy_file(e.path(), out / "runs" / name);
        }
      }
    }
    Provenance prov;
    prov.kind = "batch";
    prov.command = {"battswarm", "merge"};
    prov.command.insert(prov.command.end(), args.begin(), args.end());
    prov.started_at = utc_now();
    const RunsTable table = runs_csv(out, parsed, [](int) { return true; });
    write_text_atomic(out / "runs.csv", table.csv);
    for (const fs::path& d : dirs)
      if (!same_folder(d, out)) {
        const std::string line = utc_now() + " merged " + d.string() + "\n";
        std::string log;
        read_text_if_exists(out / "jobs.log", log);
        write_text_atomic(out / "jobs.log", log + line, false);
      }
    prov.ended_at = utc_now();
    write_provenance(prov, out);
    std::fprintf(stderr, "merged %zu folders into %s: %d runs copied; %d ok, %d failed, %d missing -> %s\n",
                 dirs.size(), out.c_str(), copied, table.ok, table.failed, table.missing,
                 (out / "runs.csv").c_str());
    report_unfinished(out, dirs, parsed, table);
    return table.failed + table.missing > 0 ? 1 : 0;
  } catch (const MergeRefused& e) {
    std::fprintf(stderr, "battswarm merge: %s\n", e.what());
    return 2;
  } catch (const ConfigError& e) {  // folders of different builds (version.yaml)
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm merge: %s\n", e.what());
    return 1;
  }
}

}  // namespace battswarm
