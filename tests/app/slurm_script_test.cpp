// The Slurm array script without a Slurm: its worst-case time limit, its text, and `merge`
// naming the unfinished shards with their resubmit commands (tasks run by hand, as Slurm would).
// The same script on a real Slurm: tests/slurm/live_test.sh.
#include <gtest/gtest.h>

#include "app/slurm_script.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

RunConfig planar(int robots, double time_limit_s) {
  RunConfig c;
  c.swarm.size = robots;
  c.stop.time_limit_s = time_limit_s;
  return c;
}

TEST(SlurmTimeLimit, RunCostIsTicksTimesRobotsAtTheFidelitysRate) {
  // 1000 s at 5 ticks/s = 5000 ticks; the robot-ticks part is linear in both
  const double overhead = worst_case_run_seconds(planar(1, 1e-3));
  const double c16 = worst_case_run_seconds(planar(16, 1000)), c32 = worst_case_run_seconds(planar(32, 1000));
  EXPECT_NEAR(c16 - overhead, 16 * 5000 / 600e3, 1e-9);  // planar: 600k robot-ticks/s per core
  EXPECT_NEAR(c32 - overhead, 2 * (c16 - overhead), 1e-9);
  EXPECT_NEAR(worst_case_run_seconds(planar(16, 2000)) - overhead, 2 * (c16 - overhead), 1e-9);
  // more substeps per tick cost proportionally more
  RunConfig sub = planar(16, 1000);
  sub.physics.substeps = 4;
  EXPECT_NEAR(worst_case_run_seconds(sub) - overhead, 2 * (c16 - overhead), 1e-9);
  // the full 3D s-bot is far slower per robot-tick
  RunConfig full = planar(16, 1000);
  full.swarm.fidelity = "full";
  EXPECT_GT(worst_case_run_seconds(full) - overhead, 10 * (c16 - overhead));
  // a video adds its frames, in proportion to their pixels
  RunConfig big = planar(16, 1000), small = big;
  big.render.video = small.render.video = true;
  small.render.width = 640;
  small.render.height = 360;
  const double video_small = worst_case_run_seconds(small) - c16;
  EXPECT_GT(video_small, 0.0);
  EXPECT_NEAR(worst_case_run_seconds(big) - c16, 4 * video_small, 1e-9);
}

TEST(SlurmTimeLimit, TaskCostIsItsRunsOverItsWorkersPlusItsLongestRun) {
  TempDir dir;
  write_file(dir / "b.yaml", "run: {stop: {time_limit_s: 1000}}\nsweep:\n  swarm.size: [100, 1]\nseeds: 2\n");
  const BatchSpec spec = load_batch((dir / "b.yaml").string());  // runs: 100/s0, 100/s1, 1/s0, 1/s1
  const double big = worst_case_run_seconds(spec.runs[0].config), small = worst_case_run_seconds(spec.runs[2].config);
  // two tasks: task 0 holds one big and one small run
  EXPECT_NEAR(worst_case_task_seconds(spec, 2, 1), big + small + big, 1e-9);
  EXPECT_NEAR(worst_case_task_seconds(spec, 2, 2), (big + small) / 2 + big, 1e-9);
  EXPECT_NEAR(worst_case_task_seconds(spec, 4, 1), 2 * big, 1e-9);
  EXPECT_NEAR(worst_case_task_seconds(spec, 1, 4), (2 * big + 2 * small) / 4 + big, 1e-9);
}

TEST(SlurmTimeLimit, TwiceTheWorstCasePlusAMinuteInWholeMinutes) {
  EXPECT_EQ(slurm_time_limit(0), "0:01:00");
  EXPECT_EQ(slurm_time_limit(1000), "0:35:00");  // 2060 s
  EXPECT_EQ(slurm_time_limit(1770), "1:00:00");  // exactly 60 min
  EXPECT_EQ(slurm_time_limit(50000), "1-03:48:00");  // 100060 s = 1668 min
  for (const char* good : {"90", "30:00", "2:00:00", "1-12", "1-12:30", "1-12:30:00", "UNLIMITED"})
    EXPECT_TRUE(valid_slurm_time(good)) << good;
  for (const char* bad : {"", "1h", "1:00:xx", "-5", "1-", "1:2:3:4", "1--2", "unlimited "})
    EXPECT_FALSE(valid_slurm_time(bad)) << bad;
}

