// battswarm run CONFIG.yaml [-o DIR] [--force] [--quiet] [key=value ...]: one simulation,
// headless. The run is written into a temporary sibling DIR.tmp-PID and renamed into place
// when complete, so DIR never holds half a run or a mix of two runs.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis/figures.h"
#include "app/batch_files.h"
#include "app/batch_spec.h"
#include "app/commands.h"
#include "sim/message_text.h"
#include "app/folder_lock.h"
#include "app/provenance.h"
#include "app/run_simulation.h"
#include "app/stop_signals.h"
#include "render/outputs.h"
#include "sim/config_yaml.h"
#include "sim/sha256.h"
#include "sim/count_text.h"
#include "sim/temp_name.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> temp_siblings(const fs::path& dir);

// A new folder under ./out/ named after the config and the seed; never an existing one, nor one
// that another run started in the same second is writing (its DIR.tmp-PID is there).
fs::path default_out_dir(const std::string& config_path, uint64_t seed) {
  const std::string stem = fs::path(config_path).stem().string();
  std::string when = utc_now();
  for (char& c : when)
    if (c == ':') c = '-';
  fs::path base = fs::path("out") / (stem + "_seed" + std::to_string(seed) + "_" + when);
  fs::path dir = base;
  for (int k = 2; fs::exists(dir) || !temp_siblings(dir).empty(); ++k) dir = base.string() + "_" + std::to_string(k);
  return dir;
}

// Bad input about the output folder: exit 2.
struct FolderRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What in an earlier run's folder this program did not write ("" when nothing): --force replaces a
// run's folder whole, so a user's file put there (or a folder that merely holds a run's
// provenance.json) is never deleted with it.
std::string foreign_file(const fs::path& dir) {
  // the names `run`, `render`, `report`, `plot`, `view` and a batch's worker write into a run's folder
  static const char* const kRunFiles[] = {"config.yaml", "provenance.json", "summary.csv", "summary.json",
                                          "timeseries.csv", "rounds.csv", "robots.csv", "trajectory.bin",
                                          "video.mp4", "report.md", "view.html", "worker.log", ".battswarm.lock"};
  // exact names only: figures plot draws for a run (or lists in its record), stills the recorded config renders
  std::set<std::string> figures = {analysis::kFiguresListName}, stills;
  for (const std::string& f : analysis::figure_names(analysis::DirKind::Run)) {
    figures.insert(f + ".csv");
    for (const std::string& ext : analysis::figure_formats()) figures.insert(f + "." + ext);
  }
  std::error_code st_ec;
  try {
    figures.merge(analysis::figures_list((dir / "figures").string()));
  } catch (const std::exception&) {  // an unreadable list: only the names plot draws are ours
  }
  try {
    if (fs::is_regular_file(fs::symlink_status(dir / "config.yaml", st_ec))) {
      const RunConfig recorded = load_run_config((dir / "config.yaml").string());
      if (render_output_dir(recorded, dir) == dir)
        for (const double t : still_times(recorded)) stills.insert(still_name(t));
    }
  } catch (const std::exception&) {  // an unreadable record: no still is provably ours
  }
  const auto ours = [&](const fs::path& p, bool in_figures) {
    const std::string n = p.filename().string();
    if (in_figures) return figures.count(n) > 0;
    for (const char* k : kRunFiles)
      if (n == k) return true;
    if (stills.count(n)) return true;
    // what a render killed outright left staged: video.tmp-PID.mp4, a still's STEM.tmp-PID.png,
    // .write-check.tmp-PID (exact names: "video.tmp-1-notes.txt" is a user's)
    if (const auto v = split_staged_name(n, ".mp4")) return v->base == "video";
    if (const auto s = split_staged_name(n, ".png")) return stills.count(std::string(s->base) + ".png") > 0;
    const auto w = split_temp_name(n);
    return w && w->base == ".write-check";
  };
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const fs::path p = e.path();
    if (e.is_directory(ec) && !e.is_symlink(ec) && p.filename() == "figures") {
      for (const auto& f : fs::directory_iterator(p, ec))
        if (!f.is_regular_file(ec) || f.is_symlink(ec) || !ours(f.path(), true)) return f.path().string();
      continue;
    }
    if (!e.is_regular_file(ec) || e.is_symlink(ec) || !ours(p, false)) return p.string();
  }
  if (ec) return dir.string() + " (" + ec.message() + ")";
  std::string prov;
  try {
    if (!read_text_if_exists(dir / "provenance.json", prov)) return (dir / "provenance.json").string() + " (missing)";
  } catch (const std::exception&) {
    return (dir / "provenance.json").string() + " (unreadable)";
  }
  if (prov.find("\"kind\": \"run\"") == std::string::npos) return (dir / "provenance.json").string() + " (not a run's)";
  return "";
}

