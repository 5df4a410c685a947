// docgen: fills the generated regions of the results docs from the committed results, and checks
// that no number is typed by hand there (docs/reproduction.md, "How this page is made").
//
//   docgen ROOT            rewrite every region of README.md, docs/reproduction.md, docs/analysis.md,
//                          docs/render.md, docs/method.md
//   docgen ROOT --check    exit 1 (naming each region and line) when a committed doc differs from
//                          what the results give, or when a digit stands outside a region
//   docgen ROOT --lint     only the digit check (no results are read)
//   docgen ROOT --rebuild-batches DIR   DIR/NAME/{runs.csv,manifest.csv,batch.yaml} for each
//                          committed docs/results/NAME_runs.csv, for `battswarm report DIR/NAME`
//
// A region is `<!-- gen TEMPLATE -->` ... `<!-- /gen -->`; TEMPLATE is Markdown with `{fn args}`
// expressions (functions below, `{{` for a literal brace), rendered between the two markers.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "analysis/claims.h"
#include "analysis/compare.h"
#include "analysis/csv.h"
#include "analysis/data.h"
#include "analysis/declared.h"
#include "analysis/stats.h"

namespace fs = std::filesystem;
using namespace battswarm::analysis;

namespace {

struct GenError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw GenError(p.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
std::string times(double v) { return fixed(v, 2) + "x"; }
std::string pct(double v) { return fixed(100 * v, 0) + " %"; }
std::string signed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2f", v);
  return buf;
}

std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}
std::vector<std::string> split_on(const std::string& s, char c) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    if (ch == c) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n"), e = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// "null" -> "Null", "labella+null" -> "Labella+Null", as the docs name the methods
std::string method_title(const std::string& m) {
  std::string out = m;
  bool start = true;
  for (char& c : out) {
    if (start && c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
    start = c == '+';
  }
  return out;
}

// "a, b and c"
std::string and_list(const std::vector<std::string>& v, const std::string& last = " and ") {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : i + 1 == v.size() ? last : ", ") + v[i];
  return s;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

// a reason without its parenthesized lists of comparisons (kept in the report)
std::string without_lists(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '(' ) {
      int depth = 0;
      size_t k = i;
      for (; k < s.size(); ++k) {
        depth += s[k] == '(' ? 1 : s[k] == ')' ? -1 : 0;
        if (depth == 0) break;
      }
      if (k < s.size() && s.substr(i, k - i).find(" vs ") != std::string::npos) {
        if (!out.empty() && out.back() == ' ') out.pop_back();
        i = k;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}

// ---------------------------------------------------------------- committed batches

struct Batch {
  std::string name;
  BatchData data;
  std::vector<Group> groups;
  std::vector<long long> sizes, seeds;
  std::vector<std::string> methods;
  // measure ("" = eta_prime) -> judgements with stability
  std::map<std::string, std::vector<Judgement>> judged;
};

class Results {
 public:
  explicit Results(fs::path root) : root_(std::move(root)) {
    tmp_ = fs::temp_directory_path() / ("docgen-" + std::to_string(::getpid()));
  }
  ~Results() {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
  const fs::path& root() const { return root_; }

  Batch& batch(const std::string& name) {
    auto it = batches_.find(name);
    if (it != batches_.end()) return *it->second;
    const fs::path src = root_ / "docs" / "results" / (name + "_runs.csv");
    if (!fs::exists(src)) throw GenError("no committed results docs/results/" + name + "_runs.csv");
    // load_batch reads DIR/runs.csv: a private copy under the batch's own name
    const fs::path dir = tmp_ / name;
    fs::create_directories(dir);
    fs::copy_file(src, dir / "runs.csv", fs::copy_options::overwrite_existing);
    auto b = std::make_unique<Batch>();
    b->name = name;
    b->data = load_batch(dir.string());
    b->data.dir = name;
    b->groups = aggregate(b->data);
    std::set<long long> sizes, seeds;
    for (const auto& r : b->data.runs) {
      if (r.status != "ok") continue;
      sizes.insert(r.swarm_size);
      seeds.insert(r.seed);
      if (std::find(b->methods.begin(), b->methods.end(), r.method) == b->methods.end()) b->methods.push_back(r.method);
    }
    std::sort(b->methods.begin(), b->methods.end(),
              [](const std::string& a, const std::string& c) { return method_rank(a) < method_rank(c); });
    b->sizes.assign(sizes.begin(), sizes.end());
    b->seeds.assign(seeds.begin(), seeds.end());
    return *batches_.emplace(name, std::move(b)).first->second;
  }

  const std::vector<Judgement>& judged(Batch& b, const std::string& measure) {
    auto it = b.judged.find(measure);
    if (it != b.judged.end()) return it->second;
    EvalOptions o;
    o.stability_resamples = paper_claims_declaration().stability_resamples;
    o.measure = measure;
    return b.judged[measure] = evaluate(paper_claims_declaration(), b.data, b.groups, o);
  }

  // the claim's judgement in the batch (split: "" or e.g. "swarm.fidelity=full")
  const Judgement& claim(Batch& b, int n, const std::string& measure = "", const std::string& split = "") {
    for (const Judgement& j : judged(b, measure))
      if (j.claim == n && (split.empty() || j.split == split)) return j;
    throw GenError(b.name + ": no judgement of claim " + std::to_string(n) + (split.empty() ? "" : " at " + split));
  }

  // a batch file's `analysis:` section, read as a batch folder's batch.yaml is
  Declaration config_declaration(const std::string& name) {
    const fs::path dir = tmp_ / ("decl-" + name);
    fs::create_directories(dir);
    fs::copy_file(root_ / "configs" / (name + ".yaml"), dir / "batch.yaml", fs::copy_options::overwrite_existing);
    return batch_declaration(dir.string());
  }

  const Group& point(Batch& b, const std::string& method, long long size, const std::string& extra = "") {
    for (const Group& g : b.groups)
      if (g.key.method == method && g.key.swarm_size == size &&
          (extra.empty() || (!g.key.extra.empty() && g.key.extra[0] == extra)))
        return g;
    throw GenError(b.name + ": no point " + method + " at " + std::to_string(size));
  }

 private:
  fs::path root_, tmp_;
  std::map<std::string, std::unique_ptr<Batch>> batches_;
};

long long to_ll(const std::string& s) {
  try {
    size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw GenError("not an integer: '" + s + "'");
}

double measure_mean(const Group& g, const std::string& measure) {
  const auto it = g.stats.find(measure);
  if (it == g.stats.end() || it->second.n == 0) throw GenError("no values of " + measure + " at " + g.key.method);
  return it->second.mean;
}

// sizes as the docs write them: consecutive sizes of the batch as "16-256", others listed
std::string sizes_text(const std::vector<long long>& all, std::vector<long long> some) {
  std::sort(some.begin(), some.end());
  std::vector<std::string> parts;
  for (size_t i = 0; i < some.size();) {
    size_t j = i;
    auto idx = [&](long long s) { return std::find(all.begin(), all.end(), s) - all.begin(); };
    while (j + 1 < some.size() && idx(some[j + 1]) == idx(some[j]) + 1) ++j;
    if (j >= i + 2) {
      parts.push_back(std::to_string(some[i]) + "-" + std::to_string(some[j]));
    } else {
      for (size_t k = i; k <= j; ++k) parts.push_back(std::to_string(some[k]));
    }
    i = j + 1;
  }
  return and_list(parts);
}

// "null at 16, well at 32" (a Tally's list) -> method -> sizes, in order of appearance
std::vector<std::pair<std::string, std::vector<long long>>> by_method(const std::vector<std::string>& labels) {
  std::vector<std::pair<std::string, std::vector<long long>>> out;
  static const std::regex re(R"(^(?:null vs )?(\S+) at (\d+)$)");
  for (const auto& l : labels) {
    std::smatch m;
    const std::string t = trim(l);
    if (!std::regex_match(t, m, re)) throw GenError("cannot read the comparison label '" + t + "'");
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == m[1].str(); });
    if (it == out.end()) {
      out.push_back({m[1].str(), {}});
      it = out.end() - 1;
    }
    it->second.push_back(to_ll(m[2].str()));
  }
  return out;
}

std::string verdict_with_stability(const Judgement& j) {
  std::string v = j.verdict;
  if (j.stability < 0) return v + " (stability not computed)";
  if (fragile(j)) return v + ", fragile (" + fixed(j.stability, 2) + ")";
  return v + " (stability " + fixed(j.stability, 2) + ")";
}

// the comparisons of a judgement in one direction
std::vector<const Comparison*> in_direction(const Judgement& j, Direction d) {
  std::vector<const Comparison*> out;
  for (const auto& c : j.comparisons)
    if (c.direction == d && std::isfinite(c.p_holm)) out.push_back(&c);
  return out;
}

// "Null at 16-256; Well and Ill at 32" from comparisons labelled "M at S"
std::string grouped_labels(const Batch& b, const std::vector<const Comparison*>& cs, bool with_ratio) {
  if (cs.empty()) return "";
  std::vector<std::string> labels;
  for (const auto* c : cs) labels.push_back(c->label);
  const auto groups = by_method(labels);
  // methods with the same sizes share one phrase
  std::vector<std::pair<std::vector<std::string>, std::vector<long long>>> merged;
  for (const auto& [m, s] : groups) {
    auto it = std::find_if(merged.begin(), merged.end(), [&](const auto& p) { return p.second == s; });
    if (it == merged.end()) merged.push_back({{method_title(m)}, s});
    else it->first.push_back(method_title(m));
  }
  std::vector<std::string> parts;
  for (const auto& [ms, s] : merged) {
    std::string p = and_list(ms) + " at " + sizes_text(b.sizes, s);
    if (with_ratio) {
      double lo = 1e300, hi = -1e300;
      for (const auto* c : cs) {
        const auto g = by_method({c->label});
        if (std::find(ms.begin(), ms.end(), method_title(g[0].first)) == ms.end()) continue;
        if (std::find(s.begin(), s.end(), g[0].second[0]) == s.end()) continue;
        lo = std::min(lo, c->ratio);
        hi = std::max(hi, c->ratio);
      }
      p += ": " + (fixed(lo, 2) == fixed(hi, 2) ? times(lo) : fixed(lo, 2) + "-" + times(hi));
    }
    parts.push_back(p);
  }
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? "; " : "") + parts[i];
  return s;
}

// the gain of the best adaptive variant (by mean) over the baseline at each size
std::vector<std::pair<long long, double>> best_gains(Results& R, Batch& b, const std::string& measure) {
  std::vector<std::pair<long long, double>> out;
  for (long long s : b.sizes) {
    double best = -1;
    for (const char* m : {"well", "ill", "null"}) best = std::max(best, measure_mean(R.point(b, m, s), measure));
    out.push_back({s, best / measure_mean(R.point(b, "baseline", s), measure)});
  }
  return out;
}

// the slope clause a claim-3 reason carries: "slope per doubling 0.07895 [0.07498, 0.08307] (grows)"
std::string slope_text(const Judgement& j) {
  static const std::regex re(R"(slope per doubling (\S+) \[(\S+), (\S+)\] \(([^)]*)\))");
  std::smatch m;
  if (!std::regex_search(j.reason, m, re)) throw GenError("claim 3's reason names no slope: " + j.reason);
  auto num = [](const std::string& s) { return std::stod(s); };
  return "slope per doubling " + signed2(num(m[1])).substr(0, 1) + fixed(std::fabs(num(m[1])), 3) + " [" +
         fixed(num(m[2]), 3) + ", " + fixed(num(m[3]), 3) + "] (" + m[4].str() + ")";
}

// a batch's runs with seeds in [lo, hi] only
BatchData seed_subset(const BatchData& d, long long lo, long long hi) {
  BatchData s = d;
  s.runs.clear();
  for (const auto& r : d.runs)
    if (r.seed >= lo && r.seed <= hi) s.runs.push_back(r);
  return s;
}

// ---------------------------------------------------------------- the claims, in words

// the "for" comparison with the largest Holm p: the one a verdict that holds leans on most
std::string weakest(const Judgement& j) {
  const Comparison* weak = nullptr;
  for (const auto* c : in_direction(j, Direction::For))
    if (!weak || c->p_holm > weak->p_holm) weak = c;
  if (!weak) return "no comparison";
  const auto g = by_method({weak->label});
  return "Null against " + method_title(g[0].first) + " at " + std::to_string(g[0].second[0]) + " robots (Holm p " +
         fixed(weak->p_holm, 3) + "; Mann-Whitney " + fixed(weak->p_holm_mwu, 3) + ", Wilcoxon " +
         fixed(weak->p_holm_wilcoxon, 3) + ")";
}

std::string claim_cell(Results& R, Batch& b, int n, const std::string& measure = "") {
  const Judgement& j = R.claim(b, n, measure);
  std::ostringstream s;
  s << "**" << verdict_with_stability(j) << "**: ";
  const auto f = in_direction(j, Direction::For), u = in_direction(j, Direction::None), a = in_direction(j, Direction::Against);
  if (n == 1 || n == 4) {
    s << "of " << j.counts.total() << " comparisons " << f.size() << " for";
    if (!f.empty()) s << " (" << grouped_labels(b, f, n == 4) << ")";
    s << ", " << u.size() << " not detectably different";
    if (!u.empty()) s << " (" << grouped_labels(b, u, n == 4) << ")";
    s << ", " << a.size() << " against";
    if (!a.empty()) s << " (" << grouped_labels(b, a, true) << ")";
  } else if (n == 2) {
    auto sizes_of = [&](const std::string& list) {
      std::vector<long long> v;
      for (const auto& p : split_on(list, ','))
        if (!trim(p).empty()) v.push_back(to_ll(trim(p)));
      return v;
    };
    s << "Null significantly above both others at " << j.counts.n_for << " of " << j.counts.total() << " sizes";
    if (j.counts.n_for) s << " (" << sizes_text(b.sizes, sizes_of(j.counts.for_list)) << ")";
    s << ", not distinguishable from the best at " << j.counts.n_none;
    if (j.counts.n_none) s << " (" << sizes_text(b.sizes, sizes_of(j.counts.none_list)) << ")";
    s << ", beaten at " << j.counts.n_against;
    if (j.claim_verdict == Verdict::Holds) s << "; the weakest size rests on " << weakest(j);
  } else if (n == 3) {
    const auto gains = best_gains(R, b, measure.empty() ? "eta_prime" : measure);
    s << "the best variant's gain over the baseline is ";
    std::vector<std::string> parts;
    for (const auto& [size, g] : gains) parts.push_back(times(g) + " (" + std::to_string(size) + ")");
    s << and_list(parts, ", ") << "; in [2, 3] at " << j.counts.n_for << " of " << j.counts.total() << " sizes; "
      << slope_text(j);
  }
  return s.str();
}

// "with seeds 0-9 alone ... ; with seeds 10-19 alone ..." for one claim
std::string halves(Batch& b, int n) {
  const long long lo = b.seeds.front(), hi = b.seeds.back(), mid = lo + (hi - lo + 1) / 2 - 1;
  std::vector<std::string> parts;
  for (auto [a, z] : {std::pair{lo, mid}, std::pair{mid + 1, hi}}) {
    const BatchData d = seed_subset(b.data, a, z);
    const auto groups = aggregate(d);
    EvalOptions o;
    o.with_ci = false;
    const auto js = evaluate(paper_claims_declaration(), d, groups, o);
    for (const auto& j : js) {
      if (j.claim != n) continue;
      std::string t = "seeds " + std::to_string(a) + "-" + std::to_string(z) + " alone: " + j.verdict;
      if (n == 2) t += " (Null best at " + std::to_string(j.counts.n_for) + " of " + std::to_string(j.counts.total()) + " sizes)";
      else t += " (" + std::to_string(j.counts.n_for) + " for, " + std::to_string(j.counts.n_none) + " not different, " +
                std::to_string(j.counts.n_against) + " against)";
      parts.push_back(t);
    }
  }
  return and_list(parts, "; ");
}

std::string tally_text(const Judgement& j) {
  return std::to_string(j.counts.n_for) + " for, " + std::to_string(j.counts.n_none) + " not different, " +
         std::to_string(j.counts.n_against) + " against";
}

// ---------------------------------------------------------------- tables

std::string fig_table(Results& R, Batch& b) {
  std::ostringstream s;
  int n = -1;
  for (const auto& g : b.groups) n = n < 0 ? g.n_ok : (n == g.n_ok ? n : -2);
  s << "mean η′ [95% t CI], " << (n > 0 ? std::to_string(n) + " runs per cell" : "runs per cell as the report lists")
    << "\n\n| robots |";
  for (const auto& m : b.methods) s << " " << m << " |";
  s << "\n|---|";
  for (size_t i = 0; i < b.methods.size(); ++i) s << "---|";
  s << "\n";
  for (long long size : b.sizes) {
    s << "| " << size << " |";
    for (const auto& m : b.methods) {
      const Stats& st = R.point(b, m, size).stats.at("eta_prime");
      s << " " << fixed(st.mean, 3) << " [" << fixed(st.ci_low, 3) << ", " << fixed(st.ci_high, 3) << "] |";
    }
    s << "\n";
  }
  return s.str();
}

std::string claims_table(Results& R, const std::string& planar1, const std::string& planar2, const std::string& full1,
                         const std::string& full2) {
  std::ostringstream s;
  s << "| claim | planar | full 3D s-bot |\n| --- | --- | --- |\n";
  for (int n = 1; n <= 4; ++n) {
    Batch& p = R.batch(n == 4 ? planar2 : planar1);
    Batch& f = R.batch(n == 4 ? full2 : full1);
    s << "| " << n << ". " << R.claim(p, n).statement << " | " << claim_cell(R, p, n) << " | " << claim_cell(R, f, n)
      << " |\n";
  }
  return s.str();
}

std::string readme_claims_table(Results& R, const std::string& planar1, const std::string& planar2,
                                const std::string& full1, const std::string& full2) {
  std::ostringstream s;
  s << "| claim | planar: verdict | planar: stability | full 3D s-bot: verdict | full 3D s-bot: stability |\n"
       "| --- | --- | --- | --- | --- |\n";
  for (int n = 1; n <= 4; ++n) {
    Batch& p = R.batch(n == 4 ? planar2 : planar1);
    Batch& f = R.batch(n == 4 ? full2 : full1);
    const Judgement &jp = R.claim(p, n), &jf = R.claim(f, n);
    auto cell = [&](const Judgement& j) {
      return "**" + j.verdict + (fragile(j) ? ", fragile" : "") + "** (" + tally_text(j) + (n == 2 || n == 3 ? " sizes" : "") + ")";
    };
    auto stab = [](const Judgement& j) { return j.stability < 0 ? std::string("–") : fixed(j.stability, 2) + (fragile(j) ? " (fragile)" : ""); };
    s << "| " << jp.statement << " | " << cell(jp) << " | " << stab(jp) << " | " << cell(jf) << " | " << stab(jf) << " |\n";
  }
  return s.str();
}

// the mean Pearson correlation of eta' between two methods' runs of the same seed, over every pair of
// methods at every point of the batches
struct Correlation {
  double mean = 0, lo = 1, hi = -1;
  int pairs = 0;
};
Correlation seed_correlation(Results& R, const std::vector<std::string>& names) {
  Correlation c;
  double sum = 0;
  for (const auto& name : names) {
    Batch& b = R.batch(name);
    for (size_t i = 0; i < b.groups.size(); ++i)
      for (size_t k = i + 1; k < b.groups.size(); ++k) {
        const Group &g = b.groups[i], &h = b.groups[k];
        if (g.key.swarm_size != h.key.swarm_size || g.key.extra != h.key.extra) continue;
        const Sample &x = g.samples.at("eta_prime"), &y = h.samples.at("eta_prime");
        std::map<long long, double> ys;
        for (size_t t = 0; t < y.seeds.size(); ++t) ys[y.seeds[t]] = y.values[t];
        std::vector<double> a, z;
        for (size_t t = 0; t < x.seeds.size(); ++t)
          if (ys.count(x.seeds[t])) {
            a.push_back(x.values[t]);
            z.push_back(ys[x.seeds[t]]);
          }
        if (a.size() < 3) continue;
        const double ma = describe(a).mean, mz = describe(z).mean;
        double sab = 0, saa = 0, szz = 0;
        for (size_t t = 0; t < a.size(); ++t) {
          sab += (a[t] - ma) * (z[t] - mz);
          saa += (a[t] - ma) * (a[t] - ma);
          szz += (z[t] - mz) * (z[t] - mz);
        }
        if (saa <= 0 || szz <= 0) continue;  // a constant sample (identical runs) has no correlation
        const double r = sab / std::sqrt(saa * szz);
        sum += r;
        ++c.pairs;
        c.lo = std::min(c.lo, r);
        c.hi = std::max(c.hi, r);
      }
  }
  if (c.pairs == 0) throw GenError("no pair of points to correlate");
  c.mean = sum / c.pairs;
  return c;
}

// ---------------------------------------------------------------- the fidelity batch

struct FidelityCheck {
  int points = 0, differ_eta = 0, differ_r = 0;
  double lo = 1e300, hi = -1e300;
};
FidelityCheck fidelity_check(Results& R, Batch& b) {
  FidelityCheck out;
  std::vector<Comparison> eta, r;
  for (const auto& m : b.methods)
    for (long long s : b.sizes) {
      const Group &f = R.point(b, m, s, "full"), &p = R.point(b, m, s, "planar");
      const std::string label = m + " at " + std::to_string(s);
      eta.push_back(compare(f, p, "eta_prime", label, 1, true, false));
      r.push_back(compare(f, p, "resources_collected", label, 1, true, false));
      out.lo = std::min(out.lo, eta.back().ratio);
      out.hi = std::max(out.hi, eta.back().ratio);
      ++out.points;
    }
  correct_family(eta);
  correct_family(r);
  for (const auto& c : eta) out.differ_eta += c.direction != Direction::None;
  for (const auto& c : r) out.differ_r += c.direction != Direction::None;
  return out;
}

// how many of batch `a`'s runs at `key=value` equal `b`'s run of the same method, size and seed,
// output for output: every column from `ticks` on, matched by name (older runs.csv files carry an
// extra swarm_size column and print numbers with more digits), equal as text or as the same number
std::pair<int, int> copied_runs(Results& R, const std::string& a, const std::string& value, const std::string& b) {
  auto rows = [&](const std::string& name) {
    return CsvTable::read((R.root() / "docs" / "results" / (name + "_runs.csv")).string(), true);
  };
  R.batch(a);
  const CsvTable ta = rows(a), tb = rows(b);
  std::vector<std::pair<size_t, size_t>> outputs;  // (column in a, column in b)
  for (size_t c = tb.col("ticks"); c < tb.header().size(); ++c) outputs.emplace_back(ta.col(tb.header()[c]), c);
  auto same_cell = [](const std::string& x, const std::string& y) {
    if (x == y) return true;
    char* ex = nullptr;
    char* ey = nullptr;
    const double dx = std::strtod(x.c_str(), &ex), dy = std::strtod(y.c_str(), &ey);
    return !x.empty() && !y.empty() && *ex == '\0' && *ey == '\0' && dx == dy;
  };
  auto key = [](const CsvTable& t, size_t r) {
    return t.str(r, t.col("method")) + "|" + t.str(r, t.col("swarm.size")) + "|" + t.str(r, t.col("seed"));
  };
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < tb.rows(); ++i) index[key(tb, i)] = i;
  int n = 0, same = 0;
  const size_t fid = ta.col("swarm.fidelity");
  for (size_t i = 0; i < ta.rows(); ++i) {
    if (ta.str(i, fid) != value) continue;
    ++n;
    const auto it = index.find(key(ta, i));
    if (it == index.end()) continue;
    same += std::all_of(outputs.begin(), outputs.end(), [&](const std::pair<size_t, size_t>& c) {
      return same_cell(ta.str(i, c.first), tb.str(it->second, c.second));
    });
  }
  return {same, n};
}

