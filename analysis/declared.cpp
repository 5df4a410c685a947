// Declared analyses judged on a batch: each entry becomes families of comparisons (one per
// combination of the keys that split it), Holm-corrected together and counted as the verdict
// rule says; the paper's claims are entries of this kind (configs/analyses/paper_claims.yaml).
#include "analysis/declared.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "analysis/csv.h"
#include "analysis/markdown.h"
#include "analysis/stats.h"
#include "sim/message_text.h"
#include "sim/count_text.h"

namespace battswarm::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool is_number(const std::string& s, double* v = nullptr) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (v) *v = x;
  return end == s.c_str() + s.size();
}

// values as written in a declaration and in runs.csv: "0.50" and "0.5" are one level
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  double x, y;
  return is_number(a, &x) && is_number(b, &y) && x == y;
}

bool level_less(const std::string& key, const std::string& a, const std::string& b) {
  if (key == "method" && method_rank(a) != method_rank(b)) return method_rank(a) < method_rank(b);
  double x, y;
  if (is_number(a, &x) && is_number(b, &y)) return x < y;
  return a < b;
}

std::string joined(const std::vector<std::string>& items, const std::string& sep = ", ") {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + i;
  return s;
}

void append(std::string& list, const std::string& item) { list += (list.empty() ? "" : ", ") + item; }

std::string untestable_text(const std::vector<std::string>& untestable, const std::string& what) {
  if (untestable.empty()) return "";
  return "; not testable: " + count_of(long(untestable.size()), what) + " (" + joined(untestable) + ")";
}

std::string disagreements(const Tally& t) {
  if (t.n_disagree == 0) return "";
  return "; Mann-Whitney U or Wilcoxon classify " + std::to_string(t.n_disagree) + " of " + std::to_string(t.total()) +
         " differently" + (t.n_disagree <= 8 ? ": " + t.disagree_list : std::string(" (marked in the table)"));
}

std::string symbol(const std::string& measure) {
  return measure.rfind("eta_prime", 0) == 0 ? "η′" : measure;
}

// the completion cell beside a point: r over the resources that existed in its runs
std::string completion_cell(const Group* g) {
  const Stats& c = g->stats.at("completion");
  return c.n > 0 ? "completion " + f4(c.mean) : std::string("completion not recorded");
}

std::string point_cell(const Group* g, const std::string& measure) {
  if (!g) return "–";
  return mean_ci(g->stats.at(measure)) + ", " + completion_cell(g);
}

std::string result_cell(const Comparison& c) {
  return std::string(direction_name(c.direction)) + (c.tests_disagree() ? " (MWU/Wilcoxon differ)" : "");
}

std::string noun_plural(const std::string& key) { return key == "swarm.size" ? "sizes" : "levels"; }
std::string noun_singular(const std::string& key) { return key == "swarm.size" ? "swarm size" : key; }

// ---- the points of a batch, by key ----

struct Space {
  std::vector<std::string> keys;  // point_keys(): method, swarm.size, extras
  std::string value(const Group& g, size_t k) const {
    if (k == 0) return g.key.method;
    if (k == 1) return std::to_string(g.key.swarm_size);
    return g.key.extra[k - 2];
  }
  long index(const std::string& key) const {
    const std::string k = key == "swarm_size" ? "swarm.size" : key;
    const auto it = std::find(keys.begin(), keys.end(), k);
    return it == keys.end() ? -1 : long(it - keys.begin());
  }
};

// one side of one comparison: key index -> value
using Sel = std::vector<std::pair<size_t, std::string>>;

std::string sel_text(const Space& sp, const Sel& s) {
  if (s.size() == 1 && sp.keys[s[0].first] == "method") return md_text(s[0].second);
  std::string t;
  for (const auto& [k, v] : s) append(t, md_text(sp.keys[k]) + "=" + md_text(v));
  return t;
}

// the pairs a declaration's two sides make: lists zipped, single values repeated
std::vector<std::pair<Sel, Sel>> side_pairs(const Space& sp, const Side& t, const Side& r) {
  size_t n = 1;
  for (const Side* s : {&t, &r})
    for (const auto& k : *s) n = std::max(n, k.best_of ? size_t(1) : k.values.size());
  std::vector<std::pair<Sel, Sel>> out;
  for (size_t i = 0; i < n; ++i) {
    Sel a, b;
    for (const auto& k : t) a.push_back({size_t(sp.index(k.key)), k.values.size() == 1 ? k.values[0] : k.values[i]});
    for (const auto& k : r) b.push_back({size_t(sp.index(k.key)), k.values.size() == 1 ? k.values[0] : k.values[i]});
    out.push_back({a, b});
  }
  return out;
}

// The points of one family: the groups of one split combination, matched by side and position.
struct Family {
  const Space* sp = nullptr;
  std::vector<const Group*> ran;   // groups with an ok run
  std::vector<size_t> over, pool;  // key indices
  std::string measure;
  std::deque<Group>* store = nullptr;  // pooled points live here

