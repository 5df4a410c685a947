// `battswarm merge` through the real binary: shards of differently resolved batches refused, an
// output that is not absent, empty or a folder of the same batch refused, what OUT already holds
// verified, damaged shard runs left out, a merge killed mid-way leaving nothing half-written.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/batch_files.h"
#include "app/folder_lock.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

const std::vector<std::string> kVolatile = {"provenance.json", "jobs.log"};

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

class MergeSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 2}\n");
    write_file(dir / "b.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 2\n");
  }
  // `battswarm batch --shard K/2` of `batch` (relative to dir) into `out`
  void shard(const std::string& batch, int k, const std::string& out) {
    const Result r = run_battswarm({"batch", batch, "--shard", std::to_string(k) + "/2", "-j", "2", "-o", out}, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // the digest `batch` writes (app/batch_files.h), by hand where this build's batch does not yet
    if (!fs::exists(dir / out / kResolvedFile))
      write_file(dir / out / kResolvedFile, resolved_digest_text(load_batch((dir / batch).string())));
  }
  Result merge(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"merge"};
    all.insert(all.end(), args.begin(), args.end());
    return run_battswarm(all, dir.path());
  }
  TempDir dir;
};

TEST_F(MergeSafety, ShardsOfOneBatchTextResolvedDifferentlyAreRefused) {
  // two batch files with the same text beside different base files (swarm size 2 and 6)
  write_file(dir / "A/base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 2}\n");
  write_file(dir / "B/base.yaml", "swarm: {size: 6}\nstop: {time_limit_s: 2}\n");
  for (const char* d : {"A", "B"}) write_file(dir / d / "b.yaml", read_file(dir / "b.yaml"));
  shard("A/b.yaml", 0, "sA");
  shard("B/b.yaml", 1, "sB");
  const Result r = merge({"-o", "m", "sA", "sB"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("battswarm merge: sB/resolved.sha256 differs from sA/resolved.sha256: the batch resolved to other configs"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "m"));
  // one shard at a time into the same OUT: the second is refused by OUT's digest
  ASSERT_EQ(merge({"-o", "m", "sA"}).exit_code, 1);  // half the runs: exit 1
  const auto before = tree_files(dir / "m", {FolderLock::kFileName});
  const Result second = merge({"-o", "m", "sB"});
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find("m/resolved.sha256 differs from the merged folders' resolved.sha256"), std::string::npos)
      << second.output;
  EXPECT_EQ(tree_files(dir / "m", {FolderLock::kFileName}), before);
  // base.yaml edited between two shards of one batch
  shard("b.yaml", 0, "s0");
  write_file(dir / "base.yaml", "swarm: {size: 3}\nstop: {time_limit_s: 2}\n");
  shard("b.yaml", 1, "s1");
  const Result edited = merge({"-o", "m2", "s0", "s1"});
  EXPECT_EQ(edited.exit_code, 2) << edited.output;
  EXPECT_NE(edited.output.find("s1/resolved.sha256 differs from s0/resolved.sha256"), std::string::npos) << edited.output;
  EXPECT_FALSE(fs::exists(dir / "m2"));
}

