// `render`, videos and stills under faults, through the real binary: stop signals during a
// render, runs failing (physics monitor, signal, full disk) with an earlier video in their
// render.dir, stills a few milliseconds apart, damaged trajectory records (with valid checksums,
// so that only the field checks can catch them), and a record whose size field claims 260 MB.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <functional>
#include <limits>
#include <regex>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;
using Clock = std::chrono::steady_clock;


int video_frames(const fs::path& file) {
  cv::VideoCapture v(file.string(), cv::CAP_FFMPEG);
  return v.isOpened() ? int(v.get(cv::CAP_PROP_FRAME_COUNT)) : -1;
}

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }


class RenderFaults : public ::testing::Test {
 protected:
  void SetUp() override { write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 10}\n"); }
  std::vector<std::string> run(const std::string& out, std::vector<std::string> extra) const {
    std::vector<std::string> a = {"run", "base.yaml", "-o", out, "--quiet"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  TempDir dir;
};

TEST_F(RenderFaults, SignalsStopARenderAtOnceAndKeepTheEarlierRender) {
  // 4001 samples: a 320x240 render of them takes many seconds, a signal lands mid-way
  ASSERT_EQ(run_battswarm(run("tr", {"stop.time_limit_s=2000", "output.trajectory=true"}), dir.path()).exit_code, 0);
  const Result earlier = run_battswarm({"render", "tr", "width=64", "height=64", "stride_s=100", "frames_at_s=[1]"}, dir.path());
  ASSERT_EQ(earlier.exit_code, 0) << earlier.output;
  const auto before = tree_files(dir / "tr", {});
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE(sig);
    const fs::path log = dir / ("render" + std::to_string(sig) + ".log");
    Spawned render({"render", "tr", "width=320", "height=240", "frames_at_s=[1,1000]", "--force"}, dir.path(), log);
    // both kinds of temporary are there: the staged video and the still at 1 s
    ASSERT_TRUE([&] {
      while (temp_files(dir / "tr").size() < 2) {
        if (render.exited()) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      return true;
    }()) << read_file(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto sent = Clock::now();
    render.signal_group(sig);
    const int code = render.wait();
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - sent).count(), 2.0) << "a render stops at once";
    EXPECT_EQ(code, 128 + sig) << read_file(log);
    const std::string name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP";
    EXPECT_EQ(read_file(log), "battswarm render: interrupted by " + name + "; nothing rendered (tr left as it was)\n");
    EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});
    EXPECT_TRUE(tree_files(dir / "tr", {}) == before) << "the earlier video and still must stay as they were";
  }
  EXPECT_EQ(video_frames(dir / "tr/render_overview.mp4"), 21);
}

