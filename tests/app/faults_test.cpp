// Faults survived with nothing lost, through the real binary: SIGINT and SIGTERM on a batch at
// several moments, kill -9 at a dozen, a run into a folder that holds something, full and
// read-only disks (real tmpfs mounts), physics monitors failing runs and batches, and renders
// from bad trajectories or onto a full disk.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <sys/mount.h>
#include <sys/resource.h>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;
using Clock = std::chrono::steady_clock;

// Files that legitimately differ between two executions (wall-clock times, host).
const std::vector<std::string> kVolatile = {"provenance.json", "jobs.log"};

// Run folders finished so far (temporary ones left out).
int finished_runs(const fs::path& batch) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(batch / "runs", ec))
    n += e.is_directory() && e.path().filename().string().find(".tmp-") == std::string::npos;
  return n;
}



// Whether two folders hold the same files with the same bytes (volatile ones aside); on a
// difference, names the files instead of printing them.
::testing::AssertionResult same_files(const fs::path& a, const fs::path& b) {
  const auto fa = tree_files(a, kVolatile), fb = tree_files(b, kVolatile);
  if (fa == fb) return ::testing::AssertionSuccess();
  std::string diff;
  for (const auto& [name, bytes] : fa) {
    const auto it = std::find_if(fb.begin(), fb.end(), [&](const auto& f) { return f.first == name; });
    if (it == fb.end()) diff += " only in " + a.string() + ": " + name + ";";
    else if (it->second != bytes) diff += " differs: " + name + ";";
  }
  for (const auto& [name, bytes] : fb)
    if (std::find_if(fa.begin(), fa.end(), [&](const auto& f) { return f.first == name; }) == fa.end())
      diff += " only in " + b.string() + ": " + name + ";";
  return ::testing::AssertionFailure() << a << " vs " << b << ":" << diff;
}

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::stringstream ss(line);
  for (std::string w; ss >> w;) words.push_back(w);
  return words;
}

// The arguments after "battswarm" of the "resume with: " line a stopped batch printed.
std::vector<std::string> resume_args(const std::string& output) {
  const size_t at = output.rfind("resume with: ");
  if (at == std::string::npos) return {};
  const std::string line = output.substr(at + 13, output.find('\n', at) - at - 13);
  std::vector<std::string> words = split_words(line);
  if (words.empty() || words[0] != BATTSWARM_BINARY) return {};
  words.erase(words.begin());
  return words;
}

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    // 8 runs of about half a second each: long enough for a signal to land mid-run
    write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 3000}\n");
    write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\n  swarm.size: [2, 4]\nseeds: 2\n");
  }
  std::string log_of(const std::string& name) { return read_file(dir / name); }
  TempDir dir;
};

