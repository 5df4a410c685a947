// Gains over the baseline per factor level and size; Holm-corrected across the whole batch.
#include "analysis/sensitivity.h"

#include <algorithm>

namespace battswarm::analysis {

Factor sensitivity_factor(const BatchData& batch) {
  const auto factors = batch_factors(batch);
  if (factors.size() == 1) return factors[0];
  std::string swept;
  for (const auto& k : batch.swept_keys) swept += (swept.empty() ? "" : ", ") + k;
  if (factors.empty())
    throw InputError("sensitivity: " + batch.dir + " sweeps no key besides method and swarm.size (swept: " + swept +
                     "); the figure needs exactly one more key or zip group");
  throw InputError("sensitivity: " + batch.dir + " sweeps " + std::to_string(factors.size()) +
                   " factors besides method and swarm.size (" + factor_names(factors) +
                   "); the figure needs exactly one");
}

std::vector<Gain> gains_over_baseline(const std::vector<Group>& groups, const Factor& factor, const std::string& measure) {
  std::vector<Gain> out;
  std::vector<Comparison> family;
  for (const auto& g : groups) {
    if (g.n_ok == 0 || g.key.method == "baseline") continue;
    const int level = factor.level_index(g.key.extra);
    if (level < 0) continue;
    const auto base = std::find_if(groups.begin(), groups.end(), [&](const Group& b) {
      return b.key.method == "baseline" && b.n_ok > 0 && b.key.swarm_size == g.key.swarm_size && b.key.extra == g.key.extra;
    });
    if (base == groups.end()) continue;
    Gain x;
    x.method = g.key.method;
    x.size = g.key.swarm_size;
    x.level = level;
    x.point = &g;
    x.baseline = &*base;
    x.c = compare(g, *base, measure,
                  g.key.method + " at " + std::to_string(g.key.swarm_size) + ", " + factor.keys[0] + "=" +
                      factor.levels[size_t(level)]);
    out.push_back(std::move(x));
  }
  // method order (the groups' own), then level, then size
  std::stable_sort(out.begin(), out.end(), [](const Gain& a, const Gain& b) {
    if (a.method != b.method) return method_rank(a.method) != method_rank(b.method) ? method_rank(a.method) < method_rank(b.method)
                                                                                    : a.method < b.method;
    if (a.level != b.level) return a.level < b.level;
    return a.size < b.size;
  });
  for (const auto& x : out) family.push_back(x.c);
  correct_family(family);
  for (size_t i = 0; i < out.size(); ++i) out[i].c = family[i];
  return out;
}

}  // namespace battswarm::analysis
