// The claims as families of comparisons. Each claim gathers its comparisons, Holm-corrects them
// together, counts them in three groups, and writes one table row per comparison.
#include "analysis/claims.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace battswarm::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::vector<std::string> kAdaptive = {"well", "ill", "null"};

std::string missing_list(const PointTable& t, const std::vector<std::string>& methods) {
  std::string s;
  for (const auto& m : methods)
    if (!t.count(m)) s += (s.empty() ? "" : ", ") + m;
  return s;
}

std::set<long long> sizes_of(const PointTable& t) {
  std::set<long long> s;
  for (const auto& [m, by] : t)
    for (const auto& [size, g] : by) s.insert(size);
  return s;
}

std::string at(const std::string& name, long long size) { return name + " at " + std::to_string(size); }

// "2.81 [2.7, 2.9], r/125 0.98": a point's mean with its CI, and how much of the task it did
std::string point_cell(const Group* g, const std::string& measure) {
  if (!g) return "–";
  return mean_ci(g->stats.at(measure)) + ", r/125 " + f4(g->stats.at("resources_collected").mean / kTotalResources);
}

std::string result_cell(const Comparison& c) {
  return std::string(direction_name(c.direction)) + (c.tests_disagree() ? " (MWU/Wilcoxon differ)" : "");
}

const char* kComparisonHeader =
    "| comparison | challenger | reference | ratio [95% BCa CI] | Welch p | Holm p | MWU Holm p | "
    "Wilcoxon Holm p (pairs) | result |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";

// one table row; `a` and `b` are the compared points (for r beside the measure)
std::string comparison_row(const Comparison& c, const Group* a, const Group* b) {
  std::ostringstream row;
  row << "| " << c.label << " | " << point_cell(a, c.measure) << " | " << point_cell(b, c.measure) << " | "
      << ratio_ci_text(c) << " | " << p_text(c.welch.p) << " | " << p_text(c.p_holm) << " | " << p_text(c.p_holm_mwu)
      << " | " << p_text(c.p_holm_wilcoxon) << " (" << c.pairs << ") | " << result_cell(c) << " |\n";
  return row.str();
}

// the comparisons of pairs (challenger, reference), Holm-corrected together, as one table
struct Pairwise {
  std::vector<Comparison> family;
  std::vector<std::pair<const Group*, const Group*>> points;
  void add(const Group* a, const Group* b, const std::string& measure, const std::string& label) {
    if (!a || !b) return;
    family.push_back(compare(*a, *b, measure, label));
    points.push_back({a, b});
  }
  std::string table() const {
    std::string t = kComparisonHeader;
    for (size_t i = 0; i < family.size(); ++i) t += comparison_row(family[i], points[i].first, points[i].second);
    return t;
  }
};

// the comparisons a rank test classifies differently from Welch: listed when few, else counted
std::string disagreements(const Tally& t) {
  if (t.n_disagree == 0) return "";
  return "; Mann-Whitney U or Wilcoxon classify " + std::to_string(t.n_disagree) + " of " + std::to_string(t.total()) +
         " differently" + (t.n_disagree <= 8 ? ": " + t.disagree_list : std::string(" (marked in the table)"));
}

// claims 1 and 4: every comparison of the family must be significantly for
void judge_all_for(Claim& c, Pairwise& pw, const std::string& missing) {
  correct_family(pw.family);
  c.comparisons = pw.family;
  c.counts = tally(pw.family);
  c.evidence = pw.table();
  const std::string counts = c.counts.text() + disagreements(c.counts);
  if (!missing.empty()) {
    c.verdict = Verdict::CannotJudge;
    c.reason = "missing methods: " + missing + "; " + counts;
  } else if (pw.family.empty()) {
    c.verdict = Verdict::CannotJudge;
    c.reason = "no swarm size has both methods of a comparison";
  } else {
    c.verdict = c.counts.n_for == c.counts.total() ? Verdict::Holds : Verdict::DoesNotHold;
    c.reason = counts;
  }
}

Claim claim1(const PointTable& t, const std::string& measure) {
  Claim c;
  c.id = 1;
  c.statement = "every adaptive variant (Well, Ill, Null) beats the baseline on η′ at each swarm size";
  Pairwise pw;
  for (long long s : sizes_of(t))
    for (const auto& v : kAdaptive) pw.add(find_point(t, v, s), find_point(t, "baseline", s), measure, at(v, s));
  judge_all_for(c, pw, missing_list(t, {"baseline", "well", "ill", "null"}));
  return c;
}