  bool matches(const Group& g, const Sel& s) const {
    return std::all_of(s.begin(), s.end(), [&](const auto& kv) { return same_value(sp->value(g, kv.first), kv.second); });
  }
  bool at(const Group& g, const std::vector<std::string>& pos) const {
    for (size_t i = 0; i < over.size(); ++i)
      if (!same_value(sp->value(g, over[i]), pos[i])) return false;
    return true;
  }
  // the point (pooled over `pool`) of side s at pos; `with_values` only when the measure has some
  const Group* find(const Sel& s, const std::vector<std::string>& pos, bool with_values) const {
    std::vector<const Group*> hits;
    for (const Group* g : ran)
      if (matches(*g, s) && at(*g, pos) && (!with_values || g->stats.at(measure).n > 0)) hits.push_back(g);
    if (hits.empty()) return nullptr;
    if (hits.size() == 1) return hits[0];
    // pooled: one sample of every matching point's runs; a seed stays paired with the same seed at
    // the same pooled levels (its id mixes in those levels)
    Group m = *hits[0];
    m.n_ok = m.n_failed = m.n_missing = 0;
    m.samples.clear();
    for (const Group* g : hits) {
      m.n_ok += g->n_ok, m.n_failed += g->n_failed, m.n_missing += g->n_missing;
      uint64_t salt = 0xCBF29CE484222325ull;
      for (size_t k : pool)
        for (char c : sp->value(*g, k)) salt = (salt ^ uint8_t(c)) * 0x100000001B3ull;
      for (const auto& [name, s] : g->samples) {
        Sample& to = m.samples[name];
        to.values.insert(to.values.end(), s.values.begin(), s.values.end());
        for (long long seed : s.seeds) to.seeds.push_back(pool.empty() ? seed : (long long)(uint64_t(seed) * 31 ^ salt));
      }
    }
    for (const auto& m_name : measure_names()) m.stats[m_name] = describe(m.samples[m_name].values);
    store->push_back(std::move(m));
    return &store->back();
  }
  bool has_values_anywhere(const Sel& s) const {
    return std::any_of(ran.begin(), ran.end(), [&](const Group* g) { return matches(*g, s) && g->stats.at(measure).n > 0; });
  }
  bool ran_anywhere(const Sel& s) const {
    return std::any_of(ran.begin(), ran.end(), [&](const Group* g) { return matches(*g, s); });
  }
  // positions: every combination of the over keys' values among the groups that ran, in level order
  std::vector<std::vector<std::string>> positions() const {
    std::vector<std::vector<std::string>> out;
    for (const Group* g : ran) {
      std::vector<std::string> p;
      for (size_t k : over) p.push_back(sp->value(*g, k));
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
    std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
      for (size_t i = 0; i < a.size(); ++i) {
        if (level_less(sp->keys[over[i]], a[i], b[i])) return true;
        if (level_less(sp->keys[over[i]], b[i], a[i])) return false;
      }
      return false;
    });
    return out;
  }
  std::vector<bool> shown;  // over keys a label names: those that vary, less zip partners of earlier ones
  void choose_shown() {
    shown.assign(over.size(), false);
    const auto values = [&](size_t i) {
      std::vector<std::string> v;
      for (const Group* g : ran) v.push_back(sp->value(*g, over[i]));
      return v;
    };
    std::vector<std::vector<std::string>> cols;
    for (size_t i = 0; i < over.size(); ++i) cols.push_back(values(i));
    for (size_t i = 0; i < over.size(); ++i) {
      const std::set<std::string> distinct(cols[i].begin(), cols[i].end());
      bool partner = false;
      for (size_t j = 0; j < i && !partner; ++j) {
        std::set<std::pair<std::string, std::string>> both;
        for (size_t r = 0; r < cols[i].size(); ++r) both.insert({cols[j][r], cols[i][r]});
        const std::set<std::string> dj(cols[j].begin(), cols[j].end());
        partner = shown[j] && both.size() == distinct.size() && dj.size() == distinct.size();
      }
      // the paper's claims name the size alone, however many sizes there are
      shown[i] = !partner && (distinct.size() > 1 || over.size() == 1);
    }
  }
  std::string pos_text(const std::vector<std::string>& pos) const {
    std::string t;
    size_t n = 0;
    for (size_t i = 0; i < over.size(); ++i) n += shown[i];
    for (size_t i = 0; i < over.size(); ++i)
      if (shown[i]) append(t, sp->keys[over[i]] == "swarm.size" && n == 1 ? md_text(pos[i]) : md_text(sp->keys[over[i]]) + "=" + md_text(pos[i]));
    return t;
  }
  // "missing methods: a, b" (no ok run) and "no run with a value: c", or "" when all have values
  std::string missing(const std::vector<Sel>& sides) const {
    std::string absent, valueless;
    for (const Sel& s : sides) {
      if (has_values_anywhere(s)) continue;
      append(ran_anywhere(s) ? valueless : absent, sel_text(*sp, s));
    }
    const bool methods = std::all_of(sides.begin(), sides.end(), [&](const Sel& s) { return s.size() == 1 && sp->keys[s[0].first] == "method"; });
    std::string t = absent.empty() ? "" : (methods ? "missing methods: " : "missing: ") + absent;
    if (!valueless.empty()) t += (t.empty() ? "" : "; ") + std::string("no run with a value: ") + valueless;
    return t;
  }
  // "ill at 4 (no ill run has a value)" when a side ran at pos and one has no value there
  std::string untestable(const std::vector<Sel>& sides, const std::vector<std::string>& pos, const std::string& label) const {
    bool any_ran = false;
    std::string without;
    for (const Sel& s : sides) {
      any_ran = any_ran || find(s, pos, false);
      if (!find(s, pos, true) && has_values_anywhere(s)) append(without, sel_text(*sp, s));
    }
    if (!any_ran || without.empty()) return "";
    return label + " (no " + without + " run has a value)";
  }
};

std::string label_of(const std::string& tmpl, const Family& f, const Sel& t, const Sel& r,
                     const std::vector<std::string>& pos) {
  if (tmpl.empty()) {
    const std::string p = f.pos_text(pos);
    return sel_text(*f.sp, t) + " vs " + sel_text(*f.sp, r) + (p.empty() ? "" : " at " + p);
  }
  std::string out;
  for (size_t i = 0; i < tmpl.size(); ++i) {
    if (tmpl[i] != '{') {
      out += md_text(tmpl.substr(i, 1));
      continue;
    }
    const size_t end = tmpl.find('}', i);
    if (end == std::string::npos) {
      out += md_text(tmpl.substr(i));
      break;
    }
    const std::string name = tmpl.substr(i + 1, end - i - 1);
    std::string v = "{" + name + "}";
    const auto side_value = [&](const Sel& s, const std::string& key) {
      for (const auto& [k, val] : s)
        if (f.sp->keys[k] == key) return val;
      return std::string("?");
    };
    if (name.rfind("treatment.", 0) == 0) v = side_value(t, name.substr(10));
    else if (name.rfind("reference.", 0) == 0) v = side_value(r, name.substr(10));
    else
      for (size_t k = 0; k < f.over.size(); ++k)
        if (f.sp->keys[f.over[k]] == name || (name == "swarm_size" && f.sp->keys[f.over[k]] == "swarm.size")) v = pos[k];
    out += md_text(v);
    i = end;
  }
  return out;
}

const char* kComparisonHeader =
    "| comparison | challenger | reference | ratio [95% BCa CI] | Welch p | Holm p | MWU Holm p | "
    "Wilcoxon Holm p (pairs) | result |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";

std::string comparison_row(const Comparison& c, const Group* a, const Group* b) {
  std::ostringstream row;
  row << "| " << c.label << " | " << point_cell(a, c.measure) << " | " << point_cell(b, c.measure) << " | "
      << ratio_ci_text(c) << " | " << p_text(c.welch.p) << " | " << p_text(c.p_holm) << " | " << p_text(c.p_holm_mwu)
      << " | " << p_text(c.p_holm_wilcoxon) << " (" << c.pairs << ") | " << result_cell(c) << " |\n";
  return row.str();
}

// the decider's direction becomes the comparison's (Welch by default; a rank test when declared)
void use_decider(std::vector<Comparison>& family, Decider d) {
  if (d == Decider::Welch) return;
  for (Comparison& c : family) {
    const Direction welch = c.direction;
    c.direction = d == Decider::MannWhitney ? c.direction_mwu : c.direction_wilcoxon;
    (d == Decider::MannWhitney ? c.direction_mwu : c.direction_wilcoxon) = welch;  // the others stay beside it
  }
}

// ---- the split of a batch into families ----

struct Split {
  std::string label;
  std::vector<const Group*> groups;
};

