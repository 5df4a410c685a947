// The cluster path beyond the array itself: the `slurm:` section and its flags written into the
// script, the merge job, sound defaults, merge's advice for empty, absent and timed-out shards,
// and the job ids in provenance. Tasks are run by hand, as Slurm would run them; the same on a
// real Slurm (the queue, MaxArraySize, node CPUs, the dependency job): tests/slurm/live_test.sh.
#include <gtest/gtest.h>

#include "app/slurm_script.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class SlurmOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "cfg/base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 30}\n");
    write_file(dir / "cfg/tiny.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 2\n" + section);
    fs::create_directories(dir / "elsewhere");
  }
  int run_script(const std::string& script, int task = -1) {
    const std::string env = task >= 0 ? "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " " : "";
    const std::string cmd = "cd '" + (dir / "elsewhere").string() + "' && " + env + "bash '" +
                            (dir / "cluster" / script).string() + "' > '" + (dir / "elsewhere/log").string() + "' 2>&1";
    return std::system(cmd.c_str());
  }
  std::string section =
      "slurm:\n"
      "  partition: short\n"
      "  account: proj-42\n"
      "  mem: 2G\n"
      "  constraint: \"intel&avx2\"\n"
      "  mail_user: ada@uni.example\n"
      "  mail_type: END,FAIL\n"
      "  extra: [\"--exclusive\", \"--nodes=1\"]\n"
      "  setup: [\"echo \\\"set-up ran ${NOT_SET_ANYWHERE}\\\" > setup.marker\"]\n"
      "  requeue: true\n"
      "  max_running: 2\n";
  TempDir dir;
};

TEST_F(SlurmOptionsTest, SectionAndFlagsAreWrittenIntoTheScriptSoEveryResubmitKeepsThem) {
  const Result r = run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-o", "../cluster", "--partition", "long",
                                  "--qos", "high", "--sbatch", "--gres=gpu:1"},
                                 dir / "cfg");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string script = read_file(dir / "cluster/slurm.sbatch");
  for (const char* line :
       {"#SBATCH --array=0-1%2\n", "#SBATCH --partition=long\n", "#SBATCH --account=proj-42\n", "#SBATCH --qos=high\n",
        "#SBATCH --mem=2G\n", "#SBATCH --constraint=intel&avx2\n", "#SBATCH --mail-user=ada@uni.example\n",
        "#SBATCH --mail-type=END,FAIL\n", "#SBATCH --requeue\n", "#SBATCH --open-mode=append\n",
        "#SBATCH --signal=B:USR1@120\n", "#SBATCH --exclusive\n", "#SBATCH --nodes=1\n", "#SBATCH --gres=gpu:1\n"})
    EXPECT_TRUE(has(script, line)) << line << "\n" << script;
  EXPECT_FALSE(has(script, "--partition=short")) << script;  // the flag wins over the section
  // a resubmit names only the task: every directive comes from the script
  const std::string out = fs::canonical(dir / "cluster").string();
  EXPECT_TRUE(has(r.output, "resubmit: sbatch --array=K " + out + "/slurm.sbatch")) << r.output;
  EXPECT_TRUE(has(r.output, "submit:   jid=$(sbatch --parsable " + out + "/slurm.sbatch) && sbatch "
                            "--dependency=afterany:\"${jid%%;*}\" " + out + "/merge.sbatch\n"))
      << r.output;
  // the printed merge line calls the binary by its path
  EXPECT_TRUE(has(r.output, "then:     " + std::string(BATTSWARM_BINARY) + " merge -o " + out)) << r.output;
  EXPECT_EQ(std::system(("bash -n '" + out + "/slurm.sbatch' && bash -n '" + out + "/merge.sbatch'").c_str()), 0);
  // the set-up line runs before the task, even reading an unset variable under set -u
  ASSERT_EQ(run_script("slurm.sbatch", 0), 0) << read_file(dir / "elsewhere/log");
  EXPECT_EQ(read_file(dir / "elsewhere/setup.marker"), "set-up ran \n");
  EXPECT_TRUE(fs::exists(dir / "cluster/shard-0/runs.csv"));
}

