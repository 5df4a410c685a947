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
#include <utility>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/batch_files.h"
#include "app/batch_reuse.h"
#include "app/batch_spec.h"
#include "app/commands.h"
#include "sim/message_text.h"
#include "app/folder_lock.h"
#include "app/progress.h"
#include "app/provenance.h"
#include "app/run_cost.h"
#include "app/stop_signals.h"
#include "app/worker_wait.h"
#include "sim/config_yaml.h"
#include "sim/count_text.h"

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
  std::vector<std::string> overrides;  // key=value on the base, as on a run
  std::string text;                    // a batch with no file (run -m): its generated text
  std::string verb = "batch";          // the verb that resumes it
};

// Bad input on the command line: a one-line error and exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Workers at once, at most: each is a process with its own world, so -j 100000 over a large batch
// would fork that many (a fork bomb, not a faster batch); no node has more cores than this.
constexpr int kMaxJobs = 1024;

int parse_jobs(const std::string& s) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos || std::stoi(s) < 1 ||
      std::stoi(s) > kMaxJobs)
    throw UsageError("-j: expected a number of workers from 1 to " + std::to_string(kMaxJobs) + " (got \"" +
                     message_text(s) + "\")");
  return std::stoi(s);
}

BatchOptions parse_options(const Args& args) {
  BatchOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + ": expected a value after it");
      if (args[i + 1].empty()) throw UsageError(a + ": expected a value after it (got an empty one)");
      return args[++i];
    };
    if (a == "-j" || a == "--jobs") o.jobs = parse_jobs(value());
    else if (a.rfind("-j", 0) == 0 && a.size() > 2) o.jobs = parse_jobs(a.substr(2));
    else if (a == "-o" || a == "--out") {
      o.out = value();
      if (const std::string why = dash_value_refusal(a, o.out.string(), "a folder"); !why.empty()) throw UsageError(why);
    }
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
    } else if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'" + option_hint("batch", a));
    else if (a.find('=') != std::string::npos) o.overrides.push_back(a);
    else if (o.batch_path.empty()) o.batch_path = a;
    else throw UsageError("unexpected argument '" + a + "' (one batch file only)");
  }
  if (o.batch_path.empty())
    throw UsageError("expected a batch file: batch BATCH.yaml [key=value ...] [-j N] [-o DIR] [--resume] [--shard K/N] [--reuse DIR...]");
  if (o.jobs == 0) o.jobs = std::max(1u, std::thread::hardware_concurrency());
  if (o.out.empty()) o.out = fs::path("out") / fs::path(o.batch_path).stem();
  return o;
}

void append_line(const fs::path& file, const std::string& line) {
  const int fd = open_own_log(file, false);
  const std::string text = line + "\n";
  const ssize_t n = ::write(fd, text.data(), text.size());
  const int err = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size()))
    throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(err));
}