TEST_F(Faults, SignalsStopABatchCleanlyAndItsResumeCommandFinishesIt) {
  ASSERT_EQ(run_battswarm({"batch", "tiny.yaml", "-j", "2", "-o", "clean"}, dir.path()).exit_code, 0);
  // four stops of one batch: SIGINT while it prepares, SIGTERM after 2 runs, SIGINT after 4,
  // SIGHUP (the terminal closed) after 6; each time the printed command goes on from where it stopped
  struct Moment {
    int sig, after_runs;
  };
  const Moment moments[] = {{SIGINT, 0}, {SIGTERM, 2}, {SIGINT, 4}, {SIGHUP, 6}};
  std::vector<std::string> args = {"batch", "tiny.yaml", "-j", "2", "-o", "stopped"};
  int mid_run = 0;
  for (size_t k = 0; k < std::size(moments); ++k) {
    const Moment& m = moments[k];
    const std::string log = "stop" + std::to_string(k) + ".log";
    Spawned batch(args, dir.path(), dir / log);
    // the handlers are in place once the batch has logged its start (before that the process
    // may still be loading its libraries, and a signal ends it by default, leaving nothing)
    const bool alive = wait_until(batch, [&] {
      return log_of(log).find("running") != std::string::npos && finished_runs(dir / "stopped") >= m.after_runs;
    });
    ASSERT_TRUE(alive) << "the batch ended before moment " << k << ":\n" << log_of(log);
    batch.signal_group(m.sig);
    const int code = batch.wait();
    const std::string out = log_of(log);
    EXPECT_EQ(code, 128 + m.sig) << out;
    const std::string name = m.sig == SIGINT ? "SIGINT" : (m.sig == SIGTERM ? "SIGTERM" : "SIGHUP");
    EXPECT_NE(out.find("batch tiny: stopped by " + name + ". Done: " + std::to_string(finished_runs(dir / "stopped")) +
                       " of 8 runs"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("Temporary files removed."), std::string::npos) << out;
    EXPECT_EQ(temp_files(dir / "stopped"), std::vector<std::string>{}) << out;
    EXPECT_FALSE(fs::exists(dir / "stopped/runs.csv")) << "a stopped batch is not presented as complete";
    // every run kept is complete: the same bytes as in the uninterrupted batch
    for (const auto& e : fs::directory_iterator(dir / "stopped/runs"))
      EXPECT_TRUE(same_files(e.path(), dir / "clean/runs" / e.path().filename())) << e.path();
    if (out.find(" stopped mid-run: ") != std::string::npos) ++mid_run;
    args = resume_args(out);
    ASSERT_FALSE(args.empty()) << out;
    EXPECT_EQ(args.back(), "--resume");
  }
  EXPECT_GE(mid_run, 2) << "signals should have stopped runs in the middle";
  const Result last = run_battswarm(args, dir.path());
  ASSERT_EQ(last.exit_code, 0) << last.output;
  EXPECT_EQ(read_file(dir / "stopped/runs.csv"), read_file(dir / "clean/runs.csv"));
  EXPECT_TRUE(same_files(dir / "stopped", dir / "clean"));
}

TEST_F(Faults, ASecondCtrlCStopsABatchAtOnce) {
  // workers that ignore the batch's SIGTERM and would run for a quarter of a minute or more (baseline
  // robots that crawl on almost free energy: none is lost, none quits, few resources are found):
  // only the second Ctrl-C (SIGKILL to the workers) ends the batch before its 10 s grace
  write_file(dir / "stubborn.sh", std::string("#!/bin/sh\ntrap '' TERM\nexec ") + BATTSWARM_BINARY +
                                      " \"$@\" method=baseline stop.time_limit_s=1000000 robot.speed=0.001"
                                      " energy.alpha_s=0.00001 energy.alpha_r=0.00001\n");
  fs::permissions(dir / "stubborn.sh", fs::perms::owner_all);
  ::setenv("BATTSWARM_WORKER", (dir / "stubborn.sh").c_str(), 1);
  Spawned batch({"batch", "tiny.yaml", "-j", "2", "-o", "out"}, dir.path(), dir / "batch.log");
  ::unsetenv("BATTSWARM_WORKER");
  // both workers past their shell's trap: each has made its run's own temporary folder
  // (runs/<id>.tmp-<batch pid>.tmp-<worker pid>); a SIGTERM before the trap would end the shell
  auto two_started = [&] {
    int running = 0;
    if (fs::is_directory(dir / "out/runs"))
      for (const auto& e : fs::directory_iterator(dir / "out/runs")) {
        const std::string name = e.path().filename().string();
        const size_t first = name.find(".tmp-");
        running += e.is_directory() && first != std::string::npos && name.find(".tmp-", first + 1) != std::string::npos;
      }
    return running >= 2;
  };
  ASSERT_TRUE(wait_until(batch, two_started)) << log_of("batch.log");
  batch.signal_group(SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  EXPECT_FALSE(batch.exited()) << "the workers ignore SIGTERM, so the batch must still be waiting";
  const auto second = Clock::now();
  batch.signal_group(SIGINT);
  const int code = batch.wait();
  const double took = std::chrono::duration<double>(Clock::now() - second).count();
  const std::string out = log_of("batch.log");
  EXPECT_EQ(code, 130) << out;
  EXPECT_LT(took, 5.0) << "the second Ctrl-C must not wait for the 10 s grace";
  EXPECT_NE(out.find("SIGINT: stopping 2 workers (again to stop at once)"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped by SIGINT (at once). Done: 0 of 8 runs"), std::string::npos) << out;
  EXPECT_NE(out.find("Not done: 8 (2 stopped mid-run: "), std::string::npos) << out;
  EXPECT_EQ(temp_files(dir / "out"), std::vector<std::string>{});
}

TEST_F(Faults, KillNineAtADozenMomentsThenResumeGivesTheSameBytes) {
  // 24 tiny runs; the batch is killed 12 times, each time after a further 2 runs (plus a few
  // milliseconds, to land at different points of a run), and resumed
  write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 40}\n");
  write_file(dir / "many.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\n  swarm.size: [2, 3]\nseeds: 6\n");
  ASSERT_EQ(run_battswarm({"batch", "many.yaml", "-j", "2", "-o", "clean"}, dir.path()).exit_code, 0);
  int kills = 0;
  for (int k = 0; k < 12; ++k) {
    Spawned batch({"batch", "many.yaml", "-j", "2", "-o", "killed"}, dir.path(), dir / "killed.log");
    const bool alive = wait_until(batch, [&] { return finished_runs(dir / "killed") >= 2 * k; });
    std::this_thread::sleep_for(std::chrono::milliseconds(7 * (k % 4)));
    if (alive && !batch.exited()) {
      batch.signal_group(SIGKILL);
      ++kills;
    }
    batch.wait();
  }
  EXPECT_GE(kills, 10) << "most kills must hit a running batch";
  const Result resumed = run_battswarm({"batch", "many.yaml", "-j", "2", "-o", "killed", "--resume"}, dir.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_file(dir / "killed/runs.csv"), read_file(dir / "clean/runs.csv"));
  EXPECT_TRUE(same_files(dir / "killed", dir / "clean"));
  EXPECT_EQ(temp_files(dir / "killed"), std::vector<std::string>{});
}

// `run -o DIR` writes DIR whole or not at all.
std::vector<std::string> run_args(const fs::path& out, std::vector<std::string> extra) {
  std::vector<std::string> a = {"run", "base.yaml", "-o", out.string(), "--quiet", "stop.time_limit_s=30"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

TEST_F(Faults, ARunRefusesAFolderThatHoldsAnythingUnlessForcedToReplaceARun) {
  // the case: a 4-robot run with a trajectory, then an 8-robot run without one
  ASSERT_EQ(run_battswarm(run_args("r", {"swarm.size=4", "output.trajectory=true"}), dir.path()).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "r/trajectory.bin"));
  const auto first = tree_files(dir / "r", {});
  const Result refused = run_battswarm(run_args("r", {"swarm.size=8"}), dir.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.output,
            "battswarm run: r: the folder is not empty (an earlier run?); give a new folder, or --force to replace it\n");
  EXPECT_TRUE(tree_files(dir / "r", {}) == first) << "a refused run must not touch the folder";
  const Result replaced = run_battswarm(run_args("r", {"swarm.size=8", "--force"}), dir.path());
  ASSERT_EQ(replaced.exit_code, 0) << replaced.output;
  EXPECT_FALSE(fs::exists(dir / "r/trajectory.bin")) << "nothing of the earlier run may remain";
  EXPECT_EQ(read_file(dir / "r/summary.csv").substr(read_file(dir / "r/summary.csv").find('\n') + 1, 11), "baseline,8,");
  ASSERT_EQ(run_battswarm(run_args("fresh", {"swarm.size=8"}), dir.path()).exit_code, 0);
  EXPECT_TRUE(same_files(dir / "r", dir / "fresh"));
  // --force replaces runs only: a folder with anything else in it stays
  write_file(dir / "notes/thesis.tex", "precious");
  const Result other = run_battswarm(run_args("notes", {"--force"}), dir.path());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.output.find("notes: --force replaces only an earlier run's folder"), std::string::npos) << other.output;
  EXPECT_EQ(read_file(dir / "notes/thesis.tex"), "precious");
  // an empty folder is fine, a file is not
  fs::create_directories(dir / "empty");
  EXPECT_EQ(run_battswarm(run_args("empty", {}), dir.path()).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "empty/summary.csv"));
  write_file(dir / "afile", "x");
  const Result file = run_battswarm(run_args("afile", {}), dir.path());
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_EQ(file.output, "battswarm run: afile: exists and is not a folder\n");
  EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});
}

