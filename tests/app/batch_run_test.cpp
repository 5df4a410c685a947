// End-to-end batches with the real binary: determinism across worker counts, kill -9 and
// resume, failed runs, shards merged back, the Slurm script, and folders that refuse.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

// Files that legitimately differ between two executions (wall-clock times, host).
const std::vector<std::string> kVolatile = {"provenance.json", "jobs.log"};

class BatchRun : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 30}\n");
    write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\n  swarm.size: [2, 4]\nseeds: 2\n");
  }
  Result batch(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"batch", "tiny.yaml"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_battswarm(args, dir.path());
  }
  TempDir dir;
};

TEST_F(BatchRun, SameBytesWithOneAndTwoWorkers) {
  const Result a = batch({"-j", "1", "-o", "j1"});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Result b = batch({"-j", "2", "-o", "j2"});
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto fa = tree_files(dir / "j1", kVolatile), fb = tree_files(dir / "j2", kVolatile);
  EXPECT_EQ(fa, fb);
  // 8 runs, each with its summary, and a runs.csv row per run, all ok
  const std::string runs = read_file(dir / "j1/runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 9);
  EXPECT_EQ(runs.find(",failed,"), std::string::npos);
  // the swept swarm.size stands for the summary's swarm_size: one column (docs/formats.md)
  EXPECT_NE(runs.find("\"method=baseline,swarm.size=4,seed=1\",ok,baseline,4,1,"), std::string::npos) << runs;
  EXPECT_TRUE(runs.starts_with("run_id,status,method,swarm.size,seed,ticks,")) << runs;
  EXPECT_TRUE(fs::is_regular_file(dir / "j1/runs/method=null,swarm.size=2,seed=0/summary.csv"));
  EXPECT_TRUE(fs::is_regular_file(dir / "j1/runs/method=null,swarm.size=2,seed=0/config.yaml"));
  EXPECT_EQ(read_file(dir / "j1/batch.yaml"), read_file(dir / "tiny.yaml"));
  EXPECT_NE(read_file(dir / "j1/provenance.json").find("ended_at"), std::string::npos);

  // running it again does nothing and gives the same runs.csv
  const Result again = batch({"-j", "2", "-o", "j1"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("8 already done, running 0"), std::string::npos) << again.output;
  EXPECT_EQ(read_file(dir / "j1/runs.csv"), runs);
}

TEST_F(BatchRun, TheLongestRunsStartFirstAndRunsCsvKeepsTheManifestOrder) {
  // with 60 s at 16 robots against 10 s at 2, the worst-case costs differ 48-fold
  write_file(dir / "mixed.yaml",
             "base: base.yaml\nsweep:\n  zip:\n    swarm.size: [2, 16]\n    stop.time_limit_s: [10, 60]\n  method: [baseline]\n"
             "seeds: 2\n");
  const Result r = run_battswarm({"batch", "mixed.yaml", "-j", "1", "-o", "m"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> started;
  std::istringstream log(read_file(dir / "m/jobs.log"));
  for (std::string line; std::getline(log, line);)
    if (const size_t at = line.find(" start "); at != std::string::npos) started.push_back(line.substr(at + 7, line.find(" pid=") - at - 7));
  ASSERT_EQ(started.size(), 4u) << read_file(dir / "m/jobs.log");
  // the two 16-robot runs first, each pair in manifest (seed) order
  EXPECT_EQ(started[0], "swarm.size=16,stop.time_limit_s=60,method=baseline,seed=0");
  EXPECT_EQ(started[1], "swarm.size=16,stop.time_limit_s=60,method=baseline,seed=1");
  EXPECT_EQ(started[2], "swarm.size=2,stop.time_limit_s=10,method=baseline,seed=0");
  EXPECT_EQ(started[3], "swarm.size=2,stop.time_limit_s=10,method=baseline,seed=1");
  // runs.csv in the manifest's order, whatever order the runs ran in
  const std::string runs = read_file(dir / "m/runs.csv");
  const size_t small = runs.find("\"swarm.size=2,stop.time_limit_s=10,method=baseline,seed=0\""),
               big = runs.find("\"swarm.size=16,stop.time_limit_s=60,method=baseline,seed=1\"");
  ASSERT_NE(small, std::string::npos) << runs;
  ASSERT_NE(big, std::string::npos) << runs;
  EXPECT_LT(small, big) << runs;
}

TEST_F(BatchRun, KillNineThenResumeGivesTheSameBytes) {
  ASSERT_EQ(batch({"-j", "2", "-o", "clean"}).exit_code, 0);
  // start a one-worker batch, kill -9 it once some runs are done
  std::vector<std::string> all = {BATTSWARM_BINARY, "batch", "tiny.yaml", "-j", "1", "-o", "killed"};
  std::vector<char*> argv;
  for (std::string& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.path().c_str()) != 0) ::_exit(126);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  auto finished = [&] {
    int n = 0;
    std::error_code ec;
    if (fs::is_directory(dir / "killed/runs", ec))
      for (const auto& e : fs::directory_iterator(dir / "killed/runs", ec))
        n += e.is_directory() && e.path().filename().string().find(".tmp-") == std::string::npos;
    return n;
  };
  // waits for progress, not for a time: no assertion depends on how long this takes
  int status = 0;
  bool exited = false;
  while (finished() < 3 && !exited) {
    exited = ::waitpid(pid, &status, WNOHANG) == pid;  // a batch that died early ends the wait
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(exited) << "the batch ended on its own before it could be killed";
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_LT(finished(), 8) << "the batch finished before it was killed";
  EXPECT_FALSE(fs::exists(dir / "killed/runs.csv"));

  const Result resumed = batch({"-j", "2", "-o", "killed", "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(tree_files(dir / "killed", kVolatile), tree_files(dir / "clean", kVolatile));
  for (const auto& e : fs::directory_iterator(dir / "killed/runs"))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(BatchRun, AFailedRunIsRecordedAndRerunLater) {
  // a worker wrapper that makes one run (manifest index 1) fail and another crash
  write_file(dir / "flaky.sh", std::string("#!/bin/sh\ncase \"$*\" in\n") +
                                   "  *000001.yaml*) echo 'worker broke on purpose' >&2; exit 3;;\n" +
                                   "  *000002.yaml*) kill -SEGV $$;;\nesac\nexec " + BATTSWARM_BINARY + " \"$@\"\n");
  fs::permissions(dir / "flaky.sh", fs::perms::owner_all);
  ::setenv("BATTSWARM_WORKER", (dir / "flaky.sh").c_str(), 1);
  const Result r = batch({"-j", "2", "-o", "out"});
  ::unsetenv("BATTSWARM_WORKER");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string failed = read_file(dir / "out/runs/method=null,swarm.size=2,seed=1.failed");
  EXPECT_NE(failed.find("exit status 3"), std::string::npos) << failed;
  EXPECT_NE(failed.find("worker broke on purpose"), std::string::npos) << failed;
  const std::string crashed = read_file(dir / "out/runs/method=null,swarm.size=4,seed=0.failed");
  EXPECT_NE(crashed.find("killed by signal 11"), std::string::npos) << crashed;
  const std::string runs = read_file(dir / "out/runs.csv");
  EXPECT_NE(runs.find("\"method=null,swarm.size=2,seed=1\",failed,null,2,,"), std::string::npos) << runs;
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 9);  // the other 6 ran
  EXPECT_NE(read_file(dir / "out/jobs.log").find("failed method=null,swarm.size=2,seed=1: exit status 3"), std::string::npos);

  // the same command again reruns only the failed ones
  const Result again = batch({"-j", "2", "-o", "out"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("6 already done, running 2"), std::string::npos) << again.output;
  EXPECT_FALSE(fs::exists(dir / "out/runs/method=null,swarm.size=2,seed=1.failed"));
  ASSERT_EQ(batch({"-j", "1", "-o", "clean"}).exit_code, 0);
  EXPECT_EQ(read_file(dir / "out/runs.csv"), read_file(dir / "clean/runs.csv"));
}

TEST_F(BatchRun, SlurmShardsMergedEqualTheUnshardedBatch) {
  ASSERT_EQ(batch({"-j", "2", "-o", "whole"}).exit_code, 0);
  const Result s = run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-o", "cluster", "--cpus", "1"}, dir.path());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const std::string script = read_file(dir / "cluster/slurm.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-1\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=1\n"), std::string::npos) << script;
  EXPECT_NE(script.find("--shard \"${SLURM_ARRAY_TASK_ID}/2\""), std::string::npos) << script;
  // each array task, as Slurm would start it (no daemon needed)
  for (int task = 0; task < 2; ++task) {
    const std::string cmd = "cd '" + dir.path().string() + "' && SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                            " SLURM_CPUS_PER_TASK=1 bash cluster/slurm.sbatch > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const std::string shard0 = read_file(dir / "cluster/shard-0/runs.csv");
  EXPECT_EQ(std::count(shard0.begin(), shard0.end(), '\n'), 5);  // runs 0, 2, 4, 6
  // `merge DIR...` merges shards into the folder that holds them; -o names another
  const Result m = run_battswarm({"merge", "cluster/shard-1", "cluster/shard-0"}, dir.path());
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(read_file(dir / "cluster/runs.csv"), read_file(dir / "whole/runs.csv"));
  EXPECT_EQ(tree_files(dir / "cluster/runs", kVolatile), tree_files(dir / "whole/runs", kVolatile));
  const Result mo = run_battswarm({"merge", "-o", "elsewhere", "cluster/shard-0", "cluster/shard-1"}, dir.path());
  ASSERT_EQ(mo.exit_code, 0) << mo.output;
  EXPECT_EQ(read_file(dir / "elsewhere/runs.csv"), read_file(dir / "whole/runs.csv"));

  // shard folders of another batch are refused
  write_file(dir / "other.yaml", "base: base.yaml\nsweep:\n  method: [well]\nseeds: 1\n");
  ASSERT_EQ(run_battswarm({"batch", "other.yaml", "-o", "other", "-j", "1"}, dir.path()).exit_code, 0);
  const Result refused = run_battswarm({"merge", "-o", "mix", "cluster/shard-0", "other"}, dir.path());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("other/batch.yaml differs from cluster/shard-0/batch.yaml"), std::string::npos)
      << refused.output;
}

TEST_F(BatchRun, FoldersOfAnotherBatchOrAChangedBaseAreRefused) {
  ASSERT_EQ(batch({"-j", "2", "-o", "out"}).exit_code, 0);
  write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  method: [null]\nseeds: 1\n");
  const Result r = batch({"-o", "out"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("out/batch.yaml: the folder holds a different batch"), std::string::npos) << r.output;

  write_file(dir / "tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\n  swarm.size: [2, 4]\nseeds: 2\n");
  write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 31}\n");
  const Result b = batch({"-o", "out"});
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_NE(b.output.find("out/resolved.sha256: the folder's runs were made from other resolved configs"), std::string::npos)
      << b.output;
}

// A shard run into a folder that holds other runs (unsharded, or another shard) lists them too:
// runs.csv never drops a finished run.
TEST_F(BatchRun, AShardIntoAFolderWithOtherRunsKeepsThemInRunsCsv) {
  ASSERT_EQ(batch({"-j", "2", "-o", "all"}).exit_code, 0);
  const std::string complete = read_file(dir / "all/runs.csv");
  const Result again = batch({"-o", "all", "--shard", "1/2"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_file(dir / "all/runs.csv"), complete);
  // two shards into one folder: the second's runs.csv lists both, as the unsharded batch does
  ASSERT_EQ(batch({"-o", "both", "--shard", "0/2"}).exit_code, 0);
  ASSERT_EQ(batch({"-o", "both", "--shard", "1/2"}).exit_code, 0);
  EXPECT_EQ(read_file(dir / "both/runs.csv"), complete);
}

// A finished run damaged afterwards (its summary.csv cut short) is not taken as done: the resume
// is refused before anything is written, naming the file.
TEST_F(BatchRun, AResumeOverADamagedRunIsRefusedAndChangesNothing) {
  ASSERT_EQ(batch({"-j", "2", "-o", "done"}).exit_code, 0);
  const fs::path summary = dir / "done/runs" / "method=null,swarm.size=2,seed=0" / "summary.csv";
  ASSERT_TRUE(fs::exists(summary)) << "run ids changed?";
  fs::resize_file(summary, fs::file_size(summary) - 5);
  const std::string runs = read_file(dir / "done/runs.csv");
  const Result r = batch({"-o", "done", "--resume"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "battswarm batch: done/runs/method=null,swarm.size=2,seed=0/summary.csv: cut short (no newline "
                      "at the end); delete done/runs/method=null,swarm.size=2,seed=0 to run it again\n");
  EXPECT_EQ(read_file(dir / "done/runs.csv"), runs);
  // deleted, it runs again and the batch is whole
  fs::remove_all(dir / "done/runs/method=null,swarm.size=2,seed=0");
  const Result fixed = batch({"-o", "done", "--resume"});
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  EXPECT_EQ(read_file(dir / "done/runs.csv"), runs);
}

// `batch -o` into a run's folder (or any folder with other things in it) is refused, as `run -o`
// refuses a folder that is not empty.
TEST_F(BatchRun, ABatchIntoARunsFolderIsRefused) {
  ASSERT_EQ(run_battswarm({"run", "base.yaml", "-o", "r", "--quiet"}, dir.path()).exit_code, 0);
  const std::string provenance = read_file(dir / "r/provenance.json");
  const Result b = batch({"-o", "r"});
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_EQ(b.output, "battswarm batch: r: the folder is not empty and holds no batch (no version.yaml written by "
                      "battswarm); give a new or empty folder\n");
  EXPECT_EQ(read_file(dir / "r/provenance.json"), provenance);
  EXPECT_FALSE(fs::exists(dir / "r/runs"));
}

TEST_F(BatchRun, AnUnwritableOutputFolderIsAClearError) {
  const Result r = batch({"-o", "/proc/forbidden"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("battswarm batch: cannot create the output folder /proc/forbidden"), std::string::npos)
      << r.output;
  if (::geteuid() != 0) {  // root ignores permission bits
    fs::create_directories(dir / "ro");
    fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    const Result ro = batch({"-o", "ro/out"});
    EXPECT_EQ(ro.exit_code, 1) << ro.output;
    EXPECT_NE(ro.output.find("ro/out"), std::string::npos) << ro.output;
  }
}

}  // namespace
}  // namespace battswarm
