// real binary: a second `run -o DIR` while one writes DIR is refused with the holder's pid and host,
// a killed holder never blocks; batch, tune and plot -o never write through a symbolic link; a
// folder name holding a newline stays on the one line of the message.
#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <thread>
#include <algorithm>

#include <sys/file.h>
#include <sys/stat.h>

#include "tests/app/app_test_util.h"

namespace battswarm::testing {
namespace {

const char* const kTiny = "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {trajectory: false}\n";
// long enough to be caught while it runs; always killed, never waited for
const char* const kLong =
    "swarm: {size: 30}\nstop: {time_limit_s: 200000}\nresources: {respawn_until: 100000000}\noutput: {trajectory: false}\n";

// The DIR.tmp-PID of `pid` once it holds its marker (within ~20 s), or "" if it never does.
fs::path wait_for_temp(const fs::path& dir, pid_t pid) {
  const fs::path tmp = dir.string() + ".tmp-" + std::to_string(pid);
  for (int i = 0; i < 400; ++i) {
    if (fs::exists(tmp / ".battswarm-run-temporary")) return tmp;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return {};
}

TEST(Rt3Files, ASecondRunIntoTheSameFolderIsRefusedWithTheHoldersPidAndAKillNineNeverBlocks) {
  TempDir dir;
  write_file(dir / "long.yaml", kLong);
  write_file(dir / "tiny.yaml", kTiny);
  Spawned first({"run", "long.yaml", "-o", "out", "-q"}, dir.path(), dir / "first.log");
  ASSERT_GT(first.pid(), 0);
  const fs::path tmp = wait_for_temp(dir / "out", first.pid());
  ASSERT_FALSE(tmp.empty()) << read_file(dir / "first.log");

  for (const char* force : {"", "--force"}) {
    std::vector<std::string> args = {"run", "tiny.yaml", "-o", "out", "-q"};
    if (*force) args.push_back(force);
    const Result second = run_battswarm(args, dir.path());
    EXPECT_EQ(second.exit_code, 1) << second.output;
    EXPECT_NE(second.output.find("battswarm run: out is being written by battswarm run (pid " +
                                 std::to_string(first.pid()) + " on "),
              std::string::npos)
        << second.output;
    EXPECT_EQ(std::count(second.output.begin(), second.output.end(), '\n'), 1) << second.output;
  }
  EXPECT_TRUE(fs::exists(tmp / ".battswarm-run-temporary"));  // the first run's work is untouched
  EXPECT_FALSE(fs::exists(dir / "out"));

  // kill -9: the flock dies with the holder, so the next run goes ahead and clears the leftover
  first.signal_group(SIGKILL);
  first.wait();
  const Result third = run_battswarm({"run", "tiny.yaml", "-o", "out", "-q"}, dir.path());
  EXPECT_EQ(third.exit_code, 0) << third.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.csv"));
  EXPECT_FALSE(fs::exists(tmp));
}

TEST(Rt3Files, ALiveRunsTemporaryIsNeverRemovedEvenWhenItsPidIsDeadHere) {
  // another host sharing the folder: its pid means nothing here, its flock does (this test holds it)
  TempDir dir;
  write_file(dir / "tiny.yaml", kTiny);
  const fs::path tmp = dir / "out.tmp-999999999";
  write_file(tmp / "summary.csv", "their half-written run\n");
  const fs::path marker = tmp / ".battswarm-run-temporary";
  write_file(marker, "battswarm run (pid 999999999 on other-node since 2026-01-01T00:00:00Z)\n");
  const int fd = ::open(marker.c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const Result r = run_battswarm({"run", "tiny.yaml", "-o", "out", "-q"}, dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("out is being written by battswarm run (pid 999999999 on other-node since "), std::string::npos)
      << r.output;
  EXPECT_EQ(read_file(tmp / "summary.csv"), "their half-written run\n");
  ::close(fd);
  // released (the holder ended without cleaning up): a stale leftover, removed by the next run
  const Result again = run_battswarm({"run", "tiny.yaml", "-o", "out", "-q"}, dir.path());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(fs::exists(tmp));
}

TEST(Rt3Files, TheDefaultRunFolderSkipsANameThatALiveRunIsWriting) {
  // a run started in the same second (here: another host's, whose flock the test holds) is writing
  // out/tiny_seed0_<now>.tmp-PID; a second run without -o takes the next name and leaves it alone
  TempDir dir;
  write_file(dir / "tiny.yaml", kTiny);
  std::vector<int> fds;
  std::vector<fs::path> temps;
  const std::time_t now = std::time(nullptr);
  for (std::time_t t = now; t < now + 6; ++t) {
    std::tm tm{};
    ::gmtime_r(&t, &tm);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%dT%H-%M-%SZ", &tm);
    const fs::path tmp = dir / "out" / (std::string("tiny_seed0_") + when + ".tmp-999999999");
    write_file(tmp / ".battswarm-run-temporary", "battswarm run (pid 999999999 on other-node since then)\n");
    fds.push_back(::open((tmp / ".battswarm-run-temporary").c_str(), O_RDONLY | O_CLOEXEC));
    ASSERT_EQ(::flock(fds.back(), LOCK_EX), 0);
    temps.push_back(tmp);
  }
  const Result r = run_battswarm({"run", "tiny.yaml", "-q"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const fs::path& tmp : temps) EXPECT_TRUE(fs::exists(tmp / ".battswarm-run-temporary")) << tmp;
  int written = 0;
  for (const auto& e : fs::directory_iterator(dir / "out")) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos) continue;
    ++written;
    EXPECT_EQ(name.substr(name.size() - 2), "_2") << name;
    EXPECT_TRUE(fs::exists(e.path() / "summary.csv")) << name;
  }
  EXPECT_EQ(written, 1);
  for (int fd : fds) ::close(fd);
}

TEST(Rt3Files, BatchTuneAndPlotRefuseAnOutputFolderThatIsASymlink) {
  TempDir dir;
  write_file(dir / "base.yaml", kTiny);
  write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 1\n");
  write_file(dir / "t.yaml",
             "base: base.yaml\n"
             "objective: {measure: resources_collected, statistic: mean, method: baseline, swarm_size: 2}\n"
             "search:\n  baseline.retreat_below: {range: [0.05, 0.95], start: 0.5}\n"
             "search_seeds: 1\nvalidation_seeds: {first: 100, count: 2}\nmax_evaluations: 2\n");
  fs::create_directory(dir / "elsewhere");
  fs::create_directory_symlink("elsewhere", dir / "link");
  for (const std::string& out : {std::string("link"), std::string("link/")}) {
    const Result b = run_battswarm({"batch", "tiny.yaml", "-o", out, "-j", "1"}, dir.path());
    EXPECT_EQ(b.exit_code, 2) << b.output;
    EXPECT_NE(b.output.find(": is a symbolic link, and batch does not write through one"), std::string::npos) << b.output;
    const Result m = run_battswarm({"run", "base.yaml", "-m", "method=null,baseline", "-o", out, "-j", "1"}, dir.path());
    EXPECT_EQ(m.exit_code, 2) << m.output;
    const Result t = run_battswarm({"tune", "t.yaml", "-o", out, "-j", "1"}, dir.path());
    EXPECT_EQ(t.exit_code, 2) << t.output;
    EXPECT_NE(t.output.find(": is a symbolic link, and tune does not write through one"), std::string::npos) << t.output;
  }
  ASSERT_EQ(run_battswarm({"batch", "tiny.yaml", "-o", "b", "-j", "1"}, dir.path()).exit_code, 0);
  const Result p = run_battswarm({"plot", "b", "-o", "link", "--format", "svg"}, dir.path());
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("link: is a symlink, and plot does not write its figures through one"), std::string::npos)
      << p.output;
  EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
}

TEST(Rt3Files, ASecondPlotIntoTheSameOutFolderIsRefusedWithTheHoldersPid) {
  TempDir dir;
  write_file(dir / "base.yaml", kTiny);
  write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 1\n");
  ASSERT_EQ(run_battswarm({"batch", "tiny.yaml", "-o", "b", "-j", "1"}, dir.path()).exit_code, 0);
  // a plot -o figs that is running: its lock, held (the test holds the flock in its place)
  write_file(dir / "figs" / ".battswarm.lock", "battswarm plot (pid 4242 on node7 since 2026-01-01T00:00:00Z)\n");
  const int fd = ::open((dir / "figs" / ".battswarm.lock").c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const Result busy = run_battswarm({"plot", "b", "-o", "figs", "--format", "svg"}, dir.path());
  EXPECT_EQ(busy.exit_code, 1) << busy.output;
  EXPECT_NE(busy.output.find("figs is being written by battswarm plot (pid 4242 on node7 since "), std::string::npos)
      << busy.output;
  ::close(fd);
  // released (its holder gone, as after kill -9): the next plots take the folder, again and again
  for (int i = 0; i < 2; ++i) {
    const Result r = run_battswarm({"plot", "b", "-o", "figs", "--format", "svg"}, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_TRUE(fs::exists(dir / "figs" / "eta.svg"));
}

TEST(Rt3Files, ALogThatIsAHardLinkOrAFifoIsRefusedNeverWrittenNorWaitedOn) {
  TempDir dir;
  write_file(dir / "base.yaml", kTiny);
  write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 1\n");
  write_file(dir / "thesis.txt", "my thesis\n");
  ASSERT_EQ(run_battswarm({"batch", "tiny.yaml", "-o", "b", "-j", "1"}, dir.path()).exit_code, 0);
  fs::remove(dir / "b" / "jobs.log");
  fs::create_hard_link(dir / "thesis.txt", dir / "b" / "jobs.log");
  const Result linked = run_battswarm({"batch", "tiny.yaml", "-o", "b", "-j", "1"}, dir.path());
  EXPECT_EQ(linked.exit_code, 1) << linked.output;
  EXPECT_NE(linked.output.find("b/jobs.log: a hard link to another file, not battswarm's log; it is left as it is"),
            std::string::npos)
      << linked.output;
  EXPECT_EQ(read_file(dir / "thesis.txt"), "my thesis\n");
  // a FIFO nobody reads: refused at once, where an open for writing would wait forever
  fs::remove(dir / "b" / "jobs.log");
  ASSERT_EQ(::mkfifo((dir / "b" / "jobs.log").c_str(), 0644), 0);
  Spawned fifo({"batch", "tiny.yaml", "-o", "b", "-j", "1"}, dir.path(), dir / "fifo.log");
  bool ended = false;
  for (int i = 0; i < 200 && !ended; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ended = fifo.exited();
  }
  EXPECT_TRUE(ended) << "batch waits on a FIFO named jobs.log";
  if (ended) {
    EXPECT_EQ(fifo.wait(), 1);
  }
  EXPECT_NE(read_file(dir / "fifo.log").find("b/jobs.log: a FIFO, not battswarm's log"), std::string::npos)
      << read_file(dir / "fifo.log");
}

TEST(Rt3Files, AFolderNameHoldingANewlineStaysOnTheMessagesOneLine) {
  TempDir dir;
  write_file(dir / "base.yaml", kTiny);
  write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 1\n");
  write_file(dir / "a\nb", "a user's file\n");
  write_file(dir / "c\nd" / "mine.txt", "a user's file\n");
  const std::vector<std::vector<std::string>> cases = {
      {"batch", "tiny.yaml", "-o", "a\nb", "-j", "1"}, {"batch", "tiny.yaml", "-o", "c\nd", "-j", "1"},
      {"run", "base.yaml", "-o", "a\nb", "-q"},         {"run", "base.yaml", "-o", "c\nd", "-q", "--force"},
      {"plot", "c\nd", "-o", "a\nb"},                   {"render", "c\nd", "-o", "a\nb"},
  };
  for (const auto& args : cases) {
    const Result r = run_battswarm(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args[0] << ": " << r.output;
    EXPECT_NE(r.output.find("\\n"), std::string::npos) << args[0] << ": " << r.output;
  }
  EXPECT_EQ(read_file(dir / "a\nb"), "a user's file\n");
}

}  // namespace
}  // namespace battswarm::testing