// Checks DIR before any work: a new or empty folder, or (with --force) an earlier run.
void check_out_dir(const fs::path& dir, bool force) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw FolderRefused(dir.string() + ": exists and is not a folder");
  if (fs::is_empty(dir, ec)) return;
  if (!force)
    throw FolderRefused(dir.string() +
                        ": the folder is not empty (an earlier run?); give a new folder, or --force to replace it");
  if (const std::string foreign = foreign_file(dir); !foreign.empty())
    throw FolderRefused(dir.string() +
                        ": --force replaces only an earlier run's folder, holding only what battswarm writes there, "
                        "and this one holds " + foreign + "; remove it yourself or give another folder");
}

// The file a run writes first into every temporary folder it makes, and removes last before the
// rename: what proves a DIR.tmp-PID folder is battswarm's, so that a user's folder so named is never
// removed.
constexpr const char* kTempMarker = ".battswarm-run-temporary";

// Whether `tmp` is a folder this program made (not a link, holding the marker as a regular file).
bool is_our_temp_dir(const fs::path& tmp) {
  struct stat st {};
  return ::lstat(tmp.c_str(), &st) == 0 && S_ISDIR(st.st_mode) &&
         ::lstat((tmp / kTempMarker).c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// Whether `tmp`'s marker is flocked, that is, a live run (on any host sharing the folder) writes
// into it; its first line then names that run ("battswarm run (pid P on HOST since T)").
std::optional<std::string> live_holder(const fs::path& tmp) {
  const int fd = ::open((tmp / kTempMarker).c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> holder;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    char buf[512];
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string s = n > 0 ? std::string(buf, size_t(n)) : std::string();
    if (const size_t nl = s.find('\n'); nl != std::string::npos) s.resize(nl);
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    holder = s.rfind("battswarm run ", 0) == 0 ? s : "another battswarm run";
  }
  ::close(fd);
  return holder;
}

// DIR.tmp-PID siblings of `dir` (exact names: digits after the dot-tmp-dash), this process's excluded.
std::vector<fs::path> temp_siblings(const fs::path& dir) {
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  const std::string base = dir.filename().string();
  std::vector<fs::path> found;
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::optional<TempName> t = split_temp_name(name);
    if (!t || t->base != base || t->pid == ::getpid()) continue;
    found.push_back(dir.parent_path() / name);  // named as the user named DIR, without a "./"
  }
  std::sort(found.begin(), found.end());
  return found;
}

// Whether `p` is a folder (not a link to one) with nothing in it.
bool is_empty_real_dir(const fs::path& p) {
  struct stat st {};
  std::error_code ec;
  return ::lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && fs::is_empty(p, ec) && !ec;
}

// Removes DIR.tmp-PID folders of earlier runs into DIR that died without cleaning up (kill -9):
// only that exact name, only when no process PID is alive (kill(PID, 0) says ESRCH), and only when
// it holds the marker or is empty (a run killed between its mkdir and its marker; rmdir removes
// nothing but an empty folder, so no file is lost); anything else so named is a user's, left as it
// is and reported.
void remove_stale_temp_dirs(const fs::path& dir) {
  // one pass over DIR's siblings (a batch's runs/ may hold 100000): a live holder refuses the run
  // with its pid and host (exit 1, bad timing); a killed run's flock is gone with it, so its
  // leftover never blocks
  const std::vector<fs::path> siblings = temp_siblings(dir);
  for (const fs::path& tmp : siblings)
    if (is_our_temp_dir(tmp))
      if (const auto holder = live_holder(tmp))
        throw FolderBusy(path_text(dir.string()) + " is being written by " + *holder + " (into " +
                         path_text(tmp.string()) + "); wait for it to end or stop it, then run this again");
  for (const fs::path& tmp : siblings) {
    const std::string name = tmp.filename().string();
    const long pid = split_temp_name(name)->pid;  // temp_siblings() kept only such names
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;
    if (is_empty_real_dir(tmp) && ::rmdir(tmp.c_str()) == 0) continue;
    if (live_holder(tmp)) continue;  // a live run of another host sharing the folder (same pid number)
    if (!is_our_temp_dir(tmp)) {
      std::fprintf(stderr, "battswarm run: left %s as it is: named like a run's temporary folder, but battswarm did "
                           "not make it\n", path_text(tmp.string()).c_str());
      continue;
    }
    std::error_code rm_ec;
    fs::remove_all(tmp, rm_ec);
  }
}

// The marker of this process's temporary folder, held open (and flocked) until the run is in place.
int g_marker_fd = -1;

// The temporary sibling, created new with the marker in it; on the same file system as DIR, so the
// final rename is atomic. A name taken by something battswarm did not make is refused, never removed.
fs::path make_temp_dir(const fs::path& dir) {
  const fs::path tmp = dir.string() + ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  if (!dir.parent_path().empty()) fs::create_directories(dir.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create " + dir.parent_path().string() + ": " + ec.message());
  remove_stale_temp_dirs(dir);
  const auto cannot = [&] { return std::runtime_error("cannot create " + tmp.string() + ": " + std::strerror(errno)); };
  if (::mkdir(tmp.c_str(), 0755) != 0) {
    if (errno != EEXIST) throw cannot();
    // an earlier run's, whose pid this process now has: marked, or empty (killed before its marker)
    if (is_our_temp_dir(tmp))
      fs::remove_all(tmp, ec);
    else if (!is_empty_real_dir(tmp) || ::rmdir(tmp.c_str()) != 0)
      throw FolderRefused(path_text(tmp.string()) + ": the run's temporary folder name is taken by something "
                                                    "battswarm did not make; it is left as it is (remove or rename it yourself)");
    if (::mkdir(tmp.c_str(), 0755) != 0) throw cannot();
  }
  // the marker stays open and flocked for the run's life: what tells a second run (any host) it is busy
  const int fd = ::open((tmp / kTempMarker).c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    fs::remove_all(tmp, ec);
    throw std::runtime_error("cannot create " + (tmp / kTempMarker).string() + ": " + std::strerror(err));
  }
  g_marker_fd = fd;
  const std::string who = lock_holder_line("run");
  [[maybe_unused]] const ssize_t n = ::pwrite(fd, who.data(), who.size(), 0);  // best effort: the flock is the lock
  struct stat a {}, b {};
  if (::stat(dir.c_str(), &a) == 0 && ::stat(tmp.c_str(), &b) == 0 && a.st_dev != b.st_dev) {
    fs::remove_all(tmp, ec);
    throw FolderRefused(dir.string() + ": is a mount point (another file system than its parent folder), so a "
                                       "run cannot be renamed into it; give a folder inside it");
  }
  return tmp;
}

// Puts the finished run in place: a rename onto a missing or empty DIR, or (--force) an atomic
// exchange with the earlier run, which is deleted afterwards.
void commit(const fs::path& tmp, const fs::path& dir, bool force) {
  if (std::rename(tmp.c_str(), dir.c_str()) == 0) return;
  if (errno != ENOTEMPTY && errno != EEXIST)
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + dir.string() + ": " + std::strerror(errno));
  if (!force) throw std::runtime_error(dir.string() + ": something was written into the folder while the run went");
  if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) != 0) {
    // a file system without RENAME_EXCHANGE: move the old run aside first
    const fs::path old = dir.string() + ".old-" + std::to_string(::getpid());
    if (::renameat2(AT_FDCWD, dir.c_str(), AT_FDCWD, old.c_str(), RENAME_NOREPLACE) != 0 ||  // never onto a user's
        std::rename(tmp.c_str(), dir.c_str()) != 0)
      throw std::runtime_error("cannot replace " + dir.string() + " with " + tmp.string() + ": " + std::strerror(errno));
    std::error_code ec;
    fs::remove_all(old, ec);
    return;
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);  // now the earlier run
}

