// Mixed merges and mixed results, through the real binary: a lone shard whose manifest rows were
// edited in place, a runs/ entry that is no run of the manifest (a renamed run, a link), a run
// made by another build, in merge, batch --resume and --reuse. And user text in report.md: a
// swept value or folder name never opens a link, an image, an HTML tag or a table cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

// `text` with every `from` replaced by `to`; at least one must be there
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class Rt3Merge : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 2}\n");
    write_file(dir / "b.yaml", "base: base.yaml\nsweep:\n  swarm.size: [2, 3]\nseeds: 2\n");
  }
  void run_ok(const std::vector<std::string>& args) {
    const Result r = run_battswarm(args, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  // `args` refused with exit 2 and one line holding `says`
  void refused(const std::vector<std::string>& args, const std::string& says) {
    const Result r = run_battswarm(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << r.output;
  }
  TempDir dir;
};

TEST_F(Rt3Merge, ALoneShardWhoseManifestRowWasEditedIsRefused) {
  run_ok({"batch", "b.yaml", "--shard", "0/2", "-j", "1", "-o", "s0"});
  const std::string manifest = read_file(dir / "s0/manifest.csv");
  // the same count of rows, one value changed: runs.csv would label the run with it
  write_file(dir / "s0/manifest.csv", replaced(manifest, "\"swarm.size=3,seed=0\",3,0", "\"swarm.size=3,seed=0\",7,0"));
  refused({"merge", "-o", "m", "s0"}, "battswarm merge: s0/manifest.csv does not hash to the manifest.csv line of s0/resolved.sha256");
  EXPECT_FALSE(fs::exists(dir / "m"));
  // as written, the lone shard merges
  write_file(dir / "s0/manifest.csv", manifest);
  const Result ok = run_battswarm({"merge", "-o", "m", "s0"}, dir.path());
  EXPECT_EQ(ok.exit_code, 1) << ok.output;  // the other shard's runs are missing
  EXPECT_NE(ok.output.find("2 ok, 0 failed, 2 missing"), std::string::npos) << ok.output;
}

TEST_F(Rt3Merge, ARunsEntryThatIsNoRunOfTheManifestIsNotSilentlyLeftOut) {
  run_ok({"batch", "b.yaml", "--shard", "0/2", "-j", "1", "-o", "s0"});
  run_ok({"batch", "b.yaml", "--shard", "1/2", "-j", "1", "-o", "s1"});
  // a run renamed to an id the manifest does not have
  fs::rename(dir / "s1/runs/swarm.size=2,seed=1", dir / "s1/runs/swarm.size=2,seed=9");
  refused({"merge", "-o", "m", "s0", "s1"},
          "s1/runs/swarm.size=2,seed=9: no run of the folder's manifest.csv has this name (expected only the batch's own "
          "runs in runs/; move it out and merge again)");
  fs::rename(dir / "s1/runs/swarm.size=2,seed=9", dir / "s1/runs/swarm.size=2,seed=1");
  // a run folder that is a link to one elsewhere
  fs::rename(dir / "s0/runs/swarm.size=2,seed=0", dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "s0/runs/swarm.size=2,seed=0");
  refused({"merge", "-o", "m", "s0", "s1"}, "s0/runs/swarm.size=2,seed=0: a link, not a run folder the batch wrote");
  EXPECT_FALSE(fs::exists(dir / "m"));
  fs::remove(dir / "s0/runs/swarm.size=2,seed=0");
  fs::rename(dir / "elsewhere", dir / "s0/runs/swarm.size=2,seed=0");
  // a temporary a killed batch left is no result, and no refusal
  fs::create_directories(dir / "s0/runs/swarm.size=3,seed=0.tmp-123");
  const Result ok = run_battswarm({"merge", "-o", "m", "s0", "s1"}, dir.path());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("4 ok, 0 failed, 0 missing"), std::string::npos) << ok.output;
}

TEST_F(Rt3Merge, ARunOfAnotherBuildIsNeverMergedOrResumed) {
  run_ok({"batch", "b.yaml", "--shard", "0/2", "-j", "1", "-o", "s0"});
  run_ok({"batch", "b.yaml", "--shard", "1/2", "-j", "1", "-o", "s1"});
  // a run copied in from a folder another build made (its provenance names that build)
  const fs::path prov = dir / "s1/runs/swarm.size=2,seed=1/provenance.json";
  const std::string original = read_file(prov);
  const std::regex commit("\"git_commit\": \"[^\"]*\"");
  write_file(prov, std::regex_replace(original, commit, "\"git_commit\": \"0000000000000000000000000000000000000000\""));
  refused({"merge", "-o", "m", "s0", "s1"},
          "s1/runs/swarm.size=2,seed=1/provenance.json: made by another build (git_commit: "
          "0000000000000000000000000000000000000000, expected git_commit: ");
  EXPECT_FALSE(fs::exists(dir / "m"));
  // nor taken by a resume of the folder that holds it
  refused({"batch", "b.yaml", "--shard", "1/2", "-j", "1", "-o", "s1", "--resume"},
          "battswarm batch: s1/runs/swarm.size=2,seed=1/provenance.json: made by another build");
  write_file(prov, original);
  // a run folder that is a link: refused by a resume, which would otherwise take it as done
  fs::rename(dir / "s1/runs/swarm.size=2,seed=1", dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "s1/runs/swarm.size=2,seed=1");
  refused({"batch", "b.yaml", "--shard", "1/2", "-j", "1", "-o", "s1"},
          "battswarm batch: s1/runs/swarm.size=2,seed=1: a link, not a run folder the batch wrote");
  fs::remove(dir / "s1/runs/swarm.size=2,seed=1");
  fs::rename(dir / "elsewhere", dir / "s1/runs/swarm.size=2,seed=1");
  const Result ok = run_battswarm({"merge", "-o", "m", "s0", "s1"}, dir.path());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  // OUT's own runs are held to the same rule when it is merged into again
  const fs::path out_prov = dir / "m/runs/swarm.size=3,seed=1/provenance.json";
  write_file(out_prov, std::regex_replace(read_file(out_prov), commit, "\"git_commit\": \"1111111111111111111111111111111111111111\""));
  refused({"merge", "-o", "m", "s0", "s1"}, "m/runs/swarm.size=3,seed=1/provenance.json: made by another build");
}

TEST_F(Rt3Merge, ALinkedRunIsNeverReused) {
  run_ok({"batch", "b.yaml", "-j", "1", "-o", "a"});
  // a's run is a link to a folder with the same files: no result a's batch made
  fs::rename(dir / "a/runs/swarm.size=2,seed=0", dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "a/runs/swarm.size=2,seed=0");
  const Result r = run_battswarm({"batch", "b.yaml", "-j", "1", "-o", "b", "--reuse", "a"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("reuse: 3 of 4 runs to do copied from 3 finished in the --reuse folders, 1 damaged run skipped"),
            std::string::npos)
      << r.output;
  const std::string log = read_file(dir / "b/jobs.log");
  EXPECT_EQ(log.find("reused swarm.size=2,seed=0 from"), std::string::npos) << log;
  EXPECT_FALSE(fs::is_symlink(dir / "b/runs/swarm.size=2,seed=0"));
}

// The cells of a Markdown table row: split at the pipes that are not escaped.
size_t unescaped_pipes(const std::string& row) {
  size_t n = 0;
  for (size_t i = 0; i < row.size(); ++i)
    if (row[i] == '\\') ++i;
    else n += row[i] == '|';
  return n;
}

TEST_F(Rt3Merge, UserTextInAReportIsNeverMarkup) {
  write_file(dir / "h.yaml",
             "base: base.yaml\nsweep:\n  render.dir: [\"<b>x</b>|y\", \"[a](javascript:alert(1))\", "
             "\"</script><script>alert(1)</script>\", \"![i](http://e/x.png) <!-- www.e.com a@e.com\"]\nseeds: 1\n");
  const std::string folder = "r<img src onerror>[l](http:x)|";
  run_ok({"batch", "h.yaml", "-j", "1", "-o", folder});
  run_ok({"report", folder});
  const std::string md = read_file(dir / folder / "report.md");
  // each payload is absent, or shown behind the backslash that makes it text
  for (const std::string raw : {"<b>", "<script", "</script", "<img", "<!--", "[a](", "![i](", "[l](", "http://", "www.e", "a@e"})
    for (size_t at = md.find(raw); at != std::string::npos; at = md.find(raw, at + 1))
      EXPECT_TRUE(at > 0 && md[at - 1] == '\\') << raw << " in\n" << md;
  // escaped, the text reads as written
  EXPECT_NE(md.find("\\<b>x\\</b>\\|y"), std::string::npos) << md;
  EXPECT_NE(md.find("# battswarm report: r\\<img src onerror>\\[l\\](http:x)\\|\n"), std::string::npos) << md;
  // every row of a table has its header's cells
  size_t header = 0;
  bool in_table = false;
  for (size_t at = 0, end; at < md.size(); at = end + 1) {
    end = md.find('\n', at);
    const std::string line = md.substr(at, end - at);
    if (!line.starts_with("|")) {
      in_table = false;
      continue;
    }
    if (!in_table) header = unescaped_pipes(line), in_table = true;
    EXPECT_EQ(unescaped_pipes(line), header) << line;
  }
}

}  // namespace
}  // namespace battswarm
