// battswarm merge [-o OUT] DIR...: combines shard folders of one batch into OUT (by default the
// folder that holds them), refusing folders of different batches or resolved configs, a folder
// twice, shards of disagreeing layouts and files that no longer match resolved.sha256, writes
// runs.csv over the union, and names the shards still unfinished with the command that runs each
// one again. Everything is checked before anything is written; OUT is locked for the whole merge.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "app/batch_files.h"
#include "app/batch_reuse.h"
#include "app/commands.h"
#include "app/folder_lock.h"
#include "app/provenance.h"
#include "app/slurm_query.h"
#include "app/slurm_script.h"
#include "sim/config_yaml.h"
#include "sim/count_text.h"
#include "sim/message_text.h"
#include "sim/sha256.h"
#include "sim/temp_name.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

// An error message as one line: paths from the command line may hold line breaks.
// Bad input: a one-line error and exit code 2.
struct MergeRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

// configs/NNNNNN.yaml of manifest row `index`, as `batch` names it.
std::string config_name(size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.yaml", index);
  return name;
}

// The regular files of a run folder by relative path; "" when it holds anything else (a link,
// a device), which no run writes.
std::map<std::string, fs::path> run_files(const fs::path& run, std::string& problem) {
  std::map<std::string, fs::path> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(run, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (fs::is_directory(st)) continue;
    if (!fs::is_regular_file(st)) {
      problem = it->path().string() + ": not a regular file";
      return {};
    }
    files[fs::relative(it->path(), run).string()] = it->path();
  }
  if (ec) problem = run.string() + ": " + ec.message();
  return files;
}

bool same_bytes(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::file_size(a, ec) != fs::file_size(b, ec) || ec) return false;
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  char ba[65536], bb[65536];
  while (fa && fb) {
    fa.read(ba, sizeof ba);
    fb.read(bb, sizeof bb);
    if (fa.gcount() != fb.gcount() || std::memcmp(ba, bb, static_cast<size_t>(fa.gcount())) != 0) return false;
  }
  return fa.eof() && fb.eof();
}

// The first file in which two finished copies of one run differ ("" when they agree). Runs are
// deterministic: only provenance.json (times, host) may differ.
std::string run_difference(const fs::path& a, const fs::path& b) {
  std::string pa, pb;
  auto fa = run_files(a, pa), fb = run_files(b, pb);
  if (!pa.empty()) return pa;
  if (!pb.empty()) return pb;
  fa.erase("provenance.json");
  fb.erase("provenance.json");
  for (const auto& [rel, file] : fa)
    if (!fb.count(rel)) return (a / rel).string() + " is not in " + b.string();
    else if (!same_bytes(file, fb[rel])) return (a / rel).string() + " differs from " + (b / rel).string();
  for (const auto& [rel, file] : fb)
    if (!fa.count(rel)) return (b / rel).string() + " is not in " + a.string();
  return "";
}

// A copy-on-write clone of `from` as the new file `to`; false (and nothing left) where the
// filesystem cannot clone.
bool reflink(const fs::path& from, const fs::path& to) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) return false;
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  const bool ok = out >= 0 && ::ioctl(out, FICLONE, in) == 0;
  if (out >= 0) ::close(out);
  ::close(in);
  if (!ok && out >= 0) ::unlink(to.c_str());
  return ok;
}