// `run CONFIG -m key=a,b ...`: a batch without a file, run like `battswarm batch` into a folder
// named after the config and the generated batch (the same command resumes it).
int multirun_main(const Args& args, const std::string& config_path, const std::vector<std::string>& overrides,
                  const std::optional<std::string>& seeds_given, const Args& batch_options, const std::string& out, bool one_run_flag) {
  if (one_run_flag) {
    std::fprintf(stderr, "battswarm run: --force and --quiet are for one run, not with -m (a multirun resumes "
                         "its folder, as battswarm batch does)\n");
    return 2;
  }
  uint64_t seeds = 0;
  if (seeds_given) {
    const std::string& seeds_text = *seeds_given;
    const bool digits = !seeds_text.empty() && seeds_text.size() <= 6 && seeds_text.find_first_not_of("0123456789") == std::string::npos;
    if (!digits || std::stoull(seeds_text) < 1 || std::stoull(seeds_text) > kMaxBatchRuns) {
      std::fprintf(stderr, "battswarm run: --seeds: expected a count of seeds from 1 to %zu (got \"%s\")\n",
                   kMaxBatchRuns, message_text(seeds_text).c_str());
      return 2;
    }
    seeds = std::stoull(seeds_text);
  }
  std::string text;
  try {
    text = multirun_batch_text(config_path, overrides, seeds);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::string dir = out;
  if (dir.empty())
    dir = (fs::path("out") / (fs::path(config_path).stem().string() + "-multirun-" + sha256_hex(text).substr(0, 8)))
              .string();
  return run_multirun(args, batch_options, text, dir);
}

}  // namespace

