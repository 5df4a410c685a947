// The strict reader of analysis declarations: every key known, every value of its type, each
// error one line naming the file, line, column and key path.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

#include "analysis/csv.h"
#include "analysis/declared.h"
#include "analysis/shipped_analyses.h"
#include "sim/message_text.h"

namespace battswarm::analysis {

namespace fs = std::filesystem;

const std::vector<std::string>& declaration_keys() {
  static const std::vector<std::string> keys = {"include", "comparisons", "equivalence", "factor_effects",
                                                "also_measures", "stability"};
  return keys;
}

namespace {

constexpr size_t kMaxDeclarationBytes = size_t(1) << 20;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out(1);
  for (char c : text) {
    if (c == '\n') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

struct Reader {
  std::string source, text;
  std::vector<std::string> lines;

  DeclPos pos(const YAML::Node& n) const { return {source, n.Mark().line + 1, n.Mark().column + 1}; }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    throw InputError(pos(n).text() + ": " + key + ": " + what);
  }
  // a plain null's spelling ("null" names the null-informed method)
  std::string null_text(const YAML::Node& n) const {
    const int l = n.Mark().line, c = n.Mark().column;
    if (l < 0 || size_t(l) >= lines.size() || c < 0) return "";
    const std::string& s = lines[size_t(l)];
    std::string t;
    for (size_t i = size_t(c); i < s.size() && !std::strchr(",]} #\r", s[i]); ++i) t += s[i];
    return t;
  }
  std::string describe(const YAML::Node& n) const {
    if (n.IsMap()) return "a mapping";
    if (n.IsSequence()) return "a list";
    if (n.IsNull()) {
      const std::string t = null_text(n);
      return t.empty() ? "an empty value" : t;
    }
    return "\"" + message_text(n.Scalar()) + "\"";
  }
  std::string scalar(const YAML::Node& n, const std::string& key, const std::string& expected) const {
    if (n.IsNull()) {
      const std::string t = null_text(n);
      if (t == "null") return t;
    }
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, key, "expected " + expected + " (got " + describe(n) + ")");
    return n.Scalar();
  }
  double number(const YAML::Node& n, const std::string& key, const std::string& expected) const {
    const std::string s = scalar(n, key, expected);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) fail(n, key, "expected " + expected + " (got " + describe(n) + ")");
    return v;
  }
  std::string choice(const YAML::Node& n, const std::string& key, const std::vector<std::string>& options) const {
    std::string list;
    for (size_t i = 0; i < options.size(); ++i)
      list += (i ? (i + 1 == options.size() ? " or " : ", ") : "") + options[i];
    const std::string s = scalar(n, key, list);
    if (std::find(options.begin(), options.end(), s) == options.end())
      fail(n, key, "expected " + list + " (got " + describe(n) + ")");
    return s;
  }
  std::vector<std::string> list(const YAML::Node& n, const std::string& key, const std::string& what) const {
    std::vector<std::string> out;
    if (n.IsSequence()) {
      if (n.size() == 0) fail(n, key, "expected a non-empty list of " + what + " (got an empty list)");
      for (size_t i = 0; i < n.size(); ++i) out.push_back(scalar(n[i], key + "[" + std::to_string(i) + "]", what));
    } else {
      out.push_back(scalar(n, key, what + " or a list of them"));
    }
    return out;
  }
  // the entries of a mapping, refusing duplicates and keys not in `known`
  std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& n, const std::string& key,
                                                          const std::vector<std::string>& known) const {
    if (!n.IsMap()) fail(n, key, "expected a mapping (got " + describe(n) + ")");
    std::vector<std::pair<std::string, YAML::Node>> out;
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
      const std::string path = key.empty() ? k : key + "." + k;
      if (k.empty()) fail(it->first, key, "expected a key name (got " + describe(it->first) + ")");
      if (!seen.insert(k).second) fail(it->first, path, "key given twice (expected each key once)");
      if (!known.empty() && std::find(known.begin(), known.end(), k) == known.end()) {
        std::string names;
        for (size_t i = 0; i < known.size(); ++i) names += (i ? ", " : "") + known[i];
        fail(it->first, path, "unknown key (expected one of " + names + ")");
      }
      out.push_back({k, it->second});
    }
    return out;
  }
  Side side(const YAML::Node& n, const std::string& key, bool allow_best) const {
    Side s;
    const auto es = entries(n, key, {});
    if (es.empty()) fail(n, key, "expected a mapping of swept keys to values, e.g. {method: null} (got an empty mapping)");
    for (const auto& [k, v] : es) {
      SideKey sk;
      sk.key = k == "swarm_size" ? "swarm.size" : k;
      sk.pos = pos(v);
      if (v.IsMap()) {
        const auto inner = entries(v, key + "." + k, {"best_of"});
        if (!allow_best)
          fail(v, key + "." + k, "best_of is for factor_effects only (got a mapping, expected a value or a list)");
        if (inner.empty()) fail(v, key + "." + k, "expected {best_of: [values]} (got an empty mapping)");
        sk.values = list(inner[0].second, key + "." + k + ".best_of", "values");
        sk.best_of = true;
      } else {
        sk.values = list(v, key + "." + k, "a value");
      }
      s.push_back(sk);
    }
    return s;
  }
  // two sides whose lists zip: equal lengths, or one value
  void check_zip(const Side& a, const Side& b, const YAML::Node& n, const std::string& key) const {
    size_t len = 1;
    for (const Side* s : {&a, &b})
      for (const auto& k : *s) {
        if (k.best_of) continue;
        if (k.values.size() > 1 && len > 1 && k.values.size() != len)
          fail(n, key + "." + k.key,
               "lists of different lengths (got " + std::to_string(k.values.size()) + " values, expected " +
                   std::to_string(len) + " to pair with, or one)");
        len = std::max(len, k.values.size());
      }
  }
  std::vector<std::string> keys(const YAML::Node& n, const std::string& key) const {
    std::vector<std::string> out = list(n, key, "a swept key");
    for (auto& k : out)
      if (k == "swarm_size") k = "swarm.size";
    return out;
  }
};