// ---------------------------------------------------------------- equivalence per point (fresh seeds)

// every (method, size) point's TOST verdict, full against planar, Holm over the points as the
// report's declared equivalence does (analysis/declared.cpp, judge_equivalence)
struct PointTost {
  std::string method;
  long long size = 0;
  double ratio = 0;
  std::string verdict;  // equivalent | different | not determined
};
std::vector<PointTost> point_tosts(Results& R, Batch& b, const std::string& measure, double margin) {
  std::vector<PointTost> out;
  std::vector<double> p, lo, hi;
  for (const auto& m : b.methods)
    for (long long s : b.sizes) {
      const Group &f = R.point(b, m, s, "full"), &pl = R.point(b, m, s, "planar");
      const Tost t = tost(f.samples.at(measure).values, pl.samples.at(measure).values, margin, true, false);
      out.push_back({m, s, t.estimate, ""});
      p.push_back(t.p), lo.push_back(t.p_beyond_low), hi.push_back(t.p_beyond_high);
    }
  p = holm(p), lo = holm(lo), hi = holm(hi);
  for (size_t i = 0; i < out.size(); ++i) {
    const double beyond = std::isnan(lo[i]) ? hi[i] : (std::isnan(hi[i]) ? lo[i] : std::min(lo[i], hi[i]));
    out[i].verdict = p[i] < kAlpha ? "equivalent" : (beyond < kAlpha ? "different" : "not determined");
  }
  // the count must be the report's: the batch's declared entry on this measure and margin
  const Declaration d = R.config_declaration(b.name);
  if (std::none_of(d.equivalences.begin(), d.equivalences.end(), [&](const EquivalenceDecl& e) {
        return e.measure == measure && std::fabs(e.margin - margin) <= 1e-9 && e.relative;
      }))
    throw GenError("configs/" + b.name + ".yaml declares no relative equivalence on " + measure + " at this margin");
  for (const auto& e : d.equivalences) {
    if (e.measure != measure || std::fabs(e.margin - margin) > 1e-9) continue;
    Declaration only;
    only.source = d.source;
    only.equivalences = {e};
    EvalOptions o;
    o.with_ci = false;
    const auto js = evaluate(only, b.data, b.groups, o);
    const int eq = int(std::count_if(out.begin(), out.end(), [](const PointTost& t) { return t.verdict == "equivalent"; }));
    if (js.empty() || js[0].counts.n_for != eq)
      throw GenError(b.name + ": the per-point TOST of " + measure + " disagrees with the declared entry " + e.name);
  }
  return out;
}