// Copies a run folder's regular files under a temporary name, then renames it: OUT never holds
// half a run, and a copy cut short (a full disk) is removed. Each file is a reflink where the
// filesystem has them (btrfs, XFS, and NFS 4.2 / Lustre servers through copy_file_range): the
// blocks are shared copy-on-write, so the merge costs no data copy, yet OUT's file stays its own.
// Not hard links: a shard file edited in place would change the merged result with it, which
// merge's own checks of what OUT holds would then miss.
void copy_run(const fs::path& from, const fs::path& to) {
  const fs::path tmp = to.string() + ".tmp-merge";  // one name: OUT is locked, and a killed merge's is found again
  std::error_code ec;
  fs::remove_all(tmp, ec);
  try {
    std::string problem;
    const auto files = run_files(from, problem);
    if (!problem.empty()) throw std::runtime_error(problem);
    fs::create_directories(tmp);
    for (const auto& [rel, file] : files) {
      fs::create_directories((tmp / rel).parent_path());
      if (!reflink(file, tmp / rel)) fs::copy_file(file, tmp / rel);  // ext4, tmpfs: a plain copy
    }
    fs::rename(tmp, to);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

// "NAME.tmp-PID" for this NAME: what write_text_atomic leaves when it is killed.
bool temporary_of(const std::string& file, const std::string& name) {
  const std::optional<TempName> t = split_temp_name(file);
  return t && t->base == name;
}

// The temporaries a killed merge leaves in OUT, matched exactly against the names it makes: a run
// id or a user's file may hold ".tmp-" and is never one.
std::vector<fs::path> merge_temporaries(const fs::path& out, const Manifest& manifest) {
  std::set<std::string> ids, configs;
  for (size_t i = 0; i < manifest.rows.size(); ++i) {
    ids.insert(manifest.rows[i][0]);
    configs.insert(config_name(i));
  }
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out / "runs", ec)) {
    const std::string n = e.path().filename().string();
    const std::optional<TempName> t = split_temp_name(n);
    if ((n.ends_with(".tmp-merge") && ids.count(n.substr(0, n.size() - 10))) ||
        (t && t->base.ends_with(".failed") && ids.count(std::string(t->base.substr(0, t->base.size() - 7)))))
      found.push_back(e.path());
  }
  for (const auto& e : fs::directory_iterator(out / "configs", ec)) {
    const std::string n = e.path().filename().string();
    if (const std::optional<TempName> t = split_temp_name(n); t && configs.count(std::string(t->base)))
      found.push_back(e.path());
  }
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string n = e.path().filename().string();
    for (const char* own : {"version.yaml", kResolvedFile, "batch.yaml", "manifest.csv", "runs.csv", "jobs.log",
                            "provenance.json"})
      if (temporary_of(n, own)) found.push_back(e.path());
  }
  return found;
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

// The array task logs beside a script (its --output, slurm-JOB_TASK.out): task -> the newest job's.
std::map<int, std::pair<long long, fs::path>> task_logs(const fs::path& dir) {
  std::map<int, std::pair<long long, fs::path>> logs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    long long job = 0;
    int task = 0, used = 0;
    if (std::sscanf(n.c_str(), "slurm-%lld_%d.out%n", &job, &task, &used) == 2 && size_t(used) == n.size())
      if (!logs.count(task) || logs[task].first < job) logs[task] = {job, e.path()};
  }
  return logs;
}

// Whether a task log ends with slurmstepd's "CANCELLED AT ... DUE TO TIME LIMIT" (its last 64 KiB).
bool stopped_at_time_limit(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size <= 0) return false;
  in.seekg(std::max<std::streamoff>(0, size - 65536));
  std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // slurmstepd's line for a task killed at its limit, or the batch's for Slurm's warning before it
  return tail.find("DUE TO TIME LIMIT") != std::string::npos || tail.find("stopped by SIGUSR1") != std::string::npos;
}