const std::vector<std::string>& kTop = declaration_keys();

void check_measure(const Reader& r, const YAML::Node& n, const std::string& key, const std::string& m) {
  const auto& names = measure_names();
  if (std::find(names.begin(), names.end(), m) != names.end()) return;
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + names[i];
  r.fail(n, key, "unknown measure (got \"" + message_text(m) + "\", expected one of " + list + ")");
}

std::string name_of(const Reader& r, const YAML::Node& entry, const std::string& key,
                    const std::vector<std::pair<std::string, YAML::Node>>& es, std::set<std::string>& names) {
  for (const auto& [k, v] : es)
    if (k == "name") {
      const std::string s = r.scalar(v, key + ".name", "a name");
      if (!names.insert(s).second) r.fail(v, key + ".name", "name used twice (got \"" + message_text(s) + "\", expected each entry named once)");
      return s;
    }
  r.fail(entry, key, "missing key name (expected a name for the entry)");
}

void require(const Reader& r, const YAML::Node& entry, const std::string& key,
             const std::vector<std::pair<std::string, YAML::Node>>& es, const std::vector<std::string>& needed) {
  for (const auto& k : needed)
    if (std::none_of(es.begin(), es.end(), [&](const auto& e) { return e.first == k; }))
      r.fail(entry, key, "missing key " + k);
}