TEST_F(SlurmOptionsTest, MergeJobMergesPlotsAndReportsAndFailsWhileTasksAreMissing) {
  ASSERT_EQ(run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-o", "../cluster"}, dir / "cfg").exit_code, 0);
  const std::string merge = read_file(dir / "cluster/merge.sbatch");
  EXPECT_TRUE(has(merge, "#SBATCH --partition=short\n")) << merge;
  EXPECT_TRUE(has(merge, "#SBATCH --account=proj-42\n")) << merge;
  EXPECT_FALSE(has(merge, "--requeue")) << merge;  // array-only directives stay in the array's script
  ASSERT_EQ(run_script("slurm.sbatch", 0), 0);
  // task 1 has not run: the merge job ends 1, and its log names the resubmit command
  EXPECT_NE(run_script("merge.sbatch"), 0);
  const std::string out = fs::canonical(dir / "cluster").string();
  EXPECT_TRUE(has(read_file(dir / "elsewhere/log"), "resubmit: sbatch --array=1 " + out + "/slurm.sbatch"))
      << read_file(dir / "elsewhere/log");
  ASSERT_EQ(run_script("slurm.sbatch", 1), 0);
  ASSERT_EQ(run_script("merge.sbatch"), 0) << read_file(dir / "elsewhere/log");
  EXPECT_TRUE(fs::exists(dir / "cluster/runs.csv"));
  EXPECT_TRUE(fs::exists(dir / "cluster/report.md"));
  EXPECT_TRUE(fs::exists(dir / "cluster/figures"));
  // --no-merge-job writes none
  const Result none = run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-o", "../other", "--no-merge-job"}, dir / "cfg");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_FALSE(fs::exists(dir / "other/merge.sbatch"));
  EXPECT_TRUE(has(none.output, "submit:   sbatch ")) << none.output;
}

TEST_F(SlurmOptionsTest, DefaultWorkersFollowTheShardAndOddSizesAreWarned) {
  // 4 runs in 2 shards: 2 runs each, so -j 2 (not 4 CPUs of which 2 idle)
  const Result r = run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-o", "../cluster"}, dir / "cfg");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(read_file(dir / "cluster/slurm.sbatch"), "#SBATCH --cpus-per-task=2\n"));
  const Result wide = run_battswarm({"slurm", "tiny.yaml", "--array", "6", "-j", "3", "-o", "../wide"}, dir / "cfg");
  ASSERT_EQ(wide.exit_code, 0) << wide.output;
  EXPECT_TRUE(has(wide.output, "warning: --array 6 is above the batch's 4 runs: tasks 4-5 have no run")) << wide.output;
  EXPECT_TRUE(has(wide.output, "warning: -j 3 is above the 1 run of a shard: 2 of each task's CPUs stay idle"))
      << wide.output;
}

TEST_F(SlurmOptionsTest, MergeListsEmptyAbsentAndTimedOutShardsWithTheirResubmitLines) {
  ASSERT_EQ(run_battswarm({"slurm", "tiny.yaml", "--array", "4", "--time", "1:30:00", "-o", "../cluster"}, dir / "cfg")
                .exit_code,
            0);
  const std::string out = fs::canonical(dir / "cluster").string();
  ASSERT_EQ(run_script("slurm.sbatch", 0), 0);
  // shard 1: its task ran out of time (slurmstepd's line in its log); shard 2 emptied; shard 3 gone
  write_file(dir / "cluster/slurm-4711_1.out",
             "slurmstepd: error: *** JOB 4712 ON node1 CANCELLED AT 2026-12-17T10:00:00 DUE TO TIME LIMIT ***\n");
  write_file(dir / "cluster/shard-1/jobs.log", "");
  fs::remove_all(dir / "cluster/shard-2");
  fs::create_directories(dir / "cluster/shard-2");
  fs::remove_all(dir / "cluster/shard-3");
  // the printed then: line names every shard, the absent and the empty among them
  const Result m = run_battswarm(
      {"merge", "-o", out, out + "/shard-0", out + "/shard-1", out + "/shard-2", out + "/shard-3"}, dir.path());
  EXPECT_EQ(m.exit_code, 1) << m.output;
  EXPECT_TRUE(has(m.output, "shard 1: stopped at its time limit (" + out + "/slurm-4711_1.out)")) << m.output;
  EXPECT_TRUE(has(m.output, "  resubmit: sbatch --array=1 --time=3:00:00 " + out + "/slurm.sbatch\n")) << m.output;
  EXPECT_TRUE(has(m.output, "shard 2: not started: " + out + "/shard-2 is empty")) << m.output;
  EXPECT_TRUE(has(m.output, "  resubmit: sbatch --array=2 " + out + "/slurm.sbatch\n")) << m.output;
  EXPECT_TRUE(has(m.output, "shard 3: missing: " + out + "/shard-3 does not exist")) << m.output;
  EXPECT_TRUE(has(m.output, "  resubmit: sbatch --array=3 " + out + "/slurm.sbatch\n")) << m.output;
  EXPECT_TRUE(has(read_file(dir / "cluster/runs.csv"), ",ok,"));  // shard 0's run is merged
  // no shard at all: the slurm folder's snapshot stands in and every run is listed
  const Result none = run_battswarm({"merge", "-o", out, out + "/shard-3"}, dir.path());
  EXPECT_EQ(none.exit_code, 1) << none.output;
  EXPECT_TRUE(has(none.output, "shard 3: missing")) << none.output;
}

TEST_F(SlurmOptionsTest, BadSectionValuesAreLocatedOneLineErrors) {
  const auto refused = [&](const std::string& slurm, const std::string& message) {
    write_file(dir / "cfg/bad.yaml", "base: base.yaml\nseeds: 1\nslurm:\n" + slurm);
    const Result r = run_battswarm({"slurm", "bad.yaml", "--array", "1", "-o", "../bad"}, dir / "cfg");
    EXPECT_EQ(r.exit_code, 2) << slurm << r.output;
    EXPECT_TRUE(has(r.output, message)) << slurm << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(dir / "bad"));
  };
  refused("  partiton: x\n", "bad.yaml:4:3: slurm.partiton: unknown key (expected one of partition,");
  refused("  partition: \"a b\"\n", "bad.yaml:4:14: slurm.partition: cannot go into an #SBATCH line (got \"a b\"");
  refused("  setup: [\"module load x\\nrm -rf ~\"]\n", "bad.yaml:4:11: slurm.setup[0]: cannot go into a set-up line");
  refused("  extra: [\"exclusive\"]\n", "bad.yaml:4:11: slurm.extra[0]: cannot go into an #SBATCH line");
  refused("  max_running: 0\n", "bad.yaml:4:16: slurm.max_running: expected an integer from 1 to");
  refused("  requeue: yes\n", "bad.yaml:4:12: slurm.requeue: expected true or false");
  refused("  time: 2h\n", "bad.yaml:4:9: slurm.time: expected a Slurm time limit");
  const Result flag = run_battswarm({"slurm", "tiny.yaml", "--array", "1", "--mem", "4 G"}, dir / "cfg");
  EXPECT_EQ(flag.exit_code, 2);
  EXPECT_TRUE(has(flag.output, "battswarm slurm: --mem: cannot go into an #SBATCH line (got \"4 G\"")) << flag.output;
}