// "the baseline at 2; Well at 2, 4 and 16" for points of a batch, methods in the batch's order
std::string points_text(const Batch& b, const std::vector<PointTost>& pts) {
  std::vector<std::pair<std::vector<std::string>, std::vector<long long>>> merged;
  for (const auto& m : b.methods) {
    std::vector<long long> s;
    for (const auto& t : pts)
      if (t.method == m) s.push_back(t.size);
    if (s.empty()) continue;
    const std::string name = m == "baseline" ? "the baseline" : method_title(m);
    auto it = std::find_if(merged.begin(), merged.end(), [&](const auto& p) { return p.second == s; });
    if (it == merged.end()) merged.push_back({{name}, s});
    else it->first.push_back(name);
  }
  std::vector<std::string> parts;
  for (const auto& [ms, s] : merged) {
    std::string who = ms.size() == b.methods.size() ? "every method" : and_list(ms);
    parts.push_back(who + " at " + sizes_text(b.sizes, s));
  }
  return and_list(parts, "; ");
}

// ---------------------------------------------------------------- the starting-charge study

// "1" -> "1.0", as the docs write the levels
std::string level_text(const std::string& v) { return v.find('.') == std::string::npos ? v + ".0" : v; }

// the batch's values of one extra key, in numeric order when they are numbers
std::vector<std::string> extra_values(const Batch& b, const std::string& key) {
  const auto k = std::find(b.data.extra_keys.begin(), b.data.extra_keys.end(), key) - b.data.extra_keys.begin();
  if (size_t(k) == b.data.extra_keys.size()) throw GenError(b.name + ": no swept key " + key);
  std::vector<std::string> v;
  for (const auto& g : b.groups)
    if (std::find(v.begin(), v.end(), g.key.extra[size_t(k)]) == v.end()) v.push_back(g.key.extra[size_t(k)]);
  std::sort(v.begin(), v.end(), [](const std::string& a, const std::string& c) {
    char* ea;
    char* ec;
    const double x = std::strtod(a.c_str(), &ea), y = std::strtod(c.c_str(), &ec);
    return *ea == 0 && *ec == 0 ? x < y : a < c;
  });
  return v;
}

// the point of a method and size at the starting rule and level (keys energy.initial_rule, energy.initial_battery)
const Group& start_point(const Batch& b, const std::string& method, long long size, const std::string& rule,
                         const std::string& level) {
  const auto& keys = b.data.extra_keys;
  for (const Group& g : b.groups) {
    if (g.key.method != method || g.key.swarm_size != size) continue;
    bool ok = true;
    for (size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == "energy.initial_rule") ok = ok && g.key.extra[i] == rule;
      if (keys[i] == "energy.initial_battery") ok = ok && std::stod(g.key.extra[i]) == std::stod(level);
    }
    if (ok) return g;
  }
  throw GenError(b.name + ": no point " + method + " at " + std::to_string(size) + " under " + rule + " " + level);
}
double start_gain(const Batch& b, const std::string& method, long long size, const std::string& rule,
                  const std::string& level, const std::string& measure) {
  return measure_mean(start_point(b, method, size, rule, level), measure) /
         measure_mean(start_point(b, "baseline", size, rule, level), measure);
}
std::string range_text(double lo, double hi) { return fixed(lo, 2) == fixed(hi, 2) ? times(lo) : fixed(lo, 2) + "-" + times(hi); }

// ---------------------------------------------------------------- the sensitivity study's reports

struct Cell {
  double value = NAN;
  std::string mark;  // ▲, ▼ or ""
};
struct ClaimCell {
  std::string verdict, counts;  // "does not hold", "3/8/1"
  double stability = -1;        // the seed bootstrap's share of the same verdict (-1: study.md has none)
};

struct Factor {
  std::string name, key;  // "alpha", "energy.alpha_s (zip: ...)"
  std::vector<std::string> levels;
  std::map<std::string, std::map<long long, std::vector<Cell>>> gains;  // method -> size -> per level
  std::map<int, std::vector<ClaimCell>> claims;                         // claim -> per level
  std::vector<std::string> signature;                                   // per level: its column's text
  // equal work: per level, claim -> (verdict, untestable clause or "")
  std::vector<std::map<int, std::pair<std::string, std::string>>> equal_work;
};
struct Study {
  std::string gain2x;
  std::string runs_line, ticks_line, wall_line;
  std::vector<Factor> factors;
  std::map<std::string, long long> folder_runs;
  std::vector<std::string> default_signature;
};

Study load_study(const fs::path& root) {
  Study st;
  const fs::path dir = root / "docs" / "results" / "sensitivity";
  std::istringstream in(read_file(dir / "study.md"));
  std::string line, section;
  Factor* f = nullptr;
  static const std::regex cell_re(R"(^\s*(\S+) \[[^\]]*\]\s*(▲|▼)?\s*$)");
  static const std::regex claim_re(
      R"(^\s*(holds|does not hold|cannot be judged) \((\d+/\d+/\d+)\)(?:, stability ([01]\.\d\d)|, fragile \(([01]\.\d\d)\))?\s*$)");
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      section = line.substr(3);
      f = nullptr;
      if (section != "Where the gain reaches 2x" && section != "Cost") {
        st.factors.push_back({});
        f = &st.factors.back();
        f->name = section;
      }
      continue;
    }
    if (section == "Where the gain reaches 2x" && !trim(line).empty()) st.gain2x += line;
    if (section == "Cost") {
      if (line.rfind("- runs:", 0) == 0) st.runs_line = line.substr(2);
      if (line.rfind("- robot-ticks", 0) == 0) st.ticks_line = line.substr(2);
      if (line.rfind("- wall time", 0) == 0) st.wall_line = line.substr(2);
      if (line.rfind("| ", 0) == 0 && line.rfind("| folder", 0) != 0) {
        const auto c = split_on(line, '|');
        if (c.size() > 3) st.folder_runs[trim(c[1])] = to_ll(trim(c[2]));
      }
    }
    if (!f) continue;
    if (line.rfind("Factor: ", 0) == 0) {
      const auto semi = line.find("; levels ");
      if (semi == std::string::npos) throw GenError("study.md: factor " + f->name + " names no levels");
      f->key = line.substr(8, semi - 8);
      std::string lv = line.substr(semi + 9);
      lv = trim(lv);
      if (!lv.empty() && lv.back() == '.') lv.pop_back();
      for (const auto& l : split_on(lv, ',')) f->levels.push_back(trim(l));
      f->signature.assign(f->levels.size(), "");
      f->equal_work.assign(f->levels.size(), {});
    }
    if (line.rfind("| ", 0) != 0 || line.rfind("|---", 0) == 0) continue;
    const auto c = split_on(line, '|');
    if (c.size() < f->levels.size() + 2) continue;
    const std::string first = trim(c[1]);
    if (first == "method" || first == "claim") continue;
    if (c.size() == f->levels.size() + 4) {  // | method | size | level cells |
      const long long size = to_ll(trim(c[2]));
      std::vector<Cell> cells;
      for (size_t l = 0; l < f->levels.size(); ++l) {
        std::smatch m;
        const std::string text = c[3 + l];
        f->signature[l] += text + "|";
        if (trim(text) == "–") {
          cells.push_back({});
          continue;
        }
        if (!std::regex_match(text, m, cell_re)) throw GenError("study.md: cannot read the gain '" + text + "'");
        cells.push_back({std::stod(m[1]), m[2].str()});
      }
      f->gains[first][size] = cells;
    } else if (c.size() == f->levels.size() + 3) {  // | claim | level cells |
      const int n = int(to_ll(first));
      for (size_t l = 0; l < f->levels.size(); ++l) {
        std::smatch m;
        const std::string text = c[2 + l];
        if (!std::regex_match(text, m, claim_re)) throw GenError("study.md: cannot read the verdict '" + text + "'");
        const std::string stab = m[3].matched ? m[3].str() : m[4].str();
        f->claims[n].push_back({m[1].str(), m[2].str(), stab.empty() ? -1.0 : std::stod(stab)});
        f->signature[l] += text + "|";
      }
    }
  }
  if (st.factors.empty()) throw GenError("docs/results/sensitivity/study.md: no factor sections");
  // the paper's default level is the column every factor shares (its runs are copies of one another)
  std::map<std::string, int> seen;
  for (const auto& fa : st.factors)
    for (const auto& sig : std::set<std::string>(fa.signature.begin(), fa.signature.end())) ++seen[sig];
  int most = 0;
  for (const auto& [sig, n] : seen)
    if (n > most) {
      most = n;
      st.default_signature = {sig};
    }
  // each factor's report: the claims at equal work
  static const std::regex ew_re(R"(^- \*\*Claim (\d)\*\*: \*\*([^*]+)\*\*: (.*)$)");
  for (auto& fa : st.factors) {
    std::istringstream r(read_file(dir / fa.name / "report.md"));
    bool in_ew = false;
    int level = -1;
    const std::string key = split_ws(fa.key)[0];
    while (std::getline(r, line)) {
      if (line.rfind("## ", 0) == 0) in_ew = line == "## The claims at equal work";
      if (!in_ew) continue;
      if (line.rfind("### ", 0) == 0) {
        level = -1;
        for (size_t l = 0; l < fa.levels.size(); ++l) {
          const std::string want = key + "=" + fa.levels[l];
          const std::string head = line.substr(4);
          if (head == want || head.rfind(want + ",", 0) == 0) level = int(l);
        }
        if (level < 0) throw GenError(fa.name + "/report.md: the level '" + line + "' is not one of study.md's");
      }
      std::smatch m;
      if (level >= 0 && std::regex_match(line, m, ew_re)) {
        const std::string reason = m[3].str();
        const auto nt = reason.find("not testable: ");
        std::string clause = nt == std::string::npos ? "" : reason.substr(nt + 14);
        if (!clause.empty() && clause.back() == '.') clause.pop_back();
        fa.equal_work[size_t(level)][int(to_ll(m[1]))] = {m[2].str(), clause};
      }
    }
  }
  return st;
}

