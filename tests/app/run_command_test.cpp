// `battswarm run` and `battswarm render` end to end through the real binary: the files a run
// writes for every method, their schemas, byte-identical reruns, live video and re-rendering.
#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/videoio.hpp>

#include "tests/app/app_test_util.h"
#include "tests/method_test_names.h"

namespace battswarm::testing {
namespace {

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// A small foraging run: 8 robots, 120 s, the paper's world.
std::vector<std::string> small_run(const std::string& method, const fs::path& out) {
  return {"run", std::string(BATTSWARM_SOURCE_DIR) + "/configs/paper.yaml", "-o", out.string(),
          "--quiet", "method=" + method, "swarm.size=8", "stop.time_limit_s=120", "seed=5"};
}

class RunEveryMethod : public ::testing::TestWithParam<const char*> {};

TEST_P(RunEveryMethod, WritesEveryFileWithItsSchema) {
  TempDir tmp;
  const fs::path out = tmp / "run";
  const Result r = run_battswarm(small_run(GetParam(), out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"config.yaml", "provenance.json", "timeseries.csv", "robots.csv",
                        "rounds.csv", "summary.json", "summary.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string method = GetParam();
  std::string rounds_header =
      "robot,round,t_leave_s,t_return_s,f,v,dE,EL_before,C_before,EL_after,C_after,EU_after,eee,"
      "nest_delay_s";
  if (method == "labella" || method == "labella+null") rounds_header += ",P";
  if (method == "liu" || method == "liu+null") rounds_header += ",Ts_s";
  EXPECT_EQ(first_line(read_file(out / "rounds.csv")), rounds_header);
  const std::string summary = read_file(out / "summary.csv");
  EXPECT_EQ(first_line(summary),
            "method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,"
            "energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds,energy_start,"
            "energy_charged,equal_work_seconds,equal_work_energy_in,eta_prime_equal_work,resources_existed");
  EXPECT_EQ(summary.substr(summary.find('\n') + 1, method.size() + 3), method + ",8,");
  const std::string prov = read_file(out / "provenance.json");
  for (const char* key : {"\"git_commit\"", "\"git_dirty\"", "\"seed\": 5", "\"ode\"", "\"opencv4\"",
                          "\"mesa\"", "\"host\"", "\"started_at\"", "\"ended_at\""})
    EXPECT_NE(prov.find(key), std::string::npos) << key;
  // one timeseries row per simulated second, from tick 0: 120 s -> 121 rows
  const std::string ts = read_file(out / "timeseries.csv");
  EXPECT_EQ(std::count(ts.begin(), ts.end(), '\n'), 1 + 121);
  EXPECT_EQ(ts.substr(ts.find('\n') + 1, 4), "0,0,");  // shortest round-trip numbers (docs/formats.md)
  // the config as run loads back and names the method
  EXPECT_NE(read_file(out / "config.yaml").find("method: "), std::string::npos);
  const Result check = run_battswarm({"check", (out / "config.yaml").string()});
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

INSTANTIATE_TEST_SUITE_P(AllMethods, RunEveryMethod,
                         ::testing::Values("baseline", "well", "ill", "null", "labella", "liu",
                                           "labella+null", "liu+null"),
                         [](const auto& info) { return method_test_name(info.param); });

TEST(RunCommand, SameConfigAndSeedGiveByteIdenticalOutputs) {
  TempDir tmp;
  ASSERT_EQ(run_battswarm(small_run("null", tmp / "a")).exit_code, 0);
  ASSERT_EQ(run_battswarm(small_run("null", tmp / "b")).exit_code, 0);
  for (const char* f : {"config.yaml", "timeseries.csv", "robots.csv", "rounds.csv", "summary.json",
                        "summary.csv"})
    EXPECT_EQ(read_file(tmp / "a" / f), read_file(tmp / "b" / f)) << f;
}

TEST(RunCommand, OutputSwitchesLeaveOutTheirFiles) {
  TempDir tmp;
  std::vector<std::string> args = small_run("well", tmp / "run");
  args.push_back("output.rounds=false");
  args.push_back("output.timeseries=false");
  ASSERT_EQ(run_battswarm(args).exit_code, 0);
  EXPECT_FALSE(fs::exists(tmp / "run" / "rounds.csv"));
  EXPECT_FALSE(fs::exists(tmp / "run" / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(tmp / "run" / "summary.csv"));
}

TEST(RunCommand, UnwritableOutputFolderIsAClearError) {
  const Result r = run_battswarm(small_run("baseline", "/proc/battswarm-cannot-write"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("/proc/battswarm-cannot-write"), std::string::npos) << r.output;
}

TEST(RunCommand, LiveVideoThenReRenderFromTheTrajectory) {
  TempDir tmp;
  const fs::path out = tmp / "run";
  std::vector<std::string> args = small_run("null", out);
  for (const char* a : {"stop.time_limit_s=20", "render.video=true", "render.width=320",
                        "render.height=240", "render.stride_s=1", "render.frames_at_s=[5]",
                        "output.trajectory=true"})
    args.push_back(a);
  const Result r = run_battswarm(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "trajectory.bin"));
  ASSERT_TRUE(fs::exists(out / "frame_000005.00.png"));
  // 20 s at one frame per second, plus the frame at t = 0
  cv::VideoCapture live((out / "video.mp4").string());
  ASSERT_TRUE(live.isOpened());
  EXPECT_EQ(int(live.get(cv::CAP_PROP_FRAME_COUNT)), 21);
  EXPECT_EQ(int(live.get(cv::CAP_PROP_FRAME_WIDTH)), 320);
  // re-render with another camera into another folder, without simulating
  const Result rr = run_battswarm({"render", out.string(), "camera=top", "render.dir=top",
                                   "render.width=160", "render.height=120"});
  ASSERT_EQ(rr.exit_code, 0) << rr.output;
  cv::VideoCapture again((out / "top" / "render_top.mp4").string());
  ASSERT_TRUE(again.isOpened());
  EXPECT_EQ(int(again.get(cv::CAP_PROP_FRAME_COUNT)), 21);
  EXPECT_EQ(int(again.get(cv::CAP_PROP_FRAME_HEIGHT)), 120);
  // a run without a trajectory cannot be re-rendered: exit 2 with the file named
  TempDir bare;
  ASSERT_EQ(run_battswarm(small_run("null", bare / "run")).exit_code, 0);
  const Result missing = run_battswarm({"render", (bare / "run").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("trajectory.bin"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace battswarm::testing
