// The command line's inputs and outputs through the real binary: every verb that prints to
// stdout fails (exit 1, one line) when stdout cannot take it; named inputs are read once, so
// pipes, FIFOs and <(...) work; a stop signal ends a wait on a FIFO; messages are valid UTF-8.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <sys/stat.h>

#include "sim/message_text.h"
#include "tests/app/app_test_util.h"

namespace battswarm::testing {
namespace {

struct Split {
  int exit_code = -1;
  std::string err;  // stderr alone
};

// Runs the binary with stdout sent to `stdout_path` (/dev/full: every write fails) and stderr kept.
Split run_with_stdout(const std::vector<std::string>& args, const fs::path& cwd, const std::string& stdout_path) {
  const fs::path err = fs::temp_directory_path() / ("battswarm-test-err-" + std::to_string(::getpid()));
  const pid_t pid = fork_battswarm(args, cwd, stdout_path, err);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Split r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(err)};
  fs::remove(err);
  return r;
}

// bash -c SCRIPT in cwd, with BATTSWARM set to the binary; stdout and stderr together.
Result shell(const std::string& script, const fs::path& cwd) {
  const fs::path out = fs::temp_directory_path() / ("battswarm-test-sh-" + std::to_string(::getpid()));
  const std::string cmd = "cd '" + cwd.string() + "' && BATTSWARM='" + BATTSWARM_BINARY + "' bash -c '" + script +
                          "' > '" + out.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(out)};
  fs::remove(out);
  return r;
}

bool valid_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    uint32_t cp = 0;
    const size_t n = utf8_sequence(s, i, &cp);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

const char* const kRun = "swarm: {size: 2}\nstop: {time_limit_s: 4}\noutput: {trajectory: true}\n"
                         "render: {width: 64, height: 48, stride_s: 1}\n";
const char* const kBatch = "run: {swarm: {size: 2}, stop: {time_limit_s: 2}}\nsweep: {method: [null, baseline]}\n";

class StdoutFull : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    write_file(*dir_ / "x.yaml", kRun);
    write_file(*dir_ / "b.yaml", kBatch);
    // a finished run, for the verbs that read one (plot, report, render)
    const Result r = run_battswarm({"run", "x.yaml", "-o", "done", "--quiet"}, dir_->path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static TempDir* dir_;
};
TempDir* StdoutFull::dir_ = nullptr;

TEST_F(StdoutFull, EveryVerbThatPrintsExitsOneWithOneLine) {
  // {verb as named in the message, arguments}: every verb whose results go to stdout
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"--version", {"--version"}},
      {"help", {"help"}},
      {"help", {"--help"}},
      {"help", {"help", "batch"}},
      {"show", {"show", "--help"}},
      {"check", {"check", "x.yaml"}},
      {"check", {"check", "b.yaml"}},
      {"show", {"show", "x.yaml", "seed=3"}},
      {"show", {"show", "--keys"}},
      {"show", {"show", "b.yaml"}},
      {"slurm", {"slurm", "b.yaml", "--array", "2", "-o", "cluster"}},
      {"run", {"run", "x.yaml", "-o", "printed"}},
      {"plot", {"plot", "done", "--figure", "resources", "--format", "svg"}},
      {"report", {"report", "done"}},
      {"render", {"render", "done", "render.dir=again"}},
  };
  for (const auto& [verb, args] : cases) {
    const Split r = run_with_stdout(args, dir_->path(), "/dev/full");
    const std::string what = args[0] + (args.size() > 1 ? " " + args[1] : "");
    EXPECT_EQ(r.exit_code, 1) << what << ": " << r.err;
    // the last line on stderr (run's progress line goes there before it)
    const std::string last = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
    EXPECT_EQ(last, "battswarm " + verb + ": cannot write to standard output: No space left on device\n")
        << what << ": " << r.err;
    if (verb != "run") {
      EXPECT_EQ(lines(r.err), 1) << what << ": " << r.err;
    }
  }
  // what the verbs wrote into files is whole: the run and its re-render are there
  EXPECT_TRUE(fs::exists(dir_->path() / "printed" / "summary.csv"));
  EXPECT_TRUE(fs::is_directory(dir_->path() / "done" / "again"));
  EXPECT_TRUE(fs::exists(dir_->path() / "cluster" / "slurm.sbatch"));
}