Claim claim2(const PointTable& t, const std::string& measure) {
  Claim c;
  c.id = 2;
  c.statement = "Null-informed is the best adaptive variant on η′ at most swarm sizes";
  Pairwise pw;
  std::vector<long long> sizes;
  for (long long s : sizes_of(t)) {
    const Group *w = find_point(t, "well", s), *i = find_point(t, "ill", s), *n = find_point(t, "null", s);
    if (!w || !i || !n) continue;
    sizes.push_back(s);
    pw.add(n, w, measure, "null vs well at " + std::to_string(s));
    pw.add(n, i, measure, "null vs ill at " + std::to_string(s));
  }
  correct_family(pw.family);
  c.comparisons = pw.family;
  c.evidence = pw.table();
  // null is best at a size when it beats both others significantly; beaten when either beats it
  std::string beaten;
  for (size_t k = 0; k < sizes.size(); ++k) {
    const Comparison &vw = pw.family[2 * k], &vi = pw.family[2 * k + 1];
    const std::string label = std::to_string(sizes[k]);
    if (vw.direction == Direction::For && vi.direction == Direction::For) {
      c.counts.add(Direction::For, label);
    } else if (vw.direction == Direction::Against || vi.direction == Direction::Against) {
      c.counts.add(Direction::Against, label);
      for (const Comparison* x : {&vw, &vi})
        if (x->direction == Direction::Against) beaten += (beaten.empty() ? "" : ", ") + x->label;
    } else {
      c.counts.add(Direction::None, label);
    }
  }
  const std::string miss = missing_list(t, kAdaptive);
  if (!miss.empty() || sizes.empty()) {
    c.verdict = Verdict::CannotJudge;
    c.reason = miss.empty() ? "no swarm size has all three variants" : "missing methods: " + miss;
    return c;
  }
  const Tally comparisons = tally(pw.family);
  c.verdict = 2 * c.counts.n_for > int(sizes.size()) ? Verdict::Holds : Verdict::DoesNotHold;
  c.reason = "null significantly best (above both others) at " + std::to_string(c.counts.n_for) + " of " +
             std::to_string(sizes.size()) + " sizes" +
             (c.counts.for_list.empty() ? "" : " (" + c.counts.for_list + ")") + "; not distinguishable from the best at " +
             std::to_string(c.counts.n_none) + (c.counts.none_list.empty() ? "" : " (" + c.counts.none_list + ")") +
             "; significantly beaten at " + std::to_string(c.counts.n_against) +
             (beaten.empty() ? "" : " (" + beaten + ")") + disagreements(comparisons);
  return c;
}

// least-squares slope of y against x
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i] / double(x.size()), my += y[i] / double(y.size());
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : kNaN;
}

