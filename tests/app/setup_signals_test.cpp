// Stop signals before the first tick and around it, through the real binary: a run stopped
// while its config loads or its world is built ends as a run stopped mid-way does (exit 128 +
// signal, its temporary folder removed); a temporary folder left by a kill -9 goes with the next
// run into the same folder; a batch file's expansion stops at a signal.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/batch_spec.h"
#include "app/stop_signals.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Names under dir holding ".tmp-".
std::vector<std::string> temp_names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}


// A pid no process has: a child that has ended and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

// A world whose build takes a while: the robots' lattice over a 300 m square, 5.8 million spots
// (the run itself is cut short by the signal or ends after one tick).
const char* kSlowBuild =
    "arena: {size_x: 300, size_y: 300, nest_center: {x: 150, y: 150}}\n"
    "swarm: {size: 16, placement: scatter, scatter_min: {x: 0, y: 0}, scatter_max: {x: 300, y: 300}}\n"
    "resources: {distribution: uniform}\nstop: {time_limit_s: 0.2}\n";

TEST(SetupSignals, ASignalWhileTheWorldIsBuiltEndsTheRunPromptly) {
  TempDir dir;
  write_file(dir / "slow.yaml", kSlowBuild);
  // how long the set-up takes undisturbed (the run is one tick)
  const auto t0 = Clock::now();
  const Result whole = run_battswarm({"run", "slow.yaml", "-o", "whole", "--quiet"}, dir.path());
  const double build_s = seconds_since(t0);
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  if (build_s < 0.3) GTEST_SKIP() << "the build took only " << build_s << " s here: too short to signal into";
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    const std::string log = "slow" + std::to_string(sig) + ".log";
    Spawned run({"run", "slow.yaml", "-o", "out"}, dir.path(), dir / log);
    // the temporary folder appears before the world is built
    ASSERT_TRUE(wait_until(run, [&] { return !temp_names(dir.path()).empty(); })) << read_file(dir / log);
    const auto asked = Clock::now();
    run.signal_group(sig);
    EXPECT_EQ(run.wait(), 128 + sig);
    const double took = seconds_since(asked);
    EXPECT_LT(took, build_s / 2) << "the build takes " << build_s << " s; the stop came after " << took << " s";
    EXPECT_NE(read_file(dir / log).find(std::string("battswarm run: interrupted by ") + signal_name(sig) +
                                        "; the run is not kept (out left as it was)"),
              std::string::npos)
        << read_file(dir / log);
    EXPECT_FALSE(fs::exists(dir / "out"));
    EXPECT_EQ(temp_names(dir.path()), std::vector<std::string>{});
  }
}

// Whether process pid has a handler for sig (its SigCgt mask in /proc).
bool catches(pid_t pid, int sig) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1;
  return false;
}

// CPU seconds process pid has used so far (utime + stime of /proc/PID/stat).
double cpu_seconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::stringstream rest(text.substr(text.rfind(')') + 2));  // after "pid (comm) "
  std::string field;
  for (int i = 3; i <= 13; ++i) rest >> field;
  double utime = 0, stime = 0;
  rest >> utime >> stime;
  return (utime + stime) / double(::sysconf(_SC_CLK_TCK));
}