// the groups by the values of the keys neither side nor `over`/`pool` names
std::vector<Split> splits(const Space& sp, const std::vector<Group>& groups, const std::vector<size_t>& split_keys) {
  std::vector<Split> out;
  std::vector<std::vector<std::string>> seen;
  // method or swarm size with one level splits nothing: it stays out of the labels
  std::vector<bool> varies(split_keys.size(), false);
  for (size_t i = 0; i < split_keys.size(); ++i)
    for (const Group& g : groups) varies[i] = varies[i] || sp.value(g, split_keys[i]) != sp.value(groups[0], split_keys[i]);
  for (const Group& g : groups) {
    std::vector<std::string> v;
    for (size_t k : split_keys) v.push_back(sp.value(g, k));
    auto it = std::find(seen.begin(), seen.end(), v);
    if (it == seen.end()) {
      seen.push_back(v);
      std::vector<std::string> names, shown;
      for (size_t i = 0; i < split_keys.size(); ++i) {
        const std::string& key = sp.keys[split_keys[i]];
        if (!varies[i] && (key == "method" || key == "swarm.size")) continue;
        names.push_back(key), shown.push_back(v[i]);
      }
      for (std::string& n : names) n = md_text(n);
      for (std::string& v : shown) v = md_text(v);
      out.push_back({extras_label(names, shown), {}});
      it = seen.end() - 1;
    }
    if (g.n_ok > 0) out[size_t(it - seen.begin())].groups.push_back(&g);
  }
  if (out.empty()) out.push_back({"", {}});
  return out;
}

// which keys an entry's comparisons are made over, pooled over, and split by
struct Roles {
  std::vector<size_t> over, pool, split;
};

Roles roles(const Space& sp, const std::vector<Group>& groups, const std::vector<Side>& sides, const Placement& w,
            const std::string& factor = "") {
  Roles r;
  const auto zipped = [&](size_t a, size_t b) {
    std::set<std::string> va, vb;
    std::set<std::pair<std::string, std::string>> both;
    for (const Group& g : groups) {
      va.insert(sp.value(g, a)), vb.insert(sp.value(g, b));
      both.insert({sp.value(g, a), sp.value(g, b)});
    }
    return a != b && va.size() > 1 && va.size() == vb.size() && both.size() == va.size();
  };
  std::set<size_t> named;
  for (const Side* s : {&sides[0], &sides[1]})
    for (const auto& k : *s) named.insert(size_t(sp.index(k.key)));
  // a key zipped with one the sides name varies with it: the sides name it too
  for (size_t k = 0; k < sp.keys.size(); ++k)
    if (std::any_of(named.begin(), named.end(), [&](size_t n) { return zipped(n, k); })) named.insert(k);
  for (const auto& k : w.pool) r.pool.push_back(size_t(sp.index(k)));
  if (!factor.empty()) r.over.push_back(size_t(sp.index(factor)));
  for (const auto& k : w.over)
    if (k != factor) r.over.push_back(size_t(sp.index(k)));
  for (size_t k = 0; k < sp.keys.size(); ++k) {
    if (named.count(k) || std::count(r.pool.begin(), r.pool.end(), k) || std::count(r.over.begin(), r.over.end(), k))
      continue;
    // by default a comparison spans every other key; a factor effect splits by them
    if (!w.over_given && factor.empty()) r.over.push_back(k);
    else r.split.push_back(k);
  }
  // a key zipped with an over (or pooled) key varies with it: it joins it rather than split
  std::vector<size_t> split;
  for (size_t k : r.split) {
    if (std::any_of(r.over.begin(), r.over.end(), [&](size_t o) { return zipped(o, k); })) r.over.push_back(k);
    else if (std::any_of(r.pool.begin(), r.pool.end(), [&](size_t o) { return zipped(o, k); })) r.pool.push_back(k);
    else split.push_back(k);
  }
  r.split = split;
  std::sort(r.over.begin() + (factor.empty() ? 0 : 1), r.over.end());
  return r;
}

Family family_of(const Space& sp, const Split& s, const Roles& r, const std::string& measure, std::deque<Group>& store) {
  Family f;
  f.sp = &sp;
  f.ran = s.groups;
  f.over = r.over;
  f.pool = r.pool;
  f.measure = measure;
  f.store = &store;
  f.choose_shown();
  return f;
}

Comparison run_compare(const Group& a, const Group& b, const std::string& measure, const std::string& label, double factor,
                       bool greater, bool with_ci) {
  return compare(a, b, measure, label, factor, greater, with_ci);
}

// ---- comparisons ----