Claim claim3(const PointTable& t, const std::string& measure) {
  Claim c;
  c.id = 3;
  c.statement = "the gain over the baseline shrinks as the swarm grows but stays 2-3x";
  struct Point {
    long long size;
    const Group *best, *base;
    std::string who;
  };
  std::vector<Point> points;
  for (long long s : sizes_of(t)) {
    const Group* b = find_point(t, "baseline", s);
    const Group* best = nullptr;
    std::string who;
    // the best variant by mean: choosing it favours the claim, so "does not hold" stays safe
    for (const auto& v : kAdaptive)
      if (const Group* g = find_point(t, v, s); g && (!best || g->stats.at(measure).mean > best->stats.at(measure).mean))
        best = g, who = v;
    if (b && best) points.push_back({s, best, b, who});
  }
  std::vector<Comparison> family;
  for (const Point& p : points) {
    family.push_back(compare(*p.best, *p.base, measure, "gain ≥ 2 at " + std::to_string(p.size), 2, true));
    family.push_back(compare(*p.best, *p.base, measure, "gain ≤ 3 at " + std::to_string(p.size), 3, false));
  }
  correct_family(family);
  c.comparisons = family;
  std::ostringstream ev;
  ev << "| size | best variant | its η′ | baseline η′ | gain [95% BCa CI] | vs 2: Welch p, Holm p | vs 3: Welch p, Holm p | "
        "in [2, 3] |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (size_t k = 0; k < points.size(); ++k) {
    const Comparison &lo = family[2 * k], &hi = family[2 * k + 1];
    Direction d = Direction::None;
    if (lo.direction == Direction::Against || hi.direction == Direction::Against) d = Direction::Against;
    else if (lo.direction == Direction::For) d = Direction::For;
    c.counts.add(d, std::to_string(points[k].size));
    ev << "| " << points[k].size << " | " << points[k].who << " | " << point_cell(points[k].best, measure) << " | "
       << point_cell(points[k].base, measure) << " | " << ratio_ci_text(lo) << " | " << p_text(lo.welch.p) << ", "
       << p_text(lo.p_holm) << " | " << p_text(hi.welch.p) << ", " << p_text(hi.p_holm) << " | "
       << (d == Direction::For ? "yes" : (d == Direction::Against ? "no" : "not shown")) << " |\n";
  }
  // the trend: BCa CI of the slope of g against log2 s, every point's runs resampled
  Samples samples;
  std::vector<double> x;
  for (const Point& p : points) {
    samples.push_back(p.best->samples.at(measure).values);
    samples.push_back(p.base->samples.at(measure).values);
    x.push_back(std::log2(double(p.size)));
  }
  const auto gain_slope = [x](const Samples& s) {
    std::vector<double> g;
    for (size_t k = 0; k + 1 < s.size(); k += 2) g.push_back(ratio_of_means({s[k], s[k + 1]}));
    return slope(x, g);
  };
  const double sl = points.size() >= 2 ? gain_slope(samples) : kNaN;
  const Interval ci = points.size() >= 2 ? bootstrap_bca(samples, gain_slope) : Interval{kNaN, kNaN};
  const bool shrinks = ci.high < 0, grows = ci.low > 0;
  ev << "\nTrend: slope of the gain per doubling of the swarm " << f4(sl) << " [95% BCa CI " << f4(ci.low) << ", "
     << f4(ci.high) << "]: " << (shrinks ? "shrinks" : (grows ? "grows" : "no detectable trend")) << ".\n";
  c.evidence = ev.str();
  const std::string miss = missing_list(t, {"baseline", "well", "ill", "null"});
  const std::string counts = "gain in [2, 3] at " + std::to_string(c.counts.n_for) + " of " +
                             std::to_string(points.size()) + " sizes; not shown at " + std::to_string(c.counts.n_none) +
                             (c.counts.none_list.empty() ? "" : " (" + c.counts.none_list + ")") +
                             "; significantly outside at " + std::to_string(c.counts.n_against) +
                             (c.counts.against_list.empty() ? "" : " (" + c.counts.against_list + ")") +
                             "; slope per doubling " + f4(sl) + " [" + f4(ci.low) + ", " + f4(ci.high) + "] (" +
                             (shrinks ? "shrinks" : (grows ? "grows" : "no detectable trend")) + ")" +
                             disagreements(tally(family));
  if (!t.count("baseline") || points.size() < 2) {
    c.verdict = Verdict::CannotJudge;
    c.reason = miss.empty() ? "fewer than two swarm sizes with a gain" : "missing methods: " + miss;
  } else if (!miss.empty()) {
    c.verdict = Verdict::CannotJudge;
    c.reason = "missing methods: " + miss + "; " + counts;
  } else {
    c.verdict = c.counts.n_for == int(points.size()) && shrinks ? Verdict::Holds : Verdict::DoesNotHold;
    c.reason = counts;
  }
  return c;
}

Claim claim4(const PointTable& t, const std::string& measure) {
  Claim c;
  c.id = 4;
  c.statement = "with the method, Labella and Liu beat themselves without it (labella+null > labella, liu+null > liu)";
  Pairwise pw;
  for (long long s : sizes_of(t))
    for (const std::string base : {"labella", "liu"})
      pw.add(find_point(t, base + "+null", s), find_point(t, base, s), measure, at(base, s));
  judge_all_for(c, pw, missing_list(t, {"labella", "labella+null", "liu", "liu+null"}));
  return c;
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Holds: return "holds";
    case Verdict::DoesNotHold: return "does not hold";
    case Verdict::CannotJudge: return "cannot be judged";
  }
  return "?";
}

std::vector<Claim> evaluate_claims(const std::vector<Group>& groups, const std::string& measure) {
  std::vector<Group> with;  // points where the measure was recorded at least once
  for (const auto& g : groups)
    if (g.stats.at(measure).n > 0) with.push_back(g);
  const PointTable t = point_table(with);
  return {claim1(t, measure), claim2(t, measure), claim3(t, measure), claim4(t, measure)};
}

}  // namespace battswarm::analysis
