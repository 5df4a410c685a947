// `battswarm view` through the real binary: the page it writes (self-contained, its stated size,
// the palette of sim/state_palette.h, byte-identical when made twice), the size rule (a coarser
// stride, said on stderr), --robots, --window and --stride, and `run --force` over a viewed run.
// What the page does in a browser is tests/view/view_browser_test.mjs.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "sim/state_palette.h"
#include "tests/app/app_test_util.h"
#include "viewer/view_page.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

const std::string kDemo = std::string(BATTSWARM_SOURCE_DIR) + "/configs/demo.yaml";

// a run with a trajectory: the demo's arena and method, no video
void make_run(const fs::path& dir, const std::vector<std::string>& overrides) {
  std::vector<std::string> args = {"run", kDemo, "-o", dir.string(), "--quiet", "render.video=false", "render.frames_at_s=[]"};
  args.insert(args.end(), overrides.begin(), overrides.end());
  const Result r = run_battswarm(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

// the JSON value of "key" in the page's meta (numbers and short arrays)
std::string meta_value(const std::string& html, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const size_t at = html.find(k);
  if (at == std::string::npos) return "";
  size_t end = at + k.size();
  int depth = 0;
  for (; end < html.size(); ++end) {
    const char c = html[end];
    if (c == '[' || c == '{') ++depth;
    else if (c == ']' || c == '}') {
      if (depth == 0) break;
      --depth;
    } else if (c == ',' && depth == 0) break;
  }
  return html.substr(at + k.size(), end - at - k.size());
}

class View : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!viewer::available()) GTEST_SKIP() << "built without three.js (no npm at build time)";
  }
  TempDir tmp;
};

TEST_F(View, WritesOneSelfContainedPageThatStatesItsSizeAndIsDeterministic) {
  make_run(tmp / "r", {"stop.time_limit_s=60"});
  const Result a = run_battswarm({"view", (tmp / "r").string()});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const std::string html = read_file(tmp / "r/view.html");
  ASSERT_FALSE(html.empty());
  // "FILE: 0.8 MB, 16 robots, 61 of 61 samples (every 1 s), three.js 0.187.0"
  EXPECT_TRUE(std::regex_search(a.output, std::regex("view\\.html: [0-9.]+ MB, 16 robots, 61 of 61 samples \\(every 1 s\\), three\\.js " +
                                                     std::string(viewer::three_version()) + "\n$")))
      << a.output;
  EXPECT_NE(html.find("\"page_bytes\":\"" + std::string(14 - std::to_string(html.size()).size(), ' ') +
                      std::to_string(html.size()) + "\""),
            std::string::npos)
      << "the page states its own size";
  // nothing fetched at view time: no external script, stylesheet or URL
  EXPECT_FALSE(std::regex_search(html, std::regex("<script[^>]+src=|<link[^>]+href=|https?://(?!www\\.w3\\.org)[a-z]",
                                                  std::regex::icase)));
  // three.js is inlined and its version recorded
  EXPECT_NE(html.find("\"three\":\"" + std::string(viewer::three_version()) + "\""), std::string::npos);
  // the palette is sim/state_palette.h's
  std::string palette = "[";
  for (size_t s = 0; s < kStateColors.size(); ++s)
    palette += (s ? ",[" : "[") + std::to_string(kStateColors[s].r) + "," + std::to_string(kStateColors[s].g) + "," +
               std::to_string(kStateColors[s].b) + "]";
  EXPECT_NE(html.find("\"palette\":" + palette + "]"), std::string::npos);
  // the same run gives the same bytes
  const Result b = run_battswarm({"view", (tmp / "r").string(), "-o", (tmp / "again.html").string()});
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(read_file(tmp / "again.html"), html);
  // a viewed run is still a run folder that `run --force` may replace
  const Result f = run_battswarm({"run", kDemo, "-o", (tmp / "r").string(), "--quiet", "--force", "stop.time_limit_s=5",
                                  "render.video=false", "render.frames_at_s=[]"});
  EXPECT_EQ(f.exit_code, 0) << f.output;
}

