// Helpers for app tests: temporary folders, files, and running the real battswarm binary.
#pragma once

#include <cerrno>
#include <chrono>
#include <thread>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace battswarm::testing {

namespace fs = std::filesystem;

// A CSV file's rows as cells, split at every comma (the outputs tested have no quoted commas);
// a trailing comma is an empty last cell.
inline std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "battswarm-test-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline void write_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
}

inline std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Result {
  int exit_code = -1;  // -1 when killed by a signal
  std::string output;  // stdout and stderr together
};

// Starts the battswarm binary with args in `cwd`, its stdout and stderr written to the files
// `out` and `err` (created or truncated; one file may be both, a device such as /dev/full too);
// `prefix` runs it under another program (e.g. setpriv), whose path must be absolute. Returns
// its pid, for waitpid or wait4.
inline pid_t fork_battswarm(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& out,
                            const fs::path& err, const std::vector<std::string>& prefix = {}) {
  std::vector<std::string> all = prefix;
  all.push_back(BATTSWARM_BINARY);
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = out == err ? out_fd : ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// Runs the battswarm binary with args in `cwd`, capturing its output (stdout and stderr together).
inline Result run_battswarm(const std::vector<std::string>& args, const fs::path& cwd = fs::current_path(),
                            const std::vector<std::string>& prefix = {}) {
  const fs::path log = fs::temp_directory_path() / ("battswarm-test-out-" + std::to_string(::getpid()));
  const pid_t pid = fork_battswarm(args, cwd, log, log, prefix);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = read_file(log);
  fs::remove(log);
  return r;
}

// A battswarm process started as a user's shell would start it in the foreground: default
// signal dispositions (a test runner may ignore SIGINT, and ignored signals are inherited) and a
// process group of its own, which its workers join, so that a test can signal it all as a
// terminal's Ctrl-C does and reap every member afterwards.
class Spawned {
 public:
  Spawned(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& output) {
    // orphaned workers of a killed batch come back to this process, to be reaped in wait()
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    std::vector<std::string> all = {BATTSWARM_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : all) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addchdir_np(&files, cwd.c_str());
    posix_spawn_file_actions_addopen(&files, 1, output.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t defaults, none;
    sigemptyset(&defaults);
    for (int sig : {SIGINT, SIGTERM, SIGQUIT, SIGHUP, SIGPIPE}) sigaddset(&defaults, sig);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETPGROUP);
    if (posix_spawn(&pid_, argv[0], &files, &attr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&files);
  }
  ~Spawned() {
    if (pid_ > 0 && !done_) {
      ::kill(-pid_, SIGKILL);
      wait();
    }
  }
  pid_t pid() const { return pid_; }
  // Signals the whole process group, as a terminal does.
  void signal_group(int sig) const { ::kill(-pid_, sig); }
  // Whether it has ended (reaping it if so).
  bool exited() {
    if (done_) return true;
    if (::waitpid(pid_, &status_, WNOHANG) != pid_) return false;
    done_ = true;
    reap_group();
    return true;
  }
  // Waits for it and for every process of its group; returns the exit code (-signal if killed).
  int wait() {
    if (!done_) ::waitpid(pid_, &status_, 0);
    done_ = true;
    reap_group();
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -WTERMSIG(status_);
  }

 private:
  void reap_group() {
    while (::waitpid(-pid_, nullptr, 0) > 0) {
    }
  }
  pid_t pid_ = -1;
  int status_ = 0;
  bool done_ = false;
};

// Every regular file under dir (relative path -> bytes), for byte-for-byte comparisons.
inline std::vector<std::pair<std::string, std::string>> tree_files(const fs::path& dir,
                                                                  const std::vector<std::string>& skip_names) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    bool skip = false;
    for (const std::string& s : skip_names) skip = skip || name == s;
    if (!skip) out.push_back({fs::relative(e.path(), dir).string(), read_file(e.path())});
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A tmpfs mounted on a test folder (real mounts: the tests run as root on CI). `reason` says
// why when mounting is refused.
class Tmpfs {
 public:
  Tmpfs(const fs::path& at, const std::string& options, bool read_only = false) : at_(at) {
    fs::create_directories(at);
    if (::mount("tmpfs", at.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, options.c_str()) == 0)
      mounted_ = true;
    else
      reason = std::string("mount -t tmpfs -o ") + (read_only ? "ro," : "") + options + " refused: " +
               std::strerror(errno);
  }
  ~Tmpfs() {
    if (mounted_) ::umount2(at_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  std::string reason;

 private:
  fs::path at_;
  bool mounted_ = false;
};

// Polls `ready` (every 5 ms) until it holds or the process ends; false if the process ended.
template <class F> bool wait_until(Spawned& p, F ready) {
  while (!ready()) {
    if (p.exited()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Every temporary name under a folder (none may be left once a command has ended).
inline std::vector<std::string> temp_files(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().string());
  return out;
}

}  // namespace battswarm::testing
