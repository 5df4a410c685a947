// The report: claims judged on synthetic batches built to make each claim hold, fail, or lack
// the methods it needs; the Markdown file carries the numbers and counts.
#include "analysis/report.h"

#include <cmath>
#include <filesystem>

#include <fstream>

#include <gtest/gtest.h>

#include "analysis/figures.h"
#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

std::vector<Claim> claims_of(const testing::BatchSpec& spec) {
  const std::string dir = testing::temp_dir("claims");
  write_batch(dir, spec);
  return evaluate_claims(aggregate(load_batch(dir)));
}

testing::BatchSpec paper_spec() {
  testing::BatchSpec spec;
  spec.methods = testing::kAllMethods;
  spec.sizes = testing::kPaperSizes;
  spec.seeds = 6;
  spec.eta_prime = testing::paper_like;
  return spec;
}

const Group& point(const std::vector<Group>& gs, const std::string& m, long long size) {
  for (const auto& g : gs)
    if (g.key.method == m && g.key.swarm_size == size) return g;
  throw std::runtime_error("no point " + m);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Claims, PaperLikeDataHoldsAll) {
  const auto cs = claims_of(paper_spec());
  ASSERT_EQ(cs.size(), 4u);
  for (const Claim& c : cs) EXPECT_EQ(c.verdict, Verdict::Holds) << c.id << ": " << c.reason;
  EXPECT_TRUE(has(cs[0].reason, "24 comparisons: 24 significantly for, 0 not detectably different, 0 significantly against"))
      << cs[0].reason;
  EXPECT_TRUE(has(cs[1].reason, "null significantly best (above both others) at 8 of 8 sizes")) << cs[1].reason;
  EXPECT_TRUE(has(cs[2].reason, "gain in [2, 3] at 8 of 8 sizes")) << cs[2].reason;
  EXPECT_TRUE(has(cs[2].reason, "(shrinks)")) << cs[2].reason;
  EXPECT_TRUE(has(cs[3].reason, "16 comparisons: 16 significantly for")) << cs[3].reason;
}

// clear effects in both directions and none at all, so each comparison's group is known
testing::BatchSpec failing_spec() {
  testing::BatchSpec spec = paper_spec();
  spec.eta_prime = [](const std::string& m, int s) {
    if (m == "baseline" || m == "ill" || m == "liu") return 1.0;
    if (m == "well") return s >= 64 ? 0.5 : 1.6;  // below the baseline from 64 robots on
    if (m == "null") return s <= 16 ? 1.3 : 2.0;  // beaten by Well up to 16 robots
    if (m == "labella") return 2.0;               // Labella is better without the method
    if (m == "labella+null") return 1.0;
    if (m == "liu+null") return 2.0;
    return 1.0;
  };
  return spec;
}