TEST_F(Faults, SignalsStopARunAndKeepNothing) {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    const std::string log = "run" + std::to_string(sig) + ".log";
    // a run that cannot end by itself within the test: resources never run out (4 baseline robots
    // collect the paper's 125 in well under a second of wall time) and the time limit is far away
    Spawned run({"run", "base.yaml", "-o", "long", "stop.time_limit_s=1000000", "resources.respawn_until=100000000"},
                dir.path(), dir / log);
    ASSERT_TRUE(wait_until(run, [&] { return !temp_files(dir.path()).empty(); })) << log_of(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // into the ticks
    run.signal_group(sig);
    EXPECT_EQ(run.wait(), 128 + sig);
    const std::string out = log_of(log);
    const std::string name = sig == SIGINT ? "SIGINT" : (sig == SIGTERM ? "SIGTERM" : "SIGHUP");
    EXPECT_NE(out.find("battswarm run: interrupted by " + name + "; the run is not kept (long left as it was)"),
              std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(dir / "long"));
    EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});
  }
}

// A batch whose output pipe closes (`| head`) goes on and finishes: SIGPIPE does not kill it
// with its temporary files left behind.
TEST_F(Faults, AClosedOutputPipeDoesNotStopABatch) {
  ASSERT_EQ(run_battswarm({"batch", "tiny.yaml", "-j", "2", "-o", "clean"}, dir.path()).exit_code, 0);
  // head reads one byte and exits; the shell waits for the whole pipeline, the batch included
  const std::string cmd = "cd '" + dir.path().string() + "' && ('" + BATTSWARM_BINARY +
                          "' batch tiny.yaml -j 2 -o piped 2>&1; echo $? > piped.rc) | head -c 1 > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(log_of("piped.rc"), "0\n") << "the batch's own exit status";
  EXPECT_EQ(read_file(dir / "piped/runs.csv"), read_file(dir / "clean/runs.csv"));
  EXPECT_TRUE(same_files(dir / "piped", dir / "clean"));
  EXPECT_EQ(temp_files(dir / "piped"), std::vector<std::string>{});
}

