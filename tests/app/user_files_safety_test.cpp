// battswarm never deletes or overwrites a user's file that merely sits where it writes, through the
// real binary: a lock file that is a link or a user's file, a folder or link named like a temporary
// (a dead pid's, or this very process's), and files added to a run's folder before `run --force`.
#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>

#include "analysis/figures.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

class UserFilesSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(fs::path(BATTSWARM_SOURCE_DIR) / "configs" / "paper.yaml", dir / "paper.yaml");
    write_file(dir / "b.yaml", "name: t\nbase: paper.yaml\nrun:\n  stop: {time_limit_s: 30}\n  swarm: {size: 2}\n"
                               "sweep:\n  method: [baseline]\nseeds: 4\n");
  }
  Result run(const std::string& out, const std::vector<std::string>& extra = {},
             const std::vector<std::string>& prefix = {}) {
    std::vector<std::string> args = {"run", "paper.yaml", "-o", out, "-q", "swarm.size=2", "stop.time_limit_s=20"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_battswarm(args, dir.path(), prefix);
  }
  // `sh -c 'SCRIPT; exec battswarm ARGS'`: SCRIPT runs with $$ the pid battswarm then has
  static std::vector<std::string> shell_first(const std::string& script) {
    return {"/bin/sh", "-c", script + "; exec \"$0\" \"$@\""};
  }
  static bool pid_is_free(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }
  TempDir dir;
};