TEST_F(StdoutFull, VerbsThatPrintNothingThereAndFailuresKeepTheirCodes) {
  // batch reports on stderr: a full stdout does not fail it
  const Split b = run_with_stdout({"batch", "b.yaml", "-j", "1", "-o", "batched"}, dir_->path(), "/dev/full");
  EXPECT_EQ(b.exit_code, 0) << b.err;
  // bad input stays exit 2 with its own message
  write_file(dir_->path() / "bad.yaml", "swarm: {size: 0}\n");
  const Split bad = run_with_stdout({"check", "bad.yaml"}, dir_->path(), "/dev/full");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  // and a writable stdout is untouched
  const Split ok = run_with_stdout({"check", "x.yaml"}, dir_->path(), "/dev/null");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
}

TEST(NamedInputs, ProcessSubstitutionAndPipesAreReadOnce) {
  TempDir tmp;
  write_file(tmp / "x.yaml", "swarm: {size: 3}\nstop: {time_limit_s: 2}\n");
  write_file(tmp / "b.yaml", kBatch);
  // check, show, run and batch of <(cat FILE): a pipe gives its bytes once
  const Result check = shell("$BATTSWARM check <(cat x.yaml)", tmp.path());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_EQ(check.output.rfind("ok: /dev/fd/", 0), 0u) << check.output;
  const Result batch_check = shell("$BATTSWARM check <(cat b.yaml)", tmp.path());
  EXPECT_EQ(batch_check.exit_code, 0) << batch_check.output;
  EXPECT_NE(batch_check.output.find("(batch of 2 runs)"), std::string::npos) << batch_check.output;
  const Result show = shell("$BATTSWARM show <(cat x.yaml) seed=4 | grep -E \"^(seed: 4|  size: 3)$\"", tmp.path());
  EXPECT_EQ(show.output, "seed: 4\n  size: 3\n") << show.output;
  const Result manifest = shell("$BATTSWARM show /dev/stdin < b.yaml | wc -l", tmp.path());
  EXPECT_EQ(manifest.output, "3\n") << manifest.output;  // header and two runs
  const Result run = shell("cat x.yaml | $BATTSWARM run /dev/stdin -o r --quiet", tmp.path());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(tmp / "r" / "summary.csv"));
  const Result batch = shell("$BATTSWARM batch <(cat b.yaml) -j 1 -o out", tmp.path());
  EXPECT_EQ(batch.exit_code, 0) << batch.output;
  EXPECT_EQ(read_file(tmp / "out" / "batch.yaml"), kBatch) << "the batch's copy holds the bytes that were loaded";
  EXPECT_TRUE(fs::exists(tmp / "out" / "runs.csv"));
}

TEST(NamedInputs, AFifoWhoseWriterComesLateIsWaitedFor) {
  TempDir tmp;
  write_file(tmp / "x.yaml", "swarm: {size: 3}\n");
  ASSERT_EQ(::mkfifo((tmp / "f").c_str(), 0600), 0);
  const Result r = shell("(sleep 0.5; cat x.yaml > f) & $BATTSWARM check f; wait", tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "ok: f\n");
  // a writer that closes without writing: the input is empty, and says so
  const Result empty = shell("(sleep 0.2; : > f) & $BATTSWARM check f; rc=$?; wait; exit $rc", tmp.path());
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_EQ(empty.output, "f:1:1: the file is empty (expected a mapping of config keys)\n");
}

// A FIFO held open by this process and never written: the reader waits until a signal.
struct SilentFifo {
  int fd = -1;
  explicit SilentFifo(const fs::path& path) {
    // O_CLOEXEC: not inherited, so has_open() sees the reader's own open
    if (::mkfifo(path.c_str(), 0600) == 0) fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  }
  ~SilentFifo() {
    if (fd >= 0) ::close(fd);
  }
};