Judgement judge_comparisons(const ComparisonDecl& d, const Family& f, const EvalOptions& o) {
  Judgement j;
  j.entry = md_text(d.name);
  j.claim = d.claim;
  j.statement = md_text(d.statement);
  j.kind = "comparison";
  const std::string measure = o.measure.empty() ? d.measure : o.measure;
  const auto pairs = side_pairs(*f.sp, d.treatment, d.reference);
  std::vector<Sel> sides;  // every side, for "missing", in the order messages name them
  if (!d.needs.empty()) {
    for (const auto& n : d.needs) sides.push_back({{0, n}});
  } else {
    for (const auto& [t, r] : pairs)
      for (const Sel* s : {&r, &t})
        if (std::find(sides.begin(), sides.end(), *s) == sides.end()) sides.push_back(*s);
  }
  std::vector<Comparison> family;
  std::vector<std::pair<const Group*, const Group*>> points;
  std::vector<std::string> unit_of;  // each comparison's unit label ("" without a unit)
  const auto positions = f.positions();
  const long unit_k = d.unit.empty() ? -1 : f.sp->index(d.unit);
  size_t unit_slot = 0;
  for (size_t i = 0; i < f.over.size(); ++i)
    if (long(f.over[i]) == unit_k) unit_slot = i;
  std::vector<std::string> units;  // in position order
  std::map<std::string, std::vector<std::vector<std::string>>> unit_positions;
  if (unit_k >= 0)
    for (const auto& p : positions) {
      if (!unit_positions.count(p[unit_slot])) units.push_back(p[unit_slot]);
      unit_positions[p[unit_slot]].push_back(p);
    }
  const auto add_at = [&](const std::vector<std::string>& pos, const std::string& unit) {
    for (const auto& [t, r] : pairs) {
      const Group *ga = f.find(t, pos, true), *gb = f.find(r, pos, true);
      const std::string label = label_of(d.label, f, t, r, pos);
      if (!ga || !gb) {
        if (const std::string u = f.untestable({t, r}, pos, label); !u.empty()) j.untestable.push_back(u);
        continue;
      }
      family.push_back(run_compare(*ga, *gb, measure, label, d.ratio, d.greater, o.with_ci));
      points.push_back({ga, gb});
      unit_of.push_back(unit);
    }
  };
  std::vector<std::string> tested_units;
  if (unit_k < 0) {
    for (const auto& p : positions) add_at(p, "");
  } else {
    for (const auto& u : units) {
      bool complete = true;
      for (const auto& p : unit_positions[u])
        for (const auto& [t, r] : pairs) complete = complete && f.find(t, p, true) && f.find(r, p, true);
      if (!complete) {
        for (const auto& p : unit_positions[u])
          if (const std::string un = f.untestable(sides, p, u); !un.empty()) {
            j.untestable.push_back(un);
            break;
          }
        continue;
      }
      tested_units.push_back(u);
      for (const auto& p : unit_positions[u]) add_at(p, u);
    }
  }
  correct_family(family);
  use_decider(family, d.test);
  j.comparisons = family;
  std::string table = kComparisonHeader;
  for (size_t i = 0; i < family.size(); ++i) table += comparison_row(family[i], points[i].first, points[i].second);
  j.evidence = table;
  const std::string miss = f.missing(sides);
  const Tally comparisons = tally(family);
  const auto verdict_by = [&](int n_for, int tested, int all) {
    switch (d.holds) {
      case Holds::All: return n_for < tested ? Verdict::DoesNotHold : (tested == all ? Verdict::Holds : Verdict::CannotJudge);
      case Holds::Most: return 2 * n_for > all ? Verdict::Holds : (2 * n_for > tested ? Verdict::CannotJudge : Verdict::DoesNotHold);
      case Holds::Any: return n_for > 0 ? Verdict::Holds : (tested < all ? Verdict::CannotJudge : Verdict::DoesNotHold);
    }
    return Verdict::CannotJudge;
  };
  if (unit_k < 0) {
    j.counts = comparisons;
    const std::string counts = j.counts.text() + disagreements(j.counts) + untestable_text(j.untestable, "comparisons");
    if (!miss.empty()) {
      j.claim_verdict = Verdict::CannotJudge;
      j.reason = miss + "; " + counts;
    } else if (family.empty()) {
      j.claim_verdict = Verdict::CannotJudge;
      j.reason = "no " + (f.over.size() == 1 ? noun_singular(f.sp->keys[f.over[0]]) : std::string("point")) +
                 " has both methods of a comparison" + untestable_text(j.untestable, "comparisons");
    } else {
      j.claim_verdict = verdict_by(j.counts.n_for, j.counts.total(), j.counts.total() + int(j.untestable.size()));
      j.reason = counts;
    }
  } else {
    // a unit is for when all its comparisons are, against when any is
    std::string beaten;
    for (const auto& u : tested_units) {
      bool all_for = true, any_against = false;
      for (size_t i = 0; i < family.size(); ++i) {
        if (unit_of[i] != u) continue;
        all_for = all_for && family[i].direction == Direction::For;
        if (family[i].direction == Direction::Against) any_against = true, append(beaten, family[i].label);
      }
      j.counts.add(all_for ? Direction::For : (any_against ? Direction::Against : Direction::None), u);
    }
    const std::string what = noun_plural(d.unit);
    if (!miss.empty() || tested_units.empty()) {
      j.claim_verdict = Verdict::CannotJudge;
      j.reason = (miss.empty() ? "no " + noun_singular(d.unit) + " has every comparison" : miss) +
                 untestable_text(j.untestable, what);
      return j;
    }
    const int all_units = int(tested_units.size() + j.untestable.size());
    j.claim_verdict = verdict_by(j.counts.n_for, int(tested_units.size()), all_units);
    std::set<std::string> refs;
    for (const auto& [t, r] : pairs) refs.insert(sel_text(*f.sp, r));
    const std::string treat = sel_text(*f.sp, pairs[0].first);
    const std::string others = refs.size() == 2 ? "both others" : refs.size() == 1 ? *refs.begin() : "all " + std::to_string(refs.size()) + " others";
    const std::string best = d.greater ? "best" : "lowest";
    j.reason = treat + " significantly " + best + " (" + (d.greater ? "above " : "below ") + others + ") at " +
               std::to_string(j.counts.n_for) + " of " + std::to_string(all_units) + " " + what +
               (j.counts.for_list.empty() ? "" : " (" + j.counts.for_list + ")") + "; not distinguishable from the " + best +
               " at " + std::to_string(j.counts.n_none) + (j.counts.none_list.empty() ? "" : " (" + j.counts.none_list + ")") +
               "; significantly beaten at " + std::to_string(j.counts.n_against) + (beaten.empty() ? "" : " (" + beaten + ")") +
               disagreements(comparisons) + untestable_text(j.untestable, what);
  }
  return j;
}

// ---- equivalence ----

Judgement judge_equivalence(const EquivalenceDecl& d, const Family& f, const EvalOptions& o) {
  Judgement j;
  j.entry = md_text(d.name);
  j.statement = md_text(d.statement);
  j.kind = "equivalence";
  const std::string measure = o.measure.empty() ? d.measure : o.measure;
  const auto pairs = side_pairs(*f.sp, d.treatment, d.reference);
  struct Row {
    std::string label;
    const Group *a, *b;
    Tost t;
  };
  std::vector<Row> rows;
  for (const auto& p : f.positions())
    for (const auto& [t, r] : pairs) {
      const Group *ga = f.find(t, p, true), *gb = f.find(r, p, true);
      const std::string label = label_of(d.label, f, t, r, p);
      if (!ga || !gb) {
        if (const std::string u = f.untestable({t, r}, p, label); !u.empty()) j.untestable.push_back(u);
        continue;
      }
      rows.push_back({label, ga, gb, tost(ga->samples.at(measure).values, gb->samples.at(measure).values, d.margin, d.relative, o.with_ci)});
    }
  // Holm over the family, for the TOST p and for each reversed test
  std::vector<double> p, lo, hi;
  for (const auto& r : rows) p.push_back(r.t.p), lo.push_back(r.t.p_beyond_low), hi.push_back(r.t.p_beyond_high);
  p = holm(p), lo = holm(lo), hi = holm(hi);
  int n_eq = 0, n_diff = 0;
  std::ostringstream ev;
  const std::string band = d.relative ? "[" + f4(1 - d.margin) + ", " + f4(1 + d.margin) + "] of the reference mean"
                                      : "[-" + f4(d.margin) + ", " + f4(d.margin) + "]";
  ev << "| comparison | treatment | reference | " << (d.relative ? "ratio [90% BCa CI]" : "difference [90% Welch CI]")
     << " | TOST p | Holm p | beyond p (Holm) | verdict |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::string diff_list, nd_list;
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double beyond = std::isnan(lo[i]) ? hi[i] : (std::isnan(hi[i]) ? lo[i] : std::min(lo[i], hi[i]));
    const std::string v = p[i] < kAlpha ? "equivalent" : (beyond < kAlpha ? "different" : "not determined");
    n_eq += v == "equivalent";
    n_diff += v == "different";
    if (v == "different") append(diff_list, r.label);
    if (v == "not determined") append(nd_list, r.label);
    ev << "| " << r.label << " | " << mean_ci(r.a->stats.at(measure)) << " | " << mean_ci(r.b->stats.at(measure)) << " | "
       << f4(r.t.estimate) << " [" << f4(r.t.ci90.low) << ", " << f4(r.t.ci90.high) << "] | " << p_text(r.t.p) << " | "
       << p_text(p[i]) << " | " << p_text(beyond) << " | " << v << " |\n";
    j.counts.add(v == "equivalent" ? Direction::For : v == "different" ? Direction::Against : Direction::None, r.label);
  }
  j.evidence = ev.str();
  const int n = int(rows.size());
  j.verdict = n == 0 ? "not determined" : n_diff > 0 ? "different" : (n_eq == n && j.untestable.empty() ? "equivalent" : "not determined");
  j.reason = "margin " + band + "; " + count_of(n, "comparisons") + ": " + std::to_string(n_eq) + " equivalent, " +
             std::to_string(n_diff) + " different" + (diff_list.empty() ? "" : " (" + diff_list + ")") + ", " +
             std::to_string(n - n_eq - n_diff) + " not determined" + (nd_list.empty() ? "" : " (" + nd_list + ")") +
             untestable_text(j.untestable, "comparisons");
  if (n == 0) j.reason = "no point has both sides" + untestable_text(j.untestable, "comparisons");
  return j;
}

