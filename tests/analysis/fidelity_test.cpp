// The fidelity comparison of a batch that sweeps swarm.fidelity: per point agree or differ,
// Holm-corrected across the points, and the claims' verdicts under each fidelity side by side.
#include <gtest/gtest.h>

#include "analysis/compare.h"
#include "analysis/report.h"
#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

// Fig. 1's methods at two sizes; the full fidelity lowers Null's eta' by a fifth at 16 robots
// and collects fewer resources with the baseline at 4, and agrees everywhere else.
testing::BatchSpec fidelity_spec() {
  testing::BatchSpec spec;
  spec.methods = {"well", "ill", "null", "baseline"};
  spec.sizes = {4, 16};
  spec.seeds = 10;
  spec.dims = {{{"swarm.fidelity"}, {{"planar"}, {"full"}}}};
  spec.eta_prime_at = [](const std::string& m, int s, const std::vector<std::string>& x) {
    const double v = testing::paper_like(m, s);
    return m == "null" && s == 16 && x[0] == "full" ? 0.8 * v : v;
  };
  spec.resources = [](const std::string& m, int s, const std::vector<std::string>& x) {
    return m == "baseline" && s == 4 && x[0] == "full" ? 60.0 : 100.0;
  };
  return spec;
}

TEST(Fidelity, ComparesEachPointAndTheClaims) {
  const std::string dir = testing::temp_dir("fid");
  write_batch(dir, fidelity_spec());
  const BatchData batch = load_batch(dir);
  const auto groups = aggregate(batch);
  const std::string md = fidelity_section(batch, groups);
  ASSERT_NE(md.find("### full against planar"), std::string::npos) << md;
  EXPECT_NE(md.find("| null | 16 |"), std::string::npos);
  // the two planted differences, and agreement at the other six points
  const auto row = [&](const std::string& head) {
    const size_t at = md.find(head);
    return at == std::string::npos ? std::string() : md.substr(at, md.find('\n', at) - at);
  };
  EXPECT_NE(row("| null | 16 |").find("| differ (η′) |"), std::string::npos) << row("| null | 16 |");
  EXPECT_NE(row("| baseline | 4 |").find("| differ (r) |"), std::string::npos) << row("| baseline | 4 |");
  EXPECT_NE(row("| well | 4 |").find("| agree |"), std::string::npos) << row("| well | 4 |");
  EXPECT_NE(md.find("1 of 8 points differ on η′ and 1 on r."), std::string::npos) << md;
  // the ratio in the row is the ratio of the two points' means, computed here
  const Group *full = nullptr, *planar = nullptr;
  for (const auto& g : groups)
    if (g.key.method == "null" && g.key.swarm_size == 16) (g.key.extra[0] == "full" ? full : planar) = &g;
  ASSERT_TRUE(full && planar);
  const double ratio = full->stats.at("eta_prime").mean / planar->stats.at("eta_prime").mean;
  EXPECT_NE(row("| null | 16 |").find(f4(ratio) + " ["), std::string::npos) << f4(ratio);
  EXPECT_NEAR(ratio, 0.8, 0.05);
  // the Holm family is the eight points: recompute the null-at-16 adjusted p
  std::vector<Comparison> family;
  for (const auto& g : groups)
    if (g.key.extra[0] == "full")
      for (const auto& h : groups)
        if (h.key.extra[0] == "planar" && h.key.method == g.key.method && h.key.swarm_size == g.key.swarm_size)
          family.push_back(compare(g, h, "eta_prime", g.key.method + std::to_string(g.key.swarm_size)));
  ASSERT_EQ(family.size(), 8u);
  correct_family(family);
  for (const auto& c : family) {
    if (c.label != "null16") continue;
    EXPECT_LT(c.p_holm, 0.05);
    EXPECT_NE(row("| null | 16 |").find("| " + p_text(c.p_holm) + " |"), std::string::npos) << p_text(c.p_holm);
  }
  // the claims under each fidelity: 4 verdicts each, compared
  EXPECT_NE(md.find("of 4 claim verdicts are the same under both fidelities"), std::string::npos) << md;
  // the whole report carries the section, and claims are judged per fidelity too
  const std::string report = batch_report(batch, groups, paper_claims_declaration());
  EXPECT_NE(report.find("## Fidelities compared"), std::string::npos);
  EXPECT_NE(report.find("### swarm.fidelity=full"), std::string::npos);
}

TEST(Fidelity, OneFidelityWithRunsHasNothingToCompare) {
  const std::string dir = testing::temp_dir("onefid");
  testing::BatchSpec spec = fidelity_spec();
  spec.failed.clear();
  for (int i = 0; i < 4 * 2 * 2 * 10; ++i)
    if ((i / 10) % 2 == 1) spec.failed.push_back(i);  // every full run failed
  write_batch(dir, spec);
  const BatchData batch = load_batch(dir);
  EXPECT_NE(fidelity_section(batch, aggregate(batch)).find("only planar has ok runs: nothing to compare"),
            std::string::npos);
  // a batch that does not sweep the fidelity has no section
  const std::string plain = testing::temp_dir("plain");
  testing::BatchSpec p;
  p.methods = {"baseline"};
  p.sizes = {4};
  p.eta_prime = testing::paper_like;
  write_batch(plain, p);
  const BatchData b = load_batch(plain);
  EXPECT_EQ(fidelity_section(b, aggregate(b)), "");
}

}  // namespace
}  // namespace battswarm::analysis
