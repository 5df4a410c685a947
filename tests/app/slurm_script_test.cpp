// The Slurm array script without a Slurm: its worst-case time limit, its text, and `merge`
// naming the unfinished shards with their resubmit commands (tasks run by hand, as Slurm would).
// The same script on a real Slurm: tests/slurm/live_test.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <iterator>

#include "sim/message_text.h"

#include "app/batch_files.h"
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
  EXPECT_NEAR(c16 - overhead, 16 * 5000 / 1.2e6, 1e-9);  // planar: 1.2M robot-ticks/s per core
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
  EXPECT_EQ(slurm_resubmit_command("/shared/out/fig1/slurm.sbatch", "7").text(),
            "sbatch --array=7 /shared/out/fig1/slurm.sbatch");
  EXPECT_EQ(shell_word("it's here", "x").text(), "'it'\\''s here'");
}

// Hostile strings for the encoders: each context must refuse or carry them exactly.
const std::vector<std::string> kHostile = {
    "a\nb", "a\rb", "a\tb", std::string("a\x01", 2) + "b", "a\x7f" "b", "it's", "say \"hi\"", "$(touch X)", "`touch X`",
    "a;b", "a b", "100%", "a#b", "caf\xc3\xa9", "\xc2\x9b" "31m", "\xff\xfe", "~root", "-n", "*", "a\\b", "${HOME}", "",
};

bool has_control_byte(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

TEST(SlurmEncoders, SbatchValueTakesOnlyItsConservativeSet) {
  for (const char* good : {"/shared/out/fig1", "0:06:00", "1-12:00:00", "a,b=c+d-e.f_g", "UNLIMITED"})
    EXPECT_EQ(sbatch_value(good, "x").text(), good);
  for (const std::string& bad : kHostile) {
    try {
      sbatch_value(bad, "the output folder (-o)");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const ScriptRefused& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_FALSE(has_control_byte(what)) << what;
      EXPECT_NE(what.find("the output folder (-o) cannot go into an #SBATCH line (got \""), std::string::npos) << what;
    }
  }
  EXPECT_EQ(sbatch_value(32).text(), "32");
}

TEST(SlurmEncoders, CommentTextRefusesLineBreaksAndControlBytes) {
  for (const char* good : {"0:06:00 (estimated; worst case 4 s)", "a#b $(x) `y` 'z' 100%", "caf\xc3\xa9"})
    EXPECT_EQ(comment_text(good, "x").text(), good);
  for (const char* bad : {"a\nb", "a\rb", "a\tb", "a\x01", "a\x7f", "\xc2\x9b", "\xff", "\xe2\x82"})
    EXPECT_THROW(comment_text(bad, "the note"), ScriptRefused) << bad;
}

// bash itself reads each shell word back: it must give exactly the string, and run nothing
TEST(SlurmEncoders, ShellWordIsReadBackByBashAsExactlyTheString) {
  TempDir dir;
  std::vector<std::string> carried;
  std::string script = "set -eu\ncd " + shell_word(dir.path().string(), "x").text() + "\n";
  for (const std::string& s : kHostile) {
    bool refused = false;
    try {
      const ShellWord w = shell_word(s, "the batch file");
      script += "printf '%s\\0' " + w.text() + " >> out\n";
      carried.push_back(s);
    } catch (const ScriptRefused& e) {
      refused = true;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("the batch file cannot go into a shell line"), std::string::npos) << e.what();
    }
    // control bytes, C1 controls and invalid UTF-8 are refused; everything else is carried
    const bool control = has_control_byte(s) || s.find("\xc2\x9b") != std::string::npos || s == "\xff\xfe";
    EXPECT_EQ(refused, control) << message_text(s);
  }
  // a whole printed line too: sbatch --array=K PATH with a hostile path
  script += slurm_resubmit_command("/x/a'b $(touch X);c/slurm.sbatch", "3").text() + "\n";
  write_file(dir / "run.sh", "sbatch() { printf '%s\\0' \"$@\" >> out; }\n" + script);
  ASSERT_EQ(std::system(("bash " + (dir / "run.sh").string()).c_str()), 0) << script;
  std::vector<std::string> got;
  const std::string out = read_file(dir / "out");
  for (size_t at = 0; at < out.size();) {
    const size_t end = out.find('\0', at);
    got.push_back(out.substr(at, end - at));
    at = end + 1;
  }
  carried.push_back("--array=3");
  carried.push_back("/x/a'b $(touch X);c/slurm.sbatch");
  EXPECT_EQ(got, carried);
  EXPECT_FALSE(fs::exists(dir / "X"));
  EXPECT_EQ(ShellLine::command({shell_word("a b", "x"), shell_word("c", "x")}).text(), "'a b' c");
}