// A physics monitor fails a run loudly, and a batch counts it among its failures.
TEST_F(Faults, APhysicsFaultFailsTheRunAndIsCountedByTheBatch) {
  // 1 m/s robots with one 0.2 s physics step per tick sink into the walls: the soft contacts
  // cannot hold them, and the arena monitor sees it
  const std::vector<std::string> fast = {"robot.speed=1", "robot.max_wheel_speed=1", "physics.substeps=1",
                                         "stop.time_limit_s=600"};
  std::vector<std::string> args = {"run", "base.yaml", "-o", "fault", "--quiet"};
  args.insert(args.end(), fast.begin(), fast.end());
  const Result r = run_battswarm(args, dir.path());
  EXPECT_EQ(r.exit_code, 1);
  const std::string head = "battswarm run: physics monitor: tick ";
  ASSERT_EQ(r.output.rfind(head, 0), 0u) << r.output;
  EXPECT_NE(r.output.find(": outside the arena: centre at ("), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line";
  EXPECT_FALSE(fs::exists(dir / "fault"));
  const std::string monitor_line = r.output.substr(15, r.output.find(';') - 15);  // after "battswarm run: "

  write_file(dir / "mixed.yaml", "base: base.yaml\nrun: {physics: {substeps: 1}, stop: {time_limit_s: 600}}\n"
                                 "sweep:\n  zip: {robot.speed: [0.15, 1], robot.max_wheel_speed: [0.3, 1]}\n");
  const Result b = run_battswarm({"batch", "mixed.yaml", "-j", "2", "-o", "mixed"}, dir.path());
  EXPECT_EQ(b.exit_code, 1) << b.output;
  EXPECT_NE(b.output.find("batch mixed: 1 ok, 1 failed"), std::string::npos) << b.output;
  const std::string runs = read_file(dir / "mixed/runs.csv");
  EXPECT_NE(runs.find(",failed,"), std::string::npos) << runs;
  EXPECT_NE(runs.find(",ok,"), std::string::npos) << runs;
  bool found = false;
  for (const auto& e : fs::directory_iterator(dir / "mixed/runs"))
    if (e.path().extension() == ".failed") {
      const std::string failed = read_file(e.path());
      EXPECT_NE(failed.find("failed: exit status 1: " + monitor_line + "\n"), std::string::npos) << failed;
      found = true;
    }
  EXPECT_TRUE(found);
  EXPECT_NE(read_file(dir / "mixed/jobs.log").find(monitor_line), std::string::npos);
}


// Fills a file system until `keep` bytes are left.
void fill_until(const fs::path& dir, size_t keep) {
  const fs::space_info s = fs::space(dir);
  if (s.available > keep) write_file(dir / "filler", std::string(s.available - keep, 'x'));
}

TEST_F(Faults, AFullDiskFailsARunAndLosesNothingWrittenBefore) {
  Tmpfs disk(dir / "disk", "size=1m");
  if (!disk.mounted()) GTEST_SKIP() << disk.reason << "; AFileSizeLimitFailsARunCleanlyToo covers runs with ulimit -f";
  ASSERT_EQ(run_battswarm(run_args("disk/earlier", {}), dir.path()).exit_code, 0);
  const auto earlier = tree_files(dir / "disk/earlier", {});
  fill_until(dir / "disk", 64 * 1024);
  // a 16-robot run with a trajectory needs about half a megabyte
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"swarm.size=16", "output.trajectory=true", "stop.time_limit_s=300"},
        std::vector<std::string>{"swarm.size=16", "output.trajectory=true", "stop.time_limit_s=300", "--force"}}) {
    const fs::path out = extra.back() == "--force" ? "disk/earlier" : "disk/new";
    const Result r = run_battswarm(run_args(out, extra), dir.path());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find("write failed"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the run is not kept (" + out.string() + " left as it was)"), std::string::npos) << r.output;
    EXPECT_TRUE(tree_files(dir / "disk/earlier", {}) == earlier) << "the earlier run must stay as it was";
    EXPECT_FALSE(fs::exists(dir / "disk/new"));
    EXPECT_EQ(temp_files(dir / "disk"), std::vector<std::string>{});
  }
}