// Lists the shards whose runs are not all done, each with its resubmit command; without a
// `battswarm slurm` script, the runs themselves. Where squeue answers, a task still in the queue
// is named as such and given no resubmit command (a second copy would fight it for its shard); a
// task its log says hit the time limit gets one with twice the limit.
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
  const std::map<int, std::pair<long long, fs::path>> logs = task_logs(script.parent_path());
  // the array jobs these shards ran in, newest first: every task of a submission shares its job id
  // (a pending task has no log yet), and a resubmitted task has its own
  std::set<long long, std::greater<>> jobs;
  for (const auto& [task, log] : logs) jobs.insert(log.first);
  std::map<long long, std::optional<std::map<int, std::string>>> queue;  // job -> its tasks in the queue
  for (long long job : jobs)
    if (queue.size() < 16) queue[job] = slurm_queued_tasks(std::to_string(job));
  std::string script_text;
  read_text_if_exists(script, script_text);
  for (int k = 0; k < shards; ++k) {
    if (failed[k] + missing[k] == 0) continue;
    const fs::path folder = script.parent_path() / ("shard-" + std::to_string(k));
    bool given = false;
    for (const fs::path& d : dirs) given = given || same_folder(d, folder);
    std::error_code ec;
    const auto log = logs.find(k);
    bool queued = false;
    for (const auto& [job, q] : queue)
      if (!queued && q && q->count(k)) {
        std::fprintf(stderr, "shard %d: still in the queue: task %lld_%d is %s; merge again when it has ended\n", k, job,
                     k, q->at(k).c_str());
        queued = true;
      }
    if (queued) continue;
    bool timed_out = false;
    // `battswarm slurm` writes each shard folder at submission; its task's batch starts jobs.log
    if (!fs::exists(folder, ec)) {
      std::fprintf(stderr, "shard %d: missing: %s does not exist; %s\n", k, folder.c_str(), count_text(total[k], "run").c_str());
    } else if (folder_kind(folder) == FolderKind::Empty) {
      std::fprintf(stderr, "shard %d: not started: %s is empty (its task never ran, or failed before it began); %s\n",
                   k, folder.c_str(), count_text(total[k], "run").c_str());
    } else if (log != logs.end() && stopped_at_time_limit(log->second.second)) {
      timed_out = true;
      std::fprintf(stderr, "shard %d: stopped at its time limit (%s): %d failed, %d not finished of %s in %s\n", k,
                   log->second.second.c_str(), failed[k], missing[k], count_text(total[k], "run").c_str(), folder.c_str());
    } else if (!fs::exists(folder / "jobs.log", ec)) {
      std::fprintf(stderr, "shard %d: not started: %s has no jobs.log (its task never ran, or refused to start); %s\n",
                   k, folder.c_str(), count_text(total[k], "run").c_str());
    } else if (!given) {
      std::fprintf(stderr, "shard %d: not merged: %s was not given to merge; %s\n", k, folder.c_str(), count_text(total[k], "run").c_str());
      continue;
    } else {
      std::fprintf(stderr, "shard %d: incomplete: %d failed, %d not finished of %s in %s\n", k, failed[k],
                   missing[k], count_text(total[k], "run").c_str(), folder.c_str());
    }
    try {
      const std::optional<long long> limit = slurm_time_minutes(slurm_script_time(script_text));
      if (timed_out && limit)  // the shard resumes: its finished runs are kept, so twice the limit is ample
        std::fprintf(stderr, "  resubmit: %s\n",
                     slurm_resubmit_command(script, std::to_string(k), slurm_time_text(2 * *limit)).text().c_str());
      else
        std::fprintf(stderr, "  resubmit: %s\n", slurm_resubmit_command(script, std::to_string(k)).text().c_str());
    } catch (const ScriptRefused& e) {
      std::fprintf(stderr, "  resubmit: task %d of %s (no shell line: %s)\n", k, script.c_str(), e.what());
    }
    ++resubmits;
  }
  if (resubmits > 0) std::fprintf(stderr, "when the resubmitted tasks have ended, run this merge again\n");
}

// An input folder: a batch folder (its own version.yaml marker) with batch.yaml and manifest.csv.
void check_input(const fs::path& d) {
  const std::string expected = "expected a shard folder written by battswarm batch";
  std::error_code ec;
  switch (folder_kind(d)) {
    case FolderKind::Absent:
      throw MergeRefused(d.string() + ": no such folder (" + expected + ")");
    case FolderKind::NotFolder:
      throw MergeRefused(d.string() + ": not a folder (" + expected + ")");
    case FolderKind::Empty:
      throw MergeRefused(d.string() + ": the folder is empty (" + expected + ")");
    case FolderKind::Other:
      if (std::string found; read_text_if_exists(d / "version.yaml", found)) {
        // a record of another build, or one without the line this program writes first
        check_same_version(d / "version.yaml", found, version_record(), "this build's; merge shards of one build only");
        config_fail({(d / "version.yaml").string(), 1, 1}, "",
                    "not written by battswarm (expected the record of the build that started a batch folder)");
      }
      if (fs::exists(d / "batch.yaml", ec))
        config_fail({(d / "version.yaml").string(), 1, 1}, "",
                    "no such file: the folder was written by a battswarm that recorded no version "
                    "(expected shards that name their build)");
      throw MergeRefused(d.string() + ": not a batch folder (expected batch.yaml and manifest.csv)");
    case FolderKind::Batch:
      if (const std::string problem = batch_parts_problem(d); !problem.empty()) throw MergeRefused(problem);
      if (!fs::is_regular_file(d / "batch.yaml", ec) || !fs::is_regular_file(d / "manifest.csv", ec))
        throw MergeRefused(d.string() + ": not a batch folder (expected batch.yaml and manifest.csv)");
      return;
  }
}

