// Output names: one still file per time, and the batch's refusal of two runs writing one file.
#include <cmath>
#include <cstdlib>
#include <set>

#include <gtest/gtest.h>

#include "render/outputs.h"

namespace battswarm {
namespace {

TEST(Outputs, StillNamesKeepTwoDecimalsWhenTheyAreExact) {
  EXPECT_EQ(still_name(0), "frame_000000.00.png");
  EXPECT_EQ(still_name(-0.0), "frame_000000.00.png");
  EXPECT_EQ(still_name(2.3), "frame_000002.30.png");
  EXPECT_EQ(still_name(1200), "frame_001200.00.png");
  EXPECT_EQ(still_name(5.001), "frame_000005.001.png");
  EXPECT_EQ(still_name(5.004), "frame_000005.004.png");
  EXPECT_EQ(still_name(1234567.5), "frame_1234567.50.png");
}

TEST(Outputs, DistinctTimesNeverShareAStillName) {
  // neighbours a few ulps apart, thousandths, tiny and huge times: each name reads back as its time
  std::set<std::string> names;
  std::vector<double> times = {1e-300, 1e-20, 1e-7, 0.1, 0.30000000000000004, 0.3, 999999.99, 1e6};
  for (double t = 5.0; t < 5.01; t += 0.001) times.push_back(t);
  for (double t = 7.0, k = 0; k < 5; ++k) times.push_back(t = std::nextafter(t, 8.0));
  for (double t : times) {
    const std::string n = still_name(t);
    EXPECT_TRUE(names.insert(n).second) << t << " -> " << n;
    EXPECT_EQ(std::strtod(n.c_str() + 6, nullptr), t) << n;
    EXPECT_LT(n.size(), 64u) << n;
  }
}

TEST(Outputs, StillTimesAreSortedAndDistinct) {
  RunConfig cfg;
  cfg.render.frames_at_s = {5, 2, 5, 5.001, 2};
  EXPECT_EQ(still_times(cfg), (std::vector<double>{2, 5, 5.001}));
}

RunConfig rendering(const std::string& dir, bool video, std::vector<double> stills = {}) {
  RunConfig c;
  c.render.dir = dir;
  c.render.video = video;
  c.render.frames_at_s = std::move(stills);
  return c;
}

TEST(Outputs, TwoRunsOfABatchMayNotWriteOneFile) {
  {
    RenderOutputClaims claims;  // each run's own folder: never a clash
    for (const char* dir : {"", "media", "./media/"})
      for (const char* id : {"seed=0", "seed=1"}) EXPECT_FALSE(claims.claim(rendering(dir, true, {1}), std::string(dir) + id));
  }
  {
    RenderOutputClaims claims;  // one absolute folder, one video each
    EXPECT_FALSE(claims.claim(rendering("/v", true), "a"));
    const auto clash = claims.claim(rendering("/v/", true), "b");
    ASSERT_TRUE(clash);
    EXPECT_NE(clash->find("(got /v/video.mp4 from runs a and b, "), std::string::npos) << *clash;
  }
  {
    RenderOutputClaims claims;  // relative, out of runs/<id>: all into runs/together
    EXPECT_FALSE(claims.claim(rendering("../together", true), "a"));
    const auto clash = claims.claim(rendering("../together", true), "b");
    ASSERT_TRUE(clash);
    EXPECT_NE(clash->find("(got runs/together/video.mp4 in the batch folder from runs a and b"), std::string::npos) << *clash;
  }
  {
    RenderOutputClaims claims;  // shared folder, stills only: a clash only on the same time
    EXPECT_FALSE(claims.claim(rendering("/s", false, {1, 2}), "a"));
    EXPECT_FALSE(claims.claim(rendering("/s", false, {3}), "b"));
    EXPECT_FALSE(claims.claim(rendering("/s", true, {2.5}), "c"));  // the first video there
    const auto still = claims.claim(rendering("/s", false, {4, 2}), "d");
    ASSERT_TRUE(still);
    EXPECT_NE(still->find("/s/frame_000002.00.png from runs a and d"), std::string::npos) << *still;
    const auto video = claims.claim(rendering("/s", true), "e");
    ASSERT_TRUE(video);
    EXPECT_NE(video->find("/s/video.mp4 from runs c and e"), std::string::npos) << *video;
  }
  {
    RenderOutputClaims claims;  // into another run's own folder
    EXPECT_FALSE(claims.claim(rendering("", true), "a"));
    EXPECT_TRUE(claims.claim(rendering("../a", true), "b"));
  }
  {
    RenderOutputClaims claims;  // runs that render nothing claim nothing
    EXPECT_FALSE(claims.claim(rendering("/n", false), "a"));
    EXPECT_FALSE(claims.claim(rendering("/n", false), "b"));
  }
}

}  // namespace
}  // namespace battswarm