// `plot` and `report` on a full disk: each file is written whole or not at all, so the earlier
// figures and report stay as they were and no part-written file is left.
TEST_F(Faults, AFullDiskFailsAPlotOrReportAndLeavesTheEarlierFiles) {
  Tmpfs disk(dir / "disk", "size=1m");
  if (!disk.mounted()) GTEST_SKIP() << disk.reason;
  ASSERT_EQ(run_battswarm(run_args("disk/r", {"stop.time_limit_s=200"}), dir.path()).exit_code, 0);
  const Result first = run_battswarm({"plot", "disk/r", "--format", "png,svg,pdf"}, dir.path());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_EQ(run_battswarm({"report", "disk/r"}, dir.path()).exit_code, 0);
  const auto earlier = tree_files(dir / "disk/r", {});
  fill_until(dir / "disk", 0);
  for (const std::vector<std::string>& args : {std::vector<std::string>{"plot", "disk/r", "--format", "png,svg,pdf"},
                                               std::vector<std::string>{"report", "disk/r"}}) {
    const Result r = run_battswarm(args, dir.path());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("cannot write file"), std::string::npos) << r.output;
    EXPECT_TRUE(tree_files(dir / "disk/r", {}) == earlier) << args[0] << ": the earlier files must stay as they were";
  }
  for (const auto& e : fs::recursive_directory_iterator(dir / "disk"))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST_F(Faults, AVideoCutShortByAFullDiskFailsTheRun) {
  // the encoder's write fails (and the run reads the video back too)
  Tmpfs disk(dir / "disk", "size=60k");
  if (!disk.mounted()) GTEST_SKIP() << disk.reason;
  const Result r = run_battswarm(run_args("disk/v", {"stop.time_limit_s=120", "output.timeseries=false",
                                                     "output.rounds=false", "render.video=true", "render.width=320",
                                                     "render.height=240", "render.stride_s=0.2"}),
                                 dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("/video.mp4: cannot write the video"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "disk/v"));
  EXPECT_EQ(temp_files(dir / "disk"), std::vector<std::string>{});
}

// A recorded 20 s run of 4 robots with its live video (41 frames) and a still at 5 s.
std::vector<std::string> recorded_run(const fs::path& out) {
  return run_args(out, {"stop.time_limit_s=20", "output.trajectory=true", "render.video=true", "render.width=160",
                        "render.height=120", "render.frames_at_s=[5]"});
}

int video_frames(const fs::path& file) {
  cv::VideoCapture v(file.string(), cv::CAP_FFMPEG);
  return v.isOpened() ? int(v.get(cv::CAP_PROP_FRAME_COUNT)) : -1;
}