// ---- factor effects ----

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i] / double(x.size()), my += y[i] / double(y.size());
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : kNaN;
}

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

// ratio_of_means or diff_of_means of (a, b) without copying them into a Samples: the statistics
// below run it for every bootstrap replicate (the same arithmetic, so the same bits)
double gain_of(const std::vector<double>& a, const std::vector<double>& b, bool ratio) {
  const double mb = mean_of(b);
  if (!ratio) return mean_of(a) - mb;
  return mb == 0 ? kNaN : mean_of(a) / mb;
}

double diff_of_means(const Samples& s) { return gain_of(s[0], s[1], false); }

Judgement judge_factor(const FactorEffectDecl& d, const Family& f, const EvalOptions& o) {
  Judgement j;
  j.entry = md_text(d.name);
  j.claim = d.claim;
  j.statement = md_text(d.statement);
  j.kind = "factor effect";
  const std::string measure = o.measure.empty() ? d.measure : o.measure;
  const Space& sp = *f.sp;
  const size_t tk = size_t(sp.index(d.treatment[0].key)), rk = size_t(sp.index(d.reference[0].key));
  const Sel ref = {{rk, d.reference[0].values[0]}};
  std::vector<Sel> cands;
  for (const auto& v : d.treatment[0].values) cands.push_back({{tk, v}});
  std::vector<Sel> sides;
  if (!d.needs.empty()) {
    for (const auto& n : d.needs) sides.push_back({{0, n}});
  } else {
    sides.push_back(ref);
    sides.insert(sides.end(), cands.begin(), cands.end());
  }
  struct Point {
    std::vector<std::string> pos;
    std::string level, who;
    const Group *best, *base;
  };
  std::vector<Point> points;
  const std::string fkey = sp.keys[f.over[0]];
  for (const auto& p : f.positions()) {
    const Group* b = f.find(ref, p, true);
    const Group* best = nullptr;
    std::string who;
    // the best treatment by mean: choosing it favours a claim that it beats the reference
    for (const Sel& c : cands)
      if (const Group* g = f.find(c, p, true); g && (!best || g->stats.at(measure).mean > best->stats.at(measure).mean))
        best = g, who = md_text(c[0].second);
    const std::string label = f.pos_text(p);
    if (b && best) points.push_back({p, p[0], who, best, b});
    else if (const std::string u = f.untestable(b ? cands : std::vector<Sel>{ref}, p, label); !u.empty())
      j.untestable.push_back(u);
  }
  const bool log2x = d.scale == "log2", index_x = d.scale == "index";
  std::vector<double> x;
  for (size_t i = 0; i < points.size(); ++i) {
    double v = double(i);
    if (!index_x && !is_number(points[i].level, &v)) v = double(i);
    x.push_back(log2x ? std::log2(v) : v);
  }
  Samples samples;
  for (const Point& p : points) {
    samples.push_back(p.best->samples.at(measure).values);
    samples.push_back(p.base->samples.at(measure).values);
  }
  const bool ratio = d.ratio;
  const auto gains = [ratio](const Samples& s) {
    std::vector<double> g;
    g.reserve(s.size() / 2);
    for (size_t k = 0; k + 1 < s.size(); k += 2) g.push_back(gain_of(s[k], s[k + 1], ratio));
    return g;
  };
  const auto gain_slope = [x, gains](const Samples& s) { return slope(x, gains(s)); };
  const int inner = o.with_ci ? kBootstrapResamples : kBootstrapResamples / 5;
  const double sl = points.size() >= 2 ? gain_slope(samples) : kNaN;
  const Interval ci = points.size() >= 2 ? bootstrap_bca(samples, gain_slope, inner) : Interval{kNaN, kNaN};
  const bool shrinks = ci.high < 0, grows = ci.low > 0;
  const std::string trend_word = shrinks ? "shrinks" : (grows ? "grows" : "no detectable trend");
  const std::string per = log2x ? "doubling" : (index_x ? "level" : "unit");
  const std::string per_long =
      log2x ? (fkey == "swarm.size" ? "doubling of the swarm" : "doubling of " + fkey) : (index_x ? "level of " + fkey : "unit of " + fkey);
  std::ostringstream ev;
  const std::string miss = f.missing(sides);
  if (d.has_within) {
    // the claim form: the gain inside [low, high] at every level, and the trend as expected
    std::vector<Comparison> family;
    for (const Point& p : points) {
      const std::string at = md_text(p.level);
      family.push_back(run_compare(*p.best, *p.base, measure, "gain ≥ " + f4(d.within_low) + " at " + at, d.within_low, true, o.with_ci));
      family.push_back(run_compare(*p.best, *p.base, measure, "gain ≤ " + f4(d.within_high) + " at " + at, d.within_high, false, o.with_ci));
    }
    correct_family(family);
    j.comparisons = family;
    const std::string lo_s = f4(d.within_low), hi_s = f4(d.within_high);
    ev << "| " << (fkey == "swarm.size" ? "size" : fkey) << " | best variant | its " << symbol(measure) << " | "
       << sel_text(sp, ref) << " " << symbol(measure) << " | gain [95% BCa CI] | vs " << lo_s << ": Welch p, Holm p | vs "
       << hi_s << ": Welch p, Holm p | in [" << lo_s << ", " << hi_s << "] |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (size_t k = 0; k < points.size(); ++k) {
      const Comparison &lo = family[2 * k], &hi = family[2 * k + 1];
      Direction dir = Direction::None;
      if (lo.direction == Direction::Against || hi.direction == Direction::Against) dir = Direction::Against;
      else if (lo.direction == Direction::For) dir = Direction::For;
      j.counts.add(dir, md_text(points[k].level));
      ev << "| " << md_text(points[k].level) << " | " << points[k].who << " | " << point_cell(points[k].best, measure) << " | "
         << point_cell(points[k].base, measure) << " | " << ratio_ci_text(lo) << " | " << p_text(lo.welch.p) << ", "
         << p_text(lo.p_holm) << " | " << p_text(hi.welch.p) << ", " << p_text(hi.p_holm) << " | "
         << (dir == Direction::For ? "yes" : (dir == Direction::Against ? "no" : "not shown")) << " |\n";
    }
    ev << "\nTrend: slope of the gain per " << per_long << " " << f4(sl) << " [95% BCa CI " << f4(ci.low) << ", "
       << f4(ci.high) << "]: " << trend_word << ".\n";
    j.evidence = ev.str();
    const std::string what = noun_plural(fkey);
    const std::string counts = "gain in [" + lo_s + ", " + hi_s + "] at " + std::to_string(j.counts.n_for) + " of " +
                               std::to_string(points.size()) + " " + what + "; not shown at " + std::to_string(j.counts.n_none) +
                               (j.counts.none_list.empty() ? "" : " (" + j.counts.none_list + ")") +
                               "; significantly outside at " + std::to_string(j.counts.n_against) +
                               (j.counts.against_list.empty() ? "" : " (" + j.counts.against_list + ")") + "; slope per " +
                               per + " " + f4(sl) + " [" + f4(ci.low) + ", " + f4(ci.high) + "] (" + trend_word + ")" +
                               disagreements(tally(family)) + untestable_text(j.untestable, what);
    const bool trend_ok = d.trend < 0 ? shrinks : (d.trend > 0 ? grows : true);
    if (!f.has_values_anywhere(ref) || points.size() < 2) {
      j.claim_verdict = Verdict::CannotJudge;
      j.reason = miss.empty() ? "fewer than two " + (fkey == "swarm.size" ? std::string("swarm sizes") : "levels of " + fkey) + " with a gain" : miss;
    } else if (!miss.empty()) {
      j.claim_verdict = Verdict::CannotJudge;
      j.reason = miss + "; " + counts;
    } else {
      const bool holds_where_tested = j.counts.n_for == int(points.size()) && trend_ok;
      j.claim_verdict = !holds_where_tested ? Verdict::DoesNotHold : j.untestable.empty() ? Verdict::Holds : Verdict::CannotJudge;
      j.reason = counts;
    }
    return j;
  }
  // the change of the gain across levels: each level's gain, every pair's change, the trend, and
  // the interaction test of the two-way model
  const std::string gname = ratio ? "gain (ratio of means)" : "gain (difference of means)";
  ev << "| " << fkey << " | treatment | " << sel_text(sp, ref) << " | " << gname << " [95% BCa CI] |\n| --- | --- | --- | --- |\n";
  std::vector<Interval> gci;
  for (size_t k = 0; k < points.size(); ++k) {
    const Samples s = {samples[2 * k], samples[2 * k + 1]};
    const double g = ratio ? ratio_of_means(s) : diff_of_means(s);
    const Interval i = o.with_ci ? bootstrap_bca(s, ratio ? Statistic(ratio_of_means) : Statistic(diff_of_means)) : Interval{kNaN, kNaN};
    ev << "| " << md_text(points[k].level) << " | " << points[k].who << " " << mean_ci(points[k].best->stats.at(measure)) << " | "
       << mean_ci(points[k].base->stats.at(measure)) << " | " << f4(g) << " [" << f4(i.low) << ", " << f4(i.high) << "] |\n";
  }
  if (o.with_ci && points.size() >= 2) {
    ev << "\n| change | Δ gain [95% BCa CI] | CI excludes 0 |\n| --- | --- | --- |\n";
    for (size_t a = 0; a < points.size(); ++a)
      for (size_t b = a + 1; b < points.size(); ++b) {
        const Samples s = {samples[2 * a], samples[2 * a + 1], samples[2 * b], samples[2 * b + 1]};
        const auto change = [ratio](const Samples& q) {
          return gain_of(q[2], q[3], ratio) - gain_of(q[0], q[1], ratio);
        };
        const Interval i = bootstrap_bca(s, change);
        ev << "| " << md_text(points[a].level) << " → " << md_text(points[b].level) << " | " << f4(change(s)) << " [" << f4(i.low) << ", "
           << f4(i.high) << "] | " << (i.low > 0 || i.high < 0 ? "yes" : "no") << " |\n";
      }
    ev << "\nTrend: slope of the gain per " << per_long << " " << f4(sl) << " [95% BCa CI " << f4(ci.low) << ", "
       << f4(ci.high) << "]: " << trend_word << ".\n";
  }
  // the global test: the side x level interaction, on log values for a ratio
  std::vector<std::vector<std::vector<double>>> cells(2);
  bool positive = true;
  for (size_t k = 0; k < points.size(); ++k)
    for (int s = 0; s < 2; ++s) {
      std::vector<double> v = samples[2 * k + size_t(s)];
      if (ratio)
        for (double& y : v) positive = positive && y > 0, y = std::log(std::max(y, 1e-300));
      cells[size_t(s)].push_back(v);
    }
  const Interaction it = positive && points.size() >= 2 ? interaction_test(cells) : Interaction{kNaN, kNaN, 0, 0};
  ev << "\nInteraction (" << (ratio ? "log " : "") << symbol(measure) << " ~ side × " << fkey << "): F(" << it.df1 << ", "
     << it.df2 << ") = " << f4(it.f) << ", p = " << p_text(it.p) << (positive ? "" : " (a value ≤ 0: no log scale)") << ".\n";
  j.evidence = ev.str();
  if (!miss.empty() || points.size() < 2 || std::isnan(it.p)) {
    j.verdict = "cannot be judged";
    j.reason = (miss.empty() ? (points.size() < 2 ? "fewer than two levels of " + fkey + " with both sides" : "the interaction test is undefined (no variance, or a value ≤ 0)") : miss) +
               untestable_text(j.untestable, noun_plural(fkey));
    return j;
  }
  j.verdict = it.p < kAlpha ? "changes" : "no detectable change";
  j.reason = "the " + gname + " of " + points[0].who + " over " + sel_text(sp, ref) + " " +
             (it.p < kAlpha ? "changes" : "shows no detectable change") + " across " + fkey + " (interaction F(" +
             std::to_string(it.df1) + ", " + std::to_string(it.df2) + ") = " + f4(it.f) + ", p = " + p_text(it.p) +
             "); slope per " + per + " " + f4(sl) + " [" + f4(ci.low) + ", " + f4(ci.high) + "] (" + trend_word + ")" +
             untestable_text(j.untestable, noun_plural(fkey));
  return j;
}