// SIGKILL leaves no chance to clean up: the next render of the same outputs removes what the
// dead one staged for them, and keeps what a live process staged and every other file.
TEST_F(RenderFaults, TheNextRenderRemovesWhatAKilledOneLeft) {
  ASSERT_EQ(run_battswarm(run("tr", {"stop.time_limit_s=2000", "output.trajectory=true"}), dir.path()).exit_code, 0);
  Spawned killed({"render", "tr", "width=320", "height=240", "frames_at_s=[1]"}, dir.path(), dir / "killed.log");
  ASSERT_TRUE([&] {
    while (temp_files(dir / "tr").size() < 2) {
      if (killed.exited()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }()) << read_file(dir / "killed.log");
  killed.signal_group(SIGKILL);
  EXPECT_EQ(killed.wait(), -SIGKILL);
  ASSERT_EQ(temp_files(dir / "tr").size(), 2u);
  const std::string live = "video.tmp-" + std::to_string(::getpid()) + ".mp4";  // this test's: alive
  write_file(dir / "tr" / live, "in use");
  const std::string live_own = "render_overview.tmp-" + std::to_string(::getpid()) + ".mp4";
  write_file(dir / "tr" / live_own, "in use");
  write_file(dir / "tr/frame_000002.00.tmp-99999999.png", "not this render's");
  const Result next = run_battswarm({"render", "tr", "width=64", "height=64", "stride_s=100", "frames_at_s=[1]"}, dir.path());
  ASSERT_EQ(next.exit_code, 0) << next.output;
  std::vector<std::string> kept = {(dir / "tr" / "frame_000002.00.tmp-99999999.png").string(), (dir / "tr" / live_own).string(),
                                   (dir / "tr" / live).string()};
  std::vector<std::string> left = temp_files(dir / "tr");
  std::sort(kept.begin(), kept.end());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, kept);
  EXPECT_EQ(video_frames(dir / "tr/render_overview.mp4"), 21);
}

TEST_F(RenderFaults, AFailedRunNeverReplacesTheVideoInItsRenderDir) {
  // several runs share an absolute render.dir (not in one batch: that is refused at load)
  const std::string vids = "render.dir=" + (dir / "vids").string();
  const std::vector<std::string> video = {"render.video=true", "render.width=64", "render.height=64",
                                          "render.frames_at_s=[2]", vids};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), video.begin(), video.end());
    return extra;
  };
  ASSERT_EQ(run_battswarm(run("a", with({})), dir.path()).exit_code, 0);
  ASSERT_EQ(video_frames(dir / "vids/video.mp4"), 21);
  const auto first = tree_files(dir / "vids", {});

  // a physics monitor fails the run at 18 s, after 37 frames and the still
  const Result fault = run_battswarm(run("b", with({"robot.speed=1", "robot.max_wheel_speed=1", "physics.substeps=1",
                                                    "stop.time_limit_s=600"})),
                                     dir.path());
  EXPECT_EQ(fault.exit_code, 1) << fault.output;
  EXPECT_EQ(lines(fault.output), 1) << fault.output;
  EXPECT_TRUE(tree_files(dir / "vids", {}) == first) << "a failed run's partial video replaced the complete one";

  // a stop signal in the middle of a run that would not end by itself
  Spawned stopped(run("c", with({"stop.time_limit_s=1000000", "resources.respawn_until=100000000"})), dir.path(),
                  dir / "c.log");
  ASSERT_TRUE([&] {
    while (temp_files(dir / "vids").empty()) {
      if (stopped.exited()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }()) << read_file(dir / "c.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // frames and the still written
  stopped.signal_group(SIGTERM);
  EXPECT_EQ(stopped.wait(), 143) << read_file(dir / "c.log");
  EXPECT_TRUE(tree_files(dir / "vids", {}) == first);
  EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});

  // a complete run does replace them
  ASSERT_EQ(run_battswarm(run("d", with({"stop.time_limit_s=5"})), dir.path()).exit_code, 0);
  EXPECT_EQ(video_frames(dir / "vids/video.mp4"), 11);
  EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});
}

TEST_F(RenderFaults, ARunOnAFullDiskKeepsTheEarlierVideoInItsRenderDir) {
  Tmpfs disk(dir / "disk", "size=2m");
  if (!disk.mounted()) GTEST_SKIP() << disk.reason;
  const std::string vids = "render.dir=" + (dir / "disk/vids").string();
  ASSERT_EQ(run_battswarm(run("a", {"render.video=true", "render.width=64", "render.height=64", vids}), dir.path()).exit_code, 0);
  const auto first = tree_files(dir / "disk/vids", {});
  const fs::space_info s = fs::space(dir / "disk");
  write_file(dir / "disk/filler", std::string(s.available - 8 * 1024, 'x'));
  // 601 frames of 320x240 need far more than the 8 kB left
  const Result full = run_battswarm(run("b", {"render.video=true", "render.width=320", "render.height=240",
                                              "render.stride_s=0.2", "stop.time_limit_s=120", vids}),
                                    dir.path());
  EXPECT_EQ(full.exit_code, 1) << full.output;
  EXPECT_EQ(lines(full.output), 1) << full.output;
  EXPECT_NE(full.output.find("/disk/vids/video.mp4: cannot write the video"), std::string::npos)
      << full.output;
  EXPECT_TRUE(tree_files(dir / "disk/vids", {}) == first);
  EXPECT_EQ(temp_files(dir / "disk"), std::vector<std::string>{});
}

TEST_F(RenderFaults, StillsAMillisecondApartGetTheirOwnFiles) {
  // one tick is 0.2 s: these are taken at the same tick, but each time asked for gets its file
  const std::string times = "render.frames_at_s=[5.001, 5.004, 5.003999, 2.3, 5, 5]";
  const std::vector<std::string> names = {"frame_000002.30.png", "frame_000005.00.png", "frame_000005.001.png",
                                          "frame_000005.003999.png", "frame_000005.004.png"};
  ASSERT_EQ(run_battswarm(run("r", {times, "render.width=64", "render.height=64", "output.trajectory=true"}), dir.path()).exit_code, 0);
  const Result again = run_battswarm({"render", "r", "video=false", "width=32", "height=32", "dir=again",
                                      "frames_at_s=[5.001, 5.004, 5.003999, 2.3, 5, 5]"},
                                     dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output, "r/again: 5 stills\n");
  for (const auto& [folder, size] : {std::pair<fs::path, int>{dir / "r", 64}, {dir / "r/again", 32}}) {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".png") found.push_back(e.path().filename().string());
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, names) << folder;
    for (const std::string& n : names) EXPECT_EQ(cv::imread((folder / n).string()).cols, size) << folder / n;
  }
}

