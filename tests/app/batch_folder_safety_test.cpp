// A batch folder is touched only by what made it, through the real binary: temporaries matched
// exactly (a run id or a user's file holding ".tmp-" is kept), finished runs and --reuse copies
// checked against the batch before they are trusted, one writer at a time (a second batch, a
// report or a plot is refused while a batch runs; kill -9 leaves no lock behind), and a stop
// during set-up ends promptly.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "app/batch_files.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;
using Clock = std::chrono::steady_clock;

// Files that legitimately differ between two executions (wall-clock times, host).
const std::vector<std::string> kVolatile = {"provenance.json", "jobs.log"};

// Entries of a folder (names only), sorted.
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}


class BatchFolderSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 20}\n");
    // a swept string that holds ".tmp-": its runs' ids do too
    write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  render.dir: [a.tmp-1, b]\n  method: [null, baseline]\nseeds: 2\n");
    // a worker wrapper that holds run 0 (manifest index 0) until the test creates GO
    write_file(dir / "slow.sh", "#!/bin/sh\ncase \"$*\" in\n  *000000.yaml*) while [ ! -e '" + (dir / "GO").string() +
                                    "' ]; do sleep 0.02; done;;\nesac\nexec " + BATTSWARM_BINARY + " \"$@\"\n");
    fs::permissions(dir / "slow.sh", fs::perms::owner_all);
  }
  Result batch(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"batch", "tiny.yaml", "-j", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_battswarm(args, dir.path());
  }
  // A batch whose run 0 waits for GO, started as a shell would start it.
  std::unique_ptr<Spawned> slow_batch(const std::string& out, const std::string& log) {
    ::setenv("BATTSWARM_WORKER", (dir / "slow.sh").c_str(), 1);
    auto p = std::make_unique<Spawned>(std::vector<std::string>{"batch", "tiny.yaml", "-j", "2", "-o", out}, dir.path(),
                                       dir / log);
    ::unsetenv("BATTSWARM_WORKER");
    return p;
  }
  // Whether run 0 of `out` has been started (its worker's output file exists) and every other
  // run of the batch has finished.
  bool only_run0_left(const std::string& out) {
    const std::string id0 = "render.dir=a.tmp-1,method=null,seed=0";
    bool running = false;
    int finished = 0;
    for (const std::string& n : names_in(dir / out / "runs")) {
      running = running || (n.starts_with(id0 + ".tmp-") && n.ends_with(".log"));
      finished += n.find(".tmp-", n.find(",seed=")) == std::string::npos && !n.ends_with(".failed");
    }
    return running && finished == 7;
  }
  TempDir dir;
};