// OUT may be absent, empty, a batch folder (checked to be of this batch later), or a folder that
// holds nothing but the shards merged into it; never a run's folder, a project's or /.
void check_output(const fs::path& out, const std::vector<fs::path>& dirs) {
  const std::string advice = "; name a new or empty folder, or one of this batch, with -o OUT";
  switch (folder_kind(out)) {
    case FolderKind::Absent:
    case FolderKind::Empty:
      return;
    case FolderKind::Batch:
      if (const std::string problem = batch_parts_problem(out); !problem.empty()) throw MergeRefused(problem);
      return;
    case FolderKind::NotFolder:
      throw MergeRefused(out.string() + ": not a folder" + advice);
    case FolderKind::Other:
      break;
  }
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    if (e.path().filename() == FolderLock::kFileName) continue;
    bool input = false;
    for (const fs::path& d : dirs) input = input || same_folder(e.path(), d);
    if (!input)
      throw MergeRefused(out.string() + ": not a batch folder (it holds " + e.path().filename().string() +
                         ", which is no shard given to merge)" + advice);
  }
  if (ec) throw std::runtime_error("cannot read " + out.string() + ": " + ec.message());
}

// The --shard K/N that folder `d`'s batch recorded in its provenance.json; nullopt for a folder a
// merge wrote (it records none: it may hold runs of every shard).
std::optional<Shard> recorded_shard(const fs::path& d) {
  std::string prov;
  if (!read_text_if_exists(d / "provenance.json", prov)) return std::nullopt;
  const std::string key = "\n  \"shard\": \"";
  const size_t at = prov.find(key);
  if (at == std::string::npos) return std::nullopt;
  const size_t end = prov.find('"', at + key.size());
  try {
    return parse_shard(prov.substr(at + key.size(), end == std::string::npos ? 0 : end - at - key.size()));
  } catch (const ConfigError&) {
    throw MergeRefused((d / "provenance.json").string() + ": bad shard record (expected \"K/N\" as battswarm batch writes it)");
  }
}

// The manifest rows folder `d` claims: its recorded shard's, and every run it holds a config or a
// finished result of (a folder that ran two shards, or was merged, claims them all).
std::vector<bool> claimed_rows(const fs::path& d, const std::optional<Shard>& shard, const Manifest& manifest) {
  std::vector<bool> claims(manifest.rows.size(), false);
  std::error_code ec;
  for (size_t i = 0; i < manifest.rows.size(); ++i)
    claims[i] = (shard && shard->contains(int(i))) || fs::exists(d / "configs" / config_name(i), ec) ||
                fs::is_directory(d / "runs" / manifest.rows[i][0], ec);
  return claims;
}

std::string shard_text(const std::optional<Shard>& s) {
  return s ? "shard " + std::to_string(s->k) + "/" + std::to_string(s->n) : "a merged folder";
}

// Every input once, all of one shard layout (one N, each K once), no run claimed by two inputs:
// else a run would be taken from whichever folder came first, and jobs.log would name a shard twice.
// An input that is OUT itself gives nothing and is checked as OUT.
void check_layout(const std::vector<fs::path>& dirs, const fs::path& out, const Manifest& manifest) {
  for (size_t i = 0; i < dirs.size(); ++i)
    for (size_t j = i + 1; j < dirs.size(); ++j)
      if (same_folder(dirs[i], dirs[j]))
        throw MergeRefused(path_text(dirs[i].string()) + " and " + path_text(dirs[j].string()) +
                           " are the same folder (expected each shard once)");
  std::vector<size_t> inputs;
  std::vector<std::optional<Shard>> shards;
  std::vector<std::vector<bool>> claims;
  for (size_t i = 0; i < dirs.size(); ++i)
    if (!same_folder(dirs[i], out)) {
      inputs.push_back(i);
      shards.push_back(recorded_shard(dirs[i]));
      claims.push_back(claimed_rows(dirs[i], shards.back(), manifest));
    }
  const auto both = [&](size_t a, size_t b) {
    return path_text(dirs[inputs[a]].string()) + " (" + shard_text(shards[a]) + ") and " +
           path_text(dirs[inputs[b]].string()) + " (" + shard_text(shards[b]) + ")";
  };
  for (size_t a = 0; a < inputs.size(); ++a)
    for (size_t b = a + 1; b < inputs.size(); ++b) {
      if (shards[a] && shards[b] && shards[a]->n != shards[b]->n)
        throw MergeRefused(both(a, b) + " are shards of different --shard layouts (expected shards K/N of one N)");
      if (shards[a] && shards[b] && shards[a]->k == shards[b]->k)
        throw MergeRefused(both(a, b) + " are the same shard (expected each shard once; a copy of a shard folder?)");
    }
  // each run's first claimant, so that the check costs one pass over the manifest per input
  std::vector<size_t> owner(manifest.rows.size(), inputs.size());
  for (size_t b = 0; b < inputs.size(); ++b)
    for (size_t r = 0; r < manifest.rows.size(); ++r)
      if (claims[b][r]) {
        if (owner[r] != inputs.size())
          throw MergeRefused(both(owner[r], b) + " both hold run " + manifest.rows[r][0] +
                             " (expected shards that share no run; a folder that ran another shard too?)");
        owner[r] = b;
      }
}