std::vector<Judgement> evaluate_once(const Declaration& d, const Space& sp, const std::vector<Group>& groups,
                                     const EvalOptions& o) {
  std::vector<Judgement> out;
  std::deque<Group> store;
  for (const auto& c : d.comparisons) {
    const Roles r = roles(sp, groups, {c.treatment, c.reference}, c.where);
    for (const Split& s : splits(sp, groups, r.split)) {
      Judgement j = judge_comparisons(c, family_of(sp, s, r, o.measure.empty() ? c.measure : o.measure, store), o);
      j.split = s.label;
      j.verdict = verdict_name(j.claim_verdict);
      out.push_back(std::move(j));
    }
  }
  for (const auto& e : d.equivalences) {
    const Roles r = roles(sp, groups, {e.treatment, e.reference}, e.where);
    for (const Split& s : splits(sp, groups, r.split)) {
      Judgement j = judge_equivalence(e, family_of(sp, s, r, o.measure.empty() ? e.measure : o.measure, store), o);
      j.split = s.label;
      out.push_back(std::move(j));
    }
  }
  for (const auto& fe : d.factor_effects) {
    const Roles r = roles(sp, groups, {fe.treatment, fe.reference}, fe.where, fe.factor);
    for (const Split& s : splits(sp, groups, r.split)) {
      Judgement j = judge_factor(fe, family_of(sp, s, r, o.measure.empty() ? fe.measure : o.measure, store), o);
      j.split = s.label;
      if (fe.has_within) j.verdict = verdict_name(j.claim_verdict);
      out.push_back(std::move(j));
    }
  }
  // by split (in the order they first appear), the paper's claims in their order, others as declared
  std::vector<std::string> split_order;
  for (const auto& j : out)
    if (std::find(split_order.begin(), split_order.end(), j.split) == split_order.end()) split_order.push_back(j.split);
  const auto rank = [&](const Judgement& j) {
    return std::make_pair(std::find(split_order.begin(), split_order.end(), j.split) - split_order.begin(), j.claim);
  };
  std::stable_sort(out.begin(), out.end(), [&](const Judgement& a, const Judgement& b) {
    const auto ra = rank(a), rb = rank(b);
    if (ra.first != rb.first) return ra.first < rb.first;
    return a.claim > 0 && b.claim > 0 && ra.second < rb.second;
  });
  return out;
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

std::vector<std::string> point_keys(const BatchData& batch) {
  std::vector<std::string> k = {"method", "swarm.size"};
  k.insert(k.end(), batch.extra_keys.begin(), batch.extra_keys.end());
  return k;
}

void check_declaration(const Declaration& d, const BatchData& batch) {
  const std::vector<std::string> keys = point_keys(batch);
  std::map<std::string, std::set<std::string>> levels;
  for (const auto& r : batch.runs) {
    levels["method"].insert(r.method);
    levels["swarm.size"].insert(std::to_string(r.swarm_size));
    for (size_t i = 0; i < r.extra.size(); ++i) levels[batch.extra_keys[i]].insert(r.extra[i]);
  }
  const auto key_ok = [&](const std::string& k, const DeclPos& pos, const std::string& where) {
    if (std::find(keys.begin(), keys.end(), k) == keys.end())
      throw InputError(pos.text() + ": " + where + ": not a key of this batch (got " + k + ", expected one of " +
                       joined(keys) + ")");
  };
  const auto side_ok = [&](const Side& s, const std::string& where, const std::string& name) {
    for (const auto& k : s) {
      key_ok(k.key, k.pos, where);
      for (const auto& v : k.values)
        // a built-in method the batch did not run is absent (its claims cannot be judged), not a typo
        if (!(k.key == "method" && method_rank(v) < method_rank("")) &&
            std::none_of(levels[k.key].begin(), levels[k.key].end(), [&](const std::string& l) { return same_value(l, v); }))
          throw InputError(k.pos.text() + ": " + name + "." + k.key + ": no run of this batch has this value (got \"" +
                           message_text(v) + "\", expected one of " + joined({levels[k.key].begin(), levels[k.key].end()}) + ")");
    }
  };
  const auto place_ok = [&](const Placement& w, const DeclPos& pos, const std::string& name, const Side& t, const Side& r) {
    for (const auto& k : w.over) key_ok(k, pos, name + ".over");
    for (const auto& k : w.pool) key_ok(k, pos, name + ".pool");
    for (const auto& k : w.pool)
      if (std::count(w.over.begin(), w.over.end(), k))
        throw InputError(pos.text() + ": " + name + ": " + k + " is both pooled and compared over (expected one)");
    for (const Side* s : {&t, &r})
      for (const auto& sk : *s)
        if (std::count(w.over.begin(), w.over.end(), sk.key) || std::count(w.pool.begin(), w.pool.end(), sk.key))
          throw InputError(pos.text() + ": " + name + ": " + sk.key + " is named by a side and by over/pool (expected one)");
  };
  for (const auto& c : d.comparisons) {
    side_ok(c.treatment, "treatment", c.name + ".treatment");
    side_ok(c.reference, "reference", c.name + ".reference");
    place_ok(c.where, c.pos, c.name, c.treatment, c.reference);
    if (!c.unit.empty()) {
      key_ok(c.unit, c.pos, c.name + ".unit");
      const Roles r = roles(Space{keys}, {}, {c.treatment, c.reference}, c.where);
      if (std::none_of(r.over.begin(), r.over.end(), [&](size_t k) { return keys[k] == c.unit; }))
        throw InputError(c.pos.text() + ": " + c.name + ".unit: not a key the comparisons are made over (got " + c.unit + ")");
    }
  }
  for (const auto& e : d.equivalences) {
    side_ok(e.treatment, "treatment", e.name + ".treatment");
    side_ok(e.reference, "reference", e.name + ".reference");
    place_ok(e.where, e.pos, e.name, e.treatment, e.reference);
  }
  for (const auto& fe : d.factor_effects) {
    side_ok(fe.treatment, "treatment", fe.name + ".treatment");
    side_ok(fe.reference, "reference", fe.name + ".reference");
    key_ok(fe.factor, fe.factor_pos, fe.name + ".factor");
    place_ok(fe.where, fe.pos, fe.name, fe.treatment, fe.reference);
  }
}

std::vector<long long> batch_seeds(const std::vector<Group>& groups) {
  std::set<long long> s;
  for (const auto& g : groups)
    for (const auto& [name, sample] : g.samples) s.insert(sample.seeds.begin(), sample.seeds.end());
  return {s.begin(), s.end()};
}

std::vector<std::vector<size_t>> seed_resamples(size_t seeds, int resamples, uint64_t seed) {
  std::vector<std::vector<size_t>> out;
  if (seeds == 0) return out;
  uint64_t state = seed;
  const auto next = [&state] {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const uint64_t limit = UINT64_MAX - UINT64_MAX % seeds;
  for (int b = 0; b < resamples; ++b) {
    std::vector<size_t> draw;
    for (size_t i = 0; i < seeds; ++i) {
      uint64_t x;
      do x = next();
      while (x >= limit);
      draw.push_back(size_t(x % seeds));
    }
    out.push_back(std::move(draw));
  }
  return out;
}

std::vector<Group> resample_groups(const std::vector<Group>& groups, const std::vector<long long>& seeds,
                                   const std::vector<size_t>& draw) {
  std::vector<Group> out;
  for (const Group& g : groups) {
    Group r;
    r.key = g.key;
    r.n_failed = g.n_failed, r.n_missing = g.n_missing;
    std::set<long long> present;
    for (const auto& m : measure_names()) {
      const Sample& s = g.samples.at(m);
      Sample& to = r.samples[m];
      // the k-th draw's runs get id k, so runs of one drawn seed stay paired across points
      for (size_t k = 0; k < draw.size(); ++k)
        for (size_t i = 0; i < s.seeds.size(); ++i)
          if (s.seeds[i] == seeds[draw[k]]) to.values.push_back(s.values[i]), to.seeds.push_back((long long)k);
      r.stats[m] = describe(to.values);
    }
    for (size_t k = 0; k < draw.size(); ++k)
      for (long long sd : g.samples.at("eta_prime").seeds)
        if (sd == seeds[draw[k]]) ++r.n_ok;
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Judgement> evaluate(const Declaration& d, const BatchData& batch, const std::vector<Group>& groups,
                                const EvalOptions& o) {
  const Space sp{point_keys(batch)};
  std::vector<Judgement> out = evaluate_once(d, sp, groups, o);
  if (o.stability_resamples <= 0) return out;
  // the seed bootstrap: every verdict again on the runs of resampled seeds
  const std::vector<long long> seeds = batch_seeds(groups);
  std::vector<int> same(out.size(), 0);
  EvalOptions quick = o;
  quick.stability_resamples = 0;
  quick.with_ci = false;
  for (const auto& draw : seed_resamples(seeds.size(), o.stability_resamples)) {
    const std::vector<Judgement> again = evaluate_once(d, sp, resample_groups(groups, seeds, draw), quick);
    for (size_t i = 0; i < out.size() && i < again.size(); ++i) same[i] += again[i].verdict == out[i].verdict;
  }
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].stability = double(same[i]) / double(o.stability_resamples);
    out[i].stability_resamples = o.stability_resamples;
  }
  return out;
}

std::string stability_clause(double stability) {
  if (stability < 0) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", stability);
  return fragile(stability) ? ", fragile (" + std::string(buf) + ")" : ", stability " + std::string(buf);
}

std::string stability_text(const Judgement& j) {
  if (j.stability < 0) return "–";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.0f%% of %d seed resamples%s", 100 * j.stability, j.stability_resamples,
                fragile(j) ? ": fragile" : "");
  return buf;
}

// ---- statistics ----

double welch_one_sided(const std::vector<double>& a, const std::vector<double>& b, bool greater) {
  const TestResult t = welch_t_test(a, b);
  if (std::isnan(t.p)) {
    // no spread on either side (r where every run collected everything): the means decide the side
    const auto flat = [](const std::vector<double>& v) {
      return v.size() >= 2 && std::adjacent_find(v.begin(), v.end(), std::not_equal_to<>()) == v.end();
    };
    if (flat(a) && flat(b)) {
      const double d = mean_of(a) - mean_of(b);
      return (greater ? d > 0 : d < 0) ? 0.0 : 1.0;
    }
    return kNaN;
  }
  // two-sided p = 2 P(T > |t|): the side the statistic points to has half of it
  const bool toward = greater ? t.statistic > 0 : t.statistic < 0;
  return toward ? t.p / 2 : 1 - t.p / 2;
}

Interval welch_diff_ci(const std::vector<double>& a, const std::vector<double>& b, double level) {
  if (a.size() < 2 || b.size() < 2) return {kNaN, kNaN};
  const double ma = mean_of(a), mb = mean_of(b);
  double sa = 0, sb = 0;
  for (double x : a) sa += (x - ma) * (x - ma);
  for (double x : b) sb += (x - mb) * (x - mb);
  const double va = sa / double(a.size() - 1) / double(a.size()), vb = sb / double(b.size() - 1) / double(b.size());
  const double se2 = va + vb;
  if (!(se2 > 0)) return {ma - mb, ma - mb};
  const double df = se2 * se2 / (va * va / double(a.size() - 1) + vb * vb / double(b.size() - 1));
  const double h = t_quantile(0.5 + level / 2, df) * std::sqrt(se2);
  return {ma - mb - h, ma - mb + h};
}

Tost tost(const std::vector<double>& a, const std::vector<double>& b, double margin, bool relative, bool with_ci) {
  Tost t;
  std::vector<double> lo = b, hi = b;
  if (relative) {
    for (double& v : lo) v *= 1 - margin;
    for (double& v : hi) v *= 1 + margin;
  } else {
    for (double& v : lo) v -= margin;
    for (double& v : hi) v += margin;
  }
  t.p_low = welch_one_sided(a, lo, true);
  t.p_high = welch_one_sided(a, hi, false);
  t.p = std::isnan(t.p_low) || std::isnan(t.p_high) ? kNaN : std::max(t.p_low, t.p_high);
  t.p_beyond_low = welch_one_sided(a, lo, false);
  t.p_beyond_high = welch_one_sided(a, hi, true);
  if (a.empty() || b.empty()) {
    t.estimate = kNaN;
    t.ci90 = {kNaN, kNaN};
  } else if (relative) {
    t.estimate = ratio_of_means({a, b});
    t.ci90 = with_ci ? bootstrap_bca({a, b}, ratio_of_means, kBootstrapResamples, 0.90) : Interval{kNaN, kNaN};
  } else {
    t.estimate = mean_of(a) - mean_of(b);
    t.ci90 = welch_diff_ci(a, b, 0.90);
  }
  const double beyond = std::isnan(t.p_beyond_low) ? t.p_beyond_high : std::min(t.p_beyond_low, t.p_beyond_high);
  t.verdict = t.p < kAlpha ? "equivalent" : (beyond < kAlpha ? "different" : "not determined");
  return t;
}

double f_sf(double f, double d1, double d2) {
  if (!(f > 0)) return 1;
  return incomplete_beta(d2 / 2, d1 / 2, d2 / (d2 + d1 * f));
}

Interaction interaction_test(const std::vector<std::vector<std::vector<double>>>& cells) {
  Interaction r{kNaN, kNaN, 0, 0};
  const size_t sides = cells.size();
  if (sides != 2) return r;
  const size_t L = cells[0].size();
  if (L < 2 || cells[1].size() != L) return r;
  size_t n = 0;
  for (const auto& s : cells)
    for (const auto& c : s) {
      if (c.empty()) return r;
      n += c.size();
    }
  // the full model: one mean per cell
  double rss_full = 0;
  for (const auto& s : cells)
    for (const auto& c : s) {
      const double m = mean_of(c);
      for (double y : c) rss_full += (y - m) * (y - m);
    }
  // the additive model y = mu + a_side + b_level, fitted by least squares (normal equations,
  // solved by Gauss-Jordan: 1 + 1 + (L - 1) parameters, so unbalanced cells are fitted exactly)
  const size_t p = 2 + (L - 1);
  std::vector<std::vector<double>> A(p, std::vector<double>(p + 1, 0.0));
  const auto row = [&](size_t s, size_t l) {
    std::vector<double> x(p, 0.0);
    x[0] = 1;
    x[1] = s == 1 ? 1 : 0;
    if (l > 0) x[1 + l] = 1;
    return x;
  };
  for (size_t s = 0; s < 2; ++s)
    for (size_t l = 0; l < L; ++l) {
      const auto x = row(s, l);
      for (double y : cells[s][l])
        for (size_t i = 0; i < p; ++i) {
          for (size_t k = 0; k < p; ++k) A[i][k] += x[i] * x[k];
          A[i][p] += x[i] * y;
        }
    }
  for (size_t c = 0; c < p; ++c) {
    size_t piv = c;
    for (size_t i = c + 1; i < p; ++i)
      if (std::fabs(A[i][c]) > std::fabs(A[piv][c])) piv = i;
    if (std::fabs(A[piv][c]) < 1e-300) return r;
    std::swap(A[c], A[piv]);
    for (size_t i = 0; i < p; ++i) {
      if (i == c) continue;
      const double m = A[i][c] / A[c][c];
      for (size_t k = c; k <= p; ++k) A[i][k] -= m * A[c][k];
    }
  }
  std::vector<double> beta(p);
  for (size_t i = 0; i < p; ++i) beta[i] = A[i][p] / A[i][i];
  double rss_add = 0;
  for (size_t s = 0; s < 2; ++s)
    for (size_t l = 0; l < L; ++l) {
      const auto x = row(s, l);
      double fit = 0;
      for (size_t i = 0; i < p; ++i) fit += x[i] * beta[i];
      for (double y : cells[s][l]) rss_add += (y - fit) * (y - fit);
    }
  r.df1 = int(L - 1);
  r.df2 = int(n) - int(2 * L);
  if (r.df2 <= 0 || !(rss_full > 0)) return r;
  r.f = std::max(0.0, (rss_add - rss_full) / r.df1) / (rss_full / r.df2);
  r.p = f_sf(r.f, r.df1, r.df2);
  return r;
}

}  // namespace battswarm::analysis
