// battswarm batch BATCH.yaml [-j N] [-o DIR] [--resume] [--shard K/N] [--reuse DIR...]: every run of a sweep,
// each in its own worker process (ODE's global random generator forbids threads, see
// notes/platform.md), written under a temporary name and renamed when it succeeded.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/batch_files.h"
#include "app/batch_reuse.h"
#include "app/batch_spec.h"
#include "app/commands.h"
#include "app/progress.h"
#include "app/provenance.h"
#include "app/worker_wait.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

struct BatchOptions {
  std::string batch_path;
  fs::path out;
  int jobs = 0;
  bool resume = false;
  Shard shard;
  std::vector<fs::path> reuse;  // batch folders whose finished runs may be copied (batch_reuse.h)
};

// Bad input on the command line: a one-line error and exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int parse_jobs(const std::string& s) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos || std::stoi(s) < 1)
    throw UsageError("-j: expected a number of workers >= 1 (got \"" + s + "\")");
  return std::stoi(s);
}

BatchOptions parse_options(const Args& args) {
  BatchOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + ": expected a value after it");
      return args[++i];
    };
    if (a == "-j" || a == "--jobs") o.jobs = parse_jobs(value());
    else if (a.rfind("-j", 0) == 0 && a.size() > 2) o.jobs = parse_jobs(a.substr(2));
    else if (a == "-o" || a == "--out") o.out = value();
    else if (a == "--resume") o.resume = true;
    else if (a == "--reuse") {
      while (i + 1 < args.size() && !args[i + 1].starts_with("-")) o.reuse.push_back(args[++i]);
      if (o.reuse.empty()) throw UsageError("--reuse: expected one or more batch folders after it");
    }
    else if (a == "--shard") {
      try {
        o.shard = parse_shard(value());
      } catch (const ConfigError& e) {
        throw UsageError(e.what());
      }
    } else if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
    else if (o.batch_path.empty()) o.batch_path = a;
    else throw UsageError("unexpected argument '" + a + "' (one batch file only)");
  }
  if (o.batch_path.empty())
    throw UsageError("expected a batch file: batch BATCH.yaml [-j N] [-o DIR] [--resume] [--shard K/N] [--reuse DIR...]");
  if (o.jobs == 0) o.jobs = std::max(1u, std::thread::hardware_concurrency());
  if (o.out.empty()) o.out = fs::path("out") / fs::path(o.batch_path).stem();
  return o;
}

void append_line(const fs::path& file, const std::string& line) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
  const std::string text = line + "\n";
  const ssize_t n = ::write(fd, text.data(), text.size());
  const int err = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size()))
    throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(err));
}