TEST_F(UserFilesSafety, LockFileLinkedToAUserFileIsRefusedAndTheFileKept) {
  write_file(dir / "thesis.txt", "MINE\n");
  fs::create_directories(dir / "L");
  fs::create_symlink("../thesis.txt", dir / "L" / ".battswarm.lock");
  const Result r = run_battswarm({"batch", "b.yaml", "-o", "L", "-j", "1"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_file(dir / "thesis.txt"), "MINE\n");
  EXPECT_TRUE(fs::is_symlink(dir / "L" / ".battswarm.lock"));
  EXPECT_NE(r.output.find("battswarm batch: "), std::string::npos) << r.output;
}

TEST_F(UserFilesSafety, LockFileHoldingAUsersTextOrHardLinkedIsRefused) {
  write_file(dir / "L" / ".battswarm.lock", "my notes\n");
  Result r = run_battswarm({"batch", "b.yaml", "-o", "L", "-j", "1"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_file(dir / "L" / ".battswarm.lock"), "my notes\n");
  EXPECT_NE(r.output.find("not battswarm's lock file"), std::string::npos) << r.output;

  write_file(dir / "thesis.txt", "");  // empty, as a released lock is: only the link tells it apart
  fs::create_directories(dir / "H");
  fs::create_hard_link(dir / "thesis.txt", dir / "H" / ".battswarm.lock");
  r = run_battswarm({"batch", "b.yaml", "-o", "H", "-j", "1"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_file(dir / "thesis.txt"), "");
  EXPECT_FALSE(fs::exists(dir / "H" / "version.yaml"));
}

TEST_F(UserFilesSafety, PlotAndReportNeverWriteThroughALinkedLockFile) {
  ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-o", "B", "-j", "2"}, dir.path()).exit_code, 0);
  write_file(dir / "thesis.txt", "MINE\n");
  fs::remove(dir / "B" / ".battswarm.lock");
  fs::create_symlink("../thesis.txt", dir / "B" / ".battswarm.lock");
  run_battswarm({"plot", "B"}, dir.path());
  run_battswarm({"report", "B"}, dir.path());
  EXPECT_EQ(read_file(dir / "thesis.txt"), "MINE\n");
  // and a batch resuming there refuses it
  const Result r = run_battswarm({"batch", "b.yaml", "-o", "B", "-j", "1"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_file(dir / "thesis.txt"), "MINE\n");
}

TEST_F(UserFilesSafety, RunKeepsAUsersFolderNamedLikeADeadRunsTemporary) {
  if (!pid_is_free(99998)) GTEST_SKIP() << "pid 99998 is in use";
  write_file(dir / "exp.tmp-99998" / "thesis.tex", "x\n");
  const Result r = run("exp");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(dir / "exp.tmp-99998" / "thesis.tex"), "x\n");
  EXPECT_NE(r.output.find("left exp.tmp-99998 as it is"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "exp" / "summary.csv"));
  EXPECT_FALSE(fs::exists(dir / "exp" / ".battswarm-run-temporary"));  // the marker never reaches the run
}

TEST_F(UserFilesSafety, RunRemovesADeadRunsOwnTemporary) {
  if (!pid_is_free(99998)) GTEST_SKIP() << "pid 99998 is in use";
  write_file(dir / "exp.tmp-99998" / ".battswarm-run-temporary", "");
  write_file(dir / "exp.tmp-99998" / "timeseries.csv", "half\n");
  const Result r = run("exp");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "exp.tmp-99998"));
}

// What a run killed between its mkdir and its marker leaves (the window SIGKILL can hit under load):
// an empty folder, which the next run removes with rmdir, so no file can go with it. A link to an
// empty folder under such a name is not a folder and stays, as does the folder it points to.
TEST_F(UserFilesSafety, RunRemovesADeadRunsEmptyTemporaryButNotALinkToOne) {
  if (!pid_is_free(99998) || !pid_is_free(99997)) GTEST_SKIP() << "pid 99998 or 99997 is in use";
  fs::create_directory(dir / "exp.tmp-99998");
  fs::create_directory(dir / "empty");
  fs::create_directory_symlink("empty", dir / "exp.tmp-99997");
  const Result r = run("exp");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "exp.tmp-99998")));
  EXPECT_TRUE(fs::is_symlink(dir / "exp.tmp-99997"));
  EXPECT_TRUE(fs::is_directory(dir / "empty"));
  EXPECT_EQ(r.output.find("left exp.tmp-99998"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left exp.tmp-99997 as it is"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "exp" / "summary.csv"));
}

TEST_F(UserFilesSafety, RunRefusesAUsersFolderNamedLikeItsOwnTemporary) {
  const Result r = run("r", {}, shell_first("mkdir r.tmp-$$ && echo x > r.tmp-$$/notes"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  int kept = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    if (e.path().filename().string().starts_with("r.tmp-")) kept += read_file(e.path() / "notes") == "x\n";
  EXPECT_EQ(kept, 1);
  EXPECT_FALSE(fs::exists(dir / "r"));
  EXPECT_NE(r.output.find("is taken by something battswarm did not make"), std::string::npos) << r.output;
}

TEST_F(UserFilesSafety, BatchNeverWritesThroughALinkNamedLikeItsMarkersTemporary) {
  write_file(dir / "victim.txt", "V\n");
  fs::create_directories(dir / "X");
  const Result r = run_battswarm({"batch", "b.yaml", "-o", "X", "-j", "1"}, dir.path(),
                                 shell_first("ln -s ../victim.txt X/version.yaml.tmp-$$"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_file(dir / "victim.txt"), "V\n");
}

TEST_F(UserFilesSafety, ForceRefusesFilesBattswarmDidNotWrite) {
  ASSERT_EQ(run("rf").exit_code, 0);
  write_file(dir / "rf" / "figures" / "my_annotated.png", "HAND\n");
  Result r = run("rf", {"--force"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_file(dir / "rf" / "figures" / "my_annotated.png"), "HAND\n");
  EXPECT_NE(r.output.find("my_annotated.png"), std::string::npos) << r.output;

  fs::remove_all(dir / "rf" / "figures");
  write_file(dir / "rf" / "frame_cover.png", "m\n");  // the recorded config renders no stills
  r = run("rf", {"--force"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(read_file(dir / "rf" / "frame_cover.png"), "m\n");
  EXPECT_NE(r.output.find("frame_cover.png"), std::string::npos) << r.output;
}

// A render's staged names are read exactly (sim/temp_name.h): a user's file that only starts like
// one ("video.tmp-1-notes.txt", a pid with a leading zero) is not battswarm's, so --force keeps it.
TEST_F(UserFilesSafety, ForceKeepsFilesNamedLikeARendersTemporary) {
  ASSERT_EQ(run("rf").exit_code, 0);
  for (const char* name : {"video.tmp-1-notes.txt", "video.tmp-07.mp4", ".write-check.tmp-1x"}) {
    write_file(dir / "rf" / name, "MINE\n");
    const Result r = run("rf", {"--force"});
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_EQ(read_file(dir / "rf" / name), "MINE\n") << name;
    EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
    fs::remove(dir / "rf" / name);
  }
  // what a killed render really leaves (a dead pid's staged video) is still replaced
  write_file(dir / "rf" / "video.tmp-99997.mp4", "");
  const Result r = run("rf", {"--force"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "rf" / "video.tmp-99997.mp4"));
}

// A batch folder's own parts (runs/, configs/, manifest.csv, ...) are never links: through a
// linked runs/ a resume wrote its runs into a user's folder, and a merge or --reuse took runs from
// wherever the link pointed.
TEST_F(UserFilesSafety, BatchMergeAndReuseRefuseABatchFolderWhosePartsAreLinks) {
  ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-o", "B", "-j", "1"}, dir.path()).exit_code, 0);
  write_file(dir / "mine" / "notes.txt", "MINE\n");
  for (const char* part : {"runs", "configs"}) {
    fs::rename(dir / "B" / part, dir / "B" / (std::string(part) + ".real"));
    fs::create_symlink("../mine", dir / "B" / part);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"batch", "b.yaml", "-o", "B", "-j", "1", "--resume"},
          std::vector<std::string>{"merge", "B", "-o", "M"},
          std::vector<std::string>{"batch", "b.yaml", "-o", "C", "-j", "1", "--reuse", "B"}}) {
      const Result r = run_battswarm(args, dir.path());
      EXPECT_EQ(r.exit_code, 2) << part << " " << args[0] << ": " << r.output;
      EXPECT_NE(r.output.find("B/" + std::string(part) + ": is a symbolic link"), std::string::npos) << r.output;
    }
    std::vector<std::string> in_mine;
    for (const auto& e : fs::directory_iterator(dir / "mine")) in_mine.push_back(e.path().filename().string());
    EXPECT_EQ(in_mine, std::vector<std::string>{"notes.txt"}) << part;
    fs::remove(dir / "B" / part);
    fs::rename(dir / "B" / (std::string(part) + ".real"), dir / "B" / part);
  }
  EXPECT_FALSE(fs::exists(dir / "M"));
  EXPECT_FALSE(fs::exists(dir / "C" / "runs"));
  // a linked manifest is refused as well; the folder as it was resumes
  fs::rename(dir / "B" / "manifest.csv", dir / "manifest.csv");
  fs::create_symlink("../manifest.csv", dir / "B" / "manifest.csv");
  EXPECT_EQ(run_battswarm({"batch", "b.yaml", "-o", "B", "-j", "1", "--resume"}, dir.path()).exit_code, 2);
  fs::remove(dir / "B" / "manifest.csv");
  fs::rename(dir / "manifest.csv", dir / "B" / "manifest.csv");
  const Result r = run_battswarm({"batch", "b.yaml", "-o", "B", "-j", "1", "--resume"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(UserFilesSafety, ForceStillReplacesARunWithTheFiguresPlotDraws) {
  ASSERT_EQ(run("rf").exit_code, 0);
  const std::string fig = analysis::figure_names(analysis::DirKind::Run).front();
  write_file(dir / "rf" / "figures" / (fig + ".png"), "drawn\n");
  write_file(dir / "rf" / "figures" / (fig + ".csv"), "data\n");
  const Result r = run("rf", {"--force"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "rf" / "figures"));
  EXPECT_TRUE(fs::exists(dir / "rf" / "summary.csv"));
}

}  // namespace
}  // namespace battswarm