TEST_F(View, TheDemoRunStaysUnderTwoMegabytes) {
  make_run(tmp / "demo", {});
  const Result a = run_battswarm({"view", (tmp / "demo").string()});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_LT(fs::file_size(tmp / "demo/view.html"), 2'000'000u);
  EXPECT_EQ(meta_value(read_file(tmp / "demo/view.html"), "frames"), "601");
}

TEST_F(View, OverTheSizeLimitItKeepsACoarserStrideAndSaysSo) {
  make_run(tmp / "r", {"swarm.size=64", "stop.time_limit_s=600", "render.stride_s=0.5"});
  const Result a = run_battswarm({"view", (tmp / "r").string(), "--max-mb", "1"});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const size_t size = fs::file_size(tmp / "r/view.html");
  EXPECT_LE(size, 1'000'000u);
  EXPECT_GT(size, 700'000u) << "the stride is no coarser than it needs to be";
  std::smatch m;
  ASSERT_TRUE(std::regex_search(a.output, m, std::regex("battswarm view: \\S+view\\.html: every (\\d+)\\w\\w sample \\(([0-9.]+) s apart, "
                                                        "of the recorded 0\\.5 s\\), to stay under 1\\.0 MB \\(--max-mb\\)\n")))
      << a.output;
  const int k = std::stoi(m[1]);
  EXPECT_GE(k, 2);
  const std::string html = read_file(tmp / "r/view.html");
  EXPECT_EQ(meta_value(html, "stride_k"), std::to_string(k));
  EXPECT_EQ(meta_value(html, "frames"), std::to_string(1200 / k + 1 + (1200 % k ? 1 : 0)))
      << "every k-th of the 1201 samples and the last";
}

TEST_F(View, RobotsWindowAndStrideKeepWhatTheySay) {
  make_run(tmp / "r", {"stop.time_limit_s=100"});
  const Result a = run_battswarm({"view", (tmp / "r").string(), "-o", (tmp / "x.html").string(), "--robots", "0-3,9",
                                  "--window", "20:60", "--stride", "2"});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const std::string html = read_file(tmp / "x.html");
  EXPECT_EQ(meta_value(html, "robots"), "[0,1,2,3,9]");
  EXPECT_EQ(meta_value(html, "frames"), "21") << "20 s to 60 s every 2 s";
  EXPECT_EQ(meta_value(html, "stride_s"), "2");
  EXPECT_NE(a.output.find("time window 20 to 60 s of 100 s"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("robots 0-3,9 of 16"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("5 robots, 21 of 101 samples (every 2 s)"), std::string::npos) << a.output;
}

TEST_F(View, WherePicksTheOneMatchingRunOfABatch) {
  write_file(tmp / "b.yaml", "name: b\nbase: " + std::string(BATTSWARM_SOURCE_DIR) +
                                 "/configs/paper.yaml\nrun: {stop: {time_limit_s: 10}, swarm: {size: 4}, output: {trajectory: true}}\n"
                                 "sweep: {method: [baseline, null]}\nseeds: 2\n");
  const Result b = run_battswarm({"batch", (tmp / "b.yaml").string(), "-j", "2", "-o", (tmp / "bb").string()});
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const Result a = run_battswarm({"view", (tmp / "bb").string(), "--where", "method=null,seed=1"});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const std::string html = read_file(tmp / "bb/runs/method=null,seed=1/view.html");
  EXPECT_NE(html.find("\"method\":\"null\",\"seed\":1,"), std::string::npos);
  EXPECT_FALSE(fs::exists(tmp / "bb/runs/method=null,seed=0/view.html"));
}

TEST(ViewVersion, VersionNamesThreeJs) {
  const Result v = run_battswarm({"--version"});
  ASSERT_EQ(v.exit_code, 0);
  if (viewer::available())
    EXPECT_NE(v.output.find(std::string("\n  three.js ") + viewer::three_version() + "\n"), std::string::npos) << v.output;
  else
    EXPECT_NE(v.output.find("\n  three.js none (built without npm: battswarm view unavailable)\n"), std::string::npos) << v.output;
}

}  // namespace
}  // namespace battswarm
