// battswarm tune TUNE.yaml [-j N] [-o DIR] [--reuse DIR...]: a derivative-free search (NLopt)
// over declared config keys for the best value of a declared objective, each evaluation a batch
// (`battswarm batch`, so parallel, resumable and byte-deterministic), then the best and the start
// validated on fresh seeds with a BCa interval (docs/tune.md).
#include <algorithm>
#include <set>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <nlopt.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "analysis/bootstrap.h"
#include "analysis/csv.h"
#include "analysis/data.h"
#include "app/batch_files.h"
#include "app/commands.h"
#include "sim/message_text.h"
#include "app/folder_lock.h"
#include "app/progress.h"
#include "app/provenance.h"
#include "app/stop_signals.h"
#include "app/tune_spec.h"
#include "sim/config_yaml.h"
#include "sim/temp_name.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// A stop signal, or a batch that stopped on one: the tune ends; running it again resumes.
struct Stopped {
  int signal;
};

// NLopt's seed for its stochastic algorithms (GN_CRS2_LM, GN_ISRES, GN_ESCH): fixed, never the time.
constexpr unsigned long kNloptSeed = 20261217;
// The search stops once a step moves every key by less than this fraction of its value.
constexpr double kXtolRel = 1e-4;

struct TuneOptions {
  std::string path;
  fs::path out;
  int jobs = 0;
  std::vector<fs::path> reuse;  // tune or batch folders whose finished runs the batches may copy
};

TuneOptions parse_options(const Args& args) {
  TuneOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size() || args[i + 1].empty()) throw UsageError(a + ": expected a value after it");
      return args[++i];
    };
    if (a == "-j" || a == "--jobs" || (a.rfind("-j", 0) == 0 && a.size() > 2)) {
      const std::string s = a.size() > 2 && a[1] == 'j' ? a.substr(2) : value();
      if (s.empty() || s.size() > 4 || s.find_first_not_of("0123456789") != std::string::npos || std::stoi(s) < 1 ||
          std::stoi(s) > 1024)
        throw UsageError("-j: expected a number of workers from 1 to 1024 (got \"" + message_text(s) + "\")");
      o.jobs = std::stoi(s);
    } else if (a == "-o" || a == "--out") {
      o.out = value();
      if (const std::string why = dash_value_refusal(a, o.out.string(), "a folder"); !why.empty()) throw UsageError(why);
    } else if (a == "--reuse") {
      while (i + 1 < args.size() && !args[i + 1].starts_with("-")) o.reuse.push_back(args[++i]);
      if (o.reuse.empty()) throw UsageError("--reuse: expected one or more tune or batch folders after it");
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + message_text(a) + "'" + option_hint("tune", a));
    } else if (o.path.empty()) {
      o.path = a;
    } else {
      throw UsageError("unexpected argument '" + message_text(a) + "' (one tune file only)");
    }
  }
  if (o.path.empty()) throw UsageError("expected a tune file: tune TUNE.yaml [-j N] [-o DIR] [--reuse DIR...]");
  if (o.jobs == 0) o.jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  if (o.out.empty()) o.out = fs::path("out") / fs::path(o.path).stem();
  return o;
}

// The batch folders under a --reuse folder (a tune's evaluations, or a batch folder itself).
void find_batch_folders(const fs::path& dir, int depth, std::vector<fs::path>& out) {
  std::error_code ec;
  if (folder_kind(dir) == FolderKind::Batch) {
    out.push_back(dir);
    return;
  }
  if (depth == 0) return;
  std::vector<fs::path> subs;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory(ec)) subs.push_back(e.path());
  std::sort(subs.begin(), subs.end());
  for (const fs::path& s : subs) find_batch_folders(s, depth - 1, out);
}

std::string seeds_text(const std::vector<uint64_t>& seeds) {
  bool contiguous = seeds.size() > 1;
  for (size_t i = 1; i < seeds.size(); ++i) contiguous = contiguous && seeds[i] == seeds[i - 1] + 1;
  if (contiguous) return std::to_string(seeds.front()) + "-" + std::to_string(seeds.back());
  std::string s;
  for (uint64_t x : seeds) s.append(s.empty() ? "" : " ").append(std::to_string(x));
  return s;
}

