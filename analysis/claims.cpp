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


// The points a claim compares: `t` holds the points where the measure has a value, `ran` every
// point with an ok run. A comparison whose methods ran at a size but that has a side without a
// value (at equal work: no run got to the count, which is what quitting looks like) is not
// testable: it is listed, and a claim that needs it cannot hold.
struct Points {
  PointTable t, ran;
  std::set<long long> sizes;  // every size with an ok run of any method
  const Group* find(const std::string& method, long long size) const { return find_point(t, method, size); }
  bool ran_at(const std::string& method, long long size) const { return find_point(ran, method, size) != nullptr; }
  // "missing methods: a, b" (no ok run anywhere) and "no run with a value: c" (ran, but never has
  // the measure: at equal work, no run of c reached the count), or "" when all have values
  std::string missing(const std::vector<std::string>& methods) const {
    std::string absent, valueless;
    for (const auto& m : methods) {
      if (t.count(m)) continue;
      std::string& list = ran.count(m) ? valueless : absent;
      list += (list.empty() ? "" : ", ") + m;
    }
    std::string s = absent.empty() ? "" : "missing methods: " + absent;
    if (!valueless.empty()) s += (s.empty() ? "" : "; ") + std::string("no run with a value: ") + valueless;
    return s;
  }
  // "ill at 4 (no ill run has a value)" when either method ran at `size` and one of them has no value
  std::string untestable(const std::vector<std::string>& methods, long long size, const std::string& label) const {
    bool any_ran = false;
    std::string without;
    for (const auto& m : methods) {
      any_ran = any_ran || ran_at(m, size);
      if (!find(m, size) && t.count(m)) without += (without.empty() ? "" : ", ") + m;
    }
    if (!any_ran || without.empty()) return "";
    return label + " (no " + without + " run has a value)";
  }
};

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