// The last `count` lines of a worker's output.
std::string tail_lines(const std::string& text, size_t count) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  std::string out;
  for (size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

// A file the folder must hold with exactly this text if it holds it at all: refused if different
// (read only, so that a refused folder is left as it was).
void check_same(const fs::path& file, const std::string& text, const std::string& what) {
  std::string old;
  if (read_text_if_exists(file, old) && old != text) throw UsageError(file.string() + ": " + what);
}

// Written when absent (check_same has passed).
void write_if_absent(const fs::path& file, const std::string& text, bool sync) {
  std::error_code ec;
  if (!fs::exists(file, ec)) write_text_atomic(file, text, sync);
}

// A stop signal during set-up: the set-up ends between two whole files.
struct SetupStopped {};
void poll_stop() {
  if (stop_signal()) throw SetupStopped{};
}

// The worker's input: named by manifest index, because `run` reads any argument holding '='
// (as run ids do) as an override.
fs::path config_file(const fs::path& out, const BatchRun& run) { return out / "configs" / config_file_name(run.index); }

// One worker: its run writes runs/<id>.tmp-PID (PID: the batch's), its output goes to
// runs/<id>.tmp-PID.log; both move into runs/<id> once the run succeeded.
struct Job {
  const BatchRun* run;
  fs::path tmp, log;
  std::chrono::steady_clock::time_point start;
};

// The last non-empty line of a worker's output: the reason it gave for failing.
std::string last_line(const std::string& text) {
  size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

// A worker's last line as the batch's reason: without "battswarm run: ", without what `run`
// says of its own folder, and with the run's final folder in place of its temporary names.
std::string worker_reason(std::string said, const fs::path& tmp, const fs::path& final_dir) {
  const std::string prefix = "battswarm run: ";
  if (said.rfind(prefix, 0) == 0) said.erase(0, prefix.size());
  if (const size_t kept = said.find("; the run is not kept"); kept != std::string::npos) said.erase(kept);
  const std::string t = tmp.string();
  for (size_t at = said.find(t); at != std::string::npos; at = said.find(t, at)) {
    size_t end = at + t.size();
    if (said.compare(end, 5, ".tmp-") == 0) end = said.find_first_not_of("0123456789", end + 5);
    said.replace(at, (end == std::string::npos ? said.size() : end) - at, final_dir.string());
    at += final_dir.string().size();
  }
  return said;
}

class Runner {
 public:
  // `exec_worker`: exec `self` for each run (BATTSWARM_WORKER); otherwise the forked child runs
  // cmd_run itself. Forking alone skips loading ~250 shared libraries per run (~0.35 s of CPU),
  // and each run still has a process of its own, reseeding ODE from its own seed.
  Runner(const BatchOptions& o, const std::vector<std::string>& run_ids, fs::path self, bool exec_worker)
      : o_(o), run_ids_(run_ids), self_(std::move(self)), exec_worker_(exec_worker),
        tmp_tag_(".tmp-" + std::to_string(::getpid())) {}

  // Starts one worker: `battswarm run CONFIG -o TMP --quiet`, output to TMP.log.
  bool start(const BatchRun& run) {
    const fs::path tmp = o_.out / "runs" / (run.id + tmp_tag_);
    const fs::path log = tmp.string() + ".log";
    const fs::path config = config_file(o_.out, run);
    int fd = -1;
    try {
      fd = open_own_log(log, true);
    } catch (const std::exception& e) {
      return fail(run, tmp, log, e.what(), "");
    }
    const std::vector<std::string> argv_s = {self_.string(), "run", config.string(), "-o", tmp.string(), "--quiet"};
    std::vector<char*> argv;
    for (const std::string& s : argv_s) argv.push_back(const_cast<char*>(s.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    std::fflush(nullptr);  // nothing buffered may be written twice by the child
    // stop signals wait until the child has its own dispositions (a signal in between would run
    // the batch's handler in the child)
    sigset_t stops, old;
    sigemptyset(&stops);
    sigaddset(&stops, SIGINT);
    sigaddset(&stops, SIGTERM);
    sigaddset(&stops, SIGHUP);
    sigaddset(&stops, SIGUSR1);
    ::sigprocmask(SIG_BLOCK, &stops, &old);
    const pid_t pid = ::fork();
    if (pid == 0) {
      reset_stop_signals_for_worker();
      ::sigprocmask(SIG_SETMASK, &old, nullptr);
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
          std::fprintf(stderr, "battswarm run: %s\n", message_line(e.what()).c_str());
        }
        std::fflush(nullptr);
        ::_exit(code);  // no parent's atexit handlers or destructors in the child
      }
      ::execv(argv[0], argv.data());
      const char msg[] = "battswarm batch: cannot exec the worker\n";
      [[maybe_unused]] ssize_t n = ::write(2, msg, sizeof msg - 1);
      ::_exit(127);
    }
    const int fork_errno = errno;
    ::sigprocmask(SIG_SETMASK, &old, nullptr);
    ::close(fd);
    if (pid < 0) return fail(run, tmp, log, std::string("cannot start a worker: ") + std::strerror(fork_errno), "");
    active_[pid] = {&run, tmp, log, std::chrono::steady_clock::now()};
    log_line("start " + run.id + " pid=" + std::to_string(pid));
    return true;
  }

  // Reaps one finished worker if there is one; false if none has finished yet.
  bool reap() {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid < 0) {
      if (errno == EINTR || errno == ECHILD) return false;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    if (pid == 0) return false;
    const auto it = active_.find(pid);
    if (it == active_.end()) return true;
    const Job job = it->second;
    active_.erase(it);
    finish(job, pid, status);
    return true;
  }

  // Asks every worker to stop (SIGTERM: the run removes its temporary folder) or, with `now`,
  // kills it (SIGKILL).
  void stop_workers(bool now) {
    for (const auto& [pid, job] : active_) ::kill(pid, now ? SIGKILL : SIGTERM);
  }

  // After a failure of the batch itself: kills and reaps every worker, removes their files.
  void abandon_workers() {
    stop_workers(true);
    for (const auto& [pid, job] : active_) {
      ::waitpid(pid, nullptr, 0);
      remove_temp(job.tmp, job.log, pid);
      stopped_.push_back(job.run->id);
    }
    active_.clear();
  }

  // Removes every temporary this batch left (the folder is locked, so every one there is its own
  // or a dead batch's), by the exact names it makes: never a run or file that merely holds ".tmp-".
  void remove_all_temps() {
    std::error_code ec;
    for (const fs::path& p : stale_temporaries(o_.out, run_ids_)) fs::remove_all(p, ec);
  }

  // Failures since the last call, one line each, for the terminal.
  std::vector<std::string> take_failures() { return std::exchange(new_failures_, {}); }

  size_t active() const { return active_.size(); }
  std::vector<pid_t> pids() const {
    std::vector<pid_t> out;
    for (const auto& [pid, job] : active_) out.push_back(pid);
    return out;
  }
  int ok() const { return ok_; }
  int failed() const { return failed_; }
  const std::vector<std::string>& stopped() const { return stopped_; }

  void log_line(const std::string& what) { append_line(o_.out / "jobs.log", utc_now() + " " + what); }

 private:
  void finish(const Job& job, pid_t pid, int status) {
    const BatchRun& run = *job.run;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - job.start).count();
    std::error_code ec;
    std::string reason;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      if (!fs::is_regular_file(job.tmp / "summary.csv", ec)) reason = "exit status 0 but no summary.csv";
    } else if (stop_signal()) {
      // stopped by the batch's own stop: not a failure, the run is simply still to do
      remove_temp(job.tmp, job.log, pid);
      stopped_.push_back(run.id);
      log_line("stopped " + run.id);
      return;
    } else if (WIFEXITED(status)) {
      reason = "exit status " + std::to_string(WEXITSTATUS(status));
    } else if (WIFSIGNALED(status)) {
      reason = "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
    } else {
      reason = "stopped with wait status " + std::to_string(status);
    }
    const fs::path final_dir = o_.out / "runs" / run.id;
    if (reason.empty()) {
      // the worker's output joins its run, then the run takes its final name in one rename
      fs::rename(job.log, job.tmp / "worker.log", ec);
      if (!ec) fs::rename(job.tmp, final_dir, ec);
      if (ec) reason = "cannot rename " + job.tmp.string() + " to " + final_dir.string() + ": " + ec.message();
    }
    if (!reason.empty()) {
      std::string output;
      try {
        read_text_if_exists(job.log, output);
      } catch (const std::exception&) {
      }
      const std::string said = worker_reason(last_line(output), job.tmp, final_dir);
      if (!said.empty()) reason += ": " + said;
      fail(run, job.tmp, job.log, reason, tail_lines(output, 30), pid);
      return;
    }
    fs::remove(o_.out / "runs" / (run.id + ".failed"), ec);
    ++ok_;
    char buf[64];
    std::snprintf(buf, sizeof buf, " %.1fs", secs);
    log_line("ok " + run.id + buf);
  }

  // The run's temporary folders (its own and the one its worker's `run` writes, named by the
  // worker's pid) and its output.
  static void remove_temp(const fs::path& tmp, const fs::path& log, pid_t worker = 0) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    fs::remove(log, ec);
    if (worker > 0) fs::remove_all(tmp.string() + ".tmp-" + std::to_string(worker), ec);
  }

  // Records a failed run (runs/<id>.failed, jobs.log) and goes on with the others. Its files go
  // first, so that a full disk has room for the record.
  bool fail(const BatchRun& run, const fs::path& tmp, const fs::path& log, const std::string& reason,
            const std::string& output, pid_t worker = 0) {
    ++failed_;
    remove_temp(tmp, log, worker);
    std::string text = "run " + run.id + " failed: " + reason + "\n";
    if (!output.empty()) text += "--- last lines of the worker's output ---\n" + output;
    new_failures_.push_back("run " + run.id + " failed: " + reason);
    write_text_atomic(o_.out / "runs" / (run.id + ".failed"), text);
    log_line("failed " + run.id + ": " + reason);
    return false;
  }

  const BatchOptions& o_;
  const std::vector<std::string>& run_ids_;  // the manifest's, for remove_all_temps
  fs::path self_;
  bool exec_worker_ = false;
  std::string tmp_tag_;
  std::map<pid_t, Job> active_;
  std::vector<std::string> stopped_, new_failures_;
  int ok_ = 0, failed_ = 0;
};