TEST(SlurmEncoders, EveryScriptInputIsEncodedForItsContext) {
  SlurmScript s;
  s.binary = "/opt/b $(touch X)/battswarm";
  s.batch_file = "/shared/a'b $(touch X);c/b.yaml";
  s.out_dir = "/shared/out/fig1";
  s.batch_name = "fig1";
  s.time_limit = "0:06:00";
  s.time_note = "0:06:00 (estimated)";
  const std::string text = slurm_script_text(s);
  EXPECT_NE(text.find("exec '/opt/b $(touch X)/battswarm' batch '/shared/a'\\''b $(touch X);c/b.yaml' -o "), std::string::npos)
      << text;
  for (const std::string& bad : {std::string("/shared/out dir"), std::string("/shared/x\ntouch PWNED\n#"),
                                 std::string("/shared/x%j"), std::string("/shared/x#y"), std::string("/shared/caf\xc3\xa9")}) {
    SlurmScript b = s;
    b.out_dir = bad;
    EXPECT_THROW(slurm_script_text(b), ScriptRefused) << bad;
  }
  for (const std::string& bad : {std::string("/opt/x\ny"), std::string("/opt/\x01")}) {
    SlurmScript b = s;
    b.binary = bad;
    EXPECT_THROW(slurm_script_text(b), ScriptRefused) << bad;
    b = s;
    b.batch_file = bad;
    EXPECT_THROW(slurm_script_text(b), ScriptRefused) << bad;
  }
  SlurmScript b = s;
  b.time_note = "x\n#SBATCH --output=/etc/passwd";
  EXPECT_THROW(slurm_script_text(b), ScriptRefused);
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
  // 3 tiny runs (a few s) plus the 120 s grace signal on top: 2 x (worst + 60) + 60 s, in minutes
  EXPECT_NE(script.find("#SBATCH --time=0:04:00\n"), std::string::npos) << script;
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
  EXPECT_NE(m.output.find("shard 1: not started: " + out +
                          "/shard-1 has no jobs.log (its task never ran, or refused to start); 3 runs\n"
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
  // the digest `batch` writes (app/batch_files.h), by hand where this build's batch does not yet
  if (!fs::exists(dir / "s0" / kResolvedFile))
    write_file(dir / "s0" / kResolvedFile, resolved_digest_text(load_batch((dir / "cfg/tiny.yaml").string())));
  const Result m = run_battswarm({"merge", "s0", "-o", "merged"}, dir.path());
  EXPECT_EQ(m.exit_code, 1) << m.output;
  EXPECT_NE(m.output.find("runs not done (no slurm.sbatch beside the shards, so no resubmit command):\n"
                          "  method=null,swarm.size=2,seed=1: missing\n"),
            std::string::npos)
      << m.output;
  EXPECT_NE(m.output.find("  method=baseline,swarm.size=4,seed=1: missing\n"), std::string::npos) << m.output;
  EXPECT_EQ(m.output.find("method=null,swarm.size=2,seed=0: missing"), std::string::npos) << m.output;  // shard 0 ran it
}

// Every file under `root`, with its bytes: what a command left behind.
std::vector<std::pair<std::string, std::string>> everything(const fs::path& root) { return tree_files(root, {}); }

TEST_F(SlurmArray, AStringThatCannotGoIntoTheScriptIsRefusedWithOneLine) {
  for (const std::string& out : {std::string("x\ntouch ") + (dir / "PWNED").string() + "\n#", std::string("x\rdone"),
                                 std::string("out dir"), std::string("x%j"), std::string("x#y"), std::string("a'b"),
                                 std::string("$(touch X)"), std::string("caf\xc3\xa9")}) {
    const auto before = everything(dir.path());
    const Result r = run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-o", "../" + out}, dir / "cfg");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find("battswarm slurm: the output folder (-o) cannot go into an #SBATCH line (got \""),
              std::string::npos)
        << r.output;
    EXPECT_EQ(everything(dir.path()), before) << "wrote something for -o " << message_text(out);
  }
  // a batch file whose name holds a line break, through the default out/<stem>
  write_file(dir / "cfg" / "x\ntouch PWNED\n#.yaml", read_file(dir / "cfg/tiny.yaml"));
  const Result r = run_battswarm({"slurm", "x\ntouch PWNED\n#.yaml", "--array", "2"}, dir / "cfg");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir / "cfg/out"));
  // folders slurm must not write into: a run's, a project's, /
  ASSERT_EQ(run_battswarm({"run", "base.yaml", "-o", "../a_run"}, dir / "cfg").exit_code, 0);
  const auto run_before = everything(dir / "a_run");
  for (const std::string& out : {(dir / "a_run").string(), (dir / "cfg").string(), std::string("/")}) {
    const Result o = run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-o", out}, dir / "cfg");
    EXPECT_EQ(o.exit_code, 2) << o.output;
    EXPECT_NE(o.output.find(": the folder is not empty and holds no batch"), std::string::npos) << o.output;
  }
  EXPECT_EQ(everything(dir / "a_run"), run_before);
  EXPECT_FALSE(fs::exists("/slurm.sbatch"));
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
}

