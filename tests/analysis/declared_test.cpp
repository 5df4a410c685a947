// Declared analyses: the new statistics against SciPy 1.10 (scipy_declared.h, from
// scipy_declared_reference.py), the strict declaration reader, and the shipped paper claims
// giving the published verdicts on the committed docs/results/*_runs.csv.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "analysis/claims.h"
#include "analysis/csv.h"
#include "analysis/declared.h"
#include "analysis/shipped_analyses.h"
#include "tests/analysis/scipy_declared.h"
#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

namespace fs = std::filesystem;

void expect_rel(double got, double want, double tol, const std::string& what) {
  if (std::isnan(want)) {
    EXPECT_TRUE(std::isnan(got)) << what;
    return;
  }
  EXPECT_NEAR(got, want, tol * std::max(1e-300, std::fabs(want))) << what;
}

TEST(DeclaredStats, TostMatchesScipy) {
  for (const auto& c : fixtures::tost_cases) {
    const Tost t = tost(*c.a, *c.b, c.margin, c.relative);
    const std::string what = "margin " + std::to_string(c.margin) + (c.relative ? " relative" : " absolute");
    expect_rel(t.p_low, c.p_low, 1e-9, what + " p_low");
    expect_rel(t.p_high, c.p_high, 1e-9, what + " p_high");
    expect_rel(t.p_beyond_low, c.p_beyond_low, 1e-9, what + " beyond low");
    expect_rel(t.p_beyond_high, c.p_beyond_high, 1e-9, what + " beyond high");
    EXPECT_DOUBLE_EQ(t.p, std::max(t.p_low, t.p_high));
    if (!c.relative) {
      expect_rel(t.ci90.low, c.ci_low, 1e-9, what + " ci low");
      expect_rel(t.ci90.high, c.ci_high, 1e-9, what + " ci high");
      // the 90% CI inside the band is the TOST at 0.05
      const bool inside = t.ci90.low > -c.margin && t.ci90.high < c.margin;
      EXPECT_EQ(inside, t.verdict == "equivalent") << what;
    }
  }
  // the three verdicts: a 5 % band too narrow for A against B, 20 % wide enough; C sits 0.1 above B
  EXPECT_EQ(tost(fixtures::tost_a, fixtures::tost_b, 0.05, true).verdict, "not determined");
  EXPECT_EQ(tost(fixtures::tost_a, fixtures::tost_b, 0.2, true).verdict, "equivalent");
  EXPECT_EQ(tost(fixtures::tost_c, fixtures::tost_b, 0.02, false).verdict, "different");
}

TEST(DeclaredStats, InteractionMatchesScipy) {
  for (const auto& c : fixtures::interaction_cases) {
    const Interaction it = interaction_test(c.cells);
    EXPECT_EQ(it.df1, c.df1);
    EXPECT_EQ(it.df2, c.df2);
    expect_rel(it.f, c.f, 1e-9, "F");
    expect_rel(it.p, c.p, 1e-8, "p");
  }
  for (const auto& c : fixtures::f_cases) expect_rel(f_sf(c.f, c.d1, c.d2), c.sf, 1e-9, "f.sf " + std::to_string(c.f));
  // no variance within cells, or one level: undefined
  EXPECT_TRUE(std::isnan(interaction_test({{{1, 1}, {2, 2}}, {{3, 3}, {4, 4}}}).p));
  EXPECT_TRUE(std::isnan(interaction_test({{{1, 2}}, {{3, 4}}}).p));
}

// two methods at three sizes, 10 seeds, every measure filled with the fixture's eta'
std::vector<Group> boot_groups() {
  std::vector<Group> gs;
  for (const auto& [name, data] : {std::make_pair("a", &fixtures::boot_a), std::make_pair("b", &fixtures::boot_b)})
    for (size_t k = 0; k < data->size(); ++k) {
      Group g;
      g.key = {name, (long long)(k + 1), {}};
      g.n_ok = int((*data)[k].size());
      for (const auto& m : measure_names()) {
        Sample& s = g.samples[m];
        if (m == "eta_prime")
          for (size_t i = 0; i < (*data)[k].size(); ++i) s.values.push_back((*data)[k][i]), s.seeds.push_back((long long)i);
        g.stats[m] = describe(s.values);
      }
      gs.push_back(g);
    }
  return gs;
}

Declaration a_beats_b() {
  Declaration d;
  ComparisonDecl c;
  c.name = "a beats b";
  c.treatment = {{"method", {"a"}, false, {}}};
  c.reference = {{"method", {"b"}, false, {}}};
  d.comparisons.push_back(c);
  return d;
}