// A still after the run's end (it stopped early: all resources collected) is not skipped
// silently: the run says so, and a render of it is refused before anything is drawn, naming the
// recording's last sample, which is where the run said it ended.
TEST_F(RenderFaults, AStillTheRecordingNeverReachesIsNotSkippedSilently) {
  const Result r = run_battswarm(run("r", {"resources.on_field=1", "resources.respawn_until=0", "stop.time_limit_s=3000",
                                           "render.frames_at_s=[100, 2999]", "render.width=64", "render.height=64",
                                           "output.trajectory=true"}),
                                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch end;
  ASSERT_TRUE(std::regex_match(r.output, end,
                               std::regex("battswarm run: render.frames_at_s: no still at 2999 s: the run ended at ([0-9.]+) s\n")))
      << r.output;
  EXPECT_GT(std::stod(end[1].str()), 100.0);
  EXPECT_LT(std::stod(end[1].str()), 2999.0);
  EXPECT_TRUE(fs::exists(dir / "r/frame_000100.00.png"));
  const auto before = tree_files(dir / "r", {});
  const Result again = run_battswarm({"render", "r", "width=64", "height=64"}, dir.path());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.output,
            "battswarm render: render.frames_at_s[1]: a still after the end of the recording (got 2999 s, expected <= " +
                end[1].str() + " s, the last sample of r/trajectory.bin); nothing rendered (r left as it was)\n");
  EXPECT_TRUE(tree_files(dir / "r", {}) == before);
}

// Runs of one batch may share an absolute render folder when their files differ: the load-time
// check refuses only two runs writing one file (tests/bad_input/render.yaml has those).
TEST_F(RenderFaults, BatchRunsMayShareARenderFolderWithDistinctFiles) {
  write_file(dir / "b.yaml", "base: base.yaml\nrun: {render: {dir: " + (dir / "stills").string() +
                                 ", width: 64, height: 64}}\nsweep: {render.frames_at_s: [[1], [2.5]]}\n");
  const Result b = run_battswarm({"batch", "b.yaml", "-j", "2", "-o", "out"}, dir.path());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(cv::imread((dir / "stills/frame_000001.00.png").string()).cols, 64);
  EXPECT_EQ(cv::imread((dir / "stills/frame_000002.50.png").string()).cols, 64);
  EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});
}

// trajectory.bin with one field changed and the record's checksum made right again.
class Patched {
 public:
  explicit Patched(const fs::path& file) : file_(file), bytes_(read_file(file)) {
    uint16_t n;
    std::memcpy(&n, bytes_.data() + 24, 2);
    for (size_t at = 26 + n; bytes_.compare(at, 4, "SNAP") == 0;) {
      records_.push_back(at);
      uint32_t payload;
      std::memcpy(&payload, bytes_.data() + at + 4, 4);
      at += 12 + payload;
    }
  }
  size_t record(size_t k) const { return records_.at(k); }
  size_t records() const { return records_.size(); }
  // Writes value at byte `field` of record k's payload and fixes the checksum.
  template <class T> void set(size_t k, size_t field, T value) {
    std::memcpy(bytes_.data() + records_.at(k) + 8 + field, &value, sizeof value);
    uint32_t payload;
    std::memcpy(&payload, bytes_.data() + records_[k] + 4, 4);
    uint32_t h = 2166136261u;  // FNV-1a, as the writer
    for (size_t i = 0; i < payload; ++i) h = (h ^ uint8_t(bytes_[records_[k] + 8 + i])) * 16777619u;
    std::memcpy(bytes_.data() + records_[k] + 8 + payload, &h, 4);
  }
  template <class T> void set_header(size_t at, T value) { std::memcpy(bytes_.data() + at, &value, sizeof value); }
  void save() const { write_file(file_, bytes_); }

 private:
  fs::path file_;
  std::string bytes_;
  std::vector<size_t> records_;
};

