// `battswarm plot` and `battswarm report`: exit 0 on success, 2 on bad input: a usage line
// after bad arguments, one located line alone for bad data.
#include <filesystem>

#include <gtest/gtest.h>

#include "app/commands.h"
#include "tests/analysis/synth.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

// runs a verb, returning its exit code and what it printed to stderr
std::pair<int, std::string> run(int (*verb)(const Args&), const Args& args) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int rc = verb(args);
  ::testing::internal::GetCapturedStdout();
  return {rc, ::testing::internal::GetCapturedStderr()};
}

std::string batch_dir() {
  const std::string dir = analysis::testing::temp_dir("cmd");
  analysis::testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {2, 8};
  spec.eta_prime = analysis::testing::paper_like;
  write_batch(dir, spec);
  return dir;
}

TEST(CmdPlot, ExitCodes) {
  const std::string dir = batch_dir();
  EXPECT_EQ(run(cmd_plot, {dir, "--figure", "fig1", "--format", "png,svg"}).first, 0);
  EXPECT_TRUE(fs::exists(dir + "/figures/fig1.png"));
  EXPECT_TRUE(fs::exists(dir + "/figures/fig1.svg"));
  EXPECT_FALSE(fs::exists(dir + "/figures/fig1.pdf"));
  EXPECT_EQ(run(cmd_plot, {dir, "--figure=fig2"}).first, 0);  // absent methods: a note, not an error
  for (const Args& bad : std::vector<Args>{{}, {dir, "--figure"}, {dir, "--bogus"}, {dir, dir}}) {
    const auto [rc, err] = run(cmd_plot, bad);
    EXPECT_EQ(rc, 2) << (bad.empty() ? "" : bad.back());
    EXPECT_NE(err.find(" (see battswarm plot --help)\n"), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
  }
  for (const Args& bad : std::vector<Args>{{dir, "--figure", "states"}, {dir, "--figure", "nope"},
                                           {dir, "--format", "gif"}, {dir + "/missing"}}) {
    const auto [rc, err] = run(cmd_plot, bad);
    EXPECT_EQ(rc, 2) << bad.back();
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    EXPECT_EQ(err.find("usage:"), std::string::npos) << err;
  }
  const auto [rc, err] = run(cmd_plot, {dir, "--figure", "states"});
  EXPECT_NE(err.find("unknown figure 'states' for a batch folder"), std::string::npos) << err;
}

TEST(CmdReport, ExitCodes) {
  const std::string dir = batch_dir();
  EXPECT_EQ(run(cmd_report, {dir}).first, 0);
  EXPECT_TRUE(fs::exists(dir + "/report.md"));
  EXPECT_EQ(run(cmd_report, {}).first, 2);
  EXPECT_EQ(run(cmd_report, {dir, dir}).first, 2);
  // a truncated runs.csv: exit 2 and the message names the file and line
  std::string runs = analysis::testing::read_file(dir + "/runs.csv");
  runs.resize(runs.size() - 5);
  analysis::testing::write_file(dir + "/runs.csv", runs);
  const auto [rc, err] = run(cmd_report, {dir});
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find(dir + "/runs.csv:21:"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
}

}  // namespace
}  // namespace battswarm

namespace battswarm {
namespace {

TEST(CmdPlot, SensitivityNeedsAFactor) {
  const std::string dir = batch_dir();  // sweeps method and size only
  const auto [rc, err] = run(cmd_plot, {dir, "--figure", "sensitivity"});
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("battswarm plot: sensitivity: " + dir + " sweeps no key besides method and swarm.size"),
            std::string::npos)
      << err;
  EXPECT_EQ(run(cmd_plot, {dir, "--figure", "all", "--format", "svg"}).first, 0);  // all: a note instead
}

TEST(CmdReport, StudyOverBatchFolders) {
  const std::string parent = analysis::testing::temp_dir("study");
  analysis::testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {4};
  spec.seeds = 3;
  spec.eta_prime = analysis::testing::paper_like;
  spec.dims = {{{"energy.p"}, {{"0.01"}, {"0.02"}}}};
  for (const char* f : {"a", "b"}) {
    fs::create_directories(parent + "/" + f);
    write_batch(parent + "/" + f, spec);
  }
  // a folder of batch folders: the study goes into it; each batch gets its report and figures
  EXPECT_EQ(run(cmd_report, {parent}).first, 0);
  EXPECT_TRUE(fs::exists(parent + "/study.md"));
  EXPECT_TRUE(fs::exists(parent + "/a/report.md"));
  EXPECT_EQ(run(cmd_plot, {parent, "--figure", "sensitivity", "--format", "png"}).first, 0);
  EXPECT_TRUE(fs::exists(parent + "/b/figures/sensitivity.png"));
  // folders named one by one, the study where -o says
  EXPECT_EQ(run(cmd_report, {parent + "/a", parent + "/b", "-o", parent + "/two.md"}).first, 0);
  EXPECT_NE(analysis::testing::read_file(parent + "/two.md").find("## b"), std::string::npos);
  // a folder with no batch inside, and -o without a name
  const std::string empty = analysis::testing::temp_dir("none");
  const auto [rc, err] = run(cmd_report, {empty});
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("nor a folder of batch folders"), std::string::npos) << err;
  EXPECT_EQ(run(cmd_report, {parent, "-o"}).first, 2);
  // one batch folder alone still writes its own report.md, as before
  fs::remove(parent + "/a/report.md");
  EXPECT_EQ(run(cmd_report, {parent + "/a"}).first, 0);
  EXPECT_TRUE(fs::exists(parent + "/a/report.md"));
  // one batch folder with -o: that batch's report in FILE, not a study of one batch
  EXPECT_EQ(run(cmd_report, {parent + "/a", "-o", parent + "/a_report.md"}).first, 0);
  const std::string one = analysis::testing::read_file(parent + "/a_report.md");
  EXPECT_EQ(one.rfind("# battswarm report: " + parent + "/a", 0), 0u) << one.substr(0, 200);
  EXPECT_EQ(one.find("battswarm study"), std::string::npos);
}

}  // namespace
}  // namespace battswarm
