// scripts/sensitivity.sh on a CI-sized study (tests/app/sensitivity_ci: two factors, 16 runs of
// 300 s): every factor's batch runs, the second copies the default level from the first, the same
// command again does nothing, shards merged give the unsharded runs.csv, and report draws the
// figures and writes the reports.
#include <gtest/gtest.h>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

const std::string kScript = std::string(BATTSWARM_SOURCE_DIR) + "/scripts/sensitivity.sh";
const std::string kConfigs = std::string(BATTSWARM_SOURCE_DIR) + "/tests/app/sensitivity_ci";

// Runs the script with `args` in `cwd`, the binary under test named by BATTSWARM.
Result study(const std::vector<std::string>& args, const fs::path& cwd) {
  std::string cmd = "cd '" + cwd.string() + "' && BATTSWARM='" BATTSWARM_BINARY "' bash '" + kScript + "'";
  for (const std::string& a : args) cmd += " '" + a + "'";
  cmd += " --configs '" + kConfigs + "' > out.log 2>&1";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = read_file(cwd / "out.log");
  return r;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SensitivityScript, RunsEveryFactorReusingTheDefaultLevelAndResumes) {
  TempDir dir;
  const Result r = study({"run", "-j", "2", "-o", "study"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"energy_p", "initial_battery"}) {
    const std::string runs = read_file(dir / "study" / f / "runs.csv");
    EXPECT_EQ(count(runs, "\n"), 1 + 8) << f;
    EXPECT_EQ(count(runs, "\",ok,"), 8) << f << "\n" << runs;
  }
  // the second factor's default level (-1: each method's own start) is the first factor's p = 0.005
  EXPECT_NE(r.output.find("reuse: 4 of 8 runs to do copied"), std::string::npos) << r.output;
  const std::string log = read_file(dir / "study/initial_battery/jobs.log");
  EXPECT_EQ(count(log, " reused energy.initial_battery=-1,"), 4) << log;
  EXPECT_EQ(count(log, " reused energy.initial_battery=1,"), 0) << log;
  EXPECT_EQ(count(log, " start "), 4) << log;
  // the same command again has nothing to do
  const Result again = study({"run", "-j", "2", "-o", "study"}, dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(count(again.output, "8 already done, running 0"), 2) << again.output;

  // two shards, then merged, give the same runs.csv; the shards reuse within themselves too
  for (const char* s : {"0/2", "1/2"}) {
    const Result sh = study({"run", "-j", "1", "--shard", s, "-o", "sharded"}, dir.path());
    ASSERT_EQ(sh.exit_code, 0) << sh.output;
    EXPECT_NE(sh.output.find("reuse: 2 of 4 runs to do copied"), std::string::npos) << sh.output;
  }
  const Result m = study({"merge", "sharded"}, dir.path());
  ASSERT_EQ(m.exit_code, 0) << m.output;
  for (const char* f : {"energy_p", "initial_battery"})
    EXPECT_EQ(read_file(dir / "sharded" / f / "runs.csv"), read_file(dir / "study" / f / "runs.csv")) << f;
}

TEST(SensitivityScript, BadInputIsExitTwo) {
  TempDir dir;
  EXPECT_EQ(study({"walk"}, dir.path()).exit_code, 2);
  EXPECT_EQ(study({"run", "--bogus"}, dir.path()).exit_code, 2);
  const Result none = study({"report", "nowhere"}, dir.path());
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("nowhere/energy_p/runs.csv missing"), std::string::npos) << none.output;
}

TEST(SensitivityScript, ReportDrawsTheFiguresAndWritesTheReports) {
  TempDir dir;
  ASSERT_EQ(study({"run", "-j", "2", "-o", "study"}, dir.path()).exit_code, 0);
  const Result r = study({"report", "study"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"energy_p", "initial_battery"}) {
    EXPECT_TRUE(fs::exists(dir / "study" / f / "report.md")) << f;
    bool figure = false;
    for (const auto& e : fs::recursive_directory_iterator(dir / "study" / f))
      figure = figure || (e.path().filename().string().find("sensitivity") != std::string::npos &&
                          e.path().extension() == ".png");
    EXPECT_TRUE(figure) << f << ": no sensitivity figure\n" << r.output;
  }
  EXPECT_TRUE(fs::exists(dir / "study/study.md")) << r.output;  // the study report over both factors
}

}  // namespace
}  // namespace battswarm