TEST_F(MergeSafety, TheOutputIsAbsentEmptyOrAFolderOfTheSameBatch) {
  shard("b.yaml", 0, "s0");
  ASSERT_EQ(run_battswarm({"run", "base.yaml", "-o", "a_run"}, dir.path()).exit_code, 0);
  write_file(dir / "project/notes.txt", "mine\n");
  write_file(dir / "a_file", "mine\n");
  const bool root_lock = fs::exists("/.battswarm.lock"), root_batch = fs::exists("/batch.yaml");
  for (const char* out : {"a_run", "project", "a_file", "/"}) {
    const auto run = tree_files(dir / "a_run", {}), project = tree_files(dir / "project", {});
    const Result r = merge({"-o", out, "s0"});
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find(std::string("battswarm merge: ") + out + ": not a"), std::string::npos) << r.output;
    EXPECT_EQ(tree_files(dir / "a_run", {}), run);
    EXPECT_EQ(tree_files(dir / "project", {}), project);
  }
  EXPECT_EQ(read_file(dir / "a_file"), "mine\n");
  EXPECT_EQ(fs::exists("/.battswarm.lock"), root_lock);
  EXPECT_EQ(fs::exists("/batch.yaml"), root_batch);
  // a folder of another batch
  write_file(dir / "c.yaml", "base: base.yaml\nseeds: 3\n");
  ASSERT_EQ(run_battswarm({"batch", "c.yaml", "-j", "2", "-o", "other"}, dir.path()).exit_code, 0);
  if (!fs::exists(dir / "other" / kResolvedFile))
    write_file(dir / "other" / kResolvedFile, resolved_digest_text(load_batch((dir / "c.yaml").string())));
  const Result other = merge({"-o", "other", "s0"});
  EXPECT_EQ(other.exit_code, 2) << other.output;
  // inputs must be batch folders: one line each
  fs::create_directories(dir / "empty");
  for (const auto& [input, says] : std::vector<std::pair<std::string, std::string>>{
           {"nowhere", "nowhere: no such folder"}, {"empty", "empty: the folder is empty"},
           {"a_file", "a_file: not a folder"}}) {
    const Result r = merge({"-o", "m", "s0", input});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("battswarm merge: " + says + " (expected a shard folder written by battswarm batch)"),
              std::string::npos)
        << r.output;
  }
  for (const char* input : {"project", "a_run"}) {
    const Result r = merge({"-o", "m", "s0", input});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(std::string("battswarm merge: ") + input + ": not a batch folder (expected batch.yaml and manifest.csv)\n"),
              std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "m"));
  // a folder that holds nothing but the shards merged into it (batch --shard into P/shard-K)
  shard("b.yaml", 0, "p/shard-0");
  shard("b.yaml", 1, "p/shard-1");
  const Result p = merge({"p/shard-0", "p/shard-1"});
  EXPECT_EQ(p.exit_code, 0) << p.output;
  ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-j", "2", "-o", "whole"}, dir.path()).exit_code, 0);
  EXPECT_EQ(read_file(dir / "p/runs.csv"), read_file(dir / "whole/runs.csv"));
}

