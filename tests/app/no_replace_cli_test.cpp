// Outputs never replace or delete a user's files, through the real binary: render's stills (a
// comparison's beside -o, a single run's in render.dir) follow the video's no-replace rule, a
// render removes no temporary-looking file it did not make, plot does not write through a
// figures symlink or over files it did not write, and view does not replace a file given as -o.
#include <gtest/gtest.h>

#include <algorithm>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

class NoReplace : public ::testing::Test {
 protected:
  void SetUp() override { write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 10}\n"); }
  void record(const std::string& out, const std::string& seed) const {
    const Result r = run_battswarm({"run", "base.yaml", "-o", out, "--quiet", "seed=" + seed, "output.trajectory=true"}, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  TempDir dir;
};

TEST_F(NoReplace, AComparisonRefusesAUsersStillAndDeletesNoTemporaryLookingFile) {
  record("ra", "1");
  record("rb", "2");
  fs::create_directories(dir / "talk");
  write_file(dir / "talk/cmp_frame_000005.00.png", "SLIDE\n");
  write_file(dir / "talk/frame_1.tmp-99997.png", "m\n");
  write_file(dir / "talk/render_x.tmp-99997.mp4", "m\n");
  write_file(dir / "talk/cmp.tmp-99997.mp4.keep", "m\n");
  const auto before = tree_files(dir / "talk", {});
  const std::vector<std::string> cmd = {"render", "ra", "rb", "-o", "talk/cmp.mp4", "render.frames_at_s=[5]",
                                        "render.width=160", "render.height=90"};
  const Result r = run_battswarm(cmd, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("talk/cmp_frame_000005.00.png: exists"), std::string::npos) << r.output;
  EXPECT_TRUE(tree_files(dir / "talk", {}) == before) << "nothing written, nothing removed";

  // --force replaces the still it names, and still removes no file it did not make
  std::vector<std::string> forced = cmd;
  forced.push_back("--force");
  const Result f = run_battswarm(forced, dir.path());
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_NE(read_file(dir / "talk/cmp_frame_000005.00.png"), "SLIDE\n");
  EXPECT_TRUE(fs::exists(dir / "talk/cmp.mp4"));
  for (const char* n : {"frame_1.tmp-99997.png", "render_x.tmp-99997.mp4", "cmp.tmp-99997.mp4.keep"})
    EXPECT_EQ(read_file(dir / "talk" / n), "m\n") << n;
}

TEST_F(NoReplace, ASingleRunRenderRefusesAStillInRenderDir) {
  record("ra", "1");
  fs::create_directories(dir / "ra/udir");
  write_file(dir / "ra/udir/frame_000005.00.png", "MINE\n");
  for (const std::string video : {"video=true", "video=false"}) {
    SCOPED_TRACE(video);
    const Result r = run_battswarm({"render", "ra", "render.dir=udir", "frames_at_s=[5]", "width=64", "height=64", video}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("ra/udir/frame_000005.00.png: exists"), std::string::npos) << r.output;
    EXPECT_EQ(read_file(dir / "ra/udir/frame_000005.00.png"), "MINE\n");
    EXPECT_FALSE(fs::exists(dir / "ra/udir/render_overview.mp4"));
    EXPECT_EQ(temp_files(dir / "ra/udir"), std::vector<std::string>{});
  }
  // a still written by the render itself, into a new folder, is fine; a second one is refused
  const std::vector<std::string> again = {"render", "ra", "render.dir=v2", "frames_at_s=[5]", "width=64", "height=64", "video=false"};
  const Result first = run_battswarm(again, dir.path());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string png = read_file(dir / "ra/v2/frame_000005.00.png");
  EXPECT_EQ(run_battswarm(again, dir.path()).exit_code, 2);
  EXPECT_EQ(read_file(dir / "ra/v2/frame_000005.00.png"), png);
}

TEST_F(NoReplace, PlotDoesNotWriteThroughAFiguresSymlinkNorOverAUsersFile) {
  write_file(dir / "b.yaml", "name: t\nbase: " + std::string(BATTSWARM_SOURCE_DIR) +
                                 "/configs/paper.yaml\nrun:\n  stop: {time_limit_s: 30}\n  swarm: {size: 2}\n"
                                 "sweep:\n  method: [baseline]\nseeds: 4\n");
  const Result b = run_battswarm({"batch", "b.yaml", "-o", "P", "-j", "1"}, dir.path());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  fs::create_directories(dir / "docs");
  write_file(dir / "docs/eta.png", "MINE\n");
  fs::create_directory_symlink("../docs", dir / "P/figures");
  const Result r = run_battswarm({"plot", "P"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("P/figures: is a symlink"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir / "docs/eta.png"), "MINE\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "docs"), fs::directory_iterator()), 1);

  // a real folder holding a file plot does not write (a note, a link to a figure) is refused too
  fs::remove(dir / "P/figures");
  fs::create_directories(dir / "P/figures");
  write_file(dir / "P/figures/notes.txt", "MINE\n");
  fs::create_symlink("../../docs/eta.png", dir / "P/figures/eta.png");
  const auto before = tree_files(dir / "P/figures", {});
  const Result u = run_battswarm({"plot", "P"}, dir.path());
  EXPECT_EQ(u.exit_code, 2) << u.output;
  EXPECT_NE(u.output.find("P/figures: holds P/figures/eta.png, which plot does not write"), std::string::npos) << u.output;
  EXPECT_TRUE(tree_files(dir / "P/figures", {}) == before);
  EXPECT_EQ(read_file(dir / "docs/eta.png"), "MINE\n");
  fs::remove(dir / "P/figures/eta.png");
  const Result n = run_battswarm({"plot", "P"}, dir.path());
  EXPECT_EQ(n.exit_code, 2) << n.output;
  EXPECT_NE(n.output.find("P/figures: holds P/figures/notes.txt, which plot does not write"), std::string::npos) << n.output;
  EXPECT_FALSE(fs::exists(dir / "P/figures/fig1.png"));

  // plot's own folder: written, then written again
  fs::remove_all(dir / "P/figures");
  const Result p1 = run_battswarm({"plot", "P"}, dir.path());
  ASSERT_EQ(p1.exit_code, 0) << p1.output;
  EXPECT_TRUE(fs::exists(dir / "P/figures/eta.png"));
  const Result p2 = run_battswarm({"plot", "P"}, dir.path());
  EXPECT_EQ(p2.exit_code, 0) << p2.output;

  // a figure-named file of the user's, in a folder no plot listed, is not plot's to replace
  fs::remove_all(dir / "P/figures");
  fs::create_directories(dir / "P/figures");
  write_file(dir / "P/figures/eta.png", "MINE\n");
  const Result m = run_battswarm({"plot", "P"}, dir.path());
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("P/figures: holds P/figures/eta.png, which plot does not write"), std::string::npos) << m.output;
  EXPECT_EQ(read_file(dir / "P/figures/eta.png"), "MINE\n");
}

TEST_F(NoReplace, ViewDoesNotReplaceAUsersFile) {
  record("ra", "1");
  write_file(dir / "notes.html", "MINE\n");
  const Result r = run_battswarm({"view", "ra", "-o", "notes.html"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "battswarm view: notes.html: exists; view does not replace it (give -o another file, or --force); nothing written\n");
  EXPECT_EQ(read_file(dir / "notes.html"), "MINE\n");
  // a user's file at the default name, or a symlink there, is not replaced either
  write_file(dir / "ra/view.html", "MINE\n");
  EXPECT_EQ(run_battswarm({"view", "ra"}, dir.path()).exit_code, 2);
  EXPECT_EQ(read_file(dir / "ra/view.html"), "MINE\n");
  fs::remove(dir / "ra/view.html");
  const Result d1 = run_battswarm({"view", "ra"}, dir.path());
  if (d1.exit_code == 1 && d1.output.find("without three.js") != std::string::npos) GTEST_SKIP() << d1.output;
  ASSERT_EQ(d1.exit_code, 0) << d1.output;
  // an earlier page of view's own in the run folder is replaced; --force replaces any file
  EXPECT_EQ(run_battswarm({"view", "ra"}, dir.path()).exit_code, 0);
  const Result f = run_battswarm({"view", "ra", "-o", "notes.html", "--force"}, dir.path());
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_NE(read_file(dir / "notes.html"), "MINE\n");
}

}  // namespace
}  // namespace battswarm