void parse_into(Declaration& d, const Reader& r, const YAML::Node& node, const std::string& prefix,
                std::set<std::string>& names, int depth) {
  const std::string top = prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1);
  if (!node.IsMap()) r.fail(node, top.empty() ? "analysis" : top, "expected a mapping of " + std::string("include, comparisons, equivalence, factor_effects") + " (got " + r.describe(node) + ")");
  for (const auto& [k, v] : r.entries(node, top, kTop)) {
    const std::string key = prefix + k;
    if (k == "include") {
      for (size_t i = 0; i < (v.IsSequence() ? v.size() : 1); ++i) {
        const YAML::Node item = v.IsSequence() ? v[i] : v;
        const std::string ik = v.IsSequence() ? key + "[" + std::to_string(i) + "]" : key;
        std::string shipped;
        for (const auto& [n, t] : shipped_analyses()) shipped += (shipped.empty() ? "" : ", ") + n;
        const std::string name = r.scalar(item, ik, "a shipped analysis (" + shipped + ")");
        const auto it = std::find_if(shipped_analyses().begin(), shipped_analyses().end(),
                                     [&](const auto& p) { return p.first == name; });
        if (it == shipped_analyses().end())
          r.fail(item, ik, "unknown shipped analysis (got \"" + message_text(name) + "\", expected one of " + shipped + ")");
        if (std::find(d.includes.begin(), d.includes.end(), name) != d.includes.end())
          r.fail(item, ik, "included twice (got \"" + name + "\")");
        if (depth > 2) r.fail(item, ik, "includes nested too deep (expected at most 2 levels)");
        d.includes.push_back(name);
        Reader inner;
        inner.source = "<shipped " + name + ".yaml>";
        inner.text = it->second;
        inner.lines = split_lines(it->second);
        YAML::Node root = YAML::Load(it->second);
        parse_into(d, inner, root["analysis"] ? root["analysis"] : root, "analysis.", names, depth + 1);
      }
    } else if (k == "also_measures") {
      d.also_measures = r.list(v, key, "a measure");
      for (const auto& m : d.also_measures) check_measure(r, v, key, m);
    } else if (k == "stability") {
      for (const auto& [sk, sv] : r.entries(v, key, {"resamples"})) {
        const double n = r.number(sv, key + "." + sk, "a whole number of resamples in [0, 10000]");
        if (n != std::floor(n) || n < 0 || n > 10000)
          r.fail(sv, key + "." + sk, "out of range (got " + r.describe(sv) + ", expected a whole number in [0, 10000])");
        d.stability_resamples = int(n);
      }
    } else {
      if (!v.IsSequence()) r.fail(v, key, "expected a list of entries (got " + r.describe(v) + ")");
      for (size_t i = 0; i < v.size(); ++i) {
        const YAML::Node e = v[i];
        const std::string ek = key + "[" + std::to_string(i) + "]";
        if (k == "comparisons") {
          const auto es = r.entries(e, ek, {"name", "statement", "claim", "treatment", "reference", "over", "pool",
                                            "measure", "test", "expect", "ratio", "unit", "holds", "label", "needs"});
          require(r, e, ek, es, {"treatment", "reference"});
          ComparisonDecl c;
          c.pos = r.pos(e);
          c.name = name_of(r, e, ek, es, names);
          for (const auto& [f, x] : es) {
            const std::string fk = ek + "." + f;
            if (f == "statement") c.statement = r.scalar(x, fk, "a sentence");
            else if (f == "claim") c.claim = int(r.number(x, fk, "a claim number"));
            else if (f == "treatment") c.treatment = r.side(x, fk, false);
            else if (f == "reference") c.reference = r.side(x, fk, false);
            else if (f == "over") c.where.over = r.keys(x, fk), c.where.over_given = true;
            else if (f == "pool") c.where.pool = r.keys(x, fk);
            else if (f == "measure") check_measure(r, x, fk, c.measure = r.scalar(x, fk, "a measure"));
            else if (f == "test") {
              const std::string t = r.choice(x, fk, {"welch", "mann_whitney", "wilcoxon"});
              c.test = t == "welch" ? Decider::Welch : (t == "mann_whitney" ? Decider::MannWhitney : Decider::Wilcoxon);
            } else if (f == "expect") c.greater = r.choice(x, fk, {"greater", "less"}) == "greater";
            else if (f == "ratio") {
              c.ratio = r.number(x, fk, "a positive number");
              if (!(c.ratio > 0)) r.fail(x, fk, "out of range (got " + r.describe(x) + ", expected a positive number)");
            } else if (f == "unit") c.unit = r.keys(x, fk).front();
            else if (f == "holds") {
              const std::string h = r.choice(x, fk, {"all", "most", "any"});
              c.holds = h == "all" ? Holds::All : (h == "most" ? Holds::Most : Holds::Any);
            } else if (f == "label") c.label = r.scalar(x, fk, "a label template");
            else if (f == "needs") c.needs = r.list(x, fk, "a method");
          }
          r.check_zip(c.treatment, c.reference, e, ek);
          d.comparisons.push_back(c);
        } else if (k == "equivalence") {
          const auto es = r.entries(e, ek, {"name", "statement", "treatment", "reference", "over", "pool", "measure",
                                            "margin", "relative", "label"});
          require(r, e, ek, es, {"treatment", "reference", "margin"});
          EquivalenceDecl q;
          q.pos = r.pos(e);
          q.name = name_of(r, e, ek, es, names);
          for (const auto& [f, x] : es) {
            const std::string fk = ek + "." + f;
            if (f == "statement") q.statement = r.scalar(x, fk, "a sentence");
            else if (f == "treatment") q.treatment = r.side(x, fk, false);
            else if (f == "reference") q.reference = r.side(x, fk, false);
            else if (f == "over") q.where.over = r.keys(x, fk), q.where.over_given = true;
            else if (f == "pool") q.where.pool = r.keys(x, fk);
            else if (f == "measure") check_measure(r, x, fk, q.measure = r.scalar(x, fk, "a measure"));
            else if (f == "margin") {
              q.margin = r.number(x, fk, "a positive number");
              if (!(q.margin > 0)) r.fail(x, fk, "out of range (got " + r.describe(x) + ", expected a positive number)");
            } else if (f == "relative") q.relative = r.choice(x, fk, {"true", "false"}) == "true";
            else if (f == "label") q.label = r.scalar(x, fk, "a label template");
          }
          if (q.relative && q.margin >= 1)
            r.fail(e, ek + ".margin", "a relative margin must be below 1 (got " + f4(q.margin) + ", expected e.g. 0.05 for 5 %)");
          r.check_zip(q.treatment, q.reference, e, ek);
          d.equivalences.push_back(q);
        } else {
          const auto es = r.entries(e, ek, {"name", "statement", "claim", "treatment", "reference", "factor", "over",
                                            "pool", "measure", "gain", "within", "trend", "scale", "needs"});
          require(r, e, ek, es, {"treatment", "reference", "factor"});
          FactorEffectDecl fe;
          fe.pos = r.pos(e);
          fe.name = name_of(r, e, ek, es, names);
          for (const auto& [f, x] : es) {
            const std::string fk = ek + "." + f;
            if (f == "statement") fe.statement = r.scalar(x, fk, "a sentence");
            else if (f == "claim") fe.claim = int(r.number(x, fk, "a claim number"));
            else if (f == "treatment") fe.treatment = r.side(x, fk, true);
            else if (f == "reference") fe.reference = r.side(x, fk, false);
            else if (f == "factor") fe.factor = r.keys(x, fk).front(), fe.factor_pos = r.pos(x);
            else if (f == "over") fe.where.over = r.keys(x, fk), fe.where.over_given = true;
            else if (f == "pool") fe.where.pool = r.keys(x, fk);
            else if (f == "measure") check_measure(r, x, fk, fe.measure = r.scalar(x, fk, "a measure"));
            else if (f == "gain") fe.ratio = r.choice(x, fk, {"ratio", "difference"}) == "ratio";
            else if (f == "within") {
              if (!x.IsSequence() || x.size() != 2)
                r.fail(x, fk, "expected [low, high] (got " + r.describe(x) + ")");
              fe.within_low = r.number(x[0], fk + "[0]", "a number");
              fe.within_high = r.number(x[1], fk + "[1]", "a number");
              if (!(fe.within_low < fe.within_high)) r.fail(x, fk, "expected low < high (got " + r.describe(x[0]) + ", " + r.describe(x[1]) + ")");
              fe.has_within = true;
            } else if (f == "trend") fe.trend = r.choice(x, fk, {"decreasing", "increasing"}) == "decreasing" ? -1 : 1;
            else if (f == "scale") fe.scale = r.choice(x, fk, {"linear", "log2", "index"});
            else if (f == "needs") fe.needs = r.list(x, fk, "a method");
          }
          if (fe.treatment.size() != 1 || fe.reference.size() != 1 || fe.treatment[0].values.size() * fe.reference[0].values.size() == 0 ||
              (!fe.treatment[0].best_of && fe.treatment[0].values.size() != 1) || fe.reference[0].values.size() != 1)
            r.fail(e, ek, "a factor effect compares one treatment with one reference (expected one key each, one value or best_of)");
          if (fe.treatment[0].key == fe.factor || fe.reference[0].key == fe.factor)
            r.fail(e, ek + ".factor", "the factor is named by a side too (got " + fe.factor + ")");
          d.factor_effects.push_back(fe);
        }
      }
    }
  }
}

}  // namespace