TEST(SlurmScript, ShardCountAndResubmitCommandReadBack) {
  SlurmScript s;
  s.binary = "/opt/battswarm/bin/battswarm";
  s.batch_file = "/shared/my configs/paper_fig1.yaml";
  s.out_dir = "/shared/out/fig1";
  s.batch_name = "paper_fig1";
  s.runs = 640;
  s.tasks = 32;
  s.cpus = 4;
  s.time_limit = "0:06:00";
  s.time_note = "0:06:00 (estimated)";
  const std::string text = slurm_script_text(s);
  EXPECT_EQ(slurm_script_shards(text), 32);
  EXPECT_EQ(slurm_script_shards("#!/bin/bash\necho hello\n"), 0);
  EXPECT_NE(text.find("#SBATCH --array=0-31\n#SBATCH --cpus-per-task=4\n#SBATCH --time=0:06:00\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("#SBATCH --chdir=/shared/out/fig1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("exec /opt/battswarm/bin/battswarm batch '/shared/my configs/paper_fig1.yaml' -o "
                      "/shared/out/fig1/shard-\"${SLURM_ARRAY_TASK_ID}\" --shard \"${SLURM_ARRAY_TASK_ID}/32\" "
                      "-j \"${SLURM_CPUS_PER_TASK:-4}\"\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(slurm_resubmit_command("/shared/out/fig1/slurm.sbatch", "7"), "sbatch --array=7 /shared/out/fig1/slurm.sbatch");
  EXPECT_EQ(shell_word("it's here"), "'it'\\''s here'");
}

class SlurmArray : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "cfg/base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 30}\n");
    write_file(dir / "cfg/tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\n  swarm.size: [2, 4]\nseeds: 2\n");
    fs::create_directories(dir / "elsewhere");
  }
  // array task `task` as Slurm starts it: in another folder, with the task id in the environment
  int run_task(int task) {
    const std::string cmd = "cd '" + (dir / "elsewhere").string() + "' && SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                            " bash '" + (dir / "cluster/slurm.sbatch").string() + "' > /dev/null 2>&1";
    return std::system(cmd.c_str());
  }
  TempDir dir;
};

TEST_F(SlurmArray, ScriptHasAbsolutePathsTimeAndCpusOfJ) {
  const Result s = run_battswarm({"slurm", "tiny.yaml", "--array", "3", "-j", "2", "-o", "../cluster"}, dir / "cfg");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const std::string script = read_file(dir / "cluster/slurm.sbatch");
  const std::string out = fs::canonical(dir / "cluster").string();
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=0:02:00\n"), std::string::npos) << script;  // 3 tiny runs
  EXPECT_NE(script.find("#SBATCH --output=" + out + "/slurm-%A_%a.out\n"), std::string::npos) << script;
  EXPECT_NE(script.find("exec " + std::string(BATTSWARM_BINARY) + " batch " + fs::canonical(dir / "cfg/tiny.yaml").string() +
                        " -o " + out + "/shard-"),
            std::string::npos)
      << script;
  EXPECT_NE(s.output.find("resubmit: sbatch --array=K " + out + "/slurm.sbatch"), std::string::npos) << s.output;
  const Result t = run_battswarm({"slurm", "tiny.yaml", "--array", "3", "--time", "1-00:00:00", "-o", "../cluster"}, dir / "cfg");
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_NE(read_file(dir / "cluster/slurm.sbatch").find("#SBATCH --time=1-00:00:00\n"), std::string::npos);
  const Result bad = run_battswarm({"slurm", "tiny.yaml", "--array", "3", "--time", "2h"}, dir / "cfg");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("battswarm slurm: --time: expected a Slurm time limit, e.g. 90, 2:00:00 or 1-12:00:00 (got \"2h\")"),
            std::string::npos)
      << bad.output;
}

