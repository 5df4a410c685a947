// Declared analyses through the real binary: a batch file's analysis: section leaves the runs
// (and resolved.sha256) as they are, and a real batch under a factor that changes the gain by
// design gives a significant factor effect, while two methods the factor does not touch do not.
#include <gtest/gtest.h>

#include "app/batch_files.h"
#include "app/batch_spec.h"
#include "tests/app/app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

const std::string kSweep =
    "base: " BATTSWARM_SOURCE_DIR "/configs/paper.yaml\n"
    "run:\n  stop: {time_limit_s: 1500}\n  swarm: {size: 8}\n"
    "sweep:\n  method: [baseline, null, well]\n  baseline.retreat_below: [0.3, 0.85]\n"
    "seeds: 12\n";

// baseline.retreat_below moves only the baseline's threshold: null's gain over the baseline changes
// with it by design; null's gain over well (neither reads it) cannot
const std::string kAnalysis =
    "analysis:\n"
    "  factor_effects:\n"
    "    - name: by_design\n      treatment: {method: null}\n      reference: {method: baseline}\n"
    "      factor: baseline.retreat_below\n"
    "    - name: untouched\n      treatment: {method: null}\n      reference: {method: well}\n"
    "      factor: baseline.retreat_below\n"
    "  comparisons:\n"
    "    - name: null_beats_baseline\n      treatment: {method: null}\n      reference: {method: baseline}\n"
    "      holds: all\n";

TEST(DeclaredAnalysis, SectionLeavesTheResolvedDigest) {
  TempDir t;
  write_file(t.path() / "with.yaml", kSweep + kAnalysis);
  write_file(t.path() / "without.yaml", kSweep);
  const battswarm::BatchSpec a = load_batch((t.path() / "with.yaml").string()), b = load_batch((t.path() / "without.yaml").string());
  EXPECT_EQ(resolved_digest_text(a), resolved_digest_text(b));
  EXPECT_EQ(manifest_csv(a), manifest_csv(b));
  // and it is read strictly, at its place
  write_file(t.path() / "bad.yaml", kSweep + "analysis:\n  factor_effects:\n    - name: x\n      treatment: {method: null}\n"
                                          "      reference: {method: baseline}\n      factor: arena.size_x\n");
  const Result r = run_battswarm({"check", "bad.yaml"}, t.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.yaml:14:15: x.factor: not a key of this batch (got arena.size_x, expected one of method, "
                          "swarm.size, baseline.retreat_below)"),
            std::string::npos)
      << r.output;
}

TEST(DeclaredAnalysis, FactorEffectByDesignAndItsNullVersion) {
  TempDir t;
  write_file(t.path() / "fe.yaml", kSweep + kAnalysis);
  const Result batch = run_battswarm({"batch", "fe.yaml", "-o", "out", "-j", "2"}, t.path());
  ASSERT_EQ(batch.exit_code, 0) << batch.output;
  const Result report = run_battswarm({"report", "out"}, t.path());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const std::string md = read_file(t.path() / "out" / "report.md");
  // the declared analyses lead, one summary row each, with their stability
  const size_t lead = md.find("## Declared analyses"), stats = md.find("## Statistics per point");
  ASSERT_LT(lead, stats);
  EXPECT_EQ(md.find("## The paper's claims"), std::string::npos);
  EXPECT_NE(md.find("| by_design | all runs | factor effect | changes | "), std::string::npos) << md.substr(lead, 2000);
  EXPECT_NE(md.find("| untouched | all runs | factor effect | no detectable change | "), std::string::npos)
      << md.substr(lead, 2000);
  EXPECT_NE(md.find("| null_beats_baseline | all runs | comparison | holds | "), std::string::npos);
  // each factor effect has its gains per level, the change between them and the interaction test
  const size_t by = md.find("### by_design");
  ASSERT_NE(by, std::string::npos);
  EXPECT_NE(md.find("| 0.3 → 0.85 | ", by), std::string::npos);
  EXPECT_NE(md.find("Interaction (log η′ ~ side × baseline.retreat_below): F(1, 44) = ", by), std::string::npos);
  // the one-factor batch's own report has the per-level gain table
  EXPECT_NE(md.find("## Gain over the baseline per level of baseline.retreat_below"), std::string::npos);
  // the same analysis from a separate file, and a bad one refused at its place
  write_file(t.path() / "a.yaml", kAnalysis);
  const Result again = run_battswarm({"report", "out", "--analysis", "a.yaml"}, t.path());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_file(t.path() / "out" / "report.md").find("| by_design | all runs | factor effect | changes | ") == std::string::npos,
            false);
  write_file(t.path() / "b.yaml", "analysis:\n  factor_effects:\n    - name: x\n      treatment: {method: nul}\n"
                                "      reference: {method: baseline}\n      factor: baseline.retreat_below\n");
  const Result bad = run_battswarm({"report", "out", "--analysis", "b.yaml"}, t.path());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.output, "battswarm report: b.yaml:4:27: x.treatment.method: no run of this batch has this value (got \"nul\", "
                        "expected one of baseline, null, well)\n");
}

}  // namespace
}  // namespace battswarm