TEST_F(RenderFaults, ADamagedRecordFailsTheRenderWithOneLocatedLine) {
  ASSERT_EQ(run_battswarm(run("good", {"output.trajectory=true"}), dir.path()).exit_code, 0);
  ASSERT_EQ(run_battswarm({"render", "good", "width=64", "height=64"}, dir.path()).exit_code, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* name;
    std::function<void(Patched&)> patch;
    std::function<std::string(const Patched&)> says;
  };
  const auto at = [](const Patched& p, size_t k) {
    return "r/trajectory.bin: record " + std::to_string(k) + " at byte " + std::to_string(p.record(k)) + ": ";
  };
  const Case cases[] = {
      {"nan time", [&](Patched& p) { p.set(1, 8, nan); }, [&](const Patched& p) { return at(p, 1) + "bad time (got nan, expected a finite time >= 0 s)"; }},
      {"time backwards", [&](Patched& p) { p.set(3, 8, 0.2); },
       [&](const Patched& p) { return at(p, 3) + "time does not increase (got 0.2 s, expected > 1 s, the time of the record before)"; }},
      {"tick backwards", [&](Patched& p) { p.set(2, 0, int64_t(1)); },
       [&](const Patched& p) { return at(p, 2) + "tick does not increase (got 1, expected > 3, the tick of the record before)"; }},
      {"nan position", [&](Patched& p) { p.set(4, 40 + 26 * 2 + 4, std::numeric_limits<float>::quiet_NaN()); },
       [&](const Patched& p) { return at(p, 4) + "robot 2: position outside the arena (got (" ; }},
      {"robot far away", [&](Patched& p) { p.set(5, 40 + 26 * 1, 300.0f); },
       [&](const Patched& p) { return at(p, 5) + "robot 1: position outside the arena (got (300, "; }},
      {"negative energy", [&](Patched& p) { p.set(0, 24, -1.0); },
       [&](const Patched& p) { return at(p, 0) + "energy used is not finite and increasing (got -1, expected >= 0)"; }},
      {"alive count", [&](Patched& p) { p.set(6, 20, int32_t(7)); },
       [&](const Patched& p) { return at(p, 6) + "robots alive does not match the robots' states (got 7, expected 4)"; }},
      {"absurd swarm", [&](Patched& p) { p.set_header(12, uint32_t(3'000'000'000u)); },
       [&](const Patched&) { return std::string("r/trajectory.bin: header at byte 12: implausible swarm size (got 3000000000, expected 1 to 100000)"); }},
      {"another swarm", [&](Patched& p) { p.set_header(12, uint32_t(5)); },
       [&](const Patched&) { return std::string("r/trajectory.bin: header at byte 12: swarm size 5 does not match the config (got swarm.size 4"); }},
      {"nan stride", [&](Patched& p) { p.set_header(16, nan); },
       [&](const Patched&) { return std::string("r/trajectory.bin: header at byte 16: implausible stride_s (got nan,"); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    fs::remove_all(dir / "r");
    fs::copy(dir / "good", dir / "r", fs::copy_options::recursive);
    Patched p(dir / "r/trajectory.bin");
    ASSERT_EQ(p.records(), 21u);
    c.patch(p);
    p.save();
    const auto before = tree_files(dir / "r", {});
    const Result r = run_battswarm({"render", "r", "width=128", "height=96", "frames_at_s=[9]"}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lines(r.output), 1) << r.output;
    EXPECT_EQ(r.output.rfind("battswarm render: " + c.says(p), 0), 0u) << r.output;
    EXPECT_NE(r.output.find("; nothing rendered (r left as it was)\n"), std::string::npos) << r.output;
    EXPECT_TRUE(tree_files(dir / "r", {}) == before);
    EXPECT_EQ(temp_files(dir.path()), std::vector<std::string>{});
  }
}

// Peak memory (kB) of one battswarm command, from wait4's rusage of that process alone.
long peak_kb(const std::vector<std::string>& args, const fs::path& cwd, int& exit_code) {
  const pid_t pid = fork_battswarm(args, cwd, "/dev/null", "/dev/null");
  int status = 0;
  struct rusage ru {};
  ::wait4(pid, &status, 0, &ru);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return ru.ru_maxrss;
}

TEST_F(RenderFaults, ARecordClaiming260MegabytesCostsNoMemory) {
  ASSERT_EQ(run_battswarm(run("r", {"output.trajectory=true"}), dir.path()).exit_code, 0);
  // a header, then a record whose size field says 260 MB, in 58 bytes
  std::string bytes = read_file(dir / "r/trajectory.bin").substr(0, 34) + "SNAP";
  const uint32_t claim = 260'000'000;
  bytes.append(reinterpret_cast<const char*>(&claim), 4);
  bytes.resize(58, '\0');
  write_file(dir / "r/trajectory.bin", bytes);
  int code = 0;
  const long bad = peak_kb({"render", "r", "width=64", "height=64"}, dir.path(), code);
  EXPECT_EQ(code, 2);
  // the same process failing before it reads anything: the libraries' own share
  const long baseline = peak_kb({"render", "nowhere"}, dir.path(), code);
  EXPECT_EQ(code, 2);
  EXPECT_LT(bad, baseline + 32 * 1024) << "kB at peak; the record's claim must be checked before allocating";
}

}  // namespace
}  // namespace battswarm