// The shards' manifest.csv and configs/ against the resolved.sha256 they carry, as `batch`
// computed it: the run count and the manifest's own hash always, the digest of the manifest and
// every config once the inputs hold every run's config.
void check_resolved(const std::vector<fs::path>& dirs, const std::string& manifest_text, const Manifest& manifest,
                    const std::string& digest) {
  const fs::path record = dirs[0] / kResolvedFile;
  const std::string suffix = "  manifest and ", own = "  manifest.csv\n";
  const size_t at = digest.find(suffix), end = digest.find('\n');
  const std::string count = at == std::string::npos || end == std::string::npos ? "" : digest.substr(at + suffix.size(), end + 1 - at - suffix.size());
  const std::string second = end == std::string::npos ? "" : digest.substr(end + 1);
  const auto hex64 = [](const std::string& s) { return s.size() >= 64 && s.find_first_not_of("0123456789abcdef") == 64; };
  if (at != 64 || !hex64(digest) || !count.ends_with(" resolved run configs\n") || second.size() != 64 + own.size() ||
      !hex64(second) || !second.ends_with(own))
    throw MergeRefused(record.string() + ": not a record battswarm batch wrote (expected \"SHA256  manifest and N "
                       "resolved run configs\" and \"SHA256  manifest.csv\"; a folder of an older build?)");
  const std::string runs = count.substr(0, count.size() - 22);
  if (runs != std::to_string(manifest.rows.size()))
    throw MergeRefused((dirs[0] / "manifest.csv").string() + ": " + count_text(long(manifest.rows.size()), "run") +
                       ", but " + record.string() + " records " + message_text(runs) +
                       " resolved run configs (the manifest was cut short or edited since the batch wrote it)");
  // a row edited in place keeps the count: the manifest's own hash tells, even in a lone shard
  if (sha256_hex(manifest_text) != second.substr(0, 64))
    throw MergeRefused((dirs[0] / "manifest.csv").string() + " does not hash to the manifest.csv line of " +
                       record.string() + " (a row edited since the batch wrote it; expected the batch's own manifest)");
  std::vector<std::string> configs;
  for (size_t i = 0; i < manifest.rows.size(); ++i) {
    std::string text;
    bool found = false;
    for (const fs::path& d : dirs)
      if ((found = read_text_if_exists(d / "configs" / config_name(i), text))) break;
    if (!found) return;  // a shard without the others: its configs alone do not make the digest
    configs.push_back(text);
  }
  if (resolved_digest_text(manifest_text, configs) != digest)
    throw MergeRefused((dirs.size() == 1 ? (dirs[0] / "manifest.csv").string() + " and " + (dirs[0] / "configs").string()
                                         : "the manifest.csv and configs/ of the merged folders") +
                       " do not hash to " + record.string() +
                       " (a file cut short or edited since the batch wrote it; expected the batch's own files)");
}

