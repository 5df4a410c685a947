// The fidelity comparison (issue 9): for a batch that sweeps swarm.fidelity, each (method, size,
// other swept keys) point under one fidelity against the same point under the reference (planar).
#include <algorithm>
#include <sstream>

#include "analysis/claims.h"
#include "analysis/declared.h"
#include "analysis/factors.h"
#include "analysis/markdown.h"
#include "analysis/report.h"
#include "sim/count_text.h"

namespace battswarm::analysis {

namespace {

// extras_label of user keys and values, each escaped for the Markdown table it goes into
std::string md_extras(std::vector<std::string> keys, std::vector<std::string> values) {
  for (std::string& k : keys) k = md_text(k);
  for (std::string& v : values) v = md_text(v);
  return extras_label(keys, values);
}


// the point's extras without the fidelity column
std::vector<std::string> without(const std::vector<std::string>& extra, size_t col) {
  std::vector<std::string> v = extra;
  v.erase(v.begin() + long(col));
  return v;
}

const char* point_verdict(const Comparison& eta, const Comparison& r) {
  const bool de = eta.direction != Direction::None, dr = r.direction != Direction::None;
  if (de && dr) return "differ (η′, r)";
  if (de) return "differ (η′)";
  if (dr) return "differ (r)";
  return "agree";
}

// The margins the fidelities are judged at (relative, of the reference's mean).
constexpr double kMargins[] = {0.05, 0.10};

// TOST verdicts of a family of points, Holm over the points as a declared equivalence does;
// "different" says which way the treatment lies beyond the margin.
std::vector<std::string> tost_verdicts(const std::vector<Tost>& ts) {
  std::vector<double> p, lo, hi;
  for (const auto& t : ts) p.push_back(t.p), lo.push_back(t.p_beyond_low), hi.push_back(t.p_beyond_high);
  p = holm(p), lo = holm(lo), hi = holm(hi);
  std::vector<std::string> v;
  for (size_t i = 0; i < ts.size(); ++i) {
    if (p[i] < kAlpha) v.push_back("equivalent");
    else if (lo[i] < kAlpha && !(hi[i] < lo[i])) v.push_back("different (lower)");
    else if (hi[i] < kAlpha) v.push_back("different (higher)");
    else v.push_back("not determined");
  }
  return v;
}

}  // namespace

std::string fidelity_section(const BatchData& batch, const std::vector<Group>& groups) {
  const auto it = std::find(batch.extra_keys.begin(), batch.extra_keys.end(), kFidelityKey);
  if (it == batch.extra_keys.end()) return "";
  const size_t col = size_t(it - batch.extra_keys.begin());
  std::vector<std::string> fidelities;
  for (const auto& g : groups)
    if (g.n_ok > 0 && std::find(fidelities.begin(), fidelities.end(), g.key.extra[col]) == fidelities.end())
      fidelities.push_back(g.key.extra[col]);
  std::ostringstream md;
  md << "## Fidelities compared\n\n";
  if (fidelities.size() < 2) {
    md << "The batch sweeps " << kFidelityKey << " but only " << (fidelities.empty() ? "no fidelity" : fidelities[0])
       << " has ok runs: nothing to compare.\n\n";
    return md.str();
  }
  // planar is the reference when present: the fidelity the paper's figures were first run on
  const std::string ref = std::find(fidelities.begin(), fidelities.end(), "planar") != fidelities.end() ? "planar"
                                                                                                      : fidelities[0];
  std::vector<std::string> other_keys = batch.extra_keys;
  other_keys.erase(other_keys.begin() + long(col));
  for (const std::string& fid : fidelities) {
    if (fid == ref) continue;
    struct Row {
      const Group *a, *b;
    };
    std::vector<Row> rows;
    std::vector<Comparison> eta, r;
    for (const auto& g : groups) {
      if (g.n_ok == 0 || g.key.extra[col] != fid) continue;
      for (const auto& h : groups) {
        if (h.n_ok == 0 || h.key.extra[col] != ref || h.key.method != g.key.method ||
            h.key.swarm_size != g.key.swarm_size || without(h.key.extra, col) != without(g.key.extra, col))
          continue;
        const std::string ex = md_extras(other_keys, without(g.key.extra, col));
        const std::string label = md_text(g.key.method) + " at " + std::to_string(g.key.swarm_size) + (ex.empty() ? "" : " (" + ex + ")");
        rows.push_back({&g, &h});
        eta.push_back(compare(g, h, "eta_prime", label));
        r.push_back(compare(g, h, "resources_collected", label));
      }
    }
    correct_family(eta);
    correct_family(r);
    md << "### " << fid << " against " << ref << "\n\n"
       << "Per point, mean η′ and r with 95% t CIs under each fidelity, their ratios (" << fid << " / " << ref
       << ", 95% BCa CI), and Welch's t-test Holm-corrected across the " << rows.size()
       << " points (η′ and r each a family). A point differs when the Holm-corrected p is below 0.05; \"agree\" "
          "means no difference was detected, not that one was ruled out.\n\n";
    md << "| method | size |";
    for (const auto& k : other_keys) md << " " << md_text(k) << " |";
    md << " η′ " << ref << " | η′ " << fid << " | η′ ratio | Welch p | Holm p | r " << ref << " | r " << fid
       << " | r ratio | r Holm p | verdict |\n|---|---|";
    for (size_t i = 0; i < other_keys.size(); ++i) md << "---|";
    md << "---|---|---|---|---|---|---|---|---|---|\n";
    int differ_eta = 0, differ_r = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      const Group& g = *rows[i].a;
      md << "| " << md_text(g.key.method) << " | " << g.key.swarm_size << " |";
      for (const auto& e : without(g.key.extra, col)) md << " " << md_text(e) << " |";
      md << " " << mean_ci(eta[i].b) << " | " << mean_ci(eta[i].a) << " | " << ratio_ci_text(eta[i]) << " | "
         << p_text(eta[i].welch.p) << " | " << p_text(eta[i].p_holm) << " | " << mean_ci(r[i].b) << " | "
         << mean_ci(r[i].a) << " | " << ratio_ci_text(r[i]) << " | " << p_text(r[i].p_holm) << " | "
         << point_verdict(eta[i], r[i]) << " |\n";
      differ_eta += eta[i].direction != Direction::None;
      differ_r += r[i].direction != Direction::None;
    }
    md << "\n" << differ_eta << " of " << count_text(long(rows.size()), "point") << " differ on η′ and " << differ_r << " on r.\n\n";
    // equivalence: what the Welch table cannot say, whether a difference beyond a margin is ruled out
    const std::vector<std::pair<std::string, std::string>> measures = {{"eta_prime", "η′"}, {"resources_collected", "r"}};
    std::vector<std::vector<std::string>> verdicts;  // per (measure, margin): one verdict per point
    std::vector<std::vector<Tost>> tosts;
    for (const auto& [m, name] : measures)
      for (double margin : kMargins) {
        std::vector<Tost> ts;
        for (const Row& row : rows)
          ts.push_back(tost(row.a->samples.at(m).values, row.b->samples.at(m).values, margin, true, margin == kMargins[0]));
        verdicts.push_back(tost_verdicts(ts));
        tosts.push_back(std::move(ts));
      }
    md << "**Equivalence (TOST).** Per point, " << fid << " / " << ref
       << " as the ratio of means with its 90% BCa CI, and two one-sided Welch tests against the reference's runs "
          "scaled by 1 - m and 1 + m, at m = 5% and 10%, Holm-corrected across the "
       << rows.size() << " points (each measure and margin a family): **equivalent** when the TOST p is below 0.05 "
          "(a difference beyond the margin is ruled out), **different** when a reversed one-sided test puts the mean "
          "beyond the margin (lower or higher: " << fid << " against " << ref
       << "), **not determined** otherwise (too few runs to tell). Samples without spread on both sides (r where "
          "every run collected everything) are judged by their means.\n\n";
    md << "| method | size |";
    for (const auto& k : other_keys) md << " " << md_text(k) << " |";
    md << " η′ ratio [90% CI] | η′ ±5% | η′ ±10% | r ratio [90% CI] | r ±5% | r ±10% |\n|---|---|";
    for (size_t i = 0; i < other_keys.size(); ++i) md << "---|";
    md << "---|---|---|---|---|---|\n";
    std::vector<std::vector<int>> counts(verdicts.size(), std::vector<int>(3, 0));
    for (size_t i = 0; i < rows.size(); ++i) {
      const Group& g = *rows[i].a;
      md << "| " << md_text(g.key.method) << " | " << g.key.swarm_size << " |";
      for (const auto& e : without(g.key.extra, col)) md << " " << md_text(e) << " |";
      for (size_t m = 0; m < measures.size(); ++m) {
        const Tost& t = tosts[2 * m][i];
        md << " " << f4(t.estimate) << " [" << f4(t.ci90.low) << ", " << f4(t.ci90.high) << "] | "
           << verdicts[2 * m][i] << " | " << verdicts[2 * m + 1][i] << " |";
      }
      md << "\n";
      for (size_t k = 0; k < verdicts.size(); ++k)
        ++counts[k][verdicts[k][i] == "equivalent" ? 0 : verdicts[k][i].rfind("different", 0) == 0 ? 1 : 2];
    }
    md << "\n";
    for (size_t k = 0; k < verdicts.size(); ++k)
      md << "- " << measures[k / 2].second << " within ±" << int(kMargins[k % 2] * 100 + 0.5) << "%: " << counts[k][0]
         << " equivalent, " << counts[k][1] << " different, " << counts[k][2] << " not determined of " << rows.size()
         << " points\n";
    md << "\n";
    // the claims under each fidelity, per combination of the other swept keys
    md << "The paper's claims under each fidelity (the verdicts of \"The paper's claims\" above):\n\n";
    md << "| claim |";
    if (!other_keys.empty()) md << " swept keys |";
    md << " " << ref << " | " << fid << " | same verdict |\n|---|";
    if (!other_keys.empty()) md << "---|";
    md << "---|---|---|\n";
    std::vector<std::vector<std::string>> combos;
    for (const auto& g : groups)
      if (auto w = without(g.key.extra, col); std::find(combos.begin(), combos.end(), w) == combos.end())
        combos.push_back(w);
    int same = 0, total = 0;
    for (const auto& combo : combos) {
      std::vector<Group> ga, gb;
      for (const auto& g : groups) {
        if (without(g.key.extra, col) != combo) continue;
        if (g.key.extra[col] == ref) gb.push_back(g);
        if (g.key.extra[col] == fid) ga.push_back(g);
      }
      const auto ca = evaluate_claims(ga), cb = evaluate_claims(gb);
      for (size_t k = 0; k < ca.size(); ++k) {
        const bool eq = ca[k].verdict == cb[k].verdict;
        same += eq;
        ++total;
        md << "| " << ca[k].id << " |";
        if (!other_keys.empty()) md << " " << md_extras(other_keys, combo) << " |";
        md << " " << verdict_name(cb[k].verdict) << " | " << verdict_name(ca[k].verdict) << " | "
           << (eq ? "yes" : "no") << " |\n";
      }
    }
    md << "\n" << same << " of " << total << " claim verdicts are the same under both fidelities.\n\n";
  }
  return md.str();
}

}  // namespace battswarm::analysis