TEST_F(MergeSafety, WhatOutAlreadyHoldsIsVerifiedNotKept) {
  shard("b.yaml", 0, "s0");
  shard("b.yaml", 1, "s1");
  ASSERT_EQ(merge({"-o", "m", "s0", "s1"}).exit_code, 0);
  // an empty resolved config, as a full disk left one in an older merge: refused, not kept
  const std::string config = read_file(dir / "m/configs/000001.yaml");
  write_file(dir / "m/configs/000001.yaml", "");
  auto before = tree_files(dir / "m", {FolderLock::kFileName});
  const Result r = merge({"-o", "m", "s0", "s1"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("m/configs/000001.yaml differs from s1/configs/000001.yaml"), std::string::npos) << r.output;
  EXPECT_EQ(tree_files(dir / "m", {FolderLock::kFileName}), before);
  write_file(dir / "m/configs/000001.yaml", config);
  // a merged run whose files no longer match the shard's
  const fs::path run = dir / "m/runs/method=null,seed=1";
  ASSERT_TRUE(fs::is_directory(run));
  write_file(run / "timeseries.csv", read_file(run / "timeseries.csv") + "1,2,3\n");
  before = tree_files(dir / "m", {FolderLock::kFileName});
  const Result t = merge({"-o", "m", "s0", "s1"});
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_NE(t.output.find("two copies of run method=null,seed=1 differ: "), std::string::npos) << t.output;
  EXPECT_EQ(tree_files(dir / "m", {FolderLock::kFileName}), before);
  // a merged run cut short since is refused too, even when no shard given has it, before anything is written
  write_file(run / "timeseries.csv", read_file(dir / "s1/runs/method=null,seed=1/timeseries.csv"));
  write_file(run / "summary.csv", "method,swarm_size\nnull");
  before = tree_files(dir / "m", {FolderLock::kFileName});
  const Result d = merge({"-o", "m", "s0"});
  EXPECT_EQ(d.exit_code, 2) << d.output;
  EXPECT_NE(d.output.find("battswarm merge: m/runs/method=null,seed=1/summary.csv: cut short (no newline at the end); "
                          "delete m/runs/method=null,seed=1 to run it again\n"),
            std::string::npos)
      << d.output;
  EXPECT_EQ(tree_files(dir / "m", {FolderLock::kFileName}), before);
  // a shard run that did not run its shard's resolved config
  fs::remove_all(run);
  write_file(dir / "s1/runs/method=null,seed=1/config.yaml", read_file(dir / "s0/configs/000000.yaml"));
  const Result c = merge({"-o", "m", "s0", "s1"});
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_NE(c.output.find("s1/runs/method=null,seed=1/config.yaml differs from s1/configs/000001.yaml"), std::string::npos)
      << c.output;
  EXPECT_FALSE(fs::exists(run));
}

TEST_F(MergeSafety, ADamagedShardRunIsNotCopied) {
  shard("b.yaml", 0, "s0");
  shard("b.yaml", 1, "s1");
  const fs::path summary = dir / "s1/runs/method=baseline,seed=1/summary.csv";
  const std::string text = read_file(summary);
  write_file(summary, text.substr(0, text.size() / 2));
  const Result r = merge({"-o", "m", "s0", "s1"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("not copied (damaged): s1/runs/method=baseline,seed=1/summary.csv: cut short (no newline at "
                          "the end); delete s1/runs/method=baseline,seed=1 to run it again\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("3 ok, 0 failed, 1 missing"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m/runs/method=baseline,seed=1"));
  EXPECT_TRUE(fs::is_directory(dir / "m/runs/method=baseline,seed=0"));
}

TEST_F(MergeSafety, AMergeKilledMidWayLeavesNothingHalfWritten) {
  // runs long enough that a run's timeseries.csv (about 3.5 kB) outgrows a resolved config (1.7 kB)
  write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 90}\n");
  shard("b.yaml", 0, "s0");
  shard("b.yaml", 1, "s1");
  ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-j", "2", "-o", "whole"}, dir.path()).exit_code, 0);
  // a file size limit stops the merge (EFBIG) in its first config file, then in its first run's copy
  for (const char* limit : {"1000", "3000"}) {
    fs::remove_all(dir / "m");
    const Result cut = run_battswarm({"merge", "-o", "m", "s0", "s1"}, dir.path(), {"/usr/bin/prlimit", std::string("--fsize=") + limit});
    EXPECT_EQ(cut.exit_code, 1) << cut.output;
    EXPECT_NE(cut.output.find(": File too large"), std::string::npos) << cut.output;
    // nothing under its final name is short: every config there is whole
    for (const auto& e : fs::directory_iterator(dir / "m/configs")) {
      if (e.path().filename().string().find(".tmp-") != std::string::npos) continue;
      EXPECT_EQ(read_file(e.path()), read_file(dir / "whole/configs" / e.path().filename())) << e.path();
    }
    EXPECT_FALSE(fs::exists(dir / "m/runs.csv"));
    // the next merge completes it, equal to the batch run whole
    const Result again = merge({"-o", "m", "s0", "s1"});
    EXPECT_EQ(again.exit_code, 0) << again.output;
    EXPECT_EQ(read_file(dir / "m/runs.csv"), read_file(dir / "whole/runs.csv"));
    EXPECT_EQ(tree_files(dir / "m/runs", kVolatile), tree_files(dir / "whole/runs", kVolatile));
    EXPECT_EQ(tree_files(dir / "m/configs", {}), tree_files(dir / "whole/configs", {}));
  }
}

TEST_F(MergeSafety, ARunWhoseIdLooksLikeATemporaryIsKept) {
  write_file(dir / "b.yaml", "base: base.yaml\nsweep:\n  render.dir: [a.tmp-1, b]\nseeds: 1\n");
  shard("b.yaml", 0, "s0");
  shard("b.yaml", 1, "s1");
  ASSERT_EQ(merge({"-o", "m", "s0", "s1"}).exit_code, 0);
  ASSERT_TRUE(fs::is_directory(dir / "m/runs/render.dir=a.tmp-1,seed=0"));
  const Result again = merge({"-o", "m", "s0", "s1"});
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("0 runs copied; 2 ok"), std::string::npos) << again.output;
  EXPECT_TRUE(fs::is_directory(dir / "m/runs/render.dir=a.tmp-1,seed=0"));
}

TEST_F(MergeSafety, AnOutputBeingWrittenIsRefused) {
  shard("b.yaml", 0, "s0");
  fs::create_directories(dir / "m");
  FolderLock held(dir / "m", "batch");
  const Result r = merge({"-o", "m", "s0"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("battswarm merge: m is being written by battswarm batch (pid "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m/batch.yaml"));
}

}  // namespace
}  // namespace battswarm