TEST(Claims, CountsComparisonsInThreeGroups) {
  const std::string dir = testing::temp_dir("fail");
  write_batch(dir, failing_spec());
  const auto groups = aggregate(load_batch(dir));
  const auto cs = evaluate_claims(groups);
  // claim 1: Well for at 2..32 and against from 64; Null for everywhere; Ill equals the baseline
  EXPECT_EQ(cs[0].verdict, Verdict::DoesNotHold);
  EXPECT_EQ(cs[0].counts.n_for, 5 + 8);
  EXPECT_EQ(cs[0].counts.n_none, 8);
  EXPECT_EQ(cs[0].counts.n_against, 3);
  EXPECT_TRUE(has(cs[0].reason, "3 significantly against (well at 64, well at 128, well at 256)")) << cs[0].reason;
  // the family is Holm-corrected as one: recompute a comparison and its adjusted p here
  ASSERT_EQ(cs[0].comparisons.size(), 24u);
  std::vector<double> raw;
  for (const auto& c : cs[0].comparisons) raw.push_back(c.welch.p);
  const std::vector<double> adjusted = holm(raw);
  const Comparison& w64 = cs[0].comparisons[3 * 5];  // sizes 2..32 come first, well first at each
  ASSERT_EQ(w64.label, "well at 64");
  const Group &well = point(groups, "well", 64), &base = point(groups, "baseline", 64);
  const TestResult t = welch_t_test(well.samples.at("eta_prime").values, base.samples.at("eta_prime").values);
  EXPECT_DOUBLE_EQ(w64.welch.p, t.p);
  EXPECT_DOUBLE_EQ(w64.p_holm, adjusted[15]);
  EXPECT_LT(w64.p_holm, 0.05);
  EXPECT_DOUBLE_EQ(w64.ratio, well.stats.at("eta_prime").mean / base.stats.at("eta_prime").mean);
  EXPECT_LT(w64.ratio_ci.low, w64.ratio);
  EXPECT_GT(w64.ratio_ci.high, w64.ratio);
  EXPECT_EQ(w64.pairs, 6);  // seeds 1..6 in both points
  EXPECT_EQ(w64.direction, Direction::Against);
  // claim 2: null beaten by Well at 2..16, best from 32 on: 4 of 8 is not most sizes
  EXPECT_EQ(cs[1].verdict, Verdict::DoesNotHold);
  EXPECT_TRUE(has(cs[1].reason, "at 4 of 8 sizes (32, 64, 128, 256)")) << cs[1].reason;
  EXPECT_TRUE(has(cs[1].reason, "significantly beaten at 4 (null vs well at 2, null vs well at 4")) << cs[1].reason;
  // claim 3: the best gain is 1.6 up to 16 robots (below 2), then 2.0: it grows
  EXPECT_EQ(cs[2].verdict, Verdict::DoesNotHold);
  EXPECT_TRUE(has(cs[2].reason, "significantly outside at 4 (2, 4, 8, 16)")) << cs[2].reason;
  EXPECT_TRUE(has(cs[2].reason, "(grows)")) << cs[2].reason;
  // claim 4: Labella is worse with the method, Liu better
  EXPECT_EQ(cs[3].verdict, Verdict::DoesNotHold);
  EXPECT_EQ(cs[3].counts.n_for, 8);
  EXPECT_EQ(cs[3].counts.n_against, 8);
  EXPECT_TRUE(has(cs[3].evidence, "| labella at 2 |")) << cs[3].evidence;
}

TEST(Claims, LossesThatAreNotSignificantAreSaidSo) {
  // the case: with the method Labella and Liu lose a little at 2 and 4 robots, within the noise
  testing::BatchSpec spec = paper_spec();
  spec.methods = {"labella", "labella+null", "liu", "liu+null"};
  spec.seeds = 10;
  spec.eta_prime = [](const std::string& m, int s) {
    const bool with = m.find("+null") != std::string::npos;
    return with ? (s <= 4 ? 0.99 : 1.5) : 1.0;
  };
  const auto cs = claims_of(spec);
  EXPECT_EQ(cs[3].verdict, Verdict::DoesNotHold);
  EXPECT_TRUE(has(cs[3].reason, "12 significantly for, 4 not detectably different (labella at 2, liu at 2, labella at 4, "
                                "liu at 4), 0 significantly against"))
      << cs[3].reason << cs[3].evidence;
}

TEST(Claims, PairedTestDisagreementIsFlagged) {
  // a 4% gain hidden by seed-to-seed spread that all methods share: Welch sees no difference,
  // the signed-rank test on pairs by seed does
  testing::BatchSpec spec;
  spec.methods = {"labella", "labella+null", "liu", "liu+null"};
  spec.sizes = {16};
  spec.seeds = 10;
  spec.spread = 0.4;
  spec.seed_shared = 0.98;
  spec.eta_prime = [](const std::string& m, int) { return m.find("+null") != std::string::npos ? 1.04 : 1.0; };
  const auto cs = claims_of(spec);
  const Comparison& c = cs[3].comparisons[0];
  EXPECT_EQ(c.direction, Direction::None) << c.p_holm;
  EXPECT_EQ(c.direction_wilcoxon, Direction::For) << c.p_holm_wilcoxon;
  EXPECT_TRUE(c.tests_disagree());
  EXPECT_TRUE(has(cs[3].reason, "Mann-Whitney U or Wilcoxon classify 2 of 2 differently: labella at 16, liu at 16")) << cs[3].reason;
  EXPECT_TRUE(has(cs[3].evidence, "no difference (MWU/Wilcoxon differ)")) << cs[3].evidence;
}