TEST(DeclaredStats, SeedBootstrapMatchesScipyOnFixedDraws) {
  const std::vector<Group> groups = boot_groups();
  const Declaration d = a_beats_b();
  const BatchData keys;
  const auto full = evaluate(d, keys, groups, {});
  ASSERT_EQ(full.size(), 1u);
  EXPECT_EQ(full[0].verdict == "holds", fixtures::boot_full_holds) << full[0].reason;
  const std::vector<long long> seeds = batch_seeds(groups);
  ASSERT_EQ(seeds.size(), 10u);
  int same = 0;
  for (const auto& draw : fixtures::boot_draws) {
    EvalOptions o;
    o.with_ci = false;
    same += evaluate(d, keys, resample_groups(groups, seeds, draw), o)[0].verdict == full[0].verdict;
  }
  EXPECT_EQ(same, fixtures::boot_same);
}

TEST(DeclaredStats, SeedResamplesAreFixedAndInRange) {
  const auto a = seed_resamples(10, 50), b = seed_resamples(10, 50);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 50u);
  for (const auto& d : a) {
    ASSERT_EQ(d.size(), 10u);
    for (size_t i : d) EXPECT_LT(i, 10u);
  }
  EXPECT_NE(seed_resamples(10, 50, kStabilitySeed + 1), a);
  // the stability fraction is the share of those draws with the full data's verdict
  EvalOptions o;
  o.stability_resamples = 50;
  const auto j = evaluate(a_beats_b(), BatchData{}, boot_groups(), o);
  EXPECT_EQ(j[0].stability_resamples, 50);
  EXPECT_GE(j[0].stability, 0);
  EXPECT_LE(j[0].stability, 1);
}

// ---- the reader ----

std::string write_file(const std::string& name, const std::string& text) {
  const std::string dir = testing::temp_dir("decl");
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& text) {
  const std::string path = write_file("a.yaml", text);
  try {
    load_declaration_file(path);
  } catch (const InputError& e) {
    const std::string m = e.what();
    return m.substr(m.find("a.yaml"));
  }
  return "(no error)";
}

TEST(DeclaredReader, RefusesWithPlaceAndKey) {
  const std::string c = "comparisons:\n  - name: x\n    treatment: {method: null}\n    reference: {method: baseline}\n";
  EXPECT_EQ(load_error(c + "    holds: some\n"), "a.yaml:5:12: comparisons[0].holds: expected all, most or any (got \"some\")");
  EXPECT_EQ(load_error(c + "    tests: welch\n"),
            "a.yaml:5:5: comparisons[0].tests: unknown key (expected one of name, statement, claim, treatment, reference, "
            "over, pool, measure, test, expect, ratio, unit, holds, label, needs)");
  EXPECT_EQ(load_error("comparisons:\n  - name: x\n    reference: {method: baseline}\n"),
            "a.yaml:2:5: comparisons[0]: missing key treatment");
  EXPECT_NE(load_error(c + "    measure: eta_primes\n").find("a.yaml:5:14: comparisons[0].measure: unknown measure (got \"eta_primes\""),
            std::string::npos);
  EXPECT_EQ(load_error("comparisons:\n  - name: x\n    treatment: {method: {best_of: [well, ill]}}\n    reference: {method: baseline}\n"),
            "a.yaml:3:25: comparisons[0].treatment.method: best_of is for factor_effects only (got a mapping, expected a value or a list)");
  EXPECT_EQ(load_error("comparisons:\n  - name: x\n    treatment: {method: [well, ill]}\n    reference: {method: [a, b, c]}\n"),
            "a.yaml:2:5: comparisons[0].method: lists of different lengths (got 3 values, expected 2 to pair with, or one)");
  EXPECT_EQ(load_error("equivalence:\n  - name: x\n    treatment: {swarm.fidelity: full}\n    reference: {swarm.fidelity: planar}\n    margin: 1.5\n"),
            "a.yaml:2:5: equivalence[0].margin: a relative margin must be below 1 (got 1.5, expected e.g. 0.05 for 5 %)");
  EXPECT_EQ(load_error("include: [paper]\n"),
            "a.yaml:1:11: include[0]: unknown shipped analysis (got \"paper\", expected one of paper_claims)");
  EXPECT_EQ(load_error(c + "  - name: x\n    treatment: {method: well}\n    reference: {method: baseline}\n"),
            "a.yaml:5:11: comparisons[1].name: name used twice (got \"x\", expected each entry named once)");
  EXPECT_EQ(load_error("stability: {resamples: 2.5}\n"),
            "a.yaml:1:24: stability.resamples: out of range (got \"2.5\", expected a whole number in [0, 10000])");
  EXPECT_EQ(load_error("analysis:\n  comparison: []\n"),
            "a.yaml:2:3: analysis.comparison: unknown key (expected one of include, comparisons, equivalence, factor_effects, also_measures, stability)");
}

TEST(DeclaredReader, NullIsTheNullMethodAndSidesZip) {
  const Declaration d = load_declaration_file(write_file(
      "a.yaml", "comparisons:\n  - name: x\n    treatment: {method: [null, well]}\n    reference: {method: baseline}\n    holds: most\n"));
  ASSERT_EQ(d.comparisons.size(), 1u);
  EXPECT_EQ(d.comparisons[0].treatment[0].values, (std::vector<std::string>{"null", "well"}));
  EXPECT_EQ(d.comparisons[0].holds, Holds::Most);
}