TEST_F(SlurmArray, MergeNamesUnfinishedShardsAndTheirResubmitCommands) {
  ASSERT_EQ(run_battswarm({"batch", "tiny.yaml", "-j", "2", "-o", "../whole"}, dir / "cfg").exit_code, 0);
  ASSERT_EQ(run_battswarm({"slurm", "tiny.yaml", "--array", "3", "-j", "1", "-o", "../cluster"}, dir / "cfg").exit_code, 0);
  const std::string out = fs::canonical(dir / "cluster").string();
  ASSERT_EQ(run_task(0), 0);
  ASSERT_EQ(run_task(2), 0);
  // task 1 never ran: shard 1 is missing, and its command is printed
  const Result m = run_battswarm({"merge", "cluster/shard-0", "cluster/shard-2"}, dir.path());
  EXPECT_EQ(m.exit_code, 1) << m.output;
  EXPECT_NE(m.output.find("5 ok, 0 failed, 3 missing"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("shard 1: missing: " + out + "/shard-1 does not exist (its task never ran); 3 runs\n"
                          "  resubmit: sbatch --array=1 " + out + "/slurm.sbatch\n"),
            std::string::npos)
      << m.output;
  EXPECT_EQ(m.output.find("shard 0"), std::string::npos) << m.output;
  // a shard folder left out of the merge is named, with nothing to resubmit
  ASSERT_EQ(run_task(1), 0);
  const Result left_out = run_battswarm({"merge", "cluster/shard-0", "cluster/shard-2"}, dir.path());
  EXPECT_EQ(left_out.exit_code, 1) << left_out.output;
  EXPECT_NE(left_out.output.find("shard 1: not merged: " + out + "/shard-1 was not given to merge; 3 runs\n"),
            std::string::npos)
      << left_out.output;
  EXPECT_EQ(left_out.output.find("resubmit"), std::string::npos) << left_out.output;
  // with every shard the merge completes, equal to the batch run whole
  const Result done = run_battswarm({"merge", "cluster/shard-0", "cluster/shard-1", "cluster/shard-2"}, dir.path());
  EXPECT_EQ(done.exit_code, 0) << done.output;
  EXPECT_EQ(done.output.find("shard "), std::string::npos) << done.output;
  EXPECT_EQ(read_file(dir / "cluster/runs.csv"), read_file(dir / "whole/runs.csv"));
  EXPECT_EQ(tree_files(dir / "cluster/runs", {"provenance.json"}), tree_files(dir / "whole/runs", {"provenance.json"}));
}

TEST_F(SlurmArray, WithoutAScriptMergeListsTheRunsNotDone) {
  ASSERT_EQ(run_battswarm({"batch", "tiny.yaml", "-j", "2", "--shard", "0/4", "-o", "../s0"}, dir / "cfg").exit_code, 0);
  const Result m = run_battswarm({"merge", "s0", "-o", "merged"}, dir.path());
  EXPECT_EQ(m.exit_code, 1) << m.output;
  EXPECT_NE(m.output.find("runs not done (no slurm.sbatch beside the shards, so no resubmit command):\n"
                          "  method=null,swarm.size=2,seed=1: missing\n"),
            std::string::npos)
      << m.output;
  EXPECT_NE(m.output.find("  method=baseline,swarm.size=4,seed=1: missing\n"), std::string::npos) << m.output;
  EXPECT_EQ(m.output.find("method=null,swarm.size=2,seed=0: missing"), std::string::npos) << m.output;  // shard 0 ran it
}

}  // namespace
}  // namespace battswarm