std::string tail_lines(const fs::path& file, size_t count) {
  std::string text;
  try {
    if (!read_text_if_exists(file, text)) return "";
  } catch (const std::exception&) {
    return "";
  }
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  std::string out;
  for (size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

// A file the folder must hold with exactly this text: written if absent, refused if different.
void ensure_same(const fs::path& file, const std::string& text, const std::string& what, bool sync) {
  std::string old;
  if (read_text_if_exists(file, old)) {
    if (old != text) throw UsageError(file.string() + ": " + what);
    return;
  }
  write_text_atomic(file, text, sync);
}

// The worker's input: named by manifest index, because `run` reads any argument holding '='
// (as run ids do) as an override.
fs::path config_file(const fs::path& out, const BatchRun& run) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.yaml", run.index);
  return out / "configs" / name;
}

struct Job {
  const BatchRun* run;
  fs::path tmp;
  std::chrono::steady_clock::time_point start;
};

class Runner {
 public:
  // `exec_worker`: exec `self` for each run (BATTSWARM_WORKER); otherwise the forked child runs
  // cmd_run itself. Forking alone skips loading ~250 shared libraries per run (~0.35 s of CPU),
  // and each run still has a process of its own, reseeding ODE from its own seed.
  Runner(const BatchOptions& o, fs::path self, bool exec_worker)
      : o_(o), self_(std::move(self)), exec_worker_(exec_worker) {}

  // Starts one worker: `battswarm run CONFIG -o TMP --quiet`, output to TMP/worker.log.
  bool start(const BatchRun& run, std::map<pid_t, Job>& active) {
    const fs::path tmp = o_.out / "runs" / (run.id + ".tmp-" + std::to_string(::getpid()));
    const fs::path config = config_file(o_.out, run);
    std::error_code ec;
    fs::remove_all(tmp, ec);
    fs::create_directories(tmp, ec);
    if (ec) return fail(run, tmp, "cannot create " + tmp.string() + ": " + ec.message(), "");
    const fs::path log = tmp / "worker.log";
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return fail(run, tmp, "cannot create " + log.string() + ": " + std::strerror(errno), "");
    const std::vector<std::string> argv_s = {self_.string(), "run", config.string(), "-o", tmp.string(), "--quiet"};
    std::vector<char*> argv;
    for (const std::string& s : argv_s) argv.push_back(const_cast<char*>(s.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    std::fflush(nullptr);  // nothing buffered may be written twice by the child
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fd);
      return fail(run, tmp, std::string("cannot start a worker: ") + std::strerror(errno), "");
    }
    if (pid == 0) {
      // a worker dies with its batch, so kill -9 of the batch leaves no orphan writing
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      if (!exec_worker_) {
        int code = 1;
        try {
          code = cmd_run(Args(argv_s.begin() + 2, argv_s.end()));  // after "battswarm run"
        } catch (const std::exception& e) {
          std::fprintf(stderr, "battswarm run: %s\n", e.what());
        }
        std::fflush(nullptr);
        ::_exit(code);  // no parent's atexit handlers or destructors in the child
      }
      ::execv(argv[0], argv.data());
      const char msg[] = "battswarm batch: cannot exec the worker\n";
      [[maybe_unused]] ssize_t n = ::write(2, msg, sizeof msg - 1);
      ::_exit(127);
    }
    ::close(fd);
    active[pid] = {&run, tmp, std::chrono::steady_clock::now()};
    log_line("start " + run.id + " pid=" + std::to_string(pid));
    return true;
  }

  void finish(const Job& job, int status) {
    const BatchRun& run = *job.run;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - job.start).count();
    std::error_code ec;
    std::string reason;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      if (!fs::is_regular_file(job.tmp / "summary.csv", ec)) reason = "exit status 0 but no summary.csv";
    } else if (WIFEXITED(status)) {
      reason = "exit status " + std::to_string(WEXITSTATUS(status));
    } else if (WIFSIGNALED(status)) {
      reason = "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
    } else {
      reason = "stopped with wait status " + std::to_string(status);
    }
    const fs::path final_dir = o_.out / "runs" / run.id;
    if (reason.empty()) {
      fs::rename(job.tmp, final_dir, ec);
      if (ec) reason = "cannot rename " + job.tmp.string() + " to " + final_dir.string() + ": " + ec.message();
    }
    if (!reason.empty()) {
      fail(run, job.tmp, reason, tail_lines(job.tmp / "worker.log", 30));
      return;
    }
    fs::remove(o_.out / "runs" / (run.id + ".failed"), ec);
    ++ok_;
    char buf[64];
    std::snprintf(buf, sizeof buf, " %.1fs", secs);
    log_line("ok " + run.id + buf);
  }

  int ok() const { return ok_; }
  int failed() const { return failed_; }

  void log_line(const std::string& what) { append_line(o_.out / "jobs.log", utc_now() + " " + what); }

 private:
  // Records a failed run (runs/<id>.failed, jobs.log) and goes on with the others.
  bool fail(const BatchRun& run, const fs::path& tmp, const std::string& reason, const std::string& output) {
    ++failed_;
    std::string text = "run " + run.id + " failed: " + reason + "\n";
    if (!output.empty()) text += "--- last lines of the worker's output ---\n" + output;
    write_text_atomic(o_.out / "runs" / (run.id + ".failed"), text);
    std::error_code ec;
    fs::remove_all(tmp, ec);
    log_line("failed " + run.id + ": " + reason);
    return false;
  }

  const BatchOptions& o_;
  fs::path self_;
  bool exec_worker_ = false;
  int ok_ = 0, failed_ = 0;
};

