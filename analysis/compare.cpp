// Pairwise comparisons and their families: the tests of analysis/stats.h on two points' samples,
// Holm's correction per test across a family, and the three-way tally the verdicts count.
#include "analysis/compare.h"
#include "sim/count_text.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace battswarm::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Direction direction_of(double p_holm, int sign, bool claim_greater) {
  if (!(p_holm < kAlpha) || sign == 0) return Direction::None;
  return (sign > 0) == claim_greater ? Direction::For : Direction::Against;
}

void append(std::string& list, const std::string& item) { list += (list.empty() ? "" : ", ") + item; }

}  // namespace

const char* direction_name(Direction d) {
  switch (d) {
    case Direction::For: return "for";
    case Direction::None: return "no difference";
    case Direction::Against: return "against";
  }
  return "?";
}

bool Comparison::tests_disagree() const {
  const bool mwu_differs = !std::isnan(mwu.p) && direction_mwu != direction;
  const bool wil_differs = !std::isnan(wilcoxon.p) && direction_wilcoxon != direction;
  return mwu_differs || wil_differs;
}

Comparison compare(const Group& a, const Group& b, const std::string& measure, const std::string& label,
                   double factor, bool claim_greater, bool with_ci) {
  Comparison c;
  c.label = label;
  c.measure = measure;
  c.factor = factor;
  c.claim_greater = claim_greater;
  c.a = a.stats.at(measure);
  c.b = b.stats.at(measure);
  const Sample& sa = a.samples.at(measure);
  const Sample& sb = b.samples.at(measure);
  std::vector<double> scaled = sb.values;
  for (double& v : scaled) v *= factor;
  c.ratio = c.b.mean != 0 ? c.a.mean / c.b.mean : kNaN;
  c.ratio_ci = with_ci ? bootstrap_bca({sa.values, sb.values}, ratio_of_means) : Interval{kNaN, kNaN};
  c.welch = welch_t_test(sa.values, scaled);
  c.mwu = mann_whitney_u(sa.values, scaled);
  // pairs by seed: the methods share placement and resources for a seed
  std::map<long long, double> by_seed;
  for (size_t i = 0; i < sb.values.size(); ++i) by_seed[sb.seeds[i]] = scaled[i];
  std::vector<double> x, y;
  for (size_t i = 0; i < sa.values.size(); ++i)
    if (const auto it = by_seed.find(sa.seeds[i]); it != by_seed.end()) {
      x.push_back(sa.values[i]);
      y.push_back(it->second);
      by_seed.erase(it);  // a seed pairs once
    }
  c.pairs = int(x.size());
  c.wilcoxon = wilcoxon_signed_rank(x, y);
  c.p_holm = c.welch.p;
  c.p_holm_mwu = c.mwu.p;
  c.p_holm_wilcoxon = c.wilcoxon.p;
  c.direction = direction_of(c.p_holm, c.welch.sign, claim_greater);
  c.direction_mwu = direction_of(c.p_holm_mwu, c.mwu.sign, claim_greater);
  c.direction_wilcoxon = direction_of(c.p_holm_wilcoxon, c.wilcoxon.sign, claim_greater);
  return c;
}

void correct_family(std::vector<Comparison>& family) {
  std::vector<double> w, m, x;
  for (const auto& c : family) {
    w.push_back(c.welch.p);
    m.push_back(c.mwu.p);
    x.push_back(c.wilcoxon.p);
  }
  w = holm(w);
  m = holm(m);
  x = holm(x);
  for (size_t i = 0; i < family.size(); ++i) {
    Comparison& c = family[i];
    c.p_holm = w[i];
    c.p_holm_mwu = m[i];
    c.p_holm_wilcoxon = x[i];
    c.direction = direction_of(c.p_holm, c.welch.sign, c.claim_greater);
    c.direction_mwu = direction_of(c.p_holm_mwu, c.mwu.sign, c.claim_greater);
    c.direction_wilcoxon = direction_of(c.p_holm_wilcoxon, c.wilcoxon.sign, c.claim_greater);
  }
}

void Tally::add(Direction d, const std::string& label) {
  switch (d) {
    case Direction::For: ++n_for, append(for_list, label); break;
    case Direction::None: ++n_none, append(none_list, label); break;
    case Direction::Against: ++n_against, append(against_list, label); break;
  }
}

Tally tally(const std::vector<Comparison>& family) {
  Tally t;
  for (const auto& c : family) {
    t.add(c.direction, c.label);
    if (c.tests_disagree()) ++t.n_disagree, append(t.disagree_list, c.label);
  }
  return t;
}

std::string Tally::text(const std::string& what) const {
  auto group = [](int n, const std::string& what, const std::string& list) {
    return std::to_string(n) + " " + what + (n > 0 && !list.empty() ? " (" + list + ")" : "");
  };
  return count_of(total(), what) + ": " + std::to_string(n_for) + " significantly for, " +
         group(n_none, "not detectably different", none_list) + ", " +
         group(n_against, "significantly against", against_list);
}

PointTable point_table(const std::vector<Group>& groups) {
  PointTable t;
  for (const auto& g : groups)
    if (g.n_ok > 0) t[g.key.method][g.key.swarm_size] = &g;
  return t;
}

const Group* find_point(const PointTable& t, const std::string& method, long long size) {
  const auto it = t.find(method);
  if (it == t.end()) return nullptr;
  const auto jt = it->second.find(size);
  return jt == it->second.end() ? nullptr : jt->second;
}

std::string f4(double v) {
  if (std::isnan(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string p_text(double p) {
  if (std::isnan(p)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, p >= 1e-3 ? "%.3f" : "%.1e", p);
  return buf;
}

std::string mean_ci(const Stats& s) { return f4(s.mean) + " [" + f4(s.ci_low) + ", " + f4(s.ci_high) + "]"; }

std::string ratio_ci_text(const Comparison& c) {
  return f4(c.ratio) + " [" + f4(c.ratio_ci.low) + ", " + f4(c.ratio_ci.high) + "]";
}

}  // namespace battswarm::analysis