int cmd_run(const Args& args) {
  std::string config_path, out;
  bool quiet = false, force = false, multirun = false;
  std::vector<std::string> overrides;
  std::optional<std::string> seeds;     // -m: --seeds N or seeds=N
  Args batch_options = {"<run -m>"};    // -m: the batch flags, handed to the batch runner
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-m" || a == "--multirun") {
      multirun = true;
    } else if (a == "--seeds" || a.starts_with("seeds=")) {
      if (a == "--seeds" && i + 1 >= args.size()) {
        std::fprintf(stderr, "battswarm run: --seeds needs a count\n");
        return 2;
      }
      seeds = a == "--seeds" ? args[++i] : a.substr(6);
    } else if (a == "-j" || a == "--jobs" || a == "--shard" || a == "--reuse" || a == "--resume" ||
               (a.starts_with("-j") && a.size() > 2)) {
      // the batch flags, for -m (checked there); --reuse takes the folders after it
      batch_options.push_back(a);
      if ((a == "-j" || a == "--jobs" || a == "--shard") && i + 1 < args.size()) batch_options.push_back(args[++i]);
      if (a == "--reuse")
        while (i + 1 < args.size() && !args[i + 1].starts_with("-") && args[i + 1].find('=') == std::string::npos)
          batch_options.push_back(args[++i]);
    } else if (a == "-o" || a == "--out") {
      if (i + 1 >= args.size() || args[i + 1].empty()) {  // an empty name would mean the default folder
        std::fprintf(stderr, "battswarm run: -o needs a folder\n");
        return 2;
      }
      out = args[++i];
      if (const std::string why = dash_value_refusal(a, out, "a folder"); !why.empty()) {
        std::fprintf(stderr, "battswarm run: %s\n", why.c_str());
        return 2;
      }
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (a == "--force") {
      force = true;
    } else if (a.find('=') != std::string::npos) {
      overrides.push_back(a);
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "battswarm run: unknown option '%s' (see battswarm run --help)%s\n", a.c_str(),
                   option_hint("run", a).c_str());
      return 2;
    } else if (config_path.empty()) {
      config_path = a;
    } else {
      std::fprintf(stderr, "battswarm run: unexpected argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (config_path.empty()) {
    std::fprintf(stderr, "battswarm run: no config file given (usage: battswarm run CONFIG.yaml [-o DIR] [--force] [--quiet] [key=value ...])\n");
    return 2;
  }
  if (!multirun && (batch_options.size() > 1 || seeds)) {
    std::fprintf(stderr, "battswarm run: %s is for a multirun (-m); one run takes -o, --force, --quiet\n",
                 seeds ? "--seeds" : batch_options[1].c_str());
    return 2;
  }
  if (multirun) return multirun_main(args, config_path, overrides, seeds, batch_options, out, quiet || force);
  // from the start, so that a signal while the config loads or the world is built ends the run
  // as one mid-run does (its temporary folder removed, exit 128 + signal)
  install_stop_handlers();
  RunConfig config;
  try {
    // read once (a FIFO gives its bytes once), then told apart from a batch file
    const YamlDoc doc = YamlDoc::from_file(config_path);
    refuse_batch_for_run(doc);
    config = load_run_config(doc, overrides);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  fs::path dir = out.empty() ? default_out_dir(config_path, config.seed) : fs::path(out).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "out/run/" names out/run
  if (dir.filename().empty() || dir.filename() == "." || dir.filename() == "..") {
    std::fprintf(stderr, "battswarm run: -o %s: name the run's folder itself, not . or ..\n", out.c_str());
    return 2;
  }
  RunOptions options;
  options.progress = !quiet;
  options.command = {"battswarm", "run"};
  options.command.insert(options.command.end(), args.begin(), args.end());
  const auto interrupted = [&](int sig) {
    std::fprintf(stderr, "battswarm run: %s; the run is not kept (%s left as it was)\n", RunInterrupted(sig).what(),
                 dir.c_str());
    return stopped_exit_code(sig);
  };
  if (const int sig = stop_signal()) return interrupted(sig);
  fs::path tmp;
  try {
    check_out_dir(dir, force);
    tmp = make_temp_dir(dir);  // refuses (FolderBusy) while another run writes DIR
  } catch (const FolderRefused& e) {
    std::fprintf(stderr, "battswarm run: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {  // the environment, or another run writing DIR (FolderBusy)
    std::fprintf(stderr, "battswarm run: %s\n", message_line(e.what()).c_str());
    return 1;
  }
  // on any failure the partial run goes with its temporary folder; DIR is as it was
  auto discard = [&] {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  };
  try {
    const RunSummary s = run_simulation(config, tmp, options);
    if (const int sig = stop_signal()) throw RunInterrupted(sig);  // the last moment DIR is still as it was
    if (::unlink((tmp / kTempMarker).c_str()) != 0)  // the run's folder holds only the run's files
      throw std::runtime_error("cannot remove " + (tmp / kTempMarker).string() + ": " + std::strerror(errno));
    commit(tmp, dir, force);
    if (!quiet)
      std::printf("%s: %s, %s, seed %llu: %s after %.1f s, %s, eta' %.4g -> %s\n",
                  config_path.c_str(), s.method.c_str(), count_text(s.swarm_size, "robot").c_str(), (unsigned long long)s.seed,
                  s.stop_reason.c_str(), s.sim_seconds, count_text(s.resources_collected, "resource").c_str(), s.eta_prime,
                  dir.c_str());
  } catch (const RunInterrupted& e) {
    discard();
    return interrupted(e.signal);
  } catch (const std::exception& e) {
    discard();
    std::fprintf(stderr, "battswarm run: %s; the run is not kept (%s left as it was)\n", e.what(), dir.c_str());
    return 1;
  }
  return 0;
}

}  // namespace battswarm