const Factor& factor(const Study& st, const std::string& name) {
  for (const auto& f : st.factors)
    if (f.name == name) return f;
  throw GenError("study.md has no factor '" + name + "'");
}
size_t level_index(const Factor& f, const std::string& level) {
  for (size_t l = 0; l < f.levels.size(); ++l)
    if (f.levels[l] == level) return l;
  throw GenError("factor " + f.name + " has no level '" + level + "'");
}
// the paper's default level of a factor: the first level whose column is the one every factor shares
// (a longer time limit than the paper's can give the same column; it is a level of its own)
bool is_default(const Study& st, const Factor& f, size_t l) {
  if (st.default_signature.empty()) return false;
  for (size_t k = 0; k < f.signature.size(); ++k)
    if (f.signature[k] == st.default_signature[0]) return k == l;
  return false;
}
std::vector<size_t> level_list(const Factor& f, const std::string& spec) {
  std::vector<size_t> out;
  if (spec == "*") {
    for (size_t l = 0; l < f.levels.size(); ++l) out.push_back(l);
  } else {
    for (const auto& l : split_on(spec, ',')) out.push_back(level_index(f, l));
  }
  return out;
}
const Cell& gain_cell(const Factor& f, const std::string& method, long long size, size_t l) {
  const auto m = f.gains.find(method);
  if (m == f.gains.end() || !m->second.count(size)) throw GenError(f.name + ": no gain of " + method + " at " + std::to_string(size));
  return m->second.at(size)[l];
}

// claim n's cell at every level of every factor, the paper's default level (shared by all) once
std::vector<const ClaimCell*> distinct_level_cells(const Study& st, int n) {
  std::vector<const ClaimCell*> out;
  int default_seen = 0;
  for (const auto& f : st.factors)
    for (size_t l = 0; l < f.levels.size(); ++l)
      if (!(is_default(st, f, l) && default_seen++)) out.push_back(&f.claims.at(n)[l]);
  return out;
}

std::string s_table(const Study& st, const Factor& f) {
  struct Col {
    const char* method;
    long long size;
  };
  const std::vector<Col> cols = {{"null", 16}, {"null", 64}, {"null", 256}, {"well", 256}, {"labella+null", 256}};
  std::ostringstream s;
  s << "| level |";
  for (const auto& c : cols) s << " " << method_title(c.method) << " at " << c.size << " |";
  for (int n = 1; n <= 4; ++n) s << " claim " << n << " |";
  s << "\n|---|";
  for (size_t i = 0; i < cols.size() + 4; ++i) s << "---|";
  s << "\n";
  for (size_t l = 0; l < f.levels.size(); ++l) {
    s << "| " << f.levels[l] << (is_default(st, f, l) ? " (paper)" : "") << " |";
    for (const auto& c : cols) {
      const Cell& g = gain_cell(f, c.method, c.size, l);
      s << " " << fixed(g.value, 2) << (g.mark.empty() ? "" : " " + g.mark) << " |";
    }
    for (int n = 1; n <= 4; ++n) {
      const ClaimCell& cc = f.claims.at(n).at(l);
      s << " " << (cc.verdict == "holds" ? "**holds**" : cc.verdict == "does not hold" ? "no" : cc.verdict) << " (" << cc.counts
        << ")" << (fragile(cc.stability) ? ", fragile (" + fixed(cc.stability, 2) + ")" : "") << " |";
    }
    s << "\n";
  }
  return s.str();
}

// ---------------------------------------------------------------- the render speed table (docs/render.md)