TEST_F(Faults, ABadTrajectoryFailsARenderAndLeavesTheEarlierOneAsItWas) {
  ASSERT_EQ(run_battswarm(recorded_run("tr"), dir.path()).exit_code, 0);
  ASSERT_EQ(video_frames(dir / "tr/video.mp4"), 41);
  const std::string traj = read_file(dir / "tr/trajectory.bin");
  const size_t first_record = traj.find("SNAP");
  ASSERT_NE(first_record, std::string::npos);
  struct Bad {
    const char* name;
    std::string bytes, says;
  };
  const Bad bad[] = {
      {"truncated", traj.substr(0, traj.size() - 7), "record 41 at byte "},
      {"bad magic", "XXXXXXXX" + traj.substr(8), "not a battswarm trajectory (bad magic)"},
      {"empty", "", "truncated header"},
      {"header only", traj.substr(0, first_record), "no end record: the file ends after 0 whole records"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.name);
    fs::remove_all(dir / "tr2");
    fs::copy(dir / "tr", dir / "tr2", fs::copy_options::recursive);
    write_file(dir / "tr2/trajectory.bin", b.bytes);
    const auto before = tree_files(dir / "tr2", {});
    // another size and a second still: every file would change if anything were written (--force:
    // the run's own stills may be replaced, so only the bad trajectory can stop the render)
    const Result r = run_battswarm({"render", "tr2", "width=320", "height=240", "frames_at_s=[5,10]", "--force"}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(r.output.rfind("battswarm render: tr2/trajectory.bin: ", 0), 0u) << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("nothing rendered (tr2 left as it was)"), std::string::npos) << r.output;
    EXPECT_TRUE(tree_files(dir / "tr2", {}) == before) << "the earlier video and still must stay as they were";
    EXPECT_EQ(temp_files(dir / "tr2"), std::vector<std::string>{});
  }
  // a good trajectory renders beside the run's video (never replacing it) and, with --force,
  // replaces the stills: the whole video, both stills, no temporaries left
  const Result ok = run_battswarm({"render", "tr", "width=320", "height=240", "frames_at_s=[5,10]", "--force"}, dir.path());
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  // (at 320x240 the robots are too small to read: said once, after the render)
  EXPECT_EQ(ok.output.rfind("battswarm render: warning: robots are ", 0), 0u) << ok.output;
  EXPECT_NE(ok.output.find(" px across in a 320x150 panel (overview camera), below 6 px their states are hard to see: give "
                           "a larger width/height, camera=top or fewer panels\n"
                           "tr/render_overview.mp4: 41 frames from 41 samples (overview, 320x240, 30 fps)\ntr: 2 stills\n"),
            std::string::npos)
      << ok.output;
  EXPECT_EQ(video_frames(dir / "tr/video.mp4"), 41);
  cv::VideoCapture v((dir / "tr/render_overview.mp4").string(), cv::CAP_FFMPEG);
  EXPECT_EQ(int(v.get(cv::CAP_PROP_FRAME_COUNT)), 41);
  EXPECT_EQ(int(v.get(cv::CAP_PROP_FRAME_WIDTH)), 320);
  EXPECT_EQ(cv::imread((dir / "tr/frame_000005.00.png").string()).cols, 320);
  EXPECT_EQ(cv::imread((dir / "tr/frame_000010.00.png").string()).cols, 320);
  EXPECT_EQ(temp_files(dir / "tr"), std::vector<std::string>{});
}

TEST_F(Faults, ARenderCutShortByAFullDiskFailsAndLeavesTheEarlierOneAsItWas) {
  ASSERT_EQ(run_battswarm(recorded_run("tr"), dir.path()).exit_code, 0);
  Tmpfs disk(dir / "disk", "size=400k");
  if (!disk.mounted()) GTEST_SKIP() << disk.reason;
  fs::copy(dir / "tr", dir / "disk/tr", fs::copy_options::recursive);
  const auto before = tree_files(dir / "disk/tr", {});
  fill_until(dir / "disk", 8 * 1024);
  // 41 frames at 640x480 need far more than the 8 kB left; without stills the video is what
  // fails (the encoder's write), with the still at 5 s the PNG does first
  const std::pair<std::string, std::string> cases[] = {
      {"frames_at_s=[]", "battswarm render: disk/tr/render_overview.mp4: cannot write the video"},
      {"frames_at_s=[5]", "battswarm render: disk/tr/frame_000005.00.png: cannot write PNG (disk full?)"}};
  for (const auto& [stills, says] : cases) {
    SCOPED_TRACE(stills);
    const Result r = run_battswarm({"render", "disk/tr", "width=640", "height=480", stills, "--force"}, dir.path());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(r.output.rfind(says, 0), 0u) << r.output;
    EXPECT_NE(r.output.find("nothing rendered (disk/tr left as it was)"), std::string::npos) << r.output;
    EXPECT_TRUE(tree_files(dir / "disk/tr", {}) == before) << "the earlier video and still must stay as they were";
    EXPECT_EQ(video_frames(dir / "disk/tr/video.mp4"), 41);
    EXPECT_EQ(temp_files(dir / "disk"), std::vector<std::string>{});
  }
}