Declaration parse_declaration_text(const YAML::Node& node, const std::string& source, const std::string& prefix,
                                   const std::string& text) {
  Declaration d;
  d.source = source;
  Reader r{source, text, split_lines(text)};
  std::set<std::string> names;
  parse_into(d, r, node, prefix, names, 0);
  return d;
}

Declaration parse_declaration(const YAML::Node& node, const std::string& source, const std::string& prefix) {
  return parse_declaration_text(node, source, prefix, "");
}

namespace {

std::string read_bounded(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": no such file (expected an analysis file)");
  return read_text_bounded(path, kMaxDeclarationBytes);
}

YAML::Node load_yaml(const std::string& text, const std::string& path) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML (" + e.msg + ")");
  }
}

}  // namespace

Declaration load_declaration_file(const std::string& path) {
  const std::string text = read_bounded(path);
  const YAML::Node root = load_yaml(text, path);
  if (root.IsMap() && root["analysis"]) {
    if (root.size() != 1) {
      Reader r{path, text, split_lines(text)};
      r.entries(root, "", {"analysis"});
    }
    return parse_declaration_text(root["analysis"], path, "analysis.", text);
  }
  return parse_declaration_text(root, path, "", text);
}

Declaration batch_declaration(const std::string& dir) {
  const std::string path = (fs::path(dir) / "batch.yaml").string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return {};
  const std::string text = read_bounded(path);
  const YAML::Node root = load_yaml(text, path);
  if (!root.IsMap() || !root["analysis"]) return {};
  return parse_declaration_text(root["analysis"], path, "analysis.", text);
}

const std::vector<std::pair<std::string, std::string>>& shipped_analyses() {
  static const std::vector<std::pair<std::string, std::string>> s = {{"paper_claims", kPaperClaimsYaml}};
  return s;
}

const Declaration& paper_claims_declaration() {
  static const Declaration d = [] {
    const std::string text = kPaperClaimsYaml;
    return parse_declaration_text(load_yaml(text, "<shipped paper_claims.yaml>"), "<shipped paper_claims.yaml>", "", text);
  }();
  return d;
}

}  // namespace battswarm::analysis