// Waits (at most 10 s) until process pid has `file` open: it is then past its start-up.
bool has_open(pid_t pid, const fs::path& file) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec))
      if (fs::read_symlink(e.path(), ec) == file) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int wait_at_most(Spawned& p, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!p.exited() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (!p.exited()) {
    p.signal_group(SIGKILL);
    p.wait();
    return 999;
  }
  return p.wait();
}

TEST(NamedInputs, AStopSignalEndsABatchWaitingOnAFifo) {
  for (const int sig : {SIGINT, SIGTERM}) {
    TempDir tmp;
    SilentFifo fifo(tmp / "f.yaml");
    ASSERT_GE(fifo.fd, 0);
    Spawned batch({"batch", "f.yaml", "-o", "out"}, tmp.path(), tmp / "log");
    ASSERT_TRUE(has_open(batch.pid(), tmp / "f.yaml")) << read_file(tmp / "log");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_FALSE(batch.exited()) << "it must wait for the FIFO's writer: " << read_file(tmp / "log");
    batch.signal_group(sig);
    EXPECT_EQ(wait_at_most(batch, std::chrono::seconds(3)), 128 + sig) << read_file(tmp / "log");
    // the batch's own stop report: what was stopped, then how to resume
    const std::string log = read_file(tmp / "log");
    EXPECT_EQ(log.rfind(std::string("batch f: stopped by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                            " while it was loaded; nothing was written.\nresume with: ", 0), 0u) << log;
    EXPECT_EQ(lines(log), 2) << log;
    EXPECT_FALSE(fs::exists(tmp / "out"));
  }
  // check installs no handler: the signal's default action ends it, as for any tool
  TempDir tmp;
  SilentFifo fifo(tmp / "f.yaml");
  Spawned check({"check", "f.yaml"}, tmp.path(), tmp / "log");
  ASSERT_TRUE(has_open(check.pid(), tmp / "f.yaml"));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_FALSE(check.exited());
  check.signal_group(SIGINT);
  EXPECT_EQ(wait_at_most(check, std::chrono::seconds(3)), -SIGINT);
}

TEST(Messages, AreValidUtf8OnOneLineWhateverTheArgumentsHold) {
  TempDir tmp;
  write_file(tmp / "x.yaml", "swarm: {size: 3}\n");
  const std::vector<std::vector<std::string>> cases = {
      {"check", "no\xff\nsuch.yaml"},                       // a file name in a located message
      {"fl\xfey"},                                           // an unknown verb
      {"help", "fl\xc3"},                                    // an unknown verb to help
      {"show", "--k\xe2\x80\xa8" "eys"},                     // an unknown option
      {"check", "x.yaml", "extra\xff"},                      // an unexpected argument
      {"check", "x.yaml", "swarm.s\xffze=1"},                // an override's unknown key
      {"check", "x.yaml", "render.dir=\xc0\xaf"},            // an override's value
      // other verbs' own messages: the stderr filter in main.cpp escapes them all
      {"batch", "--x\xff"},
      {"batch", "b\xff.yaml"},
      {"run", "--x\xff"},
      {"run", "x.yaml", "-o", "a", "-q", "extra\xfe"},
      {"merge", "--\xff"},
      {"slurm", "b\xff.yaml", "--array", "2"},
      {"plot", "--\xfe"},
      {"report", "--\xfe"},
  };
  for (const auto& args : cases) {
    const Result r = run_battswarm(args, tmp.path());
    EXPECT_NE(r.exit_code, 0) << args[0];
    EXPECT_EQ(lines(r.output), 1) << r.output;
    EXPECT_TRUE(valid_utf8(r.output)) << message_text(r.output, std::string::npos);
  }
  const Result named = run_battswarm({"check", "no\xff.yaml"}, tmp.path());
  EXPECT_EQ(named.output, "no\\xff.yaml:1:1: cannot open the file (No such file or directory)\n");
}

}  // namespace
}  // namespace battswarm::testing