// render_bench's JSON as one table: a row per benchmark kind and msaa, a column per frame size and
// robot count, frames/s (wall) with the CPU ms per frame over every thread; the median over repetitions
std::string render_table(const fs::path& file, const std::string& name) {
  const std::string text = read_file(file);
  static const std::regex name_re(R"re("name": "([^"]+)")re"), arg_re(R"((\w+):(\d+))");
  std::vector<std::string> rows, cols;
  std::map<std::pair<std::string, std::string>, std::pair<std::vector<double>, std::vector<double>>> cells;
  auto field = [](const std::string& block, const std::string& key) {
    std::smatch m;
    const std::regex re("\"" + key + "\": ([-0-9.e+]+)");
    return std::regex_search(block, m, re) ? std::stod(m[1]) : NAN;
  };
  for (auto it = std::sregex_iterator(text.begin(), text.end(), name_re); it != std::sregex_iterator(); ++it) {
    const size_t at = size_t(it->position(0));
    const std::string block = text.substr(at, text.find('}', at) - at);
    if (block.find("\"run_type\": \"iteration\"") == std::string::npos) continue;
    const std::string bench = (*it)[1];
    std::map<std::string, std::string> args;
    for (auto a = std::sregex_iterator(bench.begin(), bench.end(), arg_re); a != std::sregex_iterator(); ++a)
      args[(*a)[1]] = (*a)[2];
    const std::string kind = bench.substr(0, bench.find('/'));
    std::string label = kind == "BM_RenderFrame" ? "render only"
                        : kind == "BM_RenderEncode" ? "render + H.264"
                        : kind == "BM_RenderOne" ? "1 recorded run as `render` draws it (compositor, trails, strip) + H.264"
                        : kind == "BM_RenderCompare" ? "2 recorded runs compared + strip + H.264"
                        : kind == "BM_EncodeOnly" ? std::string("H.264 only, ") + (args["libav"] == "1" ? "libavcodec" : "OpenCV writer")
                                                  : kind;
    if (!args.count("h") || !args.count("robots")) throw GenError(name + ": benchmark " + bench + " has no h: or robots: argument");
    const std::string row = label + ", msaa " + (args.count("msaa") ? args["msaa"] : "?");
    const std::string col = args["h"] + "p, " + args["robots"];
    if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
    if (std::find(cols.begin(), cols.end(), col) == cols.end()) cols.push_back(col);
    auto& c = cells[{row, col}];
    c.first.push_back(field(block, "fps"));
    c.second.push_back(field(block, "cpu_ms_per_frame"));
  }
  if (rows.empty()) throw GenError(name + ": no render benchmark runs");
  auto median = [](std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    if (v.empty()) return double(NAN);
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  std::ostringstream s;
  s << "| frames/s (CPU ms per frame) |";
  for (const auto& c : cols) s << " " << c << " |";
  s << "\n| --- |";
  for (size_t i = 0; i < cols.size(); ++i) s << " --- |";
  s << "\n";
  for (const auto& r : rows) {
    s << "| " << r << " |";
    for (const auto& c : cols) {
      const auto it = cells.find({r, c});
      if (it == cells.end()) {
        s << "  |";
        continue;
      }
      const double fps = median(it->second.first), cpu = median(it->second.second);
      s << " " << fixed(fps, 1) << (std::isfinite(cpu) ? " (" + fixed(cpu, 0) + ")" : "") << " |";
    }
    s << "\n";
  }
  std::smatch m;
  static const std::regex date_re(R"re("date": "([^"]+)")re"), cpus_re(R"re("num_cpus": (\d+))re");
  const std::string date = std::regex_search(text, m, date_re) ? m[1].str() : "?";
  const std::string cpus = std::regex_search(text, m, cpus_re) ? m[1].str() : "?";
  s << "\n(from `docs/bench/" << name << "`, " << date << ", " << cpus << " CPUs)";
  return s.str();
}

// ---------------------------------------------------------------- the speed tables (README.md, docs/method.md)

// a Google Benchmark JSON of arena_bench: robot_ticks_per_s of each `BM_KIND/N` (median over its
// repetitions), with the file's date and CPU count for the table's source line
struct Rates {
  std::map<std::string, double> at;  // "BM_ForagingPlanar/16" -> robot-ticks/s
  std::string date, cpus;
};

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

Rates bench_rates(const fs::path& root, const std::string& name) {
  const std::string text = read_file(root / "docs" / "bench" / name);
  static const std::regex name_re(R"re("name": "(BM_\w+/\d+)[^"]*")re"), rate_re(R"re("robot_ticks_per_s": ([-0-9.e+]+))re"),
      date_re(R"re("date": "([^"]+)")re"), cpus_re(R"re("num_cpus": (\d+))re");
  std::map<std::string, std::vector<double>> all;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), name_re); it != std::sregex_iterator(); ++it) {
    const size_t at = size_t(it->position(0));
    const std::string block = text.substr(at, text.find('}', at) - at);
    if (block.find("\"run_type\": \"iteration\"") == std::string::npos) continue;
    std::smatch m;
    if (!std::regex_search(block, m, rate_re)) throw GenError(name + ": benchmark " + (*it)[1].str() + " has no robot_ticks_per_s");
    all[(*it)[1]].push_back(std::stod(m[1]));
  }
  if (all.empty()) throw GenError(name + ": no benchmark runs with robot_ticks_per_s");
  Rates r;
  for (const auto& [k, v] : all) r.at[k] = median_of(v);
  std::smatch m;
  r.date = std::regex_search(text, m, date_re) ? m[1].str().substr(0, 10) : "?";
  r.cpus = std::regex_search(text, m, cpus_re) ? m[1].str() : "?";
  return r;
}

// the robot counts of one benchmark kind, ascending
std::vector<long long> bench_sizes(const Rates& r, const std::string& kind) {
  std::vector<long long> out;
  for (const auto& [k, v] : r.at)
    if (k.rfind(kind + "/", 0) == 0) out.push_back(to_ll(k.substr(kind.size() + 1)));
  std::sort(out.begin(), out.end());
  return out;
}

double rate_at(const Rates& r, const std::string& kind, long long n) {
  const auto it = r.at.find(kind + "/" + std::to_string(n));
  return it == r.at.end() ? NAN : it->second;
}

// digits in threes: "10000" -> "10,000"
std::string grouped(const std::string& d) {
  std::string out;
  for (size_t i = 0; i < d.size(); ++i) {
    if (i > 0 && (d.size() - i) % 3 == 0) out += ',';
    out += d[i];
  }
  return out;
}

// 42.6k below 100k, 1,053k above (the hand-made tables' style)
std::string rate_text(double v) {
  if (!std::isfinite(v)) return "";
  if (v < 1e5) return fixed(v / 1000, 1) + "k";
  return grouped(fixed(v / 1000, 0)) + "k";
}

std::string count_text(long long n) {
  const std::string d = std::to_string(n);
  return d.size() > 4 ? grouped(d) : d;
}

// docs/bench/.../argos_reference.json: ARGoS's examples measured by hand on the machine, one row per case
struct ArgosRow {
  std::string arena;  // "paper" (its area_m2) or "density" (robots_per_m2)
  double area_m2 = NAN, per_m2 = NAN, foraging = NAN, diffusion = NAN;
  long long robots = 0;
};
struct ArgosRef {
  std::vector<ArgosRow> rows;
  std::string how;
};

ArgosRef argos_reference(const fs::path& root, const std::string& name) {
  const std::string text = read_file(root / "docs" / "bench" / name);
  ArgosRef ref;
  std::smatch m;
  static const std::regex how_re(R"re("how": "([^"]+)")re"), row_re(R"(\{[^{}]*"robots"[^{}]*\})");
  if (!std::regex_search(text, m, how_re)) throw GenError(name + ": no \"how\" (how the numbers were measured)");
  ref.how = m[1];
  auto num = [&](const std::string& row, const std::string& key) {
    std::smatch k;
    return std::regex_search(row, k, std::regex("\"" + key + "\": ([-0-9.e+]+)")) ? std::stod(k[1]) : NAN;
  };
  for (auto it = std::sregex_iterator(text.begin(), text.end(), row_re); it != std::sregex_iterator(); ++it) {
    const std::string row = (*it)[0];
    ArgosRow a;
    std::smatch k;
    if (std::regex_search(row, k, std::regex(R"re("arena": "(\w+)")re"))) a.arena = k[1];
    a.area_m2 = num(row, "area_m2"), a.per_m2 = num(row, "robots_per_m2");
    a.robots = (long long)num(row, "robots"), a.foraging = num(row, "foraging"), a.diffusion = num(row, "diffusion");
    if ((a.arena != "paper" && a.arena != "density") || a.robots <= 0 || !std::isfinite(a.foraging) || !std::isfinite(a.diffusion) ||
        (a.arena == "paper" && !std::isfinite(a.area_m2)) || (a.arena == "density" && !std::isfinite(a.per_m2)))
      throw GenError(name + ": a row needs arena (paper with area_m2, or density with robots_per_m2), robots, foraging and diffusion: " + row);
    ref.rows.push_back(a);
  }
  if (ref.rows.empty()) throw GenError(name + ": no rows");
  return ref;
}

// the one speed table: battswarm's arena_bench cases (planar from PLANAR, the 3D s-bot from FULL) beside
// ARGoS's examples (ARGOS) at the same arena and N, with battswarm / ARGoS. The cases are the ones
// tests/bench/arena_bench.cpp builds: BM_Foraging* the paper's task in its arena, BM_ScalingFull random
// walkers at 0.25 robots/m2, BM_ScalingPlanar random walkers at the density of 64 robots in the paper's arena
std::string speed_table(const fs::path& root, const std::string& planar_file, const std::string& full_file, const std::string& argos_file) {
  const Rates planar = bench_rates(root, planar_file), full = bench_rates(root, full_file);
  const ArgosRef ref = argos_reference(root, argos_file);
  const double paper_area = 12.0 * 6.0, full_density = 0.25, planar_density = 64 / paper_area;
  struct Group {
    std::string label, planar_kind, full_kind;
    std::function<bool(const ArgosRow&)> is;
  };
  const std::vector<Group> groups = {
      {"paper arena, " + fixed(paper_area, 0) + " m2 (battswarm: foraging)", "BM_ForagingPlanar", "BM_ForagingFull",
       [&](const ArgosRow& a) { return a.arena == "paper" && std::fabs(a.area_m2 - paper_area) < 1e-9; }},
      {fixed(full_density, 2) + " robots/m2 (battswarm: random walkers)", "", "BM_ScalingFull",
       [&](const ArgosRow& a) { return a.arena == "density" && std::fabs(a.per_m2 - full_density) < 1e-9; }},
      {fixed(planar_density, 2) + " robots/m2 (battswarm: random walkers)", "BM_ScalingPlanar", "",
       [&](const ArgosRow& a) { return a.arena == "density" && std::fabs(a.per_m2 - planar_density) < 1e-9; }},
  };
  auto ratio = [](double a, double b) {
    if (!std::isfinite(a) || !std::isfinite(b)) return std::string();
    return fixed(a / b, a / b < 10 ? 1 : 0) + "x";
  };
  auto pair = [&](double v, const ArgosRow* a) {
    if (!a || !std::isfinite(v)) return std::string();
    return ratio(v, a->foraging) + ", " + ratio(v, a->diffusion);
  };
  std::ostringstream s;
  s << "| arena | N | ARGoS foraging | ARGoS diffusion | battswarm planar | battswarm 3D s-bot |"
       " planar / ARGoS (foraging, diffusion) | 3D s-bot / ARGoS (foraging, diffusion) |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  size_t used = 0;
  for (const auto& g : groups) {
    std::set<long long> sizes;
    for (const auto& a : ref.rows)
      if (g.is(a)) sizes.insert(a.robots);
    if (!g.planar_kind.empty())
      for (long long n : bench_sizes(planar, g.planar_kind)) sizes.insert(n);
    if (!g.full_kind.empty())
      for (long long n : bench_sizes(full, g.full_kind)) sizes.insert(n);
    bool first = true;
    for (long long n : sizes) {
      const ArgosRow* a = nullptr;
      for (const auto& r : ref.rows)
        if (g.is(r) && r.robots == n) a = &r, ++used;
      const double p = g.planar_kind.empty() ? NAN : rate_at(planar, g.planar_kind, n);
      const double f = g.full_kind.empty() ? NAN : rate_at(full, g.full_kind, n);
      s << "| " << (first ? g.label : "") << " | " << count_text(n) << " | " << (a ? rate_text(a->foraging) : "") << " | "
        << (a ? rate_text(a->diffusion) : "") << " | " << rate_text(p) << " | " << rate_text(f) << " | " << pair(p, a) << " | "
        << pair(f, a) << " |\n";
      first = false;
    }
  }
  if (used != ref.rows.size()) throw GenError(argos_file + ": a row matches no arena of the table (paper arena, or a benchmarked density)");
  s << "\n(robot-ticks/s. battswarm: Google Benchmark `arena_bench`, `docs/bench/" << planar_file << "` (" << planar.date << ", "
    << planar.cpus << " CPUs) and `docs/bench/" << full_file << "` (" << full.date << ", " << full.cpus << " CPUs). ARGoS: `docs/bench/"
    << argos_file << "`, " << ref.how << ".)";
  return s.str();
}

// before and after of the 3D s-bot (BEFORE, AFTER): each BM_*Full case both files have, and the speed-up
std::string speedup_table(const fs::path& root, const std::string& before_file, const std::string& after_file) {
  const Rates before = bench_rates(root, before_file), after = bench_rates(root, after_file);
  std::ostringstream s;
  s << "| scenario | robots | before, robot-ticks/s | now, robot-ticks/s | speed-up |\n| --- | --- | --- | --- | --- |\n";
  int rows = 0;
  for (const auto& [kind, label] : std::vector<std::pair<std::string, std::string>>{
           {"BM_ForagingFull", "foraging, paper arena"}, {"BM_ScalingFull", "random walkers, " + fixed(0.25, 2) + " robots/m2"}})
    for (long long n : bench_sizes(after, kind)) {
      const double b = rate_at(before, kind, n), a = rate_at(after, kind, n);
      if (!std::isfinite(b)) continue;
      s << "| " << label << " | " << count_text(n) << " | " << rate_text(b) << " | " << rate_text(a) << " | " << fixed(a / b, 1) << "x |\n";
      ++rows;
    }
  if (!rows) throw GenError(before_file + " and " + after_file + ": no BM_*Full case in both");
  s << "\n(`docs/bench/" << before_file << "`, " << before.date << ", and `docs/bench/" << after_file << "`, " << after.date << ")";
  return s.str();
}

// how cost per robot grows over one benchmark kind's sizes: "1.73x from 64 to 10,000 robots"
std::string cost_growth(const fs::path& root, const std::string& file, const std::string& kind) {
  const Rates r = bench_rates(root, file);
  const auto sizes = bench_sizes(r, kind);
  if (sizes.size() < 2) throw GenError(file + ": fewer than two sizes of " + kind);
  const double first = rate_at(r, kind, sizes.front()), last = rate_at(r, kind, sizes.back());
  return times(first / last) + " from " + count_text(sizes.front()) + " to " + count_text(sizes.back()) + " robots";
}

// ---------------------------------------------------------------- the rank tests' floor (docs/analysis.md)

// the exact signed-rank p of n pairs all of one sign, and with the smallest |difference| of the other sign
std::pair<double, double> wilcoxon_floor(int n) {
  std::vector<double> x, y(size_t(n), 0.0);
  for (int i = 1; i <= n; ++i) x.push_back(i);
  const double p0 = wilcoxon_signed_rank(x, y, TestMethod::Exact).p;
  x[0] = -1;
  const double p1 = wilcoxon_signed_rank(x, y, TestMethod::Exact).p;
  return {p0, p1};
}
// the smallest Holm-adjusted p of k comparisons at `p` in a family of m (the rest at 1)
double holm_of(double p, int k, int m) {
  std::vector<double> v(size_t(m), 1.0);
  for (int i = 0; i < k; ++i) v[size_t(i)] = p;
  return holm(v)[0];
}
// how many comparisons at the floor p0 a family of m needs before one at p1 reaches alpha
int needed_at_floor(double p0, double p1, int m) {
  for (int k = 0; k < m; ++k) {
    std::vector<double> v(size_t(m), 1.0);
    for (int i = 0; i < k; ++i) v[size_t(i)] = p0;
    v[size_t(k)] = p1;
    if (holm(v)[size_t(k)] < kAlpha) return k;
  }
  return -1;
}

std::string g3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

// ---------------------------------------------------------------- the expression language

class Generator {
 public:
  explicit Generator(Results& r) : R(r) {}

  std::string call(const std::string& expr) {
    const auto w = split_ws(expr);
    if (w.empty()) throw GenError("empty expression {}");
    const std::string& fn = w[0];
    auto need = [&](size_t n) {
      if (w.size() != n + 1) throw GenError("{" + expr + "}: " + fn + " takes " + std::to_string(n) + " arguments");
    };
    auto measure = [](const std::string& m) { return m == "eta" ? std::string("eta_prime") : m == "ew" ? std::string("eta_prime_equal_work") : m; };
    auto jmeasure = [](const std::string& m) { return m == "ew" ? std::string("eta_prime_equal_work") : std::string(); };
    // ---- batches
    if (fn == "fig_table") return need(1), fig_table(R, R.batch(w[1]));
    if (fn == "claims_table") return need(4), claims_table(R, w[1], w[2], w[3], w[4]);
    if (fn == "readme_claims_table") return need(4), readme_claims_table(R, w[1], w[2], w[3], w[4]);
    if (fn == "runs") return need(1), std::to_string(R.batch(w[1]).data.runs.size());
    if (fn == "n") {  // runs per point
      need(1);
      const Batch& b = R.batch(w[1]);
      return std::to_string(b.groups.front().n_ok);
    }
    if (fn == "sizes") return need(1), std::to_string(R.batch(w[1]).sizes.front()) + "-" + std::to_string(R.batch(w[1]).sizes.back());
    if (fn == "nsizes") return need(1), std::to_string(R.batch(w[1]).sizes.size());
    if (fn == "nmethods") return need(1), std::to_string(R.batch(w[1]).methods.size());
    if (fn == "nseeds") return need(1), std::to_string(R.batch(w[1]).seeds.size());
    if (fn == "mean") {  // mean B METHOD SIZE MEASURE DIGITS
      need(5);
      return fixed(measure_mean(R.point(R.batch(w[1]), w[2], to_ll(w[3])), measure(w[4])), int(to_ll(w[5])));
    }
    if (fn == "ratio") {  // ratio B METHOD SIZE REFMETHOD MEASURE: mean ratio at one size
      need(5);
      Batch& b = R.batch(w[1]);
      const long long s = to_ll(w[3]);
      return times(measure_mean(R.point(b, w[2], s), measure(w[5])) / measure_mean(R.point(b, w[4], s), measure(w[5])));
    }
    if (fn == "rmax" || fn == "rshare") {  // the most resources any run of the batch collected; a point's mean r over it
      if (w.size() != (fn == "rmax" ? 2u : 4u)) throw GenError("{" + expr + "}: wrong number of arguments");
      Batch& b = R.batch(w[1]);
      double most = 0;
      for (const auto& r : b.data.runs) {
        const auto it = r.values.find("resources_collected");
        if (it != r.values.end()) most = std::max(most, it->second);
      }
      if (fn == "rmax") return fixed(most, 0);
      return fixed(measure_mean(R.point(b, w[2], to_ll(w[3])), "resources_collected") / most, 2);
    }
    if (fn == "share") {  // share B METHOD SIZE NUM DEN: mean NUM / mean DEN
      need(5);
      const Group& g = R.point(R.batch(w[1]), w[2], to_ll(w[3]));
      return pct(measure_mean(g, w[4]) / measure_mean(g, measure(w[5])));
    }
    if (fn == "verdict") {  // verdict B CLAIM [ew]
      if (w.size() != 3 && w.size() != 4) need(2);
      Batch& b = R.batch(w[1]);
      return verdict_with_stability(R.claim(b, int(to_ll(w[2])), w.size() == 4 ? jmeasure(w[3]) : ""));
    }
    if (fn == "tally") {  // tally B CLAIM [ew]
      if (w.size() != 3 && w.size() != 4) need(2);
      Batch& b = R.batch(w[1]);
      return tally_text(R.claim(b, int(to_ll(w[2])), w.size() == 4 ? jmeasure(w[3]) : ""));
    }
    if (fn == "claim_cell") {  // claim_cell B CLAIM [ew]
      if (w.size() != 3 && w.size() != 4) need(2);
      Batch& b = R.batch(w[1]);
      return claim_cell(R, b, int(to_ll(w[2])), w.size() == 4 ? jmeasure(w[3]) : "");
    }
    if (fn == "weakest") return need(2), weakest(R.claim(R.batch(w[1]), int(to_ll(w[2]))));
    if (fn == "halves") return need(2), halves(R.batch(w[1]), int(to_ll(w[2])));
    if (fn == "claim1_at") {  // claim1_at B SIZE: who wins and who loses against the baseline there
      need(2);
      Batch& b = R.batch(w[1]);
      const long long size = to_ll(w[2]);
      std::map<Direction, std::vector<std::string>> by;
      for (const auto& c : R.claim(b, 1).comparisons) {
        const auto g = by_method({c.label});
        if (g[0].second[0] == size) by[c.direction].push_back(method_title(g[0].first) + " (" + times(c.ratio) + ")");
      }
      std::vector<std::string> parts;
      if (!by[Direction::Against].empty()) parts.push_back(and_list(by[Direction::Against]) + (by[Direction::Against].size() == 1 ? " loses" : " lose") + " significantly");
      if (!by[Direction::For].empty()) parts.push_back(and_list(by[Direction::For]) + (by[Direction::For].size() == 1 ? " wins" : " win") + " significantly");
      if (!by[Direction::None].empty()) parts.push_back(and_list(by[Direction::None]) + " not detectably different");
      return "at " + std::to_string(size) + " robots " + and_list(parts, "; ");
    }
    if (fn == "slope") return need(2), slope_text(R.claim(R.batch(w[1]), 3, jmeasure(w[2])));
    if (fn == "pairing") {  // pairing B1,B2,...: mean correlation of eta' of a seed's runs across methods
      need(1);
      const Correlation c = seed_correlation(R, split_on(w[1], ','));
      return signed2(c.mean) + " (over " + std::to_string(c.pairs) + " pairs of points, " + signed2(c.lo) + " to " +
             signed2(c.hi) + ")";
    }
    // ---- the fidelity batch
    if (fn == "fid_points") return need(1), std::to_string(fidelity_check(R, R.batch(w[1])).points);
    if (fn == "fid_differ") {
      need(1);
      const FidelityCheck c = fidelity_check(R, R.batch(w[1]));
      return std::to_string(c.differ_eta) + " differ on η′ and " + std::to_string(c.differ_r) + " on r";
    }
    if (fn == "fid_range") {
      need(1);
      const FidelityCheck c = fidelity_check(R, R.batch(w[1]));
      return fixed(c.lo, 2) + "-" + fixed(c.hi, 2);
    }
    if (fn == "fid_verdicts") {  // fid_verdicts B: claim -> planar / full verdicts
      need(1);
      Batch& b = R.batch(w[1]);
      std::vector<std::string> parts;
      bool same = true;
      for (int n = 1; n <= 3; ++n) {
        const Judgement &p = R.claim(b, n, "", "swarm.fidelity=planar"), &f = R.claim(b, n, "", "swarm.fidelity=full");
        same = same && p.verdict == f.verdict;
        parts.push_back("claim " + std::to_string(n) + " " + verdict_with_stability(p) + " planar, " + verdict_with_stability(f) + " full");
      }
      return std::string(same ? "Claims 1-3 get the same verdict under both" : "The fidelities' verdicts differ") + " (claim 4's methods are not in the batch): " + join(parts, "; ");
    }
    if (fn == "fid_equivalence") {  // the declared TOST: how many points are equivalent / different / not determined
      need(1);
      Batch& b = R.batch(w[1]);
      const Declaration d = R.config_declaration(w[1]);
      Declaration only;
      only.source = d.source;
      only.equivalences = d.equivalences;
      EvalOptions o;
      o.stability_resamples = d.stability_resamples;
      std::vector<std::string> parts;
      for (const auto& j : evaluate(only, b.data, b.groups, o))
        parts.push_back("**" + verdict_with_stability(j) + "**: " + without_lists(j.reason));
      return join(parts, "; ");
    }
    // ---- equivalence per point, full against planar (a batch sweeping swarm.fidelity)
    if (fn == "fid_eq" || fn == "fid_eq_at" || fn == "fid_nd_at" || fn == "fid_diff") {
      need(3);  // fid_* B eta|r PERCENT
      Batch& b = R.batch(w[1]);
      const std::string m = w[2] == "r" ? "resources_collected" : measure(w[2]);
      const auto pts = point_tosts(R, b, m, std::stod(w[3]) / 100);
      std::vector<PointTost> eq, nd, up, down;
      for (const auto& t : pts) (t.verdict == "equivalent" ? eq : t.verdict == "different" ? (t.ratio > 1 ? up : down) : nd).push_back(t);
      if (fn == "fid_eq") return std::to_string(eq.size()) + " of " + std::to_string(pts.size());
      if (fn == "fid_eq_at") return eq.empty() ? "no point" : points_text(b, eq);
      if (fn == "fid_nd_at") return nd.empty() ? "no point" : points_text(b, nd);
      std::string s = std::to_string(up.size() + down.size());
      std::vector<std::string> parts;
      if (!up.empty()) parts.push_back("full higher at " + points_text(b, up));
      if (!down.empty()) parts.push_back("full lower at " + points_text(b, down));
      return parts.empty() ? s : s + " (" + join(parts, "; ") + ")";
    }
    if (fn == "fid_lean") {  // fid_lean B eta|r: the size where every method leans one way the most
      need(2);
      Batch& b = R.batch(w[1]);
      const std::string m = w[2] == "r" ? "resources_collected" : measure(w[2]);
      long long best_size = -1;
      double best = 0, best_lo = 0, best_hi = 0;
      for (long long s : b.sizes) {
        double lo = 1e300, hi = -1e300;
        for (const auto& meth : b.methods) {
          const double r = measure_mean(R.point(b, meth, s, "full"), m) / measure_mean(R.point(b, meth, s, "planar"), m);
          lo = std::min(lo, r), hi = std::max(hi, r);
        }
        if (lo < 1 && hi > 1) continue;  // the methods lean both ways
        const double dev = std::max(std::fabs(1 - lo), std::fabs(1 - hi));
        if (dev > best) best = dev, best_size = s, best_lo = lo, best_hi = hi;
      }
      if (best_size < 0) return "no size where every method leans the same way";
      const bool lower = best_hi < 1;
      const double a = std::fabs(1 - (lower ? best_hi : best_lo)), z = std::fabs(1 - (lower ? best_lo : best_hi));
      const std::string by = fixed(100 * a, 0) == fixed(100 * z, 0) ? pct(a) : fixed(100 * a, 0) + "-" + pct(z);
      return "at " + std::to_string(best_size) + " robots, where the full model is " + (lower ? "lower" : "higher") + " on " +
             (w[2] == "r" ? "r" : "η′") + " for every method, by " + by + " (full / planar " + fixed(best_lo, 2) + "-" +
             fixed(best_hi, 2) + ")";
    }
    // ---- the starting-charge study (energy.initial_rule x energy.initial_battery)
    auto smeasure = [&](const std::string& m) {
      return m == "used" ? std::string("eta_used") : m == "charged" ? std::string("eta_charged") : measure(m);
    };
    if (fn == "sc_levels") {  // sc_levels B: "0.5-1.0"
      need(1);
      const auto v = extra_values(R.batch(w[1]), "energy.initial_battery");
      return level_text(v.front()) + "-" + level_text(v.back());
    }
    if (fn == "sc_gain") {  // sc_gain B METHOD SIZE RULE LEVEL MEASURE
      need(6);
      return times(start_gain(R.batch(w[1]), w[2], to_ll(w[3]), w[4], w[5], smeasure(w[6])));
    }
    if (fn == "sc_mean") {  // sc_mean B METHOD SIZE RULE LEVEL MEASURE DIGITS
      need(7);
      return fixed(measure_mean(start_point(R.batch(w[1]), w[2], to_ll(w[3]), w[4], w[5]), smeasure(w[6])), int(to_ll(w[7])));
    }
    if (fn == "sc_range" || fn == "sc_level_spread" || fn == "sc_rule_spread") {  // B METHOD SIZES MEASURE
      need(4);
      Batch& b = R.batch(w[1]);
      const auto rules = extra_values(b, "energy.initial_rule"), levels = extra_values(b, "energy.initial_battery");
      double lo = 1e300, hi = -1e300, level_spread = 0, rule_spread = 0;
      for (const auto& s : split_on(w[3], ',')) {
        for (const auto& rule : rules) {
          double a = 1e300, z = -1e300;
          for (const auto& l : levels) {
            const double g = start_gain(b, w[2], to_ll(s), rule, l, smeasure(w[4]));
            lo = std::min(lo, g), hi = std::max(hi, g), a = std::min(a, g), z = std::max(z, g);
          }
          level_spread = std::max(level_spread, z - a);
        }
        for (const auto& l : levels) {
          double a = 1e300, z = -1e300;
          for (const auto& rule : rules) {
            const double g = start_gain(b, w[2], to_ll(s), rule, l, smeasure(w[4]));
            a = std::min(a, g), z = std::max(z, g);
          }
          rule_spread = std::max(rule_spread, z - a);
        }
      }
      if (fn == "sc_range") return range_text(lo, hi);
      return fixed(fn == "sc_level_spread" ? level_spread : rule_spread, 2);
    }
    if (fn == "sc_rule") {  // sc_rule B METHOD SIZE MEASURE: what the spec's rule (own) does against same, per level
      need(4);
      Batch& b = R.batch(w[1]);
      auto levels = extra_values(b, "energy.initial_battery");
      std::reverse(levels.begin(), levels.end());
      std::vector<std::string> raises, lowers, keeps;
      for (const auto& l : levels) {
        const double own = start_gain(b, w[2], to_ll(w[3]), "own", l, smeasure(w[4]));
        const double same = start_gain(b, w[2], to_ll(w[3]), "same", l, smeasure(w[4]));
        const std::string t = level_text(l) + " (" + times(own) + " against " + times(same) + ")";
        (fixed(own, 2) == fixed(same, 2) ? keeps : own > same ? raises : lowers).push_back(t);
      }
      std::vector<std::string> parts;
      if (!raises.empty()) parts.push_back("raises it at level " + and_list(raises));
      if (!lowers.empty()) parts.push_back("lowers it at " + std::string(raises.empty() ? "level " : "") + and_list(lowers));
      if (!keeps.empty()) parts.push_back("leaves it at " + and_list(keeps));
      return and_list(parts, " but ");
    }
    if (fn == "copies") {  // copies A VALUE B: runs of A at swarm.fidelity=VALUE identical to B's
      need(3);
      const auto [same, n] = copied_runs(R, w[1], w[2], w[3]);
      return std::to_string(same) + " of " + std::to_string(n);
    }
    if (fn == "seeds") {
      need(1);
      const Batch& b = R.batch(w[1]);
      return std::to_string(b.seeds.front()) + "-" + std::to_string(b.seeds.back());
    }
    if (fn == "bench") {  // bench FILE NAME FIELD: a number of a committed benchmark JSON
      need(3);
      const std::string text = read_file(R.root() / "docs" / "bench" / w[1]);
      const auto at = text.find("\"name\": \"" + w[2] + "\"");
      if (at == std::string::npos) throw GenError(w[1] + ": no benchmark " + w[2]);
      const std::regex re("\"" + w[3] + "\": ([0-9.e+]+)");
      std::smatch m;
      const std::string rest = text.substr(at, text.find('}', at) - at);
      if (!std::regex_search(rest, m, re)) throw GenError(w[1] + ": " + w[2] + " has no " + w[3]);
      return m[1].str();
    }
    if (fn == "render_table") return need(1), render_table(R.root() / "docs" / "bench" / w[1], w[1]);
    if (fn == "speed_table") return need(3), speed_table(R.root(), w[1], w[2], w[3]);  // speed_table PLANAR FULL ARGOS
    if (fn == "speedup_table") return need(2), speedup_table(R.root(), w[1], w[2]);    // speedup_table BEFORE AFTER
    if (fn == "cost_growth") return need(2), cost_growth(R.root(), w[1], w[2]);        // cost_growth FILE BM_KIND
    if (fn == "speedup_range") {  // speedup_range BEFORE AFTER BM_KIND: the smallest and largest after/before
      need(3);
      const Rates b = bench_rates(R.root(), w[1]), a = bench_rates(R.root(), w[2]);
      double lo = INFINITY, hi = -INFINITY;
      for (long long n : bench_sizes(a, w[3])) {
        const double x = rate_at(a, w[3], n) / rate_at(b, w[3], n);
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
      }
      if (!std::isfinite(lo)) throw GenError(w[1] + " and " + w[2] + ": no " + w[3] + " in both");
      return fixed(lo, 0) + "-" + fixed(hi, 0) + "x";
    }
    if (fn == "minutes") {  // minutes FILE NAME: wall_time_s in minutes
      need(2);
      return fixed(std::stod(call("bench " + w[1] + " " + w[2] + " wall_time_s")) / 60, 0);
    }
    // ---- the sensitivity study
    if (fn.rfind("s_", 0) == 0) return study_call(fn, w, expr);
    // ---- the rank tests' floor
    if (fn == "wfloor") return need(1), g3(wilcoxon_floor(int(to_ll(w[1]))).first);
    if (fn == "wnext") return need(1), g3(wilcoxon_floor(int(to_ll(w[1]))).second);
    if (fn == "wfloor_holm") {  // wfloor_holm N M: the floor times Holm's largest factor
      need(2);
      return fixed(holm_of(wilcoxon_floor(int(to_ll(w[1]))).first, 1, int(to_ll(w[2]))), 3);
    }
    if (fn == "wfloor_needed") {
      need(2);
      const auto [p0, p1] = wilcoxon_floor(int(to_ll(w[1])));
      return std::to_string(needed_at_floor(p0, p1, int(to_ll(w[2]))));
    }
    if (fn == "ufloor" || fn == "ufloor_holm") {  // ufloor N M [FAMILY]: the smallest U test p, N against M runs
      if (w.size() != (fn == "ufloor" ? 3u : 4u)) throw GenError("{" + expr + "}: wrong number of arguments");
      std::vector<double> a, b;
      for (long long i = 0; i < to_ll(w[1]); ++i) a.push_back(double(i));
      for (long long i = 0; i < to_ll(w[2]); ++i) b.push_back(double(1000 + i));
      const double p = mann_whitney_u(a, b).p;
      return fn == "ufloor" ? g3(p) : g3(holm_of(p, 1, int(to_ll(w[3]))));
    }
    if (fn == "alpha") return need(0), g3(kAlpha);
    if (fn == "resamples") return need(0), std::to_string(paper_claims_declaration().stability_resamples);
    if (fn == "fragile_below") {  // the stability under which a verdict is fragile (declared.h `fragile`)
      need(0);
      Judgement j;
      double lo = 0, hi = 1;
      for (int i = 0; i < 60; ++i) {
        j.stability = (lo + hi) / 2;
        (fragile(j) ? lo : hi) = j.stability;
      }
      return fixed(hi, 2);
    }
    if (fn == "ew_count") {  // the equal-work count of a batch's runs
      need(1);
      std::set<long long> counts;
      for (const auto& r : R.batch(w[1]).data.runs) {
        const auto a = r.values.find("eta_prime_equal_work"), e = r.values.find("equal_work_energy_in");
        if (a != r.values.end() && e != r.values.end()) counts.insert(std::llround(a->second * e->second));
      }
      if (counts.size() != 1) throw GenError(w[1] + ": not one equal-work count");
      const long long c = *counts.begin();
      const char* th = c % 10 == 1 && c % 100 != 11 ? "st" : c % 10 == 2 && c % 100 != 12 ? "nd" : c % 10 == 3 && c % 100 != 13 ? "rd" : "th";
      return std::to_string(c) + th;
    }
    if (fn == "fid_margin") {  // the declared equivalence margin, in per cent
      need(1);
      const Declaration d = R.config_declaration(w[1]);
      if (d.equivalences.empty()) throw GenError(w[1] + ".yaml declares no equivalence");
      return fixed(100 * d.equivalences[0].margin, 0) + " %" + (d.equivalences[0].relative ? "" : " (absolute)");
    }
    throw GenError("{" + expr + "}: unknown function " + fn);
  }

  std::string render(const std::string& tmpl) {
    std::string out;
    for (size_t i = 0; i < tmpl.size(); ++i) {
      if (tmpl[i] == '{' && i + 1 < tmpl.size() && tmpl[i + 1] == '{') {
        out += '{';
        ++i;
      } else if (tmpl[i] == '}' && i + 1 < tmpl.size() && tmpl[i + 1] == '}') {
        out += '}';
        ++i;
      } else if (tmpl[i] == '{') {
        const auto end = tmpl.find('}', i);
        if (end == std::string::npos) throw GenError("an expression '{' is never closed");
        out += call(tmpl.substr(i + 1, end - i - 1));
        i = end;
      } else {
        out += tmpl[i];
      }
    }
    return out;
  }

 private:
  Results& R;
  std::optional<Study> study_;

  const Study& study() {
    if (!study_) study_ = load_study(R.root());
    return *study_;
  }

  std::string study_call(const std::string& fn, const std::vector<std::string>& w, const std::string& expr) {
    const Study& st = study();
    auto need = [&](size_t n) {
      if (w.size() != n + 1) throw GenError("{" + expr + "}: " + fn + " takes " + std::to_string(n) + " arguments");
    };
    if (fn == "s_table") return need(1), s_table(st, factor(st, w[1]));
    if (fn == "s_key") return need(1), factor(st, w[1]).key;
    if (fn == "s_levels") return need(1), and_list(factor(st, w[1]).levels);
    if (fn == "s_gain2x") return need(0), st.gain2x;
    if (fn == "s_factors") return need(0), std::to_string(st.factors.size());
    if (fn == "s_cost") {
      need(0);
      long long total = 0, per_level = -1;
      for (const auto& [f, n] : st.folder_runs) total += n;
      const Factor& any = st.factors.front();
      per_level = st.folder_runs.at(any.name) / (long long)any.levels.size();
      const long long copies = (long long)(st.factors.size() - 1) * per_level;
      std::ostringstream s;
      s << "- " << st.runs_line << "\n- " << st.ticks_line << "\n- " << st.wall_line << "\n\n"
        << "These count every run in every factor's folder. The paper's default level (" << per_level
        << " runs) is in each of the " << st.factors.size() << " factors but was simulated once: "
        << copies << " of the " << total << " runs are copies (`--reuse`), so " << total - copies
        << " runs were simulated, and the robot-ticks and the rate above, which include the copies, overstate "
           "the simulation's work and speed (the copies took no simulated time).";
      return s.str();
    }
    if (fn == "s_new_runs") {  // runs each factor simulated itself
      need(0);
      const Factor& any = st.factors.front();
      const long long n = st.folder_runs.at(any.name);
      return std::to_string(n - n / (long long)any.levels.size());
    }
    if (fn == "s_gain") {  // s_gain F LEVEL METHOD SIZE
      need(4);
      const Factor& f = factor(st, w[1]);
      return times(gain_cell(f, w[3], to_ll(w[4]), level_index(f, w[2])).value);
    }
    if (fn == "s_range") {  // s_range F LEVELS METHODS SIZES: min-max of the gains
      need(4);
      const Factor& f = factor(st, w[1]);
      double lo = 1e300, hi = -1e300;
      for (size_t l : level_list(f, w[2]))
        for (const auto& m : split_on(w[3], ','))
          for (const auto& s : split_on(w[4], ',')) {
            const double v = gain_cell(f, m, to_ll(s), l).value;
            if (!std::isfinite(v)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
      return fixed(lo, 2) == fixed(hi, 2) ? times(lo) : fixed(lo, 2) + "-" + times(hi);
    }
    if (fn == "s_sig") {  // s_sig F LEVELS METHODS SIZES: how many of those gains are significant
      need(4);
      const Factor& f = factor(st, w[1]);
      int n = 0, sig = 0;
      const std::vector<std::string> methods = w[3] == "*" ? std::vector<std::string>{} : split_on(w[3], ',');
      for (size_t l : level_list(f, w[2]))
        for (const auto& [m, by_size] : f.gains) {
          if (!methods.empty() && std::find(methods.begin(), methods.end(), m) == methods.end()) continue;
          for (const auto& s : split_on(w[4], ',')) {
            ++n;
            sig += !gain_cell(f, m, to_ll(s), l).mark.empty();
          }
        }
      return (sig == 0 ? std::string("none") : std::to_string(sig)) + " of the " + std::to_string(n);
    }
    if (fn == "s_spread") {  // s_spread F LEVELS METHODS SIZES: the largest change of a gain across the levels
      need(4);
      const Factor& f = factor(st, w[1]);
      double spread = 0;
      std::vector<std::string> methods = split_on(w[3], ',');
      if (w[3] == "*") {
        methods.clear();
        for (const auto& [m, by_size] : f.gains) methods.push_back(m);
      }
      for (const auto& m : methods)
        for (const auto& s : split_on(w[4], ',')) {
          double lo = 1e300, hi = -1e300;
          for (size_t l : level_list(f, w[2])) {
            const double v = gain_cell(f, m, to_ll(s), l).value;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
          spread = std::max(spread, hi - lo);
        }
      return fixed(spread, 3);
    }
    if (fn == "s_claim") {  // s_claim F LEVEL N: "3/8/1"
      need(3);
      const Factor& f = factor(st, w[1]);
      return f.claims.at(int(to_ll(w[3]))).at(level_index(f, w[2])).counts;
    }
    if (fn == "s_holds") {  // s_holds F N: the levels where claim N holds
      need(2);
      const Factor& f = factor(st, w[1]);
      std::vector<std::string> at;
      for (size_t l = 0; l < f.levels.size(); ++l)
        if (f.claims.at(int(to_ll(w[2])))[l].verdict == "holds") at.push_back(f.levels[l]);
      return at.empty() ? "at no level" : "at " + and_list(at);
    }
    if (fn == "s_changes") {  // s_changes F: which claims' verdicts change across the levels
      need(1);
      const Factor& f = factor(st, w[1]);
      std::vector<std::string> parts;
      for (const auto& [n, cells] : f.claims) {
        std::map<std::string, std::vector<std::string>> by;
        for (size_t l = 0; l < cells.size(); ++l) by[cells[l].verdict].push_back(f.levels[l]);
        if (by.size() < 2) continue;
        std::vector<std::string> vs;
        for (const auto& [v, ls] : by) vs.push_back(v + " at " + and_list(ls));
        parts.push_back("claim " + std::to_string(n) + " " + and_list(vs, ", "));
      }
      if (parts.empty()) {
        const auto& c = f.claims.begin()->second;
        bool all_no = true;
        for (const auto& [n, cells] : f.claims) all_no = all_no && cells[0].verdict == "does not hold";
        return all_no ? "no claim holds at any level" : "no claim's verdict changes across the levels (" + c[0].verdict + ")";
      }
      return and_list(parts, "; ") + "; the other claims keep their verdict";
    }
    if (fn == "s_holds_all") {  // s_holds_all N: distinct levels (the default once) where claim N holds
      need(1);
      const std::vector<const ClaimCell*> cells = distinct_level_cells(st, int(to_ll(w[1])));
      const long holds = std::count_if(cells.begin(), cells.end(), [](const ClaimCell* c) { return c->verdict == "holds"; });
      return std::to_string(holds) + " of " + std::to_string(cells.size());
    }
    if (fn == "s_fragile_all") {  // s_fragile_all N: of the distinct levels where claim N holds, how many are fragile
      need(1);
      int holds = 0, weak = 0;
      bool known = true;
      for (const ClaimCell* c : distinct_level_cells(st, int(to_ll(w[1])))) {
        if (c->verdict != "holds") continue;
        ++holds;
        weak += fragile(c->stability);
        known = known && c->stability >= 0;
      }
      if (!known) throw GenError("{" + expr + "}: study.md gives no stability for its verdicts");
      if (holds == 0) return "it holds nowhere";
      if (weak == 0) return "none of them fragile";
      return (weak == holds ? std::string("all ") : std::string()) + std::to_string(weak) + " of them fragile, stability under 0.8";
    }
    if (fn == "s_default_claim") {  // s_default_claim N: the default level's verdict and counts
      need(1);
      for (const auto& f : st.factors)
        for (size_t l = 0; l < f.levels.size(); ++l)
          if (is_default(st, f, l)) {
            const ClaimCell& c = f.claims.at(int(to_ll(w[1])))[l];
            return c.verdict + " (" + c.counts + ")" + stability_clause(c.stability);
          }
      throw GenError("no default level found in study.md");
    }
    if (fn == "s_best_claim") {  // s_best_claim N: the levels with the most comparisons for claim N
      need(1);
      const int n = int(to_ll(w[1]));
      int best = -1;
      std::vector<std::string> at;
      std::string counts;
      for (const auto& f : st.factors)
        for (size_t l = 0; l < f.levels.size(); ++l) {
          const ClaimCell& c = f.claims.at(n)[l];
          const int k = int(to_ll(split_on(c.counts, '/')[0]));
          const std::string name = f.name + " " + f.levels[l];
          if (k > best) {
            best = k;
            at = {name};
            counts = c.counts;
          } else if (k == best && !is_default(st, f, l)) {
            at.push_back(name);
          }
        }
      return counts + " at " + and_list(at);
    }
    if (fn == "s_worst_claim") {  // s_worst_claim N: the levels with the most comparisons against claim N
      need(1);
      const int n = int(to_ll(w[1]));
      int worst = -1;
      std::vector<std::string> at;
      std::string counts;
      for (const auto& f : st.factors)
        for (size_t l = 0; l < f.levels.size(); ++l) {
          const ClaimCell& c = f.claims.at(n)[l];
          const int k = int(to_ll(split_on(c.counts, '/')[2]));
          const std::string name = f.name + " " + f.levels[l];
          if (k > worst) {
            worst = k;
            at = {name};
            counts = c.counts;
          } else if (k == worst && !is_default(st, f, l)) {
            at.push_back(name + " (" + c.counts + ")");
          }
        }
      return counts + " at " + and_list(at);
    }
    if (fn == "s_ew_untestable") {  // the equal-work verdicts that lean on comparisons no run could make
      need(0);
      std::ostringstream s;
      s << "| factor | level | claims at equal work with comparisons not testable |\n| --- | --- | --- |\n";
      int rows = 0;
      for (const auto& f : st.factors)
        for (size_t l = 0; l < f.levels.size(); ++l) {
          std::vector<std::string> parts;
          for (const auto& [n, v] : f.equal_work[l])
            if (!v.second.empty()) parts.push_back("claim " + std::to_string(n) + " **" + v.first + "** (" + v.second + ")");
          if (parts.empty()) continue;
          ++rows;
          s << "| " << f.name << " | " << f.levels[l] << " | " << join(parts, "; ") << " |\n";
        }
      if (rows == 0) return "No equal-work comparison of the study lacks values.";
      return s.str();
    }
    if (fn == "s_ew_levels") {  // how many levels have an untestable equal-work comparison
      need(0);
      int rows = 0;
      for (const auto& f : st.factors)
        for (size_t l = 0; l < f.levels.size(); ++l)
          rows += std::any_of(f.equal_work[l].begin(), f.equal_work[l].end(), [](const auto& p) { return !p.second.second.empty(); });
      return std::to_string(rows);
    }
    throw GenError("{" + expr + "}: unknown function " + fn);
  }
};

// ---------------------------------------------------------------- regions and the digit check

const std::string kOpen = "<!-- gen ", kClose = "<!-- /gen -->";

struct Region {
  size_t tmpl_begin, tmpl_end, body_begin, body_end;  // byte offsets
  int line;
};

int line_of(const std::string& text, size_t at) { return 1 + int(std::count(text.begin(), text.begin() + long(at), '\n')); }

std::vector<Region> regions(const std::string& text, const std::string& file) {
  std::vector<Region> out;
  for (size_t at = text.find(kOpen); at != std::string::npos; at = text.find(kOpen, at)) {
    Region r;
    r.line = line_of(text, at);
    r.tmpl_begin = at + kOpen.size();
    r.tmpl_end = text.find("-->", r.tmpl_begin);
    if (r.tmpl_end == std::string::npos) throw GenError(file + ":" + std::to_string(r.line) + ": a region's marker is never closed");
    r.body_begin = r.tmpl_end + 3;
    if (r.body_begin < text.size() && text[r.body_begin] == '\n') ++r.body_begin;
    r.body_end = text.find(kClose, r.body_begin);
    if (r.body_end == std::string::npos) throw GenError(file + ":" + std::to_string(r.line) + ": a region has no " + kClose);
    const size_t next = text.find(kOpen, r.body_begin);
    if (next != std::string::npos && next < r.body_end) throw GenError(file + ":" + std::to_string(r.line) + ": a region opens inside another");
    out.push_back(r);
    at = r.body_end + kClose.size();
  }
  return out;
}

std::string fill(Generator& g, const std::string& text, const std::string& file) {
  std::string out;
  size_t pos = 0;
  for (const Region& r : regions(text, file)) {
    std::string body;
    try {
      body = g.render(trim(text.substr(r.tmpl_begin, r.tmpl_end - r.tmpl_begin)));
    } catch (const std::exception& e) {
      throw GenError(file + ":" + std::to_string(r.line) + ": " + e.what());
    }
    out += text.substr(pos, r.body_begin - pos) + trim(body) + "\n";
    pos = r.body_end;
  }
  return out + text.substr(pos);
}

// digits typed by hand: what is left of `text` (one line range) outside regions, code and link targets,
// less the names that carry digits (Fig. 1, claim 2, 3D, Table 2, Eqs. 4-6)
std::vector<std::string> hand_numbers(const std::string& text, int first_line, int last_line, const std::string& file) {
  std::string t = text;
  for (const Region& r : regions(text, file))
    for (size_t i = r.tmpl_begin - kOpen.size(); i < r.body_end + kClose.size(); ++i)
      if (t[i] != '\n') t[i] = ' ';
  std::vector<std::string> out;
  std::istringstream in(t);
  std::string line;
  bool fence = false;
  static const std::vector<std::regex> allowed = {
      std::regex(R"(`[^`]*`)"),                                   // code
      std::regex(R"(\]\([^)]*\))"),                               // link targets
      std::regex(R"(<!--.*?-->)"),                                // comments
      std::regex(R"(Figs?\. [12](( and |, )[12])?)"),             // figure names
      std::regex(R"([Cc]laims? [1-4]((, | and | or |-)[1-4])*)"), // claim numbers
      std::regex(R"(\b3D\b)"),
      std::regex(R"(Table [0-9]+)"),
      std::regex(R"(Eqs?\. [0-9]+(-[0-9]+)?)"),
      std::regex(R"(Debian 12)"),
      std::regex(R"(H\.264)"),                                   // the codec's name
      std::regex(R"(95 ?%)"),                                     // the CIs' level, a name here
  };
  for (int n = 1; std::getline(in, line); ++n) {
    if (n < first_line || n > last_line) continue;
    if (line.rfind("```", 0) == 0) {
      fence = !fence;
      continue;
    }
    if (fence) continue;
    std::string rest = line;
    for (const auto& re : allowed) rest = std::regex_replace(rest, re, " ");
    if (std::any_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; }))
      out.push_back(file + ":" + std::to_string(n) + ": a number typed by hand (put it in a generated region): " + trim(line));
  }
  return out;
}

// one section of a doc: from its heading to the next `## ` heading, or to the first line starting with
// `until` when that comes first (the speed part of a section that goes on about other costs)
std::pair<int, int> section_lines(const std::string& text, const std::string& heading, const std::string& file,
                                  const std::string& until = "") {
  std::istringstream in(text);
  std::string line;
  int first = -1, last = 1 << 30;
  for (int n = 1; std::getline(in, line); ++n) {
    if (first < 0 && line.rfind(heading, 0) == 0) first = n;
    else if (first > 0 && (line.rfind("## ", 0) == 0 || (!until.empty() && line.rfind(until, 0) == 0))) {
      last = n - 1;
      break;
    }
  }
  if (first < 0) throw GenError(file + " has no section '" + heading + "'");
  return {first, last};
}

// ---------------------------------------------------------------- batch folders for `battswarm report`

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void rebuild_batches(const fs::path& root, const fs::path& out) {
  for (const auto& e : fs::directory_iterator(root / "docs" / "results")) {
    const std::string file = e.path().filename().string();
    const std::string suffix = "_runs.csv";
    if (file.size() <= suffix.size() || file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string name = file.substr(0, file.size() - suffix.size());
    const fs::path config = root / "configs" / (name + ".yaml");
    if (!fs::exists(config)) {
      std::cerr << "docgen: no configs/" << name << ".yaml for docs/results/" << file << "; skipped\n";
      continue;
    }
    const fs::path dir = out / name;
    fs::create_directories(dir);
    fs::copy_file(e.path(), dir / "runs.csv", fs::copy_options::overwrite_existing);
    fs::copy_file(config, dir / "batch.yaml", fs::copy_options::overwrite_existing);
    // manifest.csv: run_id, the swept keys, seed (docs/formats.md), every run being in runs.csv
    const BatchData b = load_batch(dir.string());
    const CsvTable t = CsvTable::read((dir / "runs.csv").string(), true);
    std::ofstream m(dir / "manifest.csv", std::ios::binary);
    m << "run_id";
    for (const auto& k : b.swept_keys) m << "," << csv_field(k);
    m << ",seed\n";
    for (size_t r = 0; r < t.rows(); ++r) {
      m << csv_field(t.str(r, 0));
      for (size_t k = 0; k < b.swept_keys.size(); ++k) m << "," << csv_field(t.str(r, 2 + k));
      m << "," << t.str(r, t.col("seed")) << "\n";
    }
    if (!m) throw GenError((dir / "manifest.csv").string() + ": cannot write");
    std::cout << name << "\n";
  }
}

// docs/render.md has one region (its speed table) and numbers of its own elsewhere: no digit check there;
// docs/method.md is checked in its speed part only (the rest records one-off measurements)
const std::vector<std::string> kDocs = {"README.md", "docs/reproduction.md", "docs/analysis.md", "docs/render.md", "docs/method.md"};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: docgen ROOT [--check | --lint | --rebuild-batches DIR]\n";
    return 2;
  }
  const fs::path root = argv[1];
  const std::string mode = argc >= 3 ? argv[2] : "";
  try {
    if (mode == "--rebuild-batches") {
      if (argc != 4) throw GenError("--rebuild-batches needs a folder");
      rebuild_batches(root, argv[3]);
      return 0;
    }
    if (!mode.empty() && mode != "--check" && mode != "--lint") throw GenError("unknown option " + mode);
    const bool check = mode == "--check";
    Results results(root);
    Generator g(results);
    int bad = 0;
    for (const auto& doc : kDocs) {
      const fs::path path = root / doc;
      const std::string text = read_file(path);
      // the results pages carry no number outside a region
      std::vector<std::string> hand;
      if (doc == "docs/reproduction.md") hand = hand_numbers(text, 1, 1 << 30, doc);
      if (doc == "README.md") {
        for (const std::string h : {"## Results", "## Speed"}) {
          const auto [a, z] = section_lines(text, h, doc);
          const auto more = hand_numbers(text, a, z, doc);
          hand.insert(hand.end(), more.begin(), more.end());
        }
      }
      if (doc == "docs/method.md") {  // the speed part of "What we measured"
        const auto [a, z] = section_lines(text, "## What we measured", doc, "**The method registry**");
        hand = hand_numbers(text, a, z, doc);
      }
      for (const auto& h : hand) std::cerr << h << "\n";
      bad += int(hand.size());
      if (mode == "--lint") {
        regions(text, doc);  // the markers must still pair up
        continue;
      }
      const std::string filled = fill(g, text, doc);
      if (filled == text) continue;
      if (check) {
        // name the first differing line of each region that differs
        std::istringstream a(text), b(filled);
        std::string la, lb;
        int n = 1;
        while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++n;
        std::cerr << doc << ":" << n << ": differs from what the committed results give:\n  committed: " << la
                  << "\n  generated: " << lb << "\n(run `scripts/publish-results.sh --docs` to regenerate)\n";
        ++bad;
      } else {
        std::ofstream out(path, std::ios::binary);
        out << filled;
        if (!out) throw GenError(doc + ": cannot write");
        std::cout << "docgen: " << doc << " regenerated\n";
      }
    }
    return bad ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "docgen: " << e.what() << "\n";
    return 2;
  }
}
