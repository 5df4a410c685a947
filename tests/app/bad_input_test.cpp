// Bad input through the real binary: each case writes its files, runs one command and
// asserts the exit code (2) and the one-line message naming file, line, column and key.
#include <gtest/gtest.h>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

struct BadInput {
  const char* name;
  const char* file;                // written as x.yaml ("" = no file)
  std::vector<std::string> args;   // after the binary; run in the temp folder
  const char* expected;            // a part of the output
  int exit_code = 2;
};

class BadInputCommand : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCommand, ExitsWithCodeAndMessage) {
  const BadInput& c = GetParam();
  TempDir dir;
  write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 30}\n");
  if (*c.file) write_file(dir / "x.yaml", c.file);
  const Result r = run_battswarm(c.args, dir.path());
  EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << "got: " << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing may run on bad input";
}

const BadInput kCases[] = {
    {"syntax", "swarm: {size: 4\n", {"check", "x.yaml"}, "x.yaml:2:1: YAML syntax error"},
    {"tab_indent", "swarm:\n\tsize: 4\n", {"check", "x.yaml"}, "x.yaml:2:6: YAML syntax error"},
    {"unknown_top", "swarms: {}\n", {"check", "x.yaml"}, "x.yaml:1:1: swarms: unknown key"},
    {"unknown_nested", "robot:\n  sped: 1\n", {"check", "x.yaml"}, "x.yaml:2:3: robot.sped: unknown key"},
    {"wrong_type", "swarm:\n  size: abc\n", {"check", "x.yaml"}, "x.yaml:2:9: swarm.size: expected an integer (got \"abc\")"},
    {"float_for_int", "physics: {substeps: 2.5}\n", {"check", "x.yaml"}, "x.yaml:1:21: physics.substeps: expected an integer (got 2.5)"},
    {"list_for_scalar", "method: [null]\n", {"check", "x.yaml"}, "x.yaml:1:9: method: expected a string (got a list)"},
    {"negative_size", "swarm: {size: -4}\n", {"check", "x.yaml"}, "x.yaml:1:15: swarm.size: out of range (got -4"},
    {"el_plus_c", "adaptive: {EL_init: 0.7, C_init: 0.4}\n", {"check", "x.yaml"}, "x.yaml:1:34: adaptive.C_init: EL_init + C_init exceeds a full battery (got 0.7 + 0.4"},
    {"nest_outside", "arena: {nest_center: {x: 11.8, y: 3}}\n", {"check", "x.yaml"}, "x.yaml:1:22: arena.nest_center: the nest is not inside the arena"},
    {"too_many_robots", "swarm: {size: 3000}\n", {"check", "x.yaml"}, "x.yaml:1:15: swarm.size: more robots than fit in the arena"},
    {"unknown_method", "method: smart\n", {"check", "x.yaml"}, "x.yaml:1:9: method: unknown name (got \"smart\""},
    {"missing_file", "", {"check", "nope.yaml"}, "nope.yaml:1:1: cannot open the file (No such file or directory)"},
    {"unknown_option", "", {"check", "base.yaml", "--", "x"}, "unknown option '--'"},
    {"empty_file", "\n", {"check", "x.yaml"}, "x.yaml:1:1: the file is empty"},
    {"empty_yaml", "# nothing here\n", {"check", "x.yaml"}, "x.yaml:1:1: the file is empty"},
    {"folder_as_config", "", {"check", "."}, ".:1:1: cannot open the file (it is a folder)"},
    {"override_unknown", "", {"show", "base.yaml", "swarm.sise=64"}, "<override>:1:1: swarm.sise: unknown key"},
    {"override_bad_value", "", {"show", "base.yaml", "method=null", "seed=-3"}, "<override>:2:6: seed: expected a non-negative integer (got -3)"},
    {"override_out_of_range", "", {"run", "base.yaml", "-o", "out", "energy.p=2"}, "<override>:1:10: energy.p: out of range (got 2"},
    {"override_contradiction", "", {"run", "base.yaml", "-o", "out", "labella.P_min=0.04"}, "<override>:1:15: labella.P_min: P_init outside [P_min, P_max]"},
    {"override_frames", "", {"check", "base.yaml", "render.frames_at_s=[10,40]"}, "<override>:1:20: render.frames_at_s: a still after the end"},
    {"batch_sweep_unknown", "base: base.yaml\nsweep:\n  swarm.sizes: [2, 4]\n", {"batch", "x.yaml", "-o", "out"}, "x.yaml:3:3: swarm.sizes: unknown key"},
    {"batch_zip_mismatch", "base: base.yaml\nsweep:\n  zip: {adaptive.EL_init: [0.2, 0.3], adaptive.C_init: [0.5, 0.4, 0.3]}\n", {"batch", "x.yaml", "-o", "out"}, "x.yaml:3:56: sweep.zip.adaptive.C_init: zipped lists differ in length (got 3, expected 2"},
    {"batch_bad_seeds", "base: base.yaml\nseeds: -1\n", {"batch", "x.yaml", "-o", "out"}, "x.yaml:2:8: seeds: expected a count or a list"},
    {"batch_unknown_key", "base: base.yaml\nseed: 3\n", {"batch", "x.yaml", "-o", "out"}, "x.yaml:2:1: seed: unknown batch key"},
    {"batch_missing_base", "base: paper.yml\n", {"check", "x.yaml"}, "x.yaml:1:7: base: no such run config file"},
    {"batch_swept_contradiction", "base: base.yaml\nsweep:\n  swarm.size: [4, 4000]\n", {"batch", "x.yaml", "-o", "out"}, "x.yaml:3:19: swarm.size: more robots than fit in the arena (got 4000"},
    {"batch_bad_shard", "base: base.yaml\n", {"batch", "x.yaml", "-o", "out", "--shard", "2/2"}, "--shard: bad shard (got \"2/2\", expected K/N with 0 <= K < N)"},
    {"batch_bad_jobs", "base: base.yaml\n", {"batch", "x.yaml", "-o", "out", "-j", "0"}, "-j: expected a number of workers >= 1 (got \"0\")"},
    {"batch_overrides", "base: base.yaml\n", {"check", "x.yaml", "seed=1"}, "overrides apply to run configs, not to a batch"},
    {"slurm_bad_array", "base: base.yaml\n", {"slurm", "x.yaml", "--array", "zero"}, "--array: expected an integer >= 1 (got \"zero\")"},
    {"merge_not_batch", "", {"merge", "-o", "out2", "."}, ".: not a batch folder (expected batch.yaml and manifest.csv)"},
};

INSTANTIATE_TEST_SUITE_P(Table, BadInputCommand, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(GoodInput, CheckAndShowAcceptAndShowRoundTrips) {
  TempDir dir;
  write_file(dir / "base.yaml", "swarm: {size: 4}\n");
  const Result ok = run_battswarm({"check", "base.yaml", "method=null"}, dir.path());
  EXPECT_EQ(ok.exit_code, 0);
  EXPECT_EQ(ok.output, "ok: base.yaml\n");
  const Result shown = run_battswarm({"show", "base.yaml", "method=null", "swarm.size=64"}, dir.path());
  ASSERT_EQ(shown.exit_code, 0) << shown.output;
  EXPECT_NE(shown.output.find("method: \"null\"\n"), std::string::npos);
  EXPECT_NE(shown.output.find("  size: 64\n"), std::string::npos);
  write_file(dir / "shown.yaml", shown.output);
  const Result again = run_battswarm({"show", "shown.yaml"}, dir.path());
  EXPECT_EQ(again.output, shown.output);
}

}  // namespace
}  // namespace battswarm