TEST(DeclaredReader, ChecksKeysAndValuesAgainstTheBatch) {
  const std::string dir = testing::temp_dir("declcheck");
  testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {4};
  spec.eta_prime = testing::paper_like;
  testing::write_batch(dir, spec);
  const BatchData batch = load_batch(dir);
  const auto err = [&](const std::string& text) {
    try {
      check_declaration(load_declaration_file(write_file("a.yaml", text)), batch);
    } catch (const InputError& e) {
      const std::string m = e.what();
      return m.substr(m.find("a.yaml"));
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(err("comparisons:\n  - name: x\n    treatment: {method: nul}\n    reference: {method: baseline}\n"),
            "a.yaml:3:25: x.treatment.method: no run of this batch has this value (got \"nul\", expected one of baseline, null)");
  EXPECT_EQ(err("comparisons:\n  - name: x\n    treatment: {arena.size_x: 12}\n    reference: {arena.size_x: 24}\n"),
            "a.yaml:3:31: treatment: not a key of this batch (got arena.size_x, expected one of method, swarm.size)");
  EXPECT_EQ(err("comparisons:\n  - name: x\n    treatment: {method: null}\n    reference: {method: baseline}\n    pool: [method]\n"),
            "a.yaml:2:5: x: method is named by a side and by over/pool (expected one)");
  // a built-in method the batch did not run is absent, not a typo: its verdict cannot be judged
  EXPECT_EQ(err("comparisons:\n  - name: x\n    treatment: {method: well}\n    reference: {method: baseline}\n"), "(no error)");
}

// ---- the shipped paper claims ----

TEST(PaperClaims, ShippedFileIsTheCompiledOne) {
  std::ifstream in(std::string(BATTSWARM_SOURCE_DIR) + "/configs/analyses/paper_claims.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), std::string(kPaperClaimsYaml));
  const Declaration& d = paper_claims_declaration();
  EXPECT_EQ(d.comparisons.size(), 3u);
  EXPECT_EQ(d.factor_effects.size(), 1u);
  EXPECT_EQ(d.also_measures, (std::vector<std::string>{"eta_prime_equal_work"}));
}

// Every claim line the committed reports publish (docs/results/*_report.md, written before the
// claims were a declaration) comes out of the declared analysis word for word.
TEST(PaperClaims, PublishedVerdictsOnCommittedRuns) {
  const fs::path results = fs::path(BATTSWARM_SOURCE_DIR) / "docs" / "results";
  int checked = 0;
  for (const std::string name : {"paper_fig1", "paper_fig1_full", "paper_fig2", "paper_fig2_full", "fidelity_fig1"}) {
    const std::string dir = testing::temp_dir("published");
    fs::copy_file(results / (name + "_runs.csv"), fs::path(dir) / "runs.csv");
    std::ifstream in(results / (name + "_report.md"));
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string published = ss.str();
    const BatchData batch = load_batch(dir);
    const auto groups = aggregate(batch);
    for (const std::string measure : {"", "eta_prime_equal_work"}) {
      EvalOptions o;
      o.measure = measure;
      for (const Judgement& j : evaluate(paper_claims_declaration(), batch, groups, o)) {
        // an equal-work line ends with its stability since the reports were regenerated with it
        const std::string line = measure.empty()
                                     ? "**Claim " + std::to_string(j.claim) + "**: " + j.statement + ". **" + j.verdict + "**: " + j.reason + ".\n"
                                     : "- **Claim " + std::to_string(j.claim) + "**: **" + j.verdict + "**: " + j.reason + " (stability ";
        EXPECT_NE(published.find(line), std::string::npos) << name << ": " << line;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 4 * 2 * 6);  // fidelity_fig1 judges each claim per fidelity
}

TEST(PaperClaims, ClaimTwoAtThePapersSettingsIsFragile) {
  const std::string dir = testing::temp_dir("fragile");
  fs::copy_file(fs::path(BATTSWARM_SOURCE_DIR) / "docs/results/paper_fig1_runs.csv", fs::path(dir) / "runs.csv");
  const BatchData batch = load_batch(dir);
  Declaration d;
  for (const auto& c : paper_claims_declaration().comparisons)
    if (c.claim == 2) d.comparisons.push_back(c);
  EvalOptions o;
  o.stability_resamples = 200;
  const auto js = evaluate(d, batch, aggregate(batch), o);
  ASSERT_EQ(js.size(), 1u);
  // which side of its threshold it falls on is up to the seeds (holds under the ODE planar solver's
  // runs, does not hold under the current solver's): judged either way, never "cannot be judged"
  EXPECT_TRUE(js[0].verdict == "holds" || js[0].verdict == "does not hold") << js[0].verdict;
  EXPECT_TRUE(fragile(js[0])) << stability_text(js[0]);
  EXPECT_GT(js[0].stability, 0.5);
}

}  // namespace
}  // namespace battswarm::analysis