std::string fmt(double v) { return std::isfinite(v) ? format_double(v) : ""; }
std::string fmt3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return std::isfinite(v) ? buf : "n/a";
}
std::string duration_text(double s) {
  char buf[48];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(std::fmod(s, 3600) / 60));
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(std::fmod(s, 60)));
  else std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

double children_cpu_s() {
  rusage ru{};
  ::getrusage(RUSAGE_CHILDREN, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// One set of runs of one config: its measure per seed, in seed order.
struct Sample {
  std::vector<double> values;
  double mean() const {
    double s = 0;
    for (double v : values) s += v;
    return values.empty() ? NAN : s / double(values.size());
  }
};

class Tuner {
 public:
  Tuner(const TuneSpec& spec, const TuneOptions& o, fs::path self) : spec_(spec), o_(o), self_(std::move(self)) {
    for (const fs::path& r : o.reuse) find_batch_folders(r, 3, reuse_);
  }

  // The runs of `config` on `seeds`, as a batch in folder `dir` (dir/batch.yaml, its base
  // dir/point.yaml, its results dir/out); a finished batch runs nothing again.
  Sample runs(const RunConfig& config, const std::vector<uint64_t>& seeds, const fs::path& dir) {
    if (stop_signal()) throw Stopped{stop_signal()};
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create " + path_text(dir.string()) + ": " + ec.message());
    std::string yaml = "# written by battswarm tune: one evaluation's runs\nname: " + spec_.name + "\nbase: point.yaml\nseeds: [";
    for (size_t i = 0; i < seeds.size(); ++i) yaml += (i ? ", " : "") + std::to_string(seeds[i]);
    yaml += "]\n";
    const std::string point = dump_run_config(config);
    std::string old;
    // a folder from another point (a tune file edited in place) would mix two points' runs
    if (read_text_if_exists(dir / "point.yaml", old) && old != point)
      throw UsageError(path_text((dir / "point.yaml").string()) +
                       ": the folder holds another point's runs (the tune file or its base changed since the tune "
                       "was started; use another -o folder)");
    write_text_atomic(dir / "point.yaml", point, false);
    write_text_atomic(dir / "batch.yaml", yaml, false);
    const fs::path out = dir / "out";
    const size_t before = started_runs(out);
    std::vector<std::string> argv_s = {self_.string(), "batch", (dir / "batch.yaml").string(), "-o", out.string(),
                                       "-j", std::to_string(o_.jobs)};
    std::vector<fs::path> reuse;
    for (const fs::path& r : reuse_)
      if (fs::absolute(r) != fs::absolute(out)) reuse.push_back(r);
    if (!reuse.empty()) {
      argv_s.push_back("--reuse");
      for (const fs::path& r : reuse) argv_s.push_back(r.string());
    }
    const int code = run_child(argv_s);
    simulated_ += started_runs(out) - before;
    if (code >= 128 && code < 128 + 65) throw Stopped{code - 128};
    if (code != 0)
      throw std::runtime_error("the batch " + path_text((dir / "batch.yaml").string()) + " ended with exit code " +
                               std::to_string(code) + " (see " + path_text((o_.out / "tune.log").string()) + ")");
    const analysis::BatchData data = analysis::load_batch(out.string());
    std::map<long long, double> by_seed;
    for (const analysis::RunRow& r : data.runs) {
      const auto v = r.values.find(spec_.measure);
      if (r.status != "ok" || v == r.values.end())
        throw std::runtime_error("run " + r.run_id + " of " + path_text(out.string()) + " has no " + spec_.measure +
                                 " (status " + r.status + ")");
      by_seed[r.seed] = v->second;
    }
    Sample s;
    for (uint64_t seed : seeds) {
      const auto it = by_seed.find(static_cast<long long>(seed));
      if (it == by_seed.end())
        throw std::runtime_error(path_text(out.string()) + " lacks the run of seed " + std::to_string(seed));
      s.values.push_back(it->second);
    }
    return s;
  }

  size_t simulated() const { return simulated_; }

 private:
  // Runs the batch command as a child, its output appended to DIR/tune.log; a stop signal to
  // the tune is passed on (a Ctrl-C reaches the whole process group anyway).
  int run_child(const std::vector<std::string>& argv_s) {
    const fs::path log = o_.out / "tune.log";
    const int fd = open_own_log(log, false);
    std::vector<char*> argv;
    for (const std::string& s : argv_s) argv.push_back(const_cast<char*>(s.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      // the batch dies with its tune, so kill -9 of the tune leaves no batch writing
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(127);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::execv(argv[0], argv.data());
      const char msg[] = "battswarm tune: cannot exec the batch\n";
      [[maybe_unused]] ssize_t n = ::write(2, msg, sizeof msg - 1);
      ::_exit(127);
    }
    const int fork_errno = errno;
    ::close(fd);
    if (pid < 0) throw std::runtime_error(std::string("cannot start the batch: ") + std::strerror(fork_errno));
    bool passed_on = false;
    for (;;) {
      int status = 0;
      const pid_t r = ::waitpid(pid, &status, WNOHANG);
      if (r == pid) {
        if (WIFEXITED(status)) return WEXITSTATUS(status);
        return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
      }
      if (r < 0 && errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
      if (stop_signal() && !passed_on) {
        ::kill(pid, SIGTERM);
        passed_on = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  // Runs a batch folder's workers started so far (its jobs.log's "start" lines).
  static size_t started_runs(const fs::path& out) {
    std::ifstream in(out / "jobs.log");
    size_t n = 0;
    for (std::string line; std::getline(in, line);)
      if (line.find("Z start ") != std::string::npos) ++n;
    return n;
  }

  const TuneSpec& spec_;
  const TuneOptions& o_;
  fs::path self_;
  std::vector<fs::path> reuse_;
  size_t simulated_ = 0;
};

// One evaluated point of the search.
struct Evaluation {
  std::vector<double> x;  // as run (tune_value)
  double objective = NAN, method_mean = NAN;
};

struct Search {
  const TuneSpec* spec = nullptr;
  Tuner* tuner = nullptr;
  const fs::path* out = nullptr;
  double reference_mean = NAN;
  std::vector<Evaluation> evals;
  std::map<std::vector<double>, size_t> seen;  // a point asked for again is not run again
  std::optional<Progress> progress;
  nlopt_opt opt = nullptr;
  std::exception_ptr error;
  std::optional<Stopped> stopped;
  size_t best = 0;

  double evaluate(const double* raw) {
    std::vector<double> x;
    for (size_t i = 0; i < spec->keys.size(); ++i) x.push_back(tune_value(spec->keys[i], raw[i]));
    Evaluation e;
    e.x = x;
    if (const auto it = seen.find(x); it != seen.end()) {
      e = evals[it->second];
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "%04zu", evals.size() + 1);
      const Sample s = tuner->runs(tune_point_config(*spec, x), spec->search_seeds, *out / "evals" / name);
      e.method_mean = s.mean();
      e.objective = spec->statistic == TuneStatistic::Ratio ? e.method_mean / reference_mean : e.method_mean;
      seen[x] = evals.size();
    }
    evals.push_back(e);
    if (evals.size() == 1 || e.objective > evals[best].objective) {
      best = evals.size() - 1;
      if (progress) progress->note("tune " + spec->name + ": best so far " + fmt3(e.objective) + " at evaluation " +
                                   std::to_string(evals.size()));
    }
    if (progress) progress->update(double(evals.size()));
    return std::isfinite(e.objective) ? e.objective : -HUGE_VAL;
  }
};

double objective_callback(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free algorithms only
  auto* s = static_cast<Search*>(data);
  // after a failure NLopt may still ask for the rest of its round (DIRECT evaluates several
  // points before it looks at the stop): run none of them, keep the first error
  if (s->error || s->stopped) return -HUGE_VAL;
  try {
    return s->evaluate(x);
  } catch (const Stopped& st) {
    s->stopped = st;
  } catch (...) {
    s->error = std::current_exception();
  }
  nlopt_force_stop(s->opt);  // no C++ exception may cross NLopt's C frames
  return -HUGE_VAL;
}

std::string nlopt_version_text() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt_version(&major, &minor, &bugfix);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix);
}

struct Validated {
  Sample method, reference;
  double value = NAN;
  analysis::Interval ci;
};

Validated validate(const TuneSpec& spec, const Sample& method, const Sample& reference) {
  Validated v;
  v.method = method;
  v.reference = reference;
  if (spec.statistic == TuneStatistic::Ratio) {
    v.value = method.mean() / reference.mean();
    v.ci = analysis::bootstrap_bca({method.values, reference.values}, analysis::ratio_of_means);
  } else {
    v.value = method.mean();
    v.ci = analysis::bootstrap_bca({method.values}, [](const analysis::Samples& s) {
      double sum = 0;
      for (double x : s[0]) sum += x;
      return sum / double(s[0].size());
    });
  }
  return v;
}

std::string params_text(const TuneSpec& spec, const std::vector<double>& x) {
  std::string s;
  for (size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + spec.keys[i].key + " = " + format_double(x[i]);
  return s;
}

// ",a,b,c": appended cell by cell (GCC 12 warns falsely, -Wrestrict, on chains of + here)
void add_cells(std::string& out, std::initializer_list<std::string> cells) {
  for (const std::string& c : cells) out.append(",").append(c);
}

std::string tune_csv(const TuneSpec& spec, const Search& search, const Evaluation& start,
                     const std::vector<double>& best, const Validated& vs, const Validated& vb) {
  std::string csv = "evaluation,phase";
  for (const TuneKey& k : spec.keys) csv += "," + k.key;
  csv += ",objective,ci_low,ci_high,method_mean,reference_mean,seeds\n";
  const std::string ss = seeds_text(spec.search_seeds), vsd = seeds_text(spec.validation_seeds);
  for (size_t i = 0; i < search.evals.size(); ++i) {
    const Evaluation& e = search.evals[i];
    csv += std::to_string(i + 1) + ",search";
    for (double v : e.x) csv.append(",").append(format_double(v));
    add_cells(csv, {fmt(e.objective), "", "", fmt(e.method_mean), fmt(search.reference_mean), ss});
    csv += "\n";
  }
  const auto row = [&](const char* phase, const std::vector<double>& x, const Validated& v) {
    csv += std::string(",") + phase;
    for (double xv : x) csv.append(",").append(format_double(xv));
    add_cells(csv, {fmt(v.value), fmt(v.ci.low), fmt(v.ci.high), fmt(v.method.mean()),
                    spec.statistic == TuneStatistic::Ratio ? fmt(v.reference.mean()) : "", vsd});
    csv += "\n";
  };
  if (search.seen.find(start.x) == search.seen.end()) {
    csv += ",start";
    for (double v : start.x) csv.append(",").append(format_double(v));
    add_cells(csv, {fmt(start.objective), "", "", fmt(start.method_mean), fmt(search.reference_mean), ss});
    csv += "\n";
  }
  row("validation_start", start.x, vs);
  row("validation_best", best, vb);
  return csv;
}

std::string method_name(const RunConfig& c) { return c.method; }

std::string tune_md(const TuneSpec& spec, const TuneOptions& o, const Search& search, const Evaluation& s0,
                    const Validated& vs, const Validated& vb, double wall_s, double cpu_s, size_t simulated,
                    const std::string& nlopt_version) {
  const bool ratio = spec.statistic == TuneStatistic::Ratio;
  const Evaluation& b = search.evals[search.best];
  const std::string what = ratio ? spec.measure + " of " + method_name(spec.treatment) + " / " + spec.measure + " of " +
                                       method_name(spec.reference) + " (ratio of means)"
                                 : "mean " + spec.measure + " of " + method_name(spec.treatment);
  std::string md = "# Tune " + spec.name + "\n\n";
  md += "- tune file: `" + fs::path(spec.path).filename().string() + "` (copied as tune.yaml)\n";
  md += "- objective: " + what + " at " + std::to_string(spec.treatment.swarm.size) + " robots, fidelity " +
        dump_value(spec.treatment, "swarm.fidelity") + "\n";
  md += "- search: NLopt " + nlopt_version + " " + spec.algorithm + ", " + std::to_string(search.evals.size()) +
        " evaluations of at most " + std::to_string(spec.max_evaluations) + ", over " +
        std::to_string(spec.keys.size()) + (spec.keys.size() == 1 ? " key\n" : " keys\n");
  md += "- search seeds (the same for every evaluation): " + seeds_text(spec.search_seeds) + " (" +
        std::to_string(spec.search_seeds.size()) + ")\n";
  md += "- validation seeds (fresh): " + seeds_text(spec.validation_seeds) + " (" +
        std::to_string(spec.validation_seeds.size()) + ")\n\n";
  md += "| point | on search seeds | validated | 95% BCa CI |";
  for (const TuneKey& k : spec.keys) md += " " + k.key + " |";
  md += "\n| --- | --- | --- | --- |";
  for (size_t i = 0; i < spec.keys.size(); ++i) md += " --- |";
  md += "\n";
  const auto line = [&](const std::string& name, const Evaluation& e, const Validated& v) {
    // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on a long chain of + here
    for (const std::string& cell : {name, fmt3(e.objective), fmt3(v.value), "[" + fmt3(v.ci.low) + ", " + fmt3(v.ci.high) + "]"})
      md.append("| ").append(cell).append(" ");
    md += "|";
    for (double x : e.x) md.append(" ").append(format_double(x)).append(" |");
    md += "\n";
  };
  line("start", s0, vs);
  line("best (evaluation " + std::to_string(search.best + 1) + ")", b, vb);
  md += "\n";
  if (ratio)
    md += "Reference " + method_name(spec.reference) + ": mean " + spec.measure + " " + fmt3(search.reference_mean) +
          " on the search seeds, " + fmt3(vb.reference.mean()) + " on the validation seeds.\n\n";
  md += "Best on the search seeds " + fmt3(b.objective) + ", on fresh seeds " + fmt3(vb.value) +
        ": the difference is what the search fitted to its own seeds.\n";
  if (ratio) {
    const bool two = std::isfinite(vb.ci.high) && vb.ci.high >= 2.0;
    md += std::string("The validated gain ") + (vb.value >= 2.0 ? "reaches" : "stays below") + " 2x; its CI " +
          (two ? "includes" : "lies below") + " 2x.\n";
  }
  md += "\n## Cost\n\nThis invocation: " + duration_text(wall_s) + " wall, " + duration_text(cpu_s) + " CPU (its batches and their workers), " +
        std::to_string(simulated) + " runs simulated with -j " + std::to_string(o.jobs) +
        " (a resumed tune counts only what it ran itself; runs already finished or reused cost nothing).\n";
  return md;
}

std::string provenance_text(const Provenance& p, const std::string& nlopt_version) {
  std::string j = provenance_json(p);
  const std::string libs = "\"libraries\": {";
  if (const size_t at = j.find(libs); at != std::string::npos)
    j.insert(at + libs.size(), "\n    \"nlopt\": \"" + nlopt_version + "\",");
  return j;
}

// The first entry of an earlier tune's folder `dir` that tune did not write ("" when none): exact
// names only, and their temporaries (NAME.tmp-PID).
std::string foreign_tune_entry(const fs::path& dir) {
  static const std::set<std::string> kFiles = {"tune.yaml", "method.yaml", "reference.yaml", "provenance.json",
                                               "tune.csv", "tune.md", "tune.log", FolderLock::kFileName};
  static const std::set<std::string> kFolders = {"evals", "reference", "start", "validation"};
  std::vector<fs::path> entries;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) entries.push_back(e.path());
  if (ec) return dir.string();
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    std::string name = p.filename().string();
    if (const std::optional<TempName> t = split_temp_name(name)) name = std::string(t->base);
    const fs::file_status st = fs::symlink_status(p, ec);
    if (kFiles.count(name) && fs::is_regular_file(st)) continue;
    if (kFolders.count(name) && fs::is_directory(st) && name == p.filename().string()) continue;
    return p.string();
  }
  return "";
}

int run_tune(const TuneOptions& o, const Args& args) {
  install_stop_handlers();
  TuneSpec spec;
  try {
    spec = load_tune(o.path);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = children_cpu_s();
  std::error_code ec;
  // a tune goes on in its own folder only: one that holds this tune file, or a new or empty one
  std::string old;
  if (is_link_path(o.out)) {
    std::fprintf(stderr, "battswarm tune: %s: is a symbolic link, and tune does not write through one; give the folder itself\n",
                 path_text(o.out.string()).c_str());
    return 2;
  }
  if (fs::exists(o.out, ec) && !fs::is_directory(o.out, ec)) {
    std::fprintf(stderr, "battswarm tune: %s: not a folder; give a folder for -o\n", path_text(o.out.string()).c_str());
    return 2;
  }
  if (!read_text_if_exists(o.out / "tune.yaml", old)) {
    if (fs::is_directory(o.out, ec))
      for (const auto& e : fs::directory_iterator(o.out, ec))
        if (e.path().filename() != FolderLock::kFileName) {
          std::fprintf(stderr, "battswarm tune: %s: the folder is not empty and holds no tune; give a new or empty folder\n",
                       path_text(o.out.string()).c_str());
          return 2;
        }
  } else if (old != spec.text) {
    std::fprintf(stderr, "battswarm tune: %s: the folder holds a different tune (tune.yaml differs from %s; use another -o folder)\n",
                 path_text(o.out.string()).c_str(), path_text(o.path).c_str());
    return 2;
  } else if (const std::string foreign = foreign_tune_entry(o.out); !foreign.empty()) {
    // the same tune.yaml is no proof: `tune tune.yaml -o .` in a project folder finds the user's own
    std::fprintf(stderr, "battswarm tune: %s: holds %s, which tune does not write, so it is not a tune's folder (its "
                         "tune.yaml may be your tune file itself); give a new or empty folder\n",
                 path_text(o.out.string()).c_str(), path_text(foreign).c_str());
    return 2;
  }
  fs::create_directories(o.out, ec);
  if (ec) {
    std::fprintf(stderr, "battswarm tune: cannot create the output folder %s: %s\n", path_text(o.out.string()).c_str(),
                 ec.message().c_str());
    return 1;
  }
  std::optional<FolderLock> lock;
  const std::string nlopt_version = nlopt_version_text();
  Provenance prov;
  prov.kind = "tune";
  prov.command = {"battswarm", "tune"};
  prov.command.insert(prov.command.end(), args.begin(), args.end());
  prov.started_at = utc_now();
  try {
    lock.emplace(o.out, "tune");
    write_text_atomic(o.out / "tune.yaml", spec.text, true);
    // the configs as run: the method's at the start point, and the reference's
    write_text_atomic(o.out / "method.yaml", dump_run_config(spec.treatment), false);
    if (spec.statistic == TuneStatistic::Ratio) write_text_atomic(o.out / "reference.yaml", dump_run_config(spec.reference), false);
    write_text_atomic(o.out / "provenance.json", provenance_text(prov, nlopt_version), false);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm tune: %s\n", message_line(e.what()).c_str());
    return 1;
  }
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::fprintf(stderr, "battswarm tune: cannot find its own binary: %s\n", ec.message().c_str());
    return 1;
  }
  Tuner tuner(spec, o, self);
  Search search;
  search.spec = &spec;
  search.tuner = &tuner;
  search.out = &o.out;
  std::vector<double> start;
  for (const TuneKey& k : spec.keys) start.push_back(tune_value(k, k.start));
  std::fprintf(stderr, "tune %s: %s over %zu key(s), at most %d evaluations of %zu runs, with %d workers -> %s\n",
               spec.name.c_str(), spec.algorithm.c_str(), spec.keys.size(), spec.max_evaluations,
               spec.search_seeds.size(), o.jobs, path_text(o.out.string()).c_str());
  nlopt_opt opt = nullptr;
  try {
    const bool ratio = spec.statistic == TuneStatistic::Ratio;
    if (ratio) {
      search.reference_mean = tuner.runs(spec.reference, spec.search_seeds, o.out / "reference" / "search").mean();
      if (!(search.reference_mean > 0))
        throw std::runtime_error("the reference's mean " + spec.measure + " on the search seeds is " +
                                 fmt(search.reference_mean) + ": a ratio over it is undefined");
    }
    // the search: NLopt maximises, calling evaluate once per point
    nlopt_srand(kNloptSeed);
    opt = nlopt_create(nlopt_algorithm_from_string(spec.algorithm.c_str()), unsigned(spec.keys.size()));
    if (!opt) throw std::runtime_error("NLopt cannot create " + spec.algorithm);
    std::vector<double> lo, hi, x = start;
    for (const TuneKey& k : spec.keys) lo.push_back(k.lo), hi.push_back(k.hi);
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    nlopt_set_maxeval(opt, spec.max_evaluations);
    nlopt_set_xtol_rel(opt, kXtolRel);
    search.opt = opt;
    nlopt_set_max_objective(opt, objective_callback, &search);
    search.progress.emplace("tune " + spec.name, double(spec.max_evaluations), "evaluations");
    double fmax = 0;
    const nlopt_result result = nlopt_optimize(opt, x.data(), &fmax);
    if (search.stopped) throw *search.stopped;
    if (search.error) std::rethrow_exception(search.error);
    if (stop_signal()) throw Stopped{stop_signal()};
    search.progress->finish(double(search.evals.size()));
    search.progress.reset();
    if (result < 0 && search.evals.empty())
      throw std::runtime_error("NLopt " + spec.algorithm + " failed (code " + std::to_string(int(result)) + ")");
    nlopt_destroy(opt);
    opt = nullptr;

    // the start on the search seeds too, when the algorithm began elsewhere (DIRECT: the centre)
    Evaluation start_eval;
    if (const auto it = search.seen.find(start); it != search.seen.end()) {
      start_eval = search.evals[it->second];
    } else {
      start_eval.x = start;
      start_eval.method_mean = tuner.runs(tune_point_config(spec, start), spec.search_seeds, o.out / "start").mean();
      start_eval.objective = ratio ? start_eval.method_mean / search.reference_mean : start_eval.method_mean;
    }
    // validation on fresh seeds: the start, the best, and the reference
    const std::vector<double>& best = search.evals[search.best].x;
    std::fprintf(stderr, "tune %s: best %s after %zu evaluations; validating on %zu fresh seeds\n", spec.name.c_str(),
                 fmt3(search.evals[search.best].objective).c_str(), search.evals.size(), spec.validation_seeds.size());
    Sample ref;
    if (ratio) ref = tuner.runs(spec.reference, spec.validation_seeds, o.out / "reference" / "validation");
    const Sample ms = tuner.runs(tune_point_config(spec, start), spec.validation_seeds, o.out / "validation" / "start");
    const Sample mb = best == start ? ms : tuner.runs(tune_point_config(spec, best), spec.validation_seeds,
                                                      o.out / "validation" / "best");
    const Validated vs = validate(spec, ms, ref), vb = validate(spec, mb, ref);
    write_text_atomic(o.out / "tune.csv", tune_csv(spec, search, start_eval, best, vs, vb));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = children_cpu_s() - cpu0;
    write_text_atomic(o.out / "tune.md", tune_md(spec, o, search, start_eval, vs, vb, wall, cpu, tuner.simulated(), nlopt_version));
    prov.ended_at = utc_now();
    write_text_atomic(o.out / "provenance.json", provenance_text(prov, nlopt_version), false);
    std::fprintf(stderr, "tune %s: best %s (validated %s, 95%% CI [%s, %s]) at %s; start validated %s; "
                 "%zu runs simulated, %s wall, %s CPU -> %s\n",
                 spec.name.c_str(), fmt3(search.evals[search.best].objective).c_str(), fmt3(vb.value).c_str(),
                 fmt3(vb.ci.low).c_str(), fmt3(vb.ci.high).c_str(), params_text(spec, best).c_str(), fmt3(vs.value).c_str(),
                 tuner.simulated(), duration_text(wall).c_str(), duration_text(cpu).c_str(),
                 path_text((o.out / "tune.md").string()).c_str());
  } catch (const Stopped& st) {
    if (opt) nlopt_destroy(opt);
    search.progress.reset();
    std::fprintf(stderr, "tune %s: stopped by %s after %zu evaluations; finished runs are kept.\nresume with: %s\n",
                 spec.name.c_str(), signal_name(st.signal), search.evals.size(),
                 shell_command([&] {
                   std::vector<std::string> w = {program_path(), "tune"};
                   w.insert(w.end(), args.begin(), args.end());
                   return w;
                 }()).c_str());
    return stopped_exit_code(st.signal);
  } catch (const UsageError& e) {
    if (opt) nlopt_destroy(opt);
    search.progress.reset();
    std::fprintf(stderr, "battswarm tune: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    if (opt) nlopt_destroy(opt);
    search.progress.reset();
    std::fprintf(stderr, "battswarm tune: %s\n", message_line(e.what()).c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int cmd_tune(const Args& args) {
  TuneOptions o;
  try {
    o = parse_options(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "battswarm tune: %s\n", message_line(e.what()).c_str());
    return 2;
  }
  return run_tune(o, args);
}

}  // namespace battswarm