// The command that continues this batch: the same one (batch, or run -m), with --resume.
std::string resume_verb = "batch";
std::string resume_command(const Args& args) {
  std::vector<std::string> words = {program_path(), resume_verb};
  words.insert(words.end(), args.begin(), args.end());
  if (std::find(args.begin(), args.end(), "--resume") == args.end()) words.push_back("--resume");
  return shell_command(words);
}

// What a stopped batch did and did not do, and how to go on.
void report_stop(const std::string& why, const BatchSpec& spec, size_t mine, size_t already, const Runner& runner,
                 size_t not_started, const Args& args) {
  const size_t done = already + size_t(runner.ok() + runner.failed());
  std::string stopped;
  for (const std::string& id : runner.stopped()) stopped += (stopped.empty() ? "" : ", ") + id;
  if (!stopped.empty()) stopped = ": " + stopped;
  std::fprintf(stderr,
               "batch %s: %s. Done: %zu of %s (%d ok and %d failed now, %zu ok before). "
               "Not done: %zu (%zu stopped mid-run%s; %zu not started). Temporary files removed.\n"
               "resume with: %s\n",
               spec.name.c_str(), why.c_str(), done, count_text(long(mine), "run").c_str(), runner.ok(), runner.failed(), already, mine - done,
               runner.stopped().size(), stopped.c_str(), not_started, resume_command(args).c_str());
}