// "; not testable: 2 (ill at 4 (...), null at 4 (...))", or "" when every comparison was made
std::string untestable_text(const std::vector<std::string>& untestable, const std::string& what) {
  if (untestable.empty()) return "";
  const std::string noun = untestable.size() == 1 ? what.substr(0, what.size() - 1) : what;  // "1 size"
  return "; not testable: " + std::to_string(untestable.size()) + " " + noun + " (" + joined(untestable) + ")";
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
  std::vector<std::string> untestable;
  void add(const Points& p, const std::string& a, const std::string& b, long long size, const std::string& measure,
           const std::string& label) {
    const Group *ga = p.find(a, size), *gb = p.find(b, size);
    if (!ga || !gb) {
      if (const std::string u = p.untestable({a, b}, size, label); !u.empty()) untestable.push_back(u);
      return;
    }
    family.push_back(compare(*ga, *gb, measure, label));
    points.push_back({ga, gb});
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

// claims 1 and 4: every comparison of the family must be made and significantly for
void judge_all_for(Claim& c, Pairwise& pw, const std::string& missing) {
  correct_family(pw.family);
  c.comparisons = pw.family;
  c.counts = tally(pw.family);
  c.untestable = pw.untestable;
  c.evidence = pw.table();
  const std::string counts = c.counts.text() + disagreements(c.counts) + untestable_text(pw.untestable, "comparisons");
  if (!missing.empty()) {
    c.verdict = Verdict::CannotJudge;
    c.reason = missing + "; " + counts;
  } else if (pw.family.empty()) {
    c.verdict = Verdict::CannotJudge;
    c.reason = "no swarm size has both methods of a comparison" + untestable_text(pw.untestable, "comparisons");
  } else if (c.counts.n_for < c.counts.total()) {
    c.verdict = Verdict::DoesNotHold;  // whatever the untestable ones would show
    c.reason = counts;
  } else {
    c.verdict = pw.untestable.empty() ? Verdict::Holds : Verdict::CannotJudge;
    c.reason = counts;
  }
}

Claim claim1(const Points& p, const std::string& measure) {
  Claim c;
  c.id = 1;
  c.statement = "every adaptive variant (Well, Ill, Null) beats the baseline on η′ at each swarm size";
  Pairwise pw;
  for (long long s : p.sizes)
    for (const auto& v : kAdaptive) pw.add(p, v, "baseline", s, measure, at(v, s));
  judge_all_for(c, pw, p.missing({"baseline", "well", "ill", "null"}));
  return c;
}

Claim claim2(const Points& p, const std::string& measure) {
  Claim c;
  c.id = 2;
  c.statement = "Null-informed is the best adaptive variant on η′ at most swarm sizes";
  Pairwise pw;
  std::vector<long long> sizes;
  for (long long s : p.sizes) {
    if (!p.find("well", s) || !p.find("ill", s) || !p.find("null", s)) {
      // a size where a variant ran without a value counts among the sizes, but not for null
      if (const std::string u = p.untestable(kAdaptive, s, std::to_string(s)); !u.empty()) c.untestable.push_back(u);
      continue;
    }
    sizes.push_back(s);
    pw.add(p, "null", "well", s, measure, "null vs well at " + std::to_string(s));
    pw.add(p, "null", "ill", s, measure, "null vs ill at " + std::to_string(s));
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
  const std::string miss = p.missing(kAdaptive);
  if (!miss.empty() || sizes.empty()) {
    c.verdict = Verdict::CannotJudge;
    c.reason = (miss.empty() ? "no swarm size has all three variants" : miss) +
               untestable_text(c.untestable, "sizes");
    return c;
  }
  const Tally comparisons = tally(pw.family);
  // "most sizes" counts the untestable sizes too; a majority of the tested ones alone is not enough
  const int all_sizes = int(sizes.size() + c.untestable.size());
  c.verdict = 2 * c.counts.n_for > all_sizes             ? Verdict::Holds
              : 2 * c.counts.n_for > int(sizes.size()) ? Verdict::CannotJudge
                                                       : Verdict::DoesNotHold;
  c.reason = "null significantly best (above both others) at " + std::to_string(c.counts.n_for) + " of " +
             std::to_string(all_sizes) + " sizes" +
             (c.counts.for_list.empty() ? "" : " (" + c.counts.for_list + ")") + "; not distinguishable from the best at " +
             std::to_string(c.counts.n_none) + (c.counts.none_list.empty() ? "" : " (" + c.counts.none_list + ")") +
             "; significantly beaten at " + std::to_string(c.counts.n_against) +
             (beaten.empty() ? "" : " (" + beaten + ")") + disagreements(comparisons) +
             untestable_text(c.untestable, "sizes");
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

Claim claim3(const Points& p, const std::string& measure) {
  Claim c;
  c.id = 3;
  c.statement = "the gain over the baseline shrinks as the swarm grows but stays 2-3x";
  struct Point {
    long long size;
    const Group *best, *base;
    std::string who;
  };
  std::vector<Point> points;
  for (long long s : p.sizes) {
    const Group* b = p.find("baseline", s);
    const Group* best = nullptr;
    std::string who;
    // the best variant by mean: choosing it favours the claim, so "does not hold" stays safe
    for (const auto& v : kAdaptive)
      if (const Group* g = p.find(v, s); g && (!best || g->stats.at(measure).mean > best->stats.at(measure).mean))
        best = g, who = v;
    if (b && best)
      points.push_back({s, best, b, who});
    else if (const std::string u = p.untestable(b ? kAdaptive : std::vector<std::string>{"baseline"}, s,
                                                std::to_string(s));
             !u.empty())
      c.untestable.push_back(u);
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
  const std::string miss = p.missing({"baseline", "well", "ill", "null"});
  const std::string counts = "gain in [2, 3] at " + std::to_string(c.counts.n_for) + " of " +
                             std::to_string(points.size()) + " sizes; not shown at " + std::to_string(c.counts.n_none) +
                             (c.counts.none_list.empty() ? "" : " (" + c.counts.none_list + ")") +
                             "; significantly outside at " + std::to_string(c.counts.n_against) +
                             (c.counts.against_list.empty() ? "" : " (" + c.counts.against_list + ")") +
                             "; slope per doubling " + f4(sl) + " [" + f4(ci.low) + ", " + f4(ci.high) + "] (" +
                             (shrinks ? "shrinks" : (grows ? "grows" : "no detectable trend")) + ")" +
                             disagreements(tally(family)) + untestable_text(c.untestable, "sizes");
  if (!p.t.count("baseline") || points.size() < 2) {
    c.verdict = Verdict::CannotJudge;
    c.reason = miss.empty() ? "fewer than two swarm sizes with a gain" : miss;
  } else if (!miss.empty()) {
    c.verdict = Verdict::CannotJudge;
    c.reason = miss + "; " + counts;
  } else {
    const bool holds_where_tested = c.counts.n_for == int(points.size()) && shrinks;
    c.verdict = !holds_where_tested ? Verdict::DoesNotHold
                : c.untestable.empty() ? Verdict::Holds
                                       : Verdict::CannotJudge;
    c.reason = counts;
  }
  return c;
}

Claim claim4(const Points& p, const std::string& measure) {
  Claim c;
  c.id = 4;
  c.statement = "with the method, Labella and Liu beat themselves without it (labella+null > labella, liu+null > liu)";
  Pairwise pw;
  for (long long s : p.sizes)
    for (const std::string base : {"labella", "liu"}) pw.add(p, base + "+null", base, s, measure, at(base, s));
  judge_all_for(c, pw, p.missing({"labella", "labella+null", "liu", "liu+null"}));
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
  Points p{point_table(with), point_table(groups), {}};
  for (const auto& [m, by] : p.ran)
    for (const auto& [size, g] : by) p.sizes.insert(size);
  return {claim1(p, measure), claim2(p, measure), claim3(p, measure), claim4(p, measure)};
}

}  // namespace battswarm::analysis