// CPU seconds of the children reaped so far.
double children_cpu() {
  struct rusage u {};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

TEST(SetupSignals, ASignalWhileTheConfigLoadsEndsTheRunAsMidRun) {
  TempDir dir;
  // a config near the 1 MiB limit, which takes yaml-cpp a while to parse
  std::string frames = "render: {frames_at_s: [";
  for (int i = 0; i < 9999; ++i) frames += "0.00000000000000000000000000000000000000000000000000000000000000000000000000001, ";
  frames += "1]}\n";
  write_file(dir / "big.yaml", "stop: {time_limit_s: 2}\nswarm: {size: 2}\n" + frames);
  // the CPU time a load takes (CPU, not wall time: other work on the machine does not count),
  // less the program's own start (the dynamic loader, before main), which comes before any handler
  write_file(dir / "small.yaml", "stop: {time_limit_s: 2}\nswarm: {size: 2}\n");
  const double cpu0 = children_cpu();
  const Result small = run_battswarm({"check", "small.yaml"}, dir.path());
  const double start_cpu = children_cpu() - cpu0;
  const Result checked = run_battswarm({"check", "big.yaml"}, dir.path());
  const double load_cpu = children_cpu() - cpu0 - start_cpu - start_cpu;
  ASSERT_EQ(small.exit_code, 0) << small.output;
  ASSERT_EQ(checked.exit_code, 0) << checked.output;
  // 0.2 s here (10000 items, the most a list takes); the signal comes within 5 ms of the handler
  if (load_cpu < 0.1) GTEST_SKIP() << "loading took only " << load_cpu << " s of CPU here: too short to signal into";
  Spawned run({"run", "big.yaml", "-o", "out"}, dir.path(), dir / "big.log");
  // the moment the run has its handler, the signal comes: the config is still being read
  ASSERT_TRUE(wait_until(run, [&] { return catches(run.pid(), SIGTERM); })) << read_file(dir / "big.log");
  run.signal_group(SIGTERM);
  const double used = cpu_seconds(run.pid());
  EXPECT_LT(used, start_cpu + load_cpu / 2) << "the handler came only after the config was read (start "
                                            << start_cpu << " s, load " << load_cpu << " s of CPU)";
  // handled, not the default action: exit 143 with the run's own line once the config is read,
  // and no folder at all
  EXPECT_EQ(run.wait(), 128 + SIGTERM);
  EXPECT_NE(read_file(dir / "big.log").find("battswarm run: interrupted by SIGTERM; the run is not kept (out left as it was)"),
            std::string::npos)
      << read_file(dir / "big.log");
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(temp_names(dir.path()), std::vector<std::string>{});
}

TEST(SetupSignals, ATemporaryFolderLeftByKillNineGoesWithTheNextRun) {
  TempDir dir;
  write_file(dir / "slow.yaml", kSlowBuild);
  Spawned run({"run", "slow.yaml", "-o", "out"}, dir.path(), dir / "killed.log");
  ASSERT_TRUE(wait_until(run, [&] { return !temp_names(dir.path()).empty(); })) << read_file(dir / "killed.log");
  run.signal_group(SIGKILL);
  EXPECT_EQ(run.wait(), -SIGKILL);
  const std::vector<std::string> left = temp_names(dir.path());
  ASSERT_EQ(left.size(), 1u);
  // beside it, names that are not a dead run's temporary folder of `out`, kept as they are
  const pid_t dead = dead_pid();
  const std::string alive = "out.tmp-" + std::to_string(::getpid());  // this test's own process
  const std::vector<std::string> kept = {alive, "out.tmp-12x", "out.tmp-", "outer.tmp-" + std::to_string(dead),
                                         "out.tmp-" + std::to_string(dead) + ".old"};
  for (const std::string& k : kept) fs::create_directory(dir / k);
  write_file(dir / ("out.tmp-" + std::to_string(dead_pid())), "a file, not a run's folder\n");
  write_file(dir / "light.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 1}\n");
  const Result next = run_battswarm({"run", "light.yaml", "-o", "out", "--quiet"}, dir.path());
  ASSERT_EQ(next.exit_code, 0) << next.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.csv"));
  std::vector<std::string> want = kept;
  for (const std::string& n : temp_names(dir.path()))
    if (n.rfind("out.tmp-", 0) == 0 && fs::is_regular_file(dir / n)) want.push_back(n);
  std::sort(want.begin(), want.end());
  EXPECT_EQ(temp_names(dir.path()), want);  // the killed run's folder went, nothing else
  EXPECT_FALSE(fs::exists(dir / left[0]));
}

TEST(SetupSignals, ABatchFileStopsExpandingAtASignal) {
  TempDir dir;
  write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 2}\n");
  write_file(dir / "many.yaml", "base: base.yaml\nseeds: 100000\nsweep: {method: [baseline]}\n");
  const std::string path = (dir / "many.yaml").string();
  // in a child process, whose stop flag the signal sets: expanding 100 000 runs takes seconds,
  // and the signal 100 ms in stops it at once
  EXPECT_EXIT(
      {
        install_stop_handlers();
        std::thread later([] {
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
          ::kill(::getpid(), SIGINT);
        });
        const auto t0 = Clock::now();
        int code = 1;
        try {
          load_batch(path);
        } catch (const BatchStopped& e) {
          code = e.signal == SIGINT && seconds_since(t0) < 1.0 ? 42 : 3;
        } catch (...) {
          code = 4;
        }
        later.join();
        std::fflush(nullptr);
        ::_exit(code);
      },
      ::testing::ExitedWithCode(42), "");
}

}  // namespace
}  // namespace battswarm