// The set-up of the -o folder, with the folder locked: the runs of `mine` still to do.
// Everything found there is checked against the batch before anything is written (a refused
// folder is left as it was); then version.yaml goes first, so that a batch killed at any later
// point leaves a folder that is still known as a batch folder.
std::vector<const BatchRun*> prepare_folder(const BatchOptions& o, const BatchSpec& spec,
                                            const std::vector<const BatchRun*>& mine,
                                            const std::optional<RunReuse>& reuse, const Provenance& prov) {
  const std::string manifest = manifest_csv(spec);
  std::vector<std::string> configs, ids;  // each run's resolved config as dumped, and its id
  for (const BatchRun& r : spec.runs) {
    poll_stop();
    configs.push_back(dump_run_config(r.config));
    ids.push_back(r.id);
  }
  const std::string& given = spec.text;  // the bytes loaded: the file is not read twice
  const std::string resolved = resolved_digest_text(manifest, configs, poll_stop);

  // checks only: the build, the batch, its resolved configs, and every result the folder holds
  ensure_version_record(o.out);  // checks a batch folder's; an empty folder's is written here, first
  const std::string as_run = !o.text.empty()       ? "the batch this run -m command makes"
                             : o.overrides.empty() ? o.batch_path
                                                   : o.batch_path + " with these overrides";
  check_same(o.out / "batch.yaml", given,
             "the folder holds a different batch (batch.yaml differs from " + as_run + "; use another -o folder)");
  check_same(o.out / "manifest.csv", manifest, "the folder holds a different batch's manifest (use another -o folder)");
  check_same(o.out / kResolvedFile, resolved,
             "the folder's runs were made from other resolved configs (a base file, or a default, changed since the "
             "batch was started; use another -o folder)");
  for (const BatchRun* r : mine) {
    poll_stop();
    check_same(config_file(o.out, *r), configs[size_t(r->index)],
               "run " + r->id + "'s resolved config changed since the batch was started (did its base or its "
               "method plugin change?)");
  }
  // a finished run is taken as this batch's only if it is whole and ran this batch's config
  // (every shard's: runs.csv lists any finished run the folder holds)
  // and was made by this build (a run copied in from another batch folder may not have been)
  std::error_code ec;
  const std::string build = version_record();
  for (const BatchRun& r : spec.runs) {
    poll_stop();
    const fs::path run = o.out / "runs" / r.id;
    if (fs::is_symlink(run, ec))
      throw UsageError(run.string() + ": a link, not a run folder the batch wrote (its target is no result of this "
                       "folder's; delete the link to run it again)");
    if (fs::is_directory(run, ec)) {
      if (const std::string problem = run_result_problem(run, configs[size_t(r.index)]); !problem.empty())
        throw UsageError(problem);
      if (const std::string problem = run_build_problem(run, build); !problem.empty())
        throw UsageError(problem + "; delete " + run.string() + " to run it again");
    }
  }

  // writes: runs left half-done by a killed batch start again from scratch; so do half-written files
  for (const fs::path& p : stale_temporaries(o.out, ids)) {
    fs::remove_all(p, ec);
    if (ec) throw std::runtime_error("cannot remove " + p.string() + ": " + ec.message());
  }
  write_if_absent(o.out / "batch.yaml", given, true);
  write_if_absent(o.out / "manifest.csv", manifest, true);
  write_if_absent(o.out / kResolvedFile, resolved, true);
  fs::create_directories(o.out / "runs", ec);
  if (!ec) fs::create_directories(o.out / "configs", ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + o.out.string() + ": " + ec.message());
  for (const BatchRun* r : mine) {
    poll_stop();
    write_if_absent(config_file(o.out, *r), configs[size_t(r->index)], false);
  }
  std::vector<const BatchRun*> todo;
  for (const BatchRun* r : mine)
    if (!fs::is_directory(o.out / "runs" / r->id, ec)) todo.push_back(r);
  if (reuse) {
    todo = reuse_runs(*reuse, todo, o.out, [&](const std::string& l) { append_line(o.out / "jobs.log", utc_now() + " " + l); },
                      [] { return stop_signal() != 0; });
    poll_stop();
  }
  write_provenance(prov, o.out);
  return todo;
}

