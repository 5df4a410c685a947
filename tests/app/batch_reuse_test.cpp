// batch --reuse: runs whose resolved config matches a finished run of another batch folder are
// copied, and the batch is byte-identical to one that simulated everything; runs of another build
// or another config are not copied; bad folders are exit 2.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/batch_reuse.h"
#include "app/provenance.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

const std::vector<std::string> kVolatile = {"provenance.json", "jobs.log"};

class BatchReuse : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 30}\n");
    // b's first energy.p level is the default: its 8 runs are a's 8 runs
    write_file(dir / "a.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\n  swarm.size: [2, 4]\nseeds: 2\n");
    write_file(dir / "b.yaml",
               "base: base.yaml\nsweep:\n  energy.p: [0.005, 0.01]\n  method: [null, baseline]\n  swarm.size: [2, 4]\nseeds: 2\n");
  }
  void run_a() { ASSERT_EQ(run_battswarm({"batch", "a.yaml", "-j", "2", "-o", "A"}, dir.path()).exit_code, 0); }
  Result batch_b(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"batch", "b.yaml", "-j", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_battswarm(args, dir.path());
  }
  static int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  }
  TempDir dir;
};

TEST_F(BatchReuse, CopiedRunsGiveTheSameBytesAsSimulatedOnes) {
  run_a();
  const Result fresh = batch_b({"-o", "fresh"});
  ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  const Result reused = batch_b({"-o", "reused", "--reuse", "A", "fresh"});
  ASSERT_EQ(reused.exit_code, 0) << reused.output;
  // every run of b is in A or fresh: all 16 copied, none simulated
  EXPECT_NE(reused.output.find("reuse: 16 of 16 runs to do copied from 24 finished"), std::string::npos) << reused.output;
  EXPECT_NE(reused.output.find("running 0 with"), std::string::npos) << reused.output;
  const Result half = batch_b({"-o", "half", "--reuse", "A"});
  ASSERT_EQ(half.exit_code, 0) << half.output;
  EXPECT_NE(half.output.find("reuse: 8 of 16 runs to do copied from 8 finished"), std::string::npos) << half.output;
  EXPECT_NE(half.output.find("running 8 with"), std::string::npos) << half.output;
  EXPECT_EQ(tree_files(dir / "half", kVolatile), tree_files(dir / "fresh", kVolatile));
  EXPECT_EQ(tree_files(dir / "reused", kVolatile), tree_files(dir / "fresh", kVolatile));
  // a copy's provenance is the original's, saying where it came from
  const std::string id = "energy.p=0.005,method=baseline,swarm.size=4,seed=1";
  const std::string prov = read_file(dir / "half/runs" / id / "provenance.json");
  EXPECT_NE(prov.find("\"reused_from\": \"" + (dir / "A/runs/method=baseline,swarm.size=4,seed=1").string() + "\""),
            std::string::npos) << prov;
  EXPECT_NE(prov.find("\"reused_at\": "), std::string::npos) << prov;
  EXPECT_NE(prov.find("\"command\": [\"battswarm\", \"run\""), std::string::npos) << prov;
  const std::string log = read_file(dir / "half/jobs.log");
  EXPECT_EQ(count(log, " reused energy.p=0.005,"), 8) << log;
  EXPECT_EQ(count(log, " reused energy.p=0.01,"), 0) << log;
  // a copy of a copy names the run that was simulated, once
  write_file(dir / "c.yaml", "base: base.yaml\nsweep:\n  energy.p: [0.005]\n  method: [baseline]\n  swarm.size: [4]\nseeds: [1]\n");
  const Result chain = run_battswarm({"batch", "c.yaml", "-j", "1", "-o", "chain", "--reuse", "half"}, dir.path());
  ASSERT_EQ(chain.exit_code, 0) << chain.output;
  const std::string chained = read_file(dir / "chain/runs" / id / "provenance.json");
  EXPECT_EQ(count(chained, "\"reused_from\""), 1) << chained;
  EXPECT_NE(chained.find("\"reused_from\": \"" + (dir / "A/runs/method=baseline,swarm.size=4,seed=1").string() + "\""),
            std::string::npos) << chained;
  EXPECT_EQ(count(chained, "\"reused_at\""), 1) << chained;
  // run again: nothing left to do or to copy
  const Result again = batch_b({"-o", "half", "--reuse", "A"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("16 already done, running 0"), std::string::npos) << again.output;
}

TEST_F(BatchReuse, OnlyTheSameConfigFromTheSameBuildIsCopied) {
  run_a();
  // another base: no config matches
  write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 31}\n");
  const Result other_config = batch_b({"-o", "c", "--reuse", "A"});
  ASSERT_EQ(other_config.exit_code, 0) << other_config.output;
  EXPECT_NE(other_config.output.find("reuse: 0 of 16 runs"), std::string::npos) << other_config.output;
  write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 30}\n");
  // a run whose provenance names another commit is simulated again
  const fs::path p = dir / "A/runs/method=null,swarm.size=2,seed=0/provenance.json";
  std::string prov = read_file(p);
  const size_t at = prov.find("\"git_commit\": \"") + 15;
  prov.replace(at, 7, "0000000");
  write_file(p, prov);
  const Result r = batch_b({"-o", "d", "--reuse", "A"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("reuse: 7 of 16 runs to do copied from 8 finished in the --reuse folders, 1 with the same "
                          "config refused: another build made them"),
            std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir / "d/runs/energy.p=0.005,method=null,swarm.size=2,seed=0/provenance.json").find("reused_from"),
            std::string::npos);
}

TEST_F(BatchReuse, BadFoldersAreExitTwo) {
  run_a();
  fs::create_directories(dir / "runs_only/runs");  // a runs/ folder alone makes no batch folder
  const Result none = batch_b({"-o", "x", "--reuse"});
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("--reuse: expected one or more batch folders"), std::string::npos) << none.output;
  const Result file = batch_b({"-o", "x", "--reuse", "a.yaml"});
  EXPECT_EQ(file.exit_code, 2) << file.output;
  EXPECT_NE(file.output.find("--reuse a.yaml: not a batch folder (no version.yaml written by battswarm in it)"),
            std::string::npos)
      << file.output;
  const Result runs_only = batch_b({"-o", "x", "--reuse", "runs_only"});
  EXPECT_EQ(runs_only.exit_code, 2) << runs_only.output;
  EXPECT_NE(runs_only.output.find("--reuse runs_only: not a batch folder"), std::string::npos) << runs_only.output;
  const Result missing = batch_b({"-o", "x", "--reuse", "A", "nowhere"});
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("--reuse nowhere: not a batch folder"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(dir / "x")) << "nothing is written before the folders are checked";
}

TEST(BuildIdentity, NamesTheBuildNotTheRun) {
  Provenance a, b;
  a.kind = "run", a.has_seed = true, a.seed = 3, a.command = {"x"}, a.started_at = "t0";
  b.kind = "batch", b.command = {"y", "z"}, b.ended_at = "t1";
  const std::string ia = build_record_of(provenance_json(a));
  EXPECT_FALSE(ia.empty());
  EXPECT_EQ(ia, build_record_of(provenance_json(b)));
  for (const char* key : {"battswarm_version: ", "git_commit: ", "git_dirty: ", "compiler: ", "ode: "})
    EXPECT_NE(ia.find(key), std::string::npos) << key;
  EXPECT_EQ(build_record_of("{\n  \"kind\": \"run\"\n}\n"), "");
}

}  // namespace
}  // namespace battswarm