TEST(Claims, GainBelowTwoFailsClaim3) {
  testing::BatchSpec spec = paper_spec();
  spec.methods = {"baseline", "well", "ill", "null"};
  // gain from 1.9x down to 1.2x: shrinks, but not 2-3x
  spec.eta_prime = [](const std::string& m, int s) {
    const double l = std::log2(double(s));
    return m == "baseline" ? 1.0 : (m == "null" ? 2.0 - 0.1 * l : 1.1);
  };
  const auto cs = claims_of(spec);
  EXPECT_EQ(cs[2].verdict, Verdict::DoesNotHold);
  EXPECT_TRUE(has(cs[2].reason, "(shrinks)")) << cs[2].reason;
  EXPECT_TRUE(has(cs[2].reason, "gain in [2, 3] at 0 of 8 sizes")) << cs[2].reason;
  EXPECT_EQ(cs[2].counts.n_for, 0);
  EXPECT_GE(cs[2].counts.n_against, 6);  // 1.9x and 1.8x may be within the noise of 2
  EXPECT_EQ(cs[3].verdict, Verdict::CannotJudge);
}

TEST(Claims, MissingMethodsCannotBeJudged) {
  testing::BatchSpec spec = paper_spec();
  spec.methods = {"null", "labella", "labella+null"};
  const auto cs = claims_of(spec);
  for (const Claim& c : cs) EXPECT_EQ(c.verdict, Verdict::CannotJudge) << c.id;
  EXPECT_TRUE(has(cs[0].reason, "missing methods: baseline, well, ill")) << cs[0].reason;
  EXPECT_TRUE(has(cs[3].reason, "missing methods: liu, liu+null")) << cs[3].reason;
  // the labella comparisons that exist are still made and counted
  EXPECT_TRUE(has(cs[3].reason, "8 comparisons: 8 significantly for")) << cs[3].reason;
}

// At equal work a point whose runs never reached the count has no value: the comparisons it
// would enter are listed as not testable, and a claim that needs them cannot hold.
TEST(Claims, ComparisonsThatCannotBeMadeAreListedAndKeepAClaimFromHolding) {
  testing::BatchSpec spec = paper_spec();
  spec.resources = [](const std::string& m, int s, const std::vector<std::string>&) {
    const bool quits = s == 4 && (m == "well" || m == "ill" || m == "null");
    return quits ? 60.0 : 118.0;  // +- 10: below 100 at every seed, or at least 108
  };
  const std::string dir = testing::temp_dir("untestable");
  write_batch(dir, spec);
  const auto groups = aggregate(load_batch(dir));
  const auto full = evaluate_claims(groups);
  for (const Claim& c : full) EXPECT_TRUE(c.untestable.empty()) << c.id << ": " << c.reason;
  const auto ew = evaluate_claims(groups, "eta_prime_equal_work");
  // claim 1: 21 comparisons made, the three adaptive variants at 4 robots not
  EXPECT_EQ(ew[0].comparisons.size(), 21u);
  EXPECT_EQ(ew[0].untestable, (std::vector<std::string>{"well at 4 (no well run has a value)",
                                                       "ill at 4 (no ill run has a value)",
                                                       "null at 4 (no null run has a value)"}));
  EXPECT_TRUE(has(ew[0].reason, "; not testable: 3 comparisons (well at 4 (no well run has a value), ill at 4"))
      << ew[0].reason;
  EXPECT_NE(ew[0].verdict, Verdict::Holds);
  // ...and had every comparison made been for, the verdict is "cannot be judged", not "holds"
  EXPECT_EQ(ew[0].verdict, ew[0].counts.n_for == ew[0].counts.total() ? Verdict::CannotJudge : Verdict::DoesNotHold)
      << ew[0].reason;
  // claim 2: the size counts among "most sizes" but cannot be counted for null
  EXPECT_EQ(ew[1].untestable, std::vector<std::string>{"4 (no well, ill, null run has a value)"});
  EXPECT_TRUE(has(ew[1].reason, " of 8 sizes")) << ew[1].reason;
  // claim 3: no adaptive variant has a value at 4
  EXPECT_EQ(ew[2].untestable, std::vector<std::string>{"4 (no well, ill, null run has a value)"});
  // claim 4 does not involve the adaptive variants alone: all of its comparisons are made
  EXPECT_TRUE(ew[3].untestable.empty()) << ew[3].reason;
  EXPECT_EQ(ew[3].comparisons.size(), 16u);

  // the rule on its own: claim 4 holds on the full run; drop labella's values at 2 robots and it
  // can no longer hold, though every comparison made is still for
  ASSERT_EQ(full[3].verdict, Verdict::Holds) << full[3].reason;
  std::vector<Group> thinned = groups;
  for (Group& g : thinned)
    if (g.key.method == "labella" && g.key.swarm_size == 2) g.stats.at("eta_prime").n = 0;
  const Claim c4 = evaluate_claims(thinned)[3];
  EXPECT_EQ(c4.verdict, Verdict::CannotJudge) << c4.reason;
  EXPECT_EQ(c4.counts.n_for, 15);
  EXPECT_TRUE(has(c4.reason, "15 comparisons: 15 significantly for")) << c4.reason;
  EXPECT_TRUE(has(c4.reason, "not testable: 1 comparison (labella at 2 (no labella run has a value))")) << c4.reason;
  // a method with no value at any size is named once, not at every size
  for (Group& g : thinned)
    if (g.key.method == "liu") g.stats.at("eta_prime").n = 0;
  const Claim none = evaluate_claims(thinned)[3];
  EXPECT_EQ(none.verdict, Verdict::CannotJudge) << none.reason;
  EXPECT_EQ(none.reason.rfind("no run with a value: liu; 7 comparisons: 7 significantly for", 0), 0u) << none.reason;
  EXPECT_EQ(none.untestable, std::vector<std::string>{"labella at 2 (no labella run has a value)"}) << none.reason;
}