// Why `batch` refuses -o folder `out` ("" when it takes it: absent, empty or a batch's, or one whose
// batch was killed while it wrote its marker).
std::string refusal(const fs::path& out) {
  if (is_link_path(out))
    return path_text(out.string()) + ": is a symbolic link, and batch does not write through one; give the folder itself";
  const FolderKind kind = folder_kind(out);
  if (kind == FolderKind::NotFolder) return path_text(out.string()) + ": not a folder; give a folder for -o";
  if (kind == FolderKind::Other && !holds_only_an_unfinished_marker(out))
    return path_text(out.string()) + ": the folder is not empty and holds no batch (no version.yaml written by battswarm); "
                          "give a new or empty folder";
  if (kind == FolderKind::Batch) return batch_parts_problem(out);
  return "";
}

// A stop before the -o folder was touched: nothing to keep or remove.
int stopped_before_writing(const std::string& name, const std::string& while_, const Args& args) {
  const int sig = stop_signal();
  std::fprintf(stderr, "batch %s: stopped by %s while %s; nothing was written.\nresume with: %s\n", name.c_str(),
               signal_name(sig), while_.c_str(), resume_command(args).c_str());
  return stopped_exit_code(sig);
}

int run_batch(const BatchOptions& o, const Args& args) {
  // SIGINT, SIGTERM: stop the workers, keep what finished, remove the rest, say how to resume
  // (from here on, so that a signal while the folder is prepared ends as cleanly)
  install_stop_handlers();
  install_time_limit_handler();
  resume_verb = o.verb;
  BatchSpec spec;
  try {
    spec = o.text.empty() ? load_batch(YamlDoc::from_file(o.batch_path), o.overrides)
                          : load_batch(YamlDoc::from_text(o.text, "<run -m>"));
  } catch (const std::exception& e) {
    // a stop while the batch was loaded (loading polls the stop signals): nothing was written
    if (stop_signal()) return stopped_before_writing(fs::path(o.batch_path).stem().string(), "it was loaded", args);
    const bool bad_input = dynamic_cast<const ConfigError*>(&e) != nullptr;
    std::fprintf(stderr, bad_input ? "%s\n" : "battswarm batch: %s\n", e.what());
    return bad_input ? 2 : 1;
  }
  std::optional<RunReuse> reuse;
  try {
    if (!o.reuse.empty()) reuse.emplace(o.reuse, o.out, [] { return stop_signal() != 0; });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", message_line(e.what()).c_str());
    return 2;
  }
  if (stop_signal()) return stopped_before_writing(spec.name, "it read the --reuse folders", args);
  std::vector<const BatchRun*> mine;
  std::vector<std::string> run_ids;
  for (const BatchRun& r : spec.runs) {
    run_ids.push_back(r.id);
    if (o.shard.contains(r.index)) mine.push_back(&r);
  }

  Provenance prov;
  prov.kind = "batch";
  prov.command = {"battswarm", o.verb};
  prov.command.insert(prov.command.end(), args.begin(), args.end());
  prov.started_at = utc_now();
  prov.base_path = spec.base_file;
  prov.base_sha256 = spec.base_sha256;
  prov.shard = std::to_string(o.shard.k) + "/" + std::to_string(o.shard.n);
  const std::string manifest = manifest_csv(spec);
  // a batch goes on in its own folder only, known by its version.yaml: never into a run's, a
  // project's, or anything else that merely holds a configs/ or runs/
  if (const std::string why = refusal(o.out); !why.empty()) {
    std::fprintf(stderr, "battswarm batch: %s\n", message_line(why).c_str());
    return 2;
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) {
    std::fprintf(stderr, "battswarm batch: cannot create the output folder %s: %s\n", o.out.c_str(), ec.message().c_str());
    return 1;
  }
  // one writer at a time, until the batch ends; a killed holder's lock dies with it
  std::optional<FolderLock> lock;
  try {
    lock.emplace(o.out, "batch");
  } catch (const LockRefused& e) {  // a user's file under the lock's name: bad input
    std::fprintf(stderr, "battswarm batch: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", message_line(e.what()).c_str());
    return 1;
  }
  std::vector<const BatchRun*> todo;
  try {
    // another writer may have filled the folder before this one took the lock
    if (const std::string why = refusal(o.out); !why.empty()) throw UsageError(why);
    todo = prepare_folder(o, spec, mine, reuse, prov);
    // the longest runs first, so that no long run starts last while the other workers idle
    order_longest_first(todo);
  } catch (const SetupStopped&) {
    const int sig = stop_signal();
    std::fprintf(stderr,
                 "batch %s: stopped by %s while it prepared %s, before any run started; runs finished before are "
                 "kept and nothing half-written is left.\nresume with: %s\n",
                 spec.name.c_str(), signal_name(sig), o.out.c_str(), resume_command(args).c_str());
    return stopped_exit_code(sig);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const ConfigError& e) {  // a folder of another build (version.yaml)
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", message_line(e.what()).c_str());
    return 1;
  }

  const size_t already = mine.size() - todo.size();
  std::fprintf(stderr, "batch %s: %s%s, %zu already done, running %zu with %s -> %s\n",
               spec.name.c_str(), count_text(long(spec.runs.size()), "run").c_str(),
               o.shard.n > 1 ? (", shard " + std::to_string(o.shard.k) + "/" + std::to_string(o.shard.n) +
                                " has " + std::to_string(mine.size())).c_str()
                             : "",
               already, todo.size(), count_text(o.jobs, "worker").c_str(), o.out.c_str());
  // BATTSWARM_WORKER wraps each worker (a profiler, nice, a fault-injecting test script);
  // it is called with the same arguments as this binary's `run`.
  const char* worker = std::getenv("BATTSWARM_WORKER");
  const bool wrapped = worker && *worker;
  Runner runner(o, run_ids, wrapped ? fs::path(worker) : fs::read_symlink("/proc/self/exe", ec), wrapped);
  if (ec) {
    std::fprintf(stderr, "battswarm batch: cannot find its own binary: %s\n", ec.message().c_str());
    return 1;
  }
  size_t next = 0;
  try {
    runner.log_line("batch start: " + count_text(long(todo.size()), "run") + " to do");
    std::optional<Progress> progress;
    progress.emplace("batch " + spec.name, static_cast<double>(todo.size()), "runs");
    bool stopping = false, killed = false;
    constexpr int kShownFailures = 10;
    int shown = 0;
    std::chrono::steady_clock::time_point stop_asked;
    while ((!stopping && next < todo.size()) || runner.active() > 0) {
      if (stop_signal() && !stopping) {
        stopping = true;
        stop_asked = std::chrono::steady_clock::now();
        runner.stop_workers(false);
        progress.reset();  // ends a live progress line
        if (runner.active() > 0)
          std::fprintf(stderr, "batch %s: %s: stopping %s (again to stop at once)\n", spec.name.c_str(),
                       signal_name(stop_signal()), count_text(long(runner.active()), "worker").c_str());
      }
      // a second signal, or workers that do not stop within 10 s: kill them
      if (stopping && !killed &&
          (stop_count() >= 2 || std::chrono::steady_clock::now() - stop_asked > std::chrono::seconds(10))) {
        killed = true;
        runner.stop_workers(true);
      }
      while (!stopping && static_cast<int>(runner.active()) < o.jobs && next < todo.size()) runner.start(*todo[next++]);
      if (runner.reap()) {
        // the first failures in full on the terminal, the rest in jobs.log and runs/*.failed
        for (const std::string& f : runner.take_failures())
          if (++shown <= kShownFailures && progress)
            progress->note(shown < kShownFailures ? f : f + " (further failures only in jobs.log)");
        if (progress) progress->update(runner.ok() + runner.failed(), runner.failed());
        continue;
      }
      if (runner.active() == 0) continue;
      // wake when a worker exits, or after 100 ms so that the progress line keeps its rate and ETA fresh
      wait_for_worker_exit(runner.pids(), std::chrono::milliseconds(stopping ? 10 : 100));
      if (progress) progress->update(runner.ok() + runner.failed(), runner.failed());
    }
    if (stopping) {
      runner.remove_all_temps();
      const std::string why = std::string("stopped by ") + signal_name(stop_signal()) + (killed ? " (at once)" : "");
      runner.log_line("batch " + why + ": " + std::to_string(runner.ok()) + " ok, " +
                      std::to_string(runner.failed()) + " failed, " + std::to_string(runner.stopped().size()) +
                      " stopped, " + std::to_string(todo.size() - next) + " not started");
      report_stop(why, spec, mine.size(), already, runner, todo.size() - next, args);
      return stopped_exit_code(stop_signal());
    }
    progress->finish(runner.ok() + runner.failed(), runner.failed());

    // this shard's runs, and any other finished run the folder holds (an earlier batch of another
    // shard, or unsharded, into the same folder): runs.csv never drops a result it could list
    const RunsTable table = runs_csv(o.out, parse_manifest(manifest), [&](int i) {
      std::error_code ec;
      return o.shard.contains(i) || fs::is_directory(o.out / "runs" / spec.runs[size_t(i)].id, ec);
    });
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
    // the batch itself cannot go on (its own files unwritable, a full disk): stop cleanly
    runner.abandon_workers();
    runner.remove_all_temps();
    std::fprintf(stderr, "battswarm batch: %s\n", message_line(e.what()).c_str());
    report_stop("stopped by an error", spec, mine.size(), already, runner, todo.size() - next, args);
    return 1;
  }
  return 0;
}

}  // namespace

int run_multirun(const Args& args, const Args& batch_options, const std::string& text, const std::string& out) {
  BatchOptions o;
  try {
    o = parse_options(batch_options);  // "<run -m>" then -j, --resume, --shard, --reuse
  } catch (const UsageError& e) {
    std::fprintf(stderr, "battswarm run: %s\n", message_line(e.what()).c_str());
    return 2;
  }
  o.text = text;
  o.verb = "run";
  if (!out.empty()) o.out = out;
  return run_batch(o, args);
}

int cmd_batch(const Args& args) {
  BatchOptions o;
  try {
    o = parse_options(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "battswarm batch: %s\n", message_line(e.what()).c_str());
    return 2;
  }
  return run_batch(o, args);
}

}  // namespace battswarm