TEST_F(SlurmArray, HostileButAllowedPathsRunExactlyTheShard) {
  // the batch file and its base under a folder whose name a shell would run, given relative
  const std::string hostile = "a'b $(touch X);c `touch X` \"d\" #e %f caf\xc3\xa9";
  write_file(dir / hostile / "base.yaml", read_file(dir / "cfg/base.yaml"));
  write_file(dir / hostile / "tiny.yaml", read_file(dir / "cfg/tiny.yaml"));
  const Result s = run_battswarm({"slurm", "tiny.yaml", "--array", "3", "-j", "1", "-o", "../cluster"}, dir / hostile);
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const fs::path script = dir / "cluster/slurm.sbatch";
  ASSERT_EQ(std::system(("bash -n '" + script.string() + "'").c_str()), 0) << read_file(script);
  // every printed line is one line bash parses
  for (const char* label : {"submit:   ", "resubmit: ", "then:     "}) {
    const size_t at = s.output.find(label);
    ASSERT_NE(at, std::string::npos) << s.output;
    const std::string line = s.output.substr(at + strlen(label), s.output.find('\n', at) - at - strlen(label));
    write_file(dir / "line.sh", line + "\n");
    EXPECT_EQ(std::system(("bash -n '" + (dir / "line.sh").string() + "'").c_str()), 0) << line;
  }
  const auto before = everything(dir.path());
  // task 0 as Slurm starts it, from another folder, with a CPU count of its own
  const std::string cmd = "cd '" + (dir / "elsewhere").string() + "' && SLURM_ARRAY_TASK_ID=0 SLURM_CPUS_PER_TASK=2 bash '" +
                          script.string() + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  // exactly the shard folder changed: its runs 0, 3, 6 were added, nothing else anywhere
  auto after = everything(dir.path());
  std::vector<std::pair<std::string, std::string>> added, removed;
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(added));
  std::set_difference(before.begin(), before.end(), after.begin(), after.end(), std::back_inserter(removed));
  EXPECT_TRUE(removed.empty()) << removed.front().first;
  for (const auto& [path, bytes] : added) EXPECT_TRUE(path.starts_with("cluster/shard-0/")) << path;
  EXPECT_TRUE(fs::is_directory(dir / "cluster/shard-0/runs/method=null,swarm.size=4,seed=1"));
  EXPECT_NE(read_file(dir / "cluster/shard-0/jobs.log").find("batch start: 3 runs to do"), std::string::npos);
  for (const auto& e : fs::recursive_directory_iterator(dir.path())) EXPECT_NE(e.path().filename(), "X") << e.path();
  EXPECT_FALSE(fs::exists(fs::current_path() / "X"));
}

TEST_F(SlurmArray, ATaskRunsWhatWasSubmittedOrRefuses) {
  ASSERT_EQ(run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-j", "1", "-o", "../cluster"}, dir / "cfg").exit_code, 0);
  // the submitted resolved configs sit in each task's shard folder before it runs
  EXPECT_EQ(read_file(dir / "cluster/shard-1/configs/000001.yaml").empty(), false);
  EXPECT_FALSE(read_file(dir / "cluster/resolved.sha256").empty());
  // a hostile task id runs nothing
  for (const char* id : {"0;touch X", "$(touch X)", "../x", "01", "2", "-1", ""}) {
    const std::string cmd = "cd '" + (dir / "elsewhere").string() + "' && SLURM_ARRAY_TASK_ID=" +
                            shell_word(id, "x").text() + " bash '" + (dir / "cluster/slurm.sbatch").string() + "' 2>/dev/null";
    EXPECT_NE(std::system(cmd.c_str()), 0) << id;
  }
  EXPECT_FALSE(fs::exists(dir / "elsewhere/X"));
  EXPECT_FALSE(fs::exists(dir / "cluster/shard-0/jobs.log"));
  // the base edited after submission: the task refuses, having run nothing
  write_file(dir / "cfg/base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 31}\n");
  EXPECT_NE(run_task(0), 0);
  EXPECT_FALSE(fs::exists(dir / "cluster/shard-0/jobs.log"));
  EXPECT_TRUE(!fs::exists(dir / "cluster/shard-0/runs") || fs::is_empty(dir / "cluster/shard-0/runs"));
  // so does one whose batch file was edited
  write_file(dir / "cfg/base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 30}\n");
  write_file(dir / "cfg/tiny.yaml", read_file(dir / "cfg/tiny.yaml") + "# edited\n");
  EXPECT_NE(run_task(1), 0);
  EXPECT_FALSE(fs::exists(dir / "cluster/shard-1/jobs.log"));
  // slurm again with the edit is refused too: the folder holds the batch as submitted
  const Result again = run_battswarm({"slurm", "tiny.yaml", "--array", "2", "-o", "../cluster"}, dir / "cfg");
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("the folder holds a different batch"), std::string::npos) << again.output;
}

}  // namespace
}  // namespace battswarm