// the batch folder's batch.yaml declares the paper's claims, as the paper's batch files do
void declare_paper_claims(const std::string& dir) {
  std::ofstream(dir + "/batch.yaml") << "base: paper.yaml\nanalysis:\n  include: [paper_claims]\n";
}

TEST(Report, WithoutADeclarationOneAutomaticTable) {
  const std::string dir = testing::temp_dir("auto");
  write_batch(dir, paper_spec());
  const std::string md = testing::read_file(write_report(dir));
  EXPECT_EQ(md.find("## The paper's claims"), std::string::npos);
  EXPECT_EQ(md.find("Claim 1"), std::string::npos);
  const size_t at = md.find("## Each method against the baseline");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(at, md.find("## Statistics per point"));
  // one row per method and size where both ran: 3 adaptive variants + labella, liu and their
  // +null forms, at 8 sizes
  const std::string table = md.substr(at, md.find("## Statistics per point") - at);
  EXPECT_EQ(testing::count_of(table, "| null vs baseline at "), 8);
  EXPECT_NE(table.find(" comparisons: "), std::string::npos);
  // --analysis FILE gives the paper's claims to the same folder
  std::ofstream(dir + "/claims.yaml") << "include: [paper_claims]\n";
  const std::string with = testing::read_file(write_report(dir, dir + "/claims.yaml"));
  EXPECT_NE(with.find("## The paper's claims"), std::string::npos);
  EXPECT_EQ(with.find("## Each method against the baseline"), std::string::npos);
}