// What one shard gives: its configs, finished runs, failure records.
struct Plan {
  std::map<std::string, fs::path> configs;  // name -> source file
  std::map<std::string, fs::path> runs;     // id -> source run folder
  std::map<std::string, fs::path> failed;   // id -> source .failed file
  std::vector<std::string> not_copied;      // damaged shard runs, one line each
};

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
      std::fprintf(stderr, "battswarm merge: unknown option '%s'%s\n", message_line(args[i]).c_str(),
                   option_hint("merge", args[i]).c_str());
      return 2;
    } else {
      dirs.push_back(args[i]);
    }
  }
  if (dirs.empty()) {
    std::fprintf(stderr, "battswarm merge: no shard folders given (usage: battswarm merge [-o OUT] DIR...)\n");
    return 2;
  }
  if (out.empty()) {
    // shards side by side (as `battswarm slurm` lays them out: OUT/shard-K) merge into their parent
    const fs::path parent = fs::absolute(dirs[0]).lexically_normal().parent_path();
    for (const fs::path& d : dirs)
      if (fs::absolute(d).lexically_normal().parent_path() != parent) {
        std::fprintf(stderr, "battswarm merge: %s and %s are not in one folder; name the output with -o OUT\n",
                     message_line(dirs[0].string()).c_str(), message_line(d.string()).c_str());
        return 2;
      }
    out = parent;
  }
  try {
    // A shard folder of a `battswarm slurm` layout that is absent or empty was never started by its
    // task: it is left out here and listed below with its resubmit command, not refused. With no
    // shard left, the slurm folder's own snapshot stands in, so runs.csv lists every run as missing.
    if (const auto [script, shards] = find_slurm_script(out, dirs); shards > 0) {
      std::vector<fs::path> present;
      for (const fs::path& d : dirs) {
        const fs::path full = fs::absolute(d).lexically_normal();
        const std::string name = full.filename().string();
        int k = -1, used = 0;
        const bool shard_name = std::sscanf(name.c_str(), "shard-%d%n", &k, &used) == 1 && size_t(used) == name.size() &&
                                k >= 0 && k < shards && full.parent_path() == script.parent_path();
        const FolderKind kind = folder_kind(d);
        if (!(shard_name && (kind == FolderKind::Absent || kind == FolderKind::Empty))) present.push_back(d);
      }
      if (present.empty() && folder_kind(out) == FolderKind::Batch) present.push_back(out);
      if (!present.empty()) dirs = present;
    }
    // every folder must be a batch folder of the same build, batch and resolved configs
    for (const fs::path& d : dirs) check_input(d);
    std::vector<std::string> versions, batches, manifests, digests;
    for (const fs::path& d : dirs) {
      versions.push_back(read_text(d / "version.yaml"));
      check_same_version(d / "version.yaml", versions.back(), versions[0],
                         "as in " + (dirs[0] / "version.yaml").string() + "; merge shards of one build only");
    }
    for (const fs::path& d : dirs) {
      batches.push_back(read_text(d / "batch.yaml"));
      if (batches.back() != batches[0])
        throw MergeRefused(d.string() + "/batch.yaml differs from " + dirs[0].string() +
                           "/batch.yaml (expected shards of one batch)");
      manifests.push_back(read_text(d / "manifest.csv"));
      if (manifests.back() != manifests[0])
        throw MergeRefused(d.string() + "/manifest.csv differs from " + dirs[0].string() + "/manifest.csv");
    }
    for (const fs::path& d : dirs) {
      std::string r;
      if (!read_text_if_exists(d / kResolvedFile, r))
        throw MergeRefused((d / kResolvedFile).string() +
                           ": no such file (expected the digest of the batch's resolved configs that battswarm "
                           "batch writes; a folder of an older build?)");
      digests.push_back(r);
      if (r != digests[0])
        throw MergeRefused((d / kResolvedFile).string() + " differs from " + (dirs[0] / kResolvedFile).string() +
                           ": the batch resolved to other configs (a base file edited between shards, another "
                           "base beside the same batch text, or a method plugin rebuilt); merge shards resolved alike only");
    }
    const std::string &version = versions[0], &batch = batches[0], &manifest = manifests[0], &digest = digests[0];
    const Manifest parsed = parse_manifest(manifest);
    check_resolved(dirs, manifest, parsed, digest);
    check_layout(dirs, out, parsed);
    std::map<std::string, size_t> index_of;
    std::vector<std::string> ids;
    for (size_t i = 0; i < parsed.rows.size(); ++i) index_of[parsed.rows[i][0]] = i, ids.push_back(parsed.rows[i][0]);

    std::error_code ec;
    // OUT's own files, and what each shard gives checked against the others and against OUT
    const auto check_out_files = [&] {
      std::string old;
      if (read_text_if_exists(out / "version.yaml", old))
        check_same_version(out / "version.yaml", old, version,
                           "as in the merged folders' version.yaml; merge into a folder of the same build");
      if (read_text_if_exists(out / kResolvedFile, old)) {
        if (old != digest)
          throw MergeRefused((out / kResolvedFile).string() + " differs from the merged folders' " + kResolvedFile +
                             ": OUT holds this batch resolved to other configs; merge into another folder");
      } else {
        for (const char* f : {"batch.yaml", "manifest.csv", "runs", "configs"})
          if (fs::exists(out / f, ec))
            throw MergeRefused(out.string() + ": a batch folder without " + kResolvedFile +
                               " (its runs' resolved configs cannot be checked); merge into another folder");
      }
      if (read_text_if_exists(out / "batch.yaml", old) && old != batch)
        throw MergeRefused((out / "batch.yaml").string() + " differs from the merged folders' batch.yaml");
      if (read_text_if_exists(out / "manifest.csv", old) && old != manifest)
        throw MergeRefused((out / "manifest.csv").string() + " differs from the merged folders' manifest.csv");
      // a run OUT holds already is whole, its own (no link) and of the shards' build, or nothing is merged into OUT
      for (const auto& [id, index] : index_of) {
        const fs::path run = out / "runs" / id;
        if (fs::is_symlink(run, ec))
          throw MergeRefused(run.string() + ": a link, not a run folder (expected the runs battswarm wrote; delete the "
                             "link and merge again)");
        if (!fs::is_directory(run, ec)) continue;
        if (const std::string problem = finished_run_problem(run); !problem.empty()) throw MergeRefused(problem);
        if (const std::string problem = run_build_problem(run, version); !problem.empty())
          throw MergeRefused(problem + "; delete " + run.string() + " and merge again");
      }
    };
    const auto make_plan = [&] {
      Plan plan;
      for (const fs::path& d : dirs) {
        if (same_folder(d, out)) continue;
        if (fs::is_directory(d / "configs", ec))
          for (const auto& e : fs::directory_iterator(d / "configs")) {
            const std::string name = e.path().filename().string();
            const size_t digits = name.find_first_not_of("0123456789");
            if (digits == 0 || digits == std::string::npos || name.substr(digits) != ".yaml") continue;  // temporaries
            if (!fs::is_regular_file(e.symlink_status()))
              throw MergeRefused(e.path().string() + ": not a regular file (expected a run's resolved config)");
            for (const fs::path& have : {out / "configs" / name, plan.configs.count(name) ? plan.configs[name] : fs::path()})
              if (!have.empty() && fs::exists(have, ec) && !same_bytes(have, e.path()))
                throw MergeRefused(have.string() + " differs from " + e.path().string() +
                                   " (expected the same resolved config; a file cut short? delete " + have.string() +
                                   " and merge again)");
            plan.configs.emplace(name, e.path());
          }
        if (!fs::is_directory(d / "runs", ec)) continue;
        std::set<fs::path> temporaries;  // what a killed batch leaves: never a result, never copied
        for (const fs::path& t : stale_temporaries(d, ids)) temporaries.insert(t);
        for (const auto& e : fs::directory_iterator(d / "runs")) {
          const std::string name = e.path().filename().string();
          const bool failure = name.ends_with(".failed") && index_of.count(name.substr(0, name.size() - 7));
          // every entry is a run of the manifest, its failure record or a temporary: anything
          // else (a run of another manifest, a renamed run, a link) is not silently left out
          if (!temporaries.count(e.path()) && (e.is_symlink() || !(index_of.count(name) || failure)))
            throw MergeRefused(e.path().string() + (e.is_symlink() ? ": a link, not a run folder the batch wrote"
                                                                    : ": no run of the folder's manifest.csv has this name") +
                               " (expected only the batch's own runs in runs/; move it out and merge again)");
          if (fs::is_directory(e.symlink_status()) && index_of.count(name)) {
            if (const std::string problem = finished_run_problem(e.path()); !problem.empty()) {
              plan.not_copied.push_back(problem);
              continue;
            }
            // the run ran its shard's resolved config, byte for byte
            const fs::path ran = e.path() / "config.yaml", given = d / "configs" / config_name(index_of[name]);
            std::string ran_text, given_text;
            if (!read_text_if_exists(ran, ran_text) || !read_text_if_exists(given, given_text)) {
              plan.not_copied.push_back((read_text_if_exists(ran, ran_text) ? given : ran).string() +
                                        ": missing; delete " + e.path().string() + " to run it again");
              continue;
            }
            if (ran_text != given_text)
              throw MergeRefused(ran.string() + " differs from " + given.string() +
                                 " (the run did not run its batch's resolved config; delete " + e.path().string() +
                                 " to run it again)");
            if (const std::string problem = run_build_problem(e.path(), version); !problem.empty())
              throw MergeRefused(problem + "; delete " + e.path().string() + " to run it again");
            for (const fs::path& have : {out / "runs" / name, plan.runs.count(name) ? plan.runs[name] : fs::path()})
              if (!have.empty() && fs::is_directory(have, ec))
                if (const std::string diff = run_difference(have, e.path()); !diff.empty())
                  throw MergeRefused("two copies of run " + name + " differ: " + diff +
                                     " (expected the same bytes; delete the damaged one and merge again)");
            plan.runs.emplace(name, e.path());
          } else if (name.ends_with(".failed") && index_of.count(name.substr(0, name.size() - 7)) &&
                     fs::is_regular_file(e.symlink_status())) {
            plan.failed.emplace(name.substr(0, name.size() - 7), e.path());
          }
        }
      }
      return plan;
    };
    // everything is checked before OUT is created or locked (a refusal writes nothing), then again
    // under the lock, when nobody else writes there
    check_output(out, dirs);
    check_out_files();
    make_plan();
    if (!fs::exists(out, ec)) {
      fs::create_directories(out, ec);
      if (ec) throw std::runtime_error("cannot create " + out.string() + ": " + ec.message());
    }
    FolderLock lock(out, "merge");
    check_output(out, dirs);
    check_out_files();
    const Plan plan = make_plan();

    // written: each file under a temporary name, then renamed
    const auto write_if_absent = [&](const fs::path& file, const std::string& text) {
      std::string have;
      if (!read_text_if_exists(file, have)) write_text_atomic(file, text);
    };
    write_if_absent(out / "version.yaml", version);
    write_if_absent(out / kResolvedFile, digest);
    write_if_absent(out / "batch.yaml", batch);
    write_if_absent(out / "manifest.csv", manifest);
    fs::create_directories(out / "runs");
    fs::create_directories(out / "configs");
    // what a merge killed mid-way left (we hold the lock: nobody else writes here)
    for (const fs::path& t : merge_temporaries(out, parsed)) fs::remove_all(t);
    for (const auto& [name, from] : plan.configs)
      if (!fs::exists(out / "configs" / name, ec)) write_text_atomic(out / "configs" / name, read_text(from), false);
    int copied = 0;
    for (const auto& [id, from] : plan.runs) {
      if (fs::is_directory(out / "runs" / id, ec)) continue;
      copy_run(from, out / "runs" / id);
      ++copied;
    }
    // a failure counts only while no copy of the run is finished; the shard's latest record wins
    for (const auto& [id, from] : plan.failed)
      if (!fs::is_directory(out / "runs" / id, ec)) write_text_atomic(out / "runs" / (id + ".failed"), read_text(from));
    for (const auto& [id, index] : index_of)
      if (fs::is_directory(out / "runs" / id, ec)) fs::remove(out / "runs" / (id + ".failed"), ec);

    Provenance prov;
    prov.kind = "batch";
    prov.command = {"battswarm", "merge"};
    prov.command.insert(prov.command.end(), args.begin(), args.end());
    prov.started_at = utc_now();
    const RunsTable table = runs_csv(out, parsed, [](int) { return true; });
    write_text_atomic(out / "runs.csv", table.csv);
    std::string log;
    read_text_if_exists(out / "jobs.log", log);
    for (const fs::path& d : dirs)
      if (!same_folder(d, out)) log += utc_now() + " merged " + d.string() + "\n";
    for (const std::string& n : plan.not_copied) log += utc_now() + " not copied: " + n + "\n";
    write_text_atomic(out / "jobs.log", log, false);
    prov.ended_at = utc_now();
    write_provenance(prov, out);
    for (size_t i = 0; i < plan.not_copied.size() && i < 10; ++i)
      std::fprintf(stderr, "not copied (damaged): %s\n", plan.not_copied[i].c_str());
    if (plan.not_copied.size() > 10)
      std::fprintf(stderr, "... and %zu more damaged runs not copied (see %s)\n", plan.not_copied.size() - 10,
                   (out / "jobs.log").c_str());
    std::fprintf(stderr, "merged %s into %s: %s copied; %d ok, %d failed, %d missing -> %s\n",
                 count_text(long(dirs.size()), "folder").c_str(), out.c_str(), count_text(copied, "run").c_str(), table.ok, table.failed, table.missing,
                 (out / "runs.csv").c_str());
    report_unfinished(out, dirs, parsed, table);
    return table.failed + table.missing > 0 ? 1 : 0;
  } catch (const MergeRefused& e) {
    std::fprintf(stderr, "battswarm merge: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const ConfigError& e) {  // folders of different builds (version.yaml)
    std::fprintf(stderr, "%s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {  // FolderBusy, a full disk, an unreadable shard
    std::fprintf(stderr, "battswarm merge: %s\n", message_line(e.what()).c_str());
    return 1;
  }
}

}  // namespace battswarm