TEST_F(Faults, AFileSizeLimitFailsARunCleanlyToo) {
  // ulimit -f, the fallback where tmpfs cannot be mounted: writes past it fail with EFBIG
  // (battswarm ignores SIGXFSZ) and are reported like a full disk
  const std::string script = "ulimit -f 64 && exec " + std::string(BATTSWARM_BINARY) +
                             " run base.yaml -o big --quiet swarm.size=16 output.trajectory=true stop.time_limit_s=300"
                             " > limit.log 2>&1";
  const int status = std::system(("cd '" + dir.path().string() + "' && " + script).c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status << " " << log_of("limit.log");
  EXPECT_NE(log_of("limit.log").find("trajectory.bin: write failed"), std::string::npos) << log_of("limit.log");
  EXPECT_FALSE(fs::exists(dir / "big"));
  EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});
}

TEST_F(Faults, AFullDiskFailsRunsOfABatchNeverRecordsThemOkAndResumesWhenThereIsRoom) {
  ASSERT_EQ(run_battswarm({"batch", "tiny.yaml", "-j", "2", "-o", "clean"}, dir.path()).exit_code, 0);
  // the batch takes 1.8 MB (a run's 3000 s timeseries about 200 kB); with room for 600 kB, the
  // disk fills a few runs in
  Tmpfs disk(dir / "disk", "size=4m");
  if (!disk.mounted()) GTEST_SKIP() << disk.reason;
  write_file(dir / "disk/earlier.csv", "an earlier result\n");
  fill_until(dir / "disk", 600 * 1024);
  const Result r = run_battswarm({"batch", "tiny.yaml", "-j", "2", "-o", "disk/b"}, dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir / "disk/earlier.csv"), "an earlier result\n");
  EXPECT_EQ(temp_files(dir / "disk/b"), std::vector<std::string>{}) << r.output;
  // every run folder kept is whole, byte for byte the uninterrupted batch's
  int kept = 0;
  for (const auto& e : fs::directory_iterator(dir / "disk/b/runs"))
    if (e.is_directory()) {
      ++kept;
      EXPECT_TRUE(same_files(e.path(), dir / "clean/runs" / e.path().filename())) << e.path();
    }
  EXPECT_LT(kept, 8) << "the disk should have filled";
  // runs.csv, if the disk let the batch write it, calls ok only what is whole
  if (fs::exists(dir / "disk/b/runs.csv")) {
    const std::string runs = read_file(dir / "disk/b/runs.csv");
    EXPECT_EQ(int(std::count(runs.begin(), runs.end(), '\n')), 9);
    size_t ok = 0;
    for (size_t at = runs.find(",ok,"); at != std::string::npos; at = runs.find(",ok,", at + 1)) ++ok;
    EXPECT_EQ(ok, size_t(kept)) << runs;
  }
  // with room again, the same command finishes the batch as if nothing had happened
  fs::remove(dir / "disk/filler");
  const Result again = run_battswarm({"batch", "tiny.yaml", "-j", "2", "-o", "disk/b"}, dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_file(dir / "disk/b/runs.csv"), read_file(dir / "clean/runs.csv"));
  EXPECT_TRUE(same_files(dir / "disk/b/runs", dir / "clean/runs"));
}

TEST_F(Faults, AReadOnlyOutputFolderIsAClearOneLineError) {
  Tmpfs ro(dir / "ro", "size=64k", true);
  if (!ro.mounted()) GTEST_SKIP() << ro.reason << " (as root, chmod does not stop writes, so there is no fallback)";
  const Result run = run_battswarm(run_args("ro/out", {}), dir.path());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.output.rfind("battswarm run: cannot create ro/out.tmp-", 0), 0u) << run.output;
  EXPECT_NE(run.output.find(": Read-only file system\n"), std::string::npos) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  const Result batch = run_battswarm({"batch", "tiny.yaml", "-o", "ro/b"}, dir.path());
  EXPECT_EQ(batch.exit_code, 1);
  EXPECT_EQ(batch.output, "battswarm batch: cannot create the output folder ro/b: Read-only file system\n");
}

}  // namespace
}  // namespace battswarm