TEST(SlurmTime, MinutesReadAndWrittenAsSlurmDoes) {
  EXPECT_EQ(slurm_time_minutes("90"), 90);
  EXPECT_EQ(slurm_time_minutes("90:30"), 91);  // M:S, seconds round up
  EXPECT_EQ(slurm_time_minutes("2:00:00"), 120);
  EXPECT_EQ(slurm_time_minutes("1-12"), 2160);
  EXPECT_EQ(slurm_time_minutes("1-00:30"), 1470);
  EXPECT_EQ(slurm_time_minutes("1-12:00:00"), 2160);
  EXPECT_EQ(slurm_time_minutes("UNLIMITED"), std::nullopt);
  EXPECT_EQ(slurm_time_minutes("2h"), std::nullopt);
  EXPECT_EQ(slurm_time_text(180), "3:00:00");
  EXPECT_EQ(slurm_time_text(2 * 2160), "3-00:00:00");
}

TEST(SlurmProvenance, RunsInsideAJobRecordItsIds) {
  TempDir dir;
  const Result r = run_battswarm({"run", std::string(BATTSWARM_SOURCE_DIR) + "/configs/paper.yaml", "-o", "run", "--quiet",
                                  "swarm.size=2", "stop.time_limit_s=5"},
                                 dir.path(),
                                 {"/usr/bin/env", "SLURM_JOB_ID=4713", "SLURM_ARRAY_JOB_ID=4711", "SLURM_ARRAY_TASK_ID=2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string p = read_file(dir / "run/provenance.json");
  EXPECT_TRUE(has(p, "\"slurm\": {\n    \"job_id\": \"4713\",\n    \"array_job_id\": \"4711\",\n"
                     "    \"array_task_id\": \"2\"\n  },\n"))
      << p;
  const Result outside = run_battswarm({"run", std::string(BATTSWARM_SOURCE_DIR) + "/configs/paper.yaml", "-o", "run2",
                                        "--quiet", "swarm.size=2", "stop.time_limit_s=5"},
                                       dir.path(), {"/usr/bin/env", "-u", "SLURM_JOB_ID"});
  ASSERT_EQ(outside.exit_code, 0) << outside.output;
  EXPECT_FALSE(has(read_file(dir / "run2/provenance.json"), "\"slurm\"")) << read_file(dir / "run2/provenance.json");
}

}  // namespace
}  // namespace battswarm
