// The fidelity comparison (issue 9): for a batch that sweeps swarm.fidelity, each (method, size,
// other swept keys) point under one fidelity against the same point under the reference (planar).
#include <algorithm>
#include <sstream>

#include "analysis/claims.h"
#include "analysis/factors.h"
#include "analysis/report.h"
#include "sim/count_text.h"

namespace battswarm::analysis {

namespace {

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
        const std::string ex = extras_label(other_keys, without(g.key.extra, col));
        const std::string label = g.key.method + " at " + std::to_string(g.key.swarm_size) + (ex.empty() ? "" : " (" + ex + ")");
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
    for (const auto& k : other_keys) md << " " << k << " |";
    md << " η′ " << ref << " | η′ " << fid << " | η′ ratio | Welch p | Holm p | r " << ref << " | r " << fid
       << " | r ratio | r Holm p | verdict |\n|---|---|";
    for (size_t i = 0; i < other_keys.size(); ++i) md << "---|";
    md << "---|---|---|---|---|---|---|---|---|---|\n";
    int differ_eta = 0, differ_r = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      const Group& g = *rows[i].a;
      md << "| " << g.key.method << " | " << g.key.swarm_size << " |";
      for (const auto& e : without(g.key.extra, col)) md << " " << e << " |";
      md << " " << mean_ci(eta[i].b) << " | " << mean_ci(eta[i].a) << " | " << ratio_ci_text(eta[i]) << " | "
         << p_text(eta[i].welch.p) << " | " << p_text(eta[i].p_holm) << " | " << mean_ci(r[i].b) << " | "
         << mean_ci(r[i].a) << " | " << ratio_ci_text(r[i]) << " | " << p_text(r[i].p_holm) << " | "
         << point_verdict(eta[i], r[i]) << " |\n";
      differ_eta += eta[i].direction != Direction::None;
      differ_r += r[i].direction != Direction::None;
    }
    md << "\n" << differ_eta << " of " << count_text(long(rows.size()), "point") << " differ on η′ and " << differ_r << " on r.\n\n";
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
        if (!other_keys.empty()) md << " " << extras_label(other_keys, combo) << " |";
        md << " " << verdict_name(cb[k].verdict) << " | " << verdict_name(ca[k].verdict) << " | "
           << (eq ? "yes" : "no") << " |\n";
      }
    }
    md << "\n" << same << " of " << total << " claim verdicts are the same under both fidelities.\n\n";
  }
  return md.str();
}

}  // namespace battswarm::analysis