int run_batch(const BatchOptions& o, const Args& args) {
  BatchSpec spec;
  try {
    spec = load_batch(o.batch_path);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::optional<RunReuse> reuse;
  try {
    if (!o.reuse.empty()) reuse.emplace(o.reuse, o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", e.what());
    return 2;
  }
  std::vector<const BatchRun*> mine;
  for (const BatchRun& r : spec.runs)
    if (o.shard.contains(r.index)) mine.push_back(&r);

  Provenance prov;
  prov.kind = "batch";
  prov.command = {"battswarm", "batch"};
  prov.command.insert(prov.command.end(), args.begin(), args.end());
  prov.started_at = utc_now();
  const std::string manifest = manifest_csv(spec);
  std::vector<const BatchRun*> todo;
  try {
    std::error_code ec;
    fs::create_directories(o.out / "runs", ec);
    if (!ec) fs::create_directories(o.out / "configs", ec);
    if (ec) throw std::runtime_error("cannot create the output folder " + o.out.string() + ": " + ec.message());
    const std::string given = read_text(o.batch_path);
    ensure_version_record(o.out);
    ensure_same(o.out / "batch.yaml", given,
                "the folder holds a different batch (batch.yaml differs from " + o.batch_path +
                    "; use another -o folder)", true);
    ensure_same(o.out / "manifest.csv", manifest, "the folder holds a different batch's manifest", true);
    for (const BatchRun* r : mine)
      ensure_same(config_file(o.out, *r), dump_run_config(r->config),
                  "run " + r->id + "'s resolved config changed since the batch was started (did its base change?)",
                  false);
    // runs left half-done by a killed batch start again from scratch
    for (const auto& e : fs::directory_iterator(o.out / "runs"))
      if (e.path().filename().string().find(".tmp-") != std::string::npos) fs::remove_all(e.path());
    for (const auto& e : fs::directory_iterator(o.out))
      if (e.path().filename().string().find(".tmp-") != std::string::npos) fs::remove_all(e.path());
    for (const BatchRun* r : mine)
      if (!fs::is_directory(o.out / "runs" / r->id)) todo.push_back(r);
    if (reuse)
      todo = reuse_runs(*reuse, todo, o.out, [&](const std::string& l) { append_line(o.out / "jobs.log", utc_now() + " " + l); });
    write_provenance(prov, o.out);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", e.what());
    return 2;
  } catch (const ConfigError& e) {  // a folder of another build (version.yaml)
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", e.what());
    return 1;
  }

  std::fprintf(stderr, "batch %s: %zu runs%s, %zu already done, running %zu with %d workers -> %s\n",
               spec.name.c_str(), spec.runs.size(),
               o.shard.n > 1 ? (", shard " + std::to_string(o.shard.k) + "/" + std::to_string(o.shard.n) +
                                " has " + std::to_string(mine.size())).c_str()
                             : "",
               mine.size() - todo.size(), todo.size(), o.jobs, o.out.c_str());
  // BATTSWARM_WORKER wraps each worker (a profiler, nice, a fault-injecting test script);
  // it is called with the same arguments as this binary's `run`.
  std::error_code ec;
  const char* worker = std::getenv("BATTSWARM_WORKER");
  const bool wrapped = worker && *worker;
  Runner runner(o, wrapped ? fs::path(worker) : fs::read_symlink("/proc/self/exe", ec), wrapped);
  if (ec) {
    std::fprintf(stderr, "battswarm batch: cannot find its own binary: %s\n", ec.message().c_str());
    return 1;
  }
  try {
    runner.log_line("batch start: " + std::to_string(todo.size()) + " runs to do");
    Progress progress("batch " + spec.name, static_cast<double>(todo.size()), "runs");
    std::map<pid_t, Job> active;
    size_t next = 0;
    while (next < todo.size() || !active.empty()) {
      while (static_cast<int>(active.size()) < o.jobs && next < todo.size()) runner.start(*todo[next++], active);
      if (active.empty()) {
        progress.update(runner.ok() + runner.failed(), runner.failed());
        continue;
      }
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
      }
      if (pid == 0) {
        // wake when a worker exits, or after 100 ms so that the progress line keeps its rate and ETA fresh
        std::vector<pid_t> pids;
        for (const auto& [p, job] : active) pids.push_back(p);
        wait_for_worker_exit(pids, std::chrono::milliseconds(100));
        progress.update(runner.ok() + runner.failed(), runner.failed());
        continue;
      }
      const auto it = active.find(pid);
      if (it == active.end()) continue;
      const Job job = it->second;
      active.erase(it);
      runner.finish(job, status);
      progress.update(runner.ok() + runner.failed(), runner.failed());
    }
    progress.finish(runner.ok() + runner.failed(), runner.failed());

    const RunsTable table = runs_csv(o.out, parse_manifest(manifest),
                                     [&](int i) { return o.shard.contains(i); });
    write_text_atomic(o.out / "runs.csv", table.csv);
    runner.log_line("batch end: " + std::to_string(table.ok) + " ok, " + std::to_string(table.failed) + " failed");
    prov.ended_at = utc_now();
    write_provenance(prov, o.out);
    std::fprintf(stderr, "batch %s: %d ok, %d failed -> %s\n", spec.name.c_str(), table.ok, table.failed,
                 (o.out / "runs.csv").c_str());
    if (table.failed > 0) {
      std::fprintf(stderr, "failed runs: see %s/runs/*.failed; run the same command again to retry them\n",
                   o.out.c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int cmd_batch(const Args& args) {
  BatchOptions o;
  try {
    o = parse_options(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", e.what());
    return 2;
  }
  return run_batch(o, args);
}

}  // namespace battswarm