TEST_F(BatchFolderSafety, OnlyTheBatchsOwnTemporariesAreRemovedOnResume) {
  ASSERT_EQ(batch({"-o", "clean"}).exit_code, 0);
  const Result first = batch({"-o", "out"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string id = "render.dir=a.tmp-1,method=null,seed=1";
  ASSERT_TRUE(fs::is_directory(dir / "out/runs" / id));
  fs::remove_all(dir / "out/runs/render.dir=b,method=baseline,seed=0");
  // what killed batches, workers, --reuse and merge leave...
  const std::vector<std::string> stale = {
      "runs/" + id + ".tmp-99999",         "runs/" + id + ".tmp-99999.log", "runs/" + id + ".tmp-99999.tmp-123",
      "runs/" + id + ".tmp-merge",         "runs/" + id + ".failed.tmp-7",  "configs/000003.yaml.tmp-55",
      "runs.csv.tmp-8",                    "resolved.sha256.tmp-9"};
  for (const std::string& s : stale) write_file(dir / "out" / s, "half\n");
  // ...and what a user keeps there, or what merely looks like a temporary
  const std::vector<std::string> kept = {"thesis.tmp-v2.tex", "configs/old.tmp-1.yaml", "configs/000099.yaml.tmp-5",
                                         "runs/notes.tmp-3", "runs/" + id + ".tmp-x", "version.yaml.tmp-abc"};
  for (const std::string& k : kept) write_file(dir / "out" / k, "mine\n");
  const Result resumed = batch({"-o", "out", "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("7 already done, running 1"), std::string::npos) << resumed.output;
  for (const std::string& s : stale) EXPECT_FALSE(fs::exists(dir / "out" / s)) << s;
  for (const std::string& k : kept) EXPECT_EQ(read_file(dir / "out" / k), "mine\n") << k;
  for (const std::string& k : kept) fs::remove(dir / "out" / k);
  EXPECT_EQ(tree_files(dir / "out", kVolatile), tree_files(dir / "clean", kVolatile));
}

TEST_F(BatchFolderSafety, StaleTemporariesAreKnownByExactName) {
  const fs::path d = dir / "f";
  const std::vector<std::string> ids = {"x=a.tmp-1,seed=0", "x=b,seed=0"};
  for (const char* n : {"runs/x=a.tmp-1,seed=0", "runs/x=a.tmp-1,seed=0.failed", "runs/x=a.tmp-1,seed=0.tmp-",
                               "runs/x=a.tmp-1,seed=0.tmp-1x", "runs/x=a.tmp-1.tmp-4", "runs/x=c,seed=0.tmp-4",
                               "configs/000002.yaml.tmp-1", "configs/00001.yaml.tmp-1", "configs/000001.yml.tmp-1",
                               "notes.csv.tmp-3", "runs.csv.tmp-",
                               // a pid as getpid() never prints one (sim/temp_name.h)
                               "runs.csv.tmp-007", "jobs.log.tmp-0", "runs/x=b,seed=0.tmp-0012", "batch.yaml.tmp-99999999999"})
    write_file(d / n, "");
  EXPECT_EQ(stale_temporaries(d, ids), std::vector<fs::path>{}) << "none of these is a temporary of the batch";
  const std::vector<std::string> temps = {"batch.yaml.tmp-1", "configs/000001.yaml.tmp-12", "jobs.log.tmp-5",
                                          "runs/x=a.tmp-1,seed=0.failed.tmp-3", "runs/x=a.tmp-1,seed=0.tmp-3",
                                          "runs/x=a.tmp-1,seed=0.tmp-3.log", "runs/x=a.tmp-1,seed=0.tmp-3.tmp-4",
                                          "runs/x=b,seed=0.tmp-merge"};
  std::vector<fs::path> want;
  for (const std::string& t : temps) {
    write_file(d / t, "");
    want.push_back(d / t);
  }
  std::sort(want.begin(), want.end());
  EXPECT_EQ(stale_temporaries(d, ids), want);
}

TEST_F(BatchFolderSafety, ABatchKilledWhileItWroteItsMarkerIsStillItsOwn) {
  ASSERT_EQ(batch({"-o", "clean"}).exit_code, 0);
  // what kill -9 leaves in the moment between creating the folder and renaming version.yaml
  write_file(dir / "out/.battswarm.lock", "battswarm batch (pid 99999 on host since 2026-01-01T00:00:00Z)\n");
  write_file(dir / "out/version.yaml.tmp-99999", "# The build");
  const Result r = batch({"-o", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(tree_files(dir / "out", kVolatile), tree_files(dir / "clean", kVolatile));
  // with anything else beside it, it is not
  write_file(dir / "other/version.yaml.tmp-99999", "# The build");
  write_file(dir / "other/notes.txt", "mine\n");
  const Result o = batch({"-o", "other"});
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_EQ(names_in(dir / "other"), (std::vector<std::string>{"notes.txt", "version.yaml.tmp-99999"}));
}

TEST_F(BatchFolderSafety, AFinishedRunOfAnotherConfigIsRefusedBeforeAnythingIsWritten) {
  ASSERT_EQ(batch({"-o", "out"}).exit_code, 0);
  const std::string run = "out/runs/render.dir=b,method=null,seed=1";
  std::string config = read_file(dir / run / "config.yaml");
  ASSERT_EQ(config.rfind("seed: 1\n", 0), 0u) << config;
  write_file(dir / run / "config.yaml", "seed: 5\n" + config.substr(8));
  fs::remove_all(dir / "out/runs/render.dir=b,method=baseline,seed=0");  // something left to do
  const auto before = tree_files(dir / "out", {});
  const Result r = batch({"-o", "out", "--resume"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "battswarm batch: " + run + "/config.yaml:1:1: not this batch's config for the run (got \"seed: 5\", "
                      "expected \"seed: 1\"); delete " + run + " to run it again\n");
  EXPECT_EQ(tree_files(dir / "out", {}), before);
  // deleted, it runs again
  fs::remove_all(dir / run);
  const Result fixed = batch({"-o", "out"});
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  EXPECT_NE(fixed.output.find("6 already done, running 2"), std::string::npos) << fixed.output;
}

TEST_F(BatchFolderSafety, ABaseEditedSinceTheBatchStartedIsRefused) {
  ASSERT_EQ(batch({"-o", "out", "--shard", "0/2"}).exit_code, 0);
  ASSERT_EQ(read_file(dir / "out" / kResolvedFile).size(), 64 + std::string("  manifest and 8 resolved run configs\n").size() + 64 + std::string("  manifest.csv\n").size());
  // the other shard into the same folder, after the base changed: the manifest is the same text
  write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 21}\n");
  const auto before = tree_files(dir / "out", {});
  const Result r = batch({"-o", "out", "--shard", "1/2"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "battswarm batch: out/resolved.sha256: the folder's runs were made from other resolved configs (a "
                      "base file, or a default, changed since the batch was started; use another -o folder)\n");
  EXPECT_EQ(tree_files(dir / "out", {}), before);
}

TEST_F(BatchFolderSafety, ReuseCopiesOnlyWholeRunsOfTheConfigTheirFolderPlanned) {
  ASSERT_EQ(batch({"-o", "clean"}).exit_code, 0);
  ASSERT_EQ(batch({"-o", "A"}).exit_code, 0);
  // one run cut short, one whose config.yaml is not what A planned for it (but is B's run 1)
  const std::string cut = "render.dir=a.tmp-1,method=null,seed=0", swapped = "render.dir=a.tmp-1,method=null,seed=1";
  std::string summary = read_file(dir / "A/runs" / cut / "summary.csv");
  write_file(dir / "A/runs" / cut / "summary.csv", summary.substr(0, summary.size() - 3));
  write_file(dir / "A/runs/render.dir=b,method=baseline,seed=1/config.yaml",
             read_file(dir / "A/runs" / swapped / "config.yaml"));
  fs::remove_all(dir / "A/runs" / swapped);
  const Result r = batch({"-o", "B", "--reuse", "A"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("reuse: 5 of 8 runs to do copied from 5 finished in the --reuse folders, 2 damaged runs skipped"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("5 already done, running 3"), std::string::npos) << r.output;
  const std::string log = read_file(dir / "B/jobs.log");
  EXPECT_EQ(log.find("reused " + cut), std::string::npos) << log;
  EXPECT_EQ(log.find("reused " + swapped), std::string::npos) << log;
  for (const std::string& id : {cut, swapped, std::string("render.dir=b,method=baseline,seed=1")})
    EXPECT_EQ(tree_files(dir / "B/runs" / id, kVolatile), tree_files(dir / "clean/runs" / id, kVolatile)) << id;
  EXPECT_EQ(read_file(dir / "B/runs.csv"), read_file(dir / "clean/runs.csv"));
}

TEST_F(BatchFolderSafety, ASecondWriterIsRefusedWhileABatchRunsAndTheFirstFinishesUntouched) {
  ASSERT_EQ(batch({"-o", "clean"}).exit_code, 0);
  ASSERT_EQ(batch({"-o", "out"}).exit_code, 0);
  fs::remove_all(dir / "out/runs/render.dir=a.tmp-1,method=null,seed=0");
  fs::remove_all(dir / "out/runs/render.dir=b,method=null,seed=0");
  fs::remove_all(dir / "out/runs/render.dir=b,method=baseline,seed=1");
  auto first = slow_batch("out", "first.log");
  ASSERT_TRUE(wait_until(*first, [&] { return only_run0_left("out"); })) << read_file(dir / "first.log");
  const std::vector<std::string> running = names_in(dir / "out/runs");
  const std::string holder = "out is being written by battswarm batch (pid " + std::to_string(first->pid()) + " on ";
  const Result second = batch({"-o", "out"});
  EXPECT_EQ(second.exit_code, 1) << second.output;
  EXPECT_EQ(second.output.rfind("battswarm batch: " + holder, 0), 0u) << second.output;
  EXPECT_NE(second.output.find("; wait for it to end or stop it, then run this again\n"), std::string::npos) << second.output;
  EXPECT_EQ(std::count(second.output.begin(), second.output.end(), '\n'), 1) << second.output;
  for (const char* verb : {"report", "plot"}) {
    const Result r = run_battswarm({verb, "out"}, dir.path());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(r.output.rfind("battswarm " + std::string(verb) + ": " + holder, 0), 0u) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out/report.md"));
  EXPECT_FALSE(fs::exists(dir / "out/figures"));
  EXPECT_EQ(names_in(dir / "out/runs"), running) << "the second writers touched the first one's files";
  write_file(dir / "GO", "");
  EXPECT_EQ(first->wait(), 0) << read_file(dir / "first.log");
  EXPECT_NE(read_file(dir / "first.log").find("batch tiny: 8 ok, 0 failed"), std::string::npos) << read_file(dir / "first.log");
  EXPECT_EQ(tree_files(dir / "out", kVolatile), tree_files(dir / "clean", kVolatile));
  // once it has ended, the folder is free again
  const Result report = run_battswarm({"report", "out"}, dir.path());
  EXPECT_EQ(report.exit_code, 0) << report.output;
}

TEST_F(BatchFolderSafety, AKilledBatchsLockDoesNotBlockItsResume) {
  ASSERT_EQ(batch({"-o", "clean"}).exit_code, 0);
  auto killed = slow_batch("out", "killed.log");
  ASSERT_TRUE(wait_until(*killed, [&] { return only_run0_left("out"); })) << read_file(dir / "killed.log");
  killed->signal_group(SIGKILL);
  killed->wait();
  // the dead holder is still named in the lock file; the kernel dropped its lock
  EXPECT_NE(read_file(dir / "out/.battswarm.lock").find("(pid " + std::to_string(killed->pid()) + " on "),
            std::string::npos);
  const Result resumed = batch({"-o", "out", "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("7 already done, running 1"), std::string::npos) << resumed.output;
  EXPECT_EQ(tree_files(dir / "out", kVolatile), tree_files(dir / "clean", kVolatile));
  EXPECT_EQ(read_file(dir / "out/.battswarm.lock"), "") << "a finished folder names no holder";
}

TEST_F(BatchFolderSafety, AStopWhileTheConfigsAreWrittenEndsPromptly) {
  write_file(dir / "big.yaml", "base: base.yaml\nseeds: 30000\n");
  Spawned big({"batch", "big.yaml", "-j", "1", "-o", "big"}, dir.path(), dir / "big.log");
  ASSERT_TRUE(wait_until(big, [&] { return names_in(dir / "big/configs").size() >= 50; })) << read_file(dir / "big.log");
  const auto asked = Clock::now();
  big.signal_group(SIGINT);
  const int code = big.wait();
  const double took = std::chrono::duration<double>(Clock::now() - asked).count();
  const std::string out = read_file(dir / "big.log");
  EXPECT_EQ(code, 130) << out;
  EXPECT_LT(took, 3.0) << out;
  EXPECT_NE(out.find("batch big: stopped by SIGINT while it prepared big, before any run started; runs finished "
                     "before are kept and nothing half-written is left.\nresume with: "),
            std::string::npos)
      << out;
  const std::vector<std::string> configs = names_in(dir / "big/configs");
  EXPECT_LT(configs.size(), 30000u);
  for (const std::string& c : configs) EXPECT_EQ(c.find(".tmp-"), std::string::npos) << c;
  EXPECT_TRUE(names_in(dir / "big/runs").empty());
  EXPECT_EQ(folder_kind(dir / "big"), FolderKind::Batch) << "a batch stopped in its set-up is still known as one";
}

}  // namespace
}  // namespace battswarm