TEST(Report, BatchReportCarriesNumbersAndCounts) {
  const std::string dir = testing::temp_dir("report");
  testing::BatchSpec spec = paper_spec();
  spec.failed = {0, 1};
  spec.left_out = {7};
  write_batch(dir, spec);
  declare_paper_claims(dir);
  const std::string path = write_report(dir);
  EXPECT_EQ(path, dir + "/report.md");
  const std::string md = testing::read_file(path);
  EXPECT_NE(md.find("- runs: 384 (" + std::to_string(8 * 8 * 6 - 3) + " ok, 2 failed, 1 missing"), std::string::npos)
      << md.substr(0, 400);
  EXPECT_NE(md.find("manifest.csv runs: 384"), std::string::npos);
  // the baseline at 2 robots: 6 seeds, 2 failed, 4 ok; baseline at 4: 1 missing
  EXPECT_NE(md.find("| baseline | 2 | 4 | 2 | 0 |"), std::string::npos);
  EXPECT_NE(md.find("| baseline | 4 | 5 | 0 | 1 |"), std::string::npos);
  // the statistics in the table are those of aggregate()
  const auto groups = aggregate(load_batch(dir));
  char mean[32];
  std::snprintf(mean, sizeof mean, "%.4g", groups.back().stats.at("eta_prime").mean);
  EXPECT_NE(md.find(mean), std::string::npos) << mean;
  // the four claims on eta' hold; at equal work each claim has one line too
  const size_t claims_at = md.find("## The paper's claims"), equal_at = md.find("## The claims at equal work");
  ASSERT_LT(claims_at, equal_at);
  EXPECT_EQ(testing::count_of(md.substr(claims_at, equal_at - claims_at), "**holds**"), 4);
  EXPECT_EQ(testing::count_of(md.substr(equal_at), "- **Claim "), 4);
  EXPECT_EQ(md.find("r/125"), std::string::npos);
  EXPECT_NE(md.find("completion"), std::string::npos);
  // the declared analyses lead, with each verdict's stability
  EXPECT_LT(md.find("## Declared analyses"), md.find("## Statistics per point"));
  EXPECT_LT(md.find("## The paper's claims"), md.find("## Statistics per point"));
  EXPECT_EQ(testing::count_of(md, "\nStability: "), 4);
  EXPECT_NE(md.find("## What drives η′"), std::string::npos);
  // every column is recorded but resources_existed (the synthetic runs predate it): completion only
  EXPECT_EQ(md.find("| not recorded | not recorded |"), std::string::npos);
  EXPECT_NE(md.find("completion not recorded"), std::string::npos);
  // the equal-work count: the runs with r >= 100 (summary_row fills the columns for those)
  int reached = 0, ok = 0;
  for (const auto& r : load_batch(dir).runs)
    if (r.status == "ok") ++ok, reached += r.values.at("resources_collected") >= 100;
  EXPECT_NE(md.find(std::to_string(reached) + " of " + std::to_string(ok) + " ok runs reached 100 resources"),
            std::string::npos);
  EXPECT_GT(reached, 0);
  EXPECT_LT(reached, ok);
  EXPECT_EQ(md.find("## Fidelities compared"), std::string::npos);  // no fidelity swept
}

TEST(Report, DriversOfEtaPrimeAreTheMeansOfTheRuns) {
  const std::string dir = testing::temp_dir("drivers");
  testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {64};
  spec.eta_prime = [](const std::string& m, int) { return m == "null" ? 1.6 : 1.15; };
  write_batch(dir, spec);
  const std::string md = testing::read_file(write_report(dir));
  const auto groups = aggregate(load_batch(dir));
  const Group& null = point(groups, "null", 64);
  // the start share: 64 robots x 0.8 over what was put in, the mean start over the mean input
  const double share = null.stats.at("energy_start").mean / null.stats.at("energy_in").mean;
  EXPECT_NEAR(null.stats.at("energy_start").mean, 64 * 0.8, 1e-9);
  char want[160];
  std::snprintf(want, sizeof want, "| %.4g | %.4g | %.4g |", null.stats.at("energy_start").mean,
                null.stats.at("energy_charged").mean, share);
  EXPECT_NE(md.find(want), std::string::npos) << want;
}

TEST(Report, OlderBatchesSayNotRecorded) {
  const std::string dir = testing::temp_dir("legacy");
  testing::BatchSpec spec = paper_spec();
  spec.legacy = true;
  write_batch(dir, spec);
  declare_paper_claims(dir);
  const std::string md = testing::read_file(write_report(dir));
  EXPECT_NE(md.find("| not recorded | not recorded | not recorded |"), std::string::npos);
  EXPECT_NE(md.find("## η′ at equal work\n\nNot recorded"), std::string::npos);
  EXPECT_EQ(testing::count_of(md, "**holds**"), 4);  // the claims need only eta'
}

TEST(Report, RunFolderAndBadInput) {
  const std::string dir = testing::temp_dir("runrep");
  testing::write_run(dir, 8, 2, 20);
  const std::string md = testing::read_file(write_report(dir));
  EXPECT_NE(md.find("| method | null |"), std::string::npos);
  EXPECT_NE(md.find("cannot be judged from one run"), std::string::npos);
  testing::write_file(dir + "/summary.csv", testing::kSummaryHeader + "\n");
  EXPECT_THROW(write_report(dir), InputError);
  EXPECT_THROW(write_report(dir + "/nope"), InputError);
}

}  // namespace
}  // namespace battswarm::analysis
