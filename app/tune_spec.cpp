// Tune file loading: base + run:, the objective, the search keys and ranges, the seeds, the
// algorithm. Every value is checked here once; the search itself never re-checks.
#include "app/tune_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "analysis/data.h"
#include "app/batch_spec.h"
#include "sim/config_yaml.h"
#include "sim/nearest_name.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTuneKeys = {"name",  "base",         "run",         "objective",       "search",
                                            "search_seeds", "validation_seeds", "algorithm", "max_evaluations"};
const std::vector<std::string> kObjectiveKeys = {"measure", "statistic", "method", "reference", "reference_run",
                                                 "swarm_size"};
// a tune evaluates a batch per point: more than this is a study for a cluster, not one tune
constexpr int kMaxEvaluations = 10000;
constexpr size_t kMaxSeeds = 10000;
// the corners of the search box are each validated at load: 2^12 configs take well under a second
constexpr size_t kMaxKeys = 12;

std::string join_list(const std::vector<std::string>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

double number(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  char* end = nullptr;
  const double v = s.empty() ? 0 : std::strtod(s.c_str(), &end);
  if (!n.IsScalar() || s.empty() || *end != '\0' || !std::isfinite(v) || std::isspace(static_cast<unsigned char>(s[0])))
    config_fail(doc.pos(n), key, "expected a finite number (got " + describe_node(doc, n) + ")");
  return v;
}

uint64_t whole(const YamlDoc& doc, const YAML::Node& n, const std::string& key, uint64_t lo, uint64_t hi) {
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  const bool digits = !s.empty() && s.size() <= 19 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || std::stoull(s) < lo || std::stoull(s) > hi)
    config_fail(doc.pos(n), key,
                "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + " (got " +
                    describe_node(doc, n) + ")");
  return std::stoull(s);
}

// search_seeds: N (seeds 0..N-1) or a list; validation_seeds: a list or {first: F, count: N}.
std::vector<uint64_t> read_seeds(const YamlDoc& doc, const YAML::Node& n, const std::string& key) {
  std::vector<uint64_t> seeds;
  if (n.IsSequence()) {
    if (n.size() == 0 || n.size() > kMaxSeeds)
      config_fail(doc.pos(n), key, "expected 1 to " + std::to_string(kMaxSeeds) + " seeds (got " +
                                       std::to_string(n.size()) + ")");
    std::set<uint64_t> seen;
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string at = key + "[" + std::to_string(i) + "]";
      const uint64_t s = whole(doc, n[i], at, 0, UINT64_MAX / 2);
      if (!seen.insert(s).second) config_fail(doc.pos(n[i]), at, "duplicate seed (got " + std::to_string(s) + " twice)");
      seeds.push_back(s);
    }
    return seeds;
  }
  uint64_t first = 0, count = 0;
  if (n.IsMap()) {
    std::map<std::string, YamlEntry> m;
    for (const YamlEntry& e : mapping_entries(doc, n, key)) {
      if (e.key != "first" && e.key != "count")
        config_fail(doc.pos(e.key_node), key + "." + e.key,
                    "unknown key (expected first, count)" + did_you_mean(e.key, {"first", "count"}));
      m[e.key] = e;
    }
    if (!m.count("count")) config_fail(doc.pos(n), key, "expected a count: {first: F, count: N}");
    if (m.count("first")) first = whole(doc, m["first"].value, key + ".first", 0, UINT64_MAX / 4);
    count = whole(doc, m["count"].value, key + ".count", 1, kMaxSeeds);
  } else if (n.IsScalar()) {
    count = whole(doc, n, key, 1, kMaxSeeds);
  } else {
    config_fail(doc.pos(n), key,
                "expected a count, a list of seeds or {first: F, count: N} (got " + describe_node(doc, n) + ")");
  }
  for (uint64_t s = 0; s < count; ++s) seeds.push_back(first + s);
  return seeds;
}

const ConfigKey* find_key(const std::string& path) {
  for (const ConfigKey& k : config_keys())
    if (k.path == path && !k.is_section) return &k;
  return nullptr;
}

std::vector<std::string> numeric_keys() {
  std::vector<std::string> out;
  for (const ConfigKey& k : config_keys())
    if (!k.is_section && (k.type == "number" || k.type == "integer") && k.path != "seed") out.push_back(k.path);
  return out;
}

// One search key: `KEY: [lo, hi]` or `KEY: {range: [lo, hi], start: x}`, checked on the treatment.
TuneKey read_key(const YamlDoc& doc, const YamlEntry& e, const ConfigBuilder& treatment) {
  const std::string where = "search." + e.key;
  const ConfigKey* ck = find_key(e.key);
  if (!ck || ck->path == "seed" || (ck->type != "number" && ck->type != "integer"))
    config_fail(doc.pos(e.key_node), where,
                "not a numeric run config key (got " + message_text(e.key) + ", expected a number or integer key such as "
                "adaptive.w1 or baseline.retreat_below)" + did_you_mean(e.key, numeric_keys()));
  TuneKey k;
  k.key = e.key;
  k.integer = ck->type == "integer";
  // reset() rebinds a node; operator= would write into the node it refers to
  YAML::Node range, start;
  bool has_range = !e.value.IsMap(), has_start = false;
  if (has_range) range.reset(e.value);
  if (e.value.IsMap()) {
    for (const YamlEntry& f : mapping_entries(doc, e.value, where)) {
      if (f.key == "range") range.reset(f.value), has_range = true;
      else if (f.key == "start") start.reset(f.value), has_start = true;
      else config_fail(doc.pos(f.key_node), where + "." + f.key,
                       "unknown key (expected range, start)" + did_you_mean(f.key, {"range", "start"}));
    }
    if (!has_range) config_fail(doc.pos(e.value), where, "expected a range: {range: [lo, hi], start: x}");
  }
  const std::string rkey = e.value.IsMap() ? where + ".range" : where;
  if (!range.IsSequence() || range.size() != 2)
    config_fail(doc.pos(range), rkey, "expected a range [lo, hi] (got " + describe_node(doc, range) + ")");
  k.lo = number(doc, range[0], rkey + "[0]");
  k.hi = number(doc, range[1], rkey + "[1]");
  if (!(k.lo < k.hi))
    config_fail(doc.pos(range), rkey,
                "expected lo < hi (got [" + format_double(k.lo) + ", " + format_double(k.hi) + "])");
  // both ends must be values the run config takes: the search may go to either
  for (const YAML::Node& end : {range[0], range[1]}) {
    ConfigBuilder probe = treatment;
    probe.set(e.key, doc, end, doc.pos(e.key_node));
    probe.validate();
  }
  if (has_start) {
    k.start = number(doc, start, where + ".start");
    ConfigBuilder probe = treatment;
    probe.set(e.key, doc, start, doc.pos(e.key_node));
    probe.validate();
  } else {
    k.start = std::stod(dump_value(treatment.config, e.key));
  }
  if (k.start < k.lo || k.start > k.hi)
    config_fail(has_start ? doc.pos(start) : doc.pos(e.key_node), where + (has_start ? ".start" : ""),
                "the start lies outside the range (got " + format_double(k.start) + ", expected within [" +
                    format_double(k.lo) + ", " + format_double(k.hi) + "]" +
                    (has_start ? "" : "; the base config's value is the start unless start: is given") + ")");
  return k;
}

}  // namespace

const std::vector<std::string>& tune_algorithms() {
  static const std::vector<std::string> a = {"LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX",  "LN_COBYLA",
                                             "LN_NEWUOA_BOUND", "LN_PRAXIS", "GN_DIRECT", "GN_DIRECT_L",
                                             "GN_CRS2_LM", "GN_ISRES", "GN_ESCH"};
  return a;
}

double tune_value(const TuneKey& k, double x) {
  x = std::clamp(x, k.lo, k.hi);
  if (k.integer) return std::round(x);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return std::clamp(std::strtod(buf, nullptr), k.lo, k.hi);
}

RunConfig tune_point_config(const TuneSpec& spec, const std::vector<double>& x) {
  RunConfig c = spec.treatment;
  for (size_t i = 0; i < spec.keys.size(); ++i)
    apply_override(c, spec.keys[i].key + "=" + format_double(tune_value(spec.keys[i], x[i])));
  validate_run_config(c, spec.path);
  return c;
}

TuneSpec load_tune(const std::string& path) {
  const YamlDoc doc = YamlDoc::from_file(path);
  if (!doc.root().IsMap())
    config_fail(doc.pos(doc.root()), "",
                "expected a tune mapping with base, objective, search, seeds (got " + describe_node(doc, doc.root()) + ")");
  std::map<std::string, YamlEntry> top;
  for (const YamlEntry& e : mapping_entries(doc, doc.root(), "")) {
    if (std::find(kTuneKeys.begin(), kTuneKeys.end(), e.key) == kTuneKeys.end())
      config_fail(doc.pos(e.key_node), e.key,
                  "unknown tune key (expected one of " + join_list(kTuneKeys) +
                      (is_config_key(e.key) ? "; run config keys go under run:" : "") + ")" + did_you_mean(e.key, kTuneKeys));
    top[e.key] = e;
  }
  for (const char* required : {"objective", "search", "search_seeds", "validation_seeds"})
    if (!top.count(required))
      config_fail(doc.pos(doc.root()), required, std::string("missing (a tune file needs objective, search, ") +
                                                     "search_seeds and validation_seeds)");
  TuneSpec spec;
  spec.path = path;
  spec.text = doc.text();
  spec.name = fs::path(path).stem().string();
  for (char& ch : spec.name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.') ch = '_';
  if (top.count("name")) {
    const YAML::Node& n = top["name"].value;
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    if (s.empty() || s.size() > 100 || !std::all_of(s.begin(), s.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
        }))
      config_fail(doc.pos(n), "name", "expected at most 100 letters, digits, _ . or - (got " + describe_node(doc, n) + ")");
    spec.name = s;
  }

  // base file (relative to the tune file), then run: on top, as a batch builds its base
  ConfigBuilder base;
  base.first_source = path;
  if (top.count("base")) {
    const YAML::Node& n = top["base"].value;
    // found as a batch finds its base: next to the file, then configs/, then BATTSWARM_CONFIG_PATH
    const std::string base_path = find_base(doc, n);
    base.apply(YamlDoc::from_file(base_path));
    base.first_source = base_path;
  }
  if (top.count("run")) {
    const YAML::Node& n = top["run"].value;
    if (!n.IsMap()) config_fail(doc.pos(n), "run", "expected a mapping of run config keys (got " + describe_node(doc, n) + ")");
    base.apply_mapping(doc, n, "");
  }

  // the objective
  const YAML::Node& on = top["objective"].value;
  if (!on.IsMap()) config_fail(doc.pos(on), "objective", "expected a mapping (got " + describe_node(doc, on) + ")");
  std::map<std::string, YamlEntry> obj;
  for (const YamlEntry& e : mapping_entries(doc, on, "objective")) {
    if (std::find(kObjectiveKeys.begin(), kObjectiveKeys.end(), e.key) == kObjectiveKeys.end())
      config_fail(doc.pos(e.key_node), "objective." + e.key,
                  "unknown objective key (expected one of " + join_list(kObjectiveKeys) + ")" +
                      did_you_mean(e.key, kObjectiveKeys));
    obj[e.key] = e;
  }
  for (const char* required : {"measure", "method", "swarm_size"})
    if (!obj.count(required))
      config_fail(doc.pos(on), std::string("objective.") + required, "missing (an objective needs measure, method and swarm_size)");
  {
    const YAML::Node& n = obj["measure"].value;
    const std::vector<std::string>& names = analysis::measure_names();
    std::string m = n.IsScalar() ? n.Scalar() : "";
    if (m == "eta'") m = "eta_prime";
    if (m == "r") m = "resources_collected";
    if (std::find(names.begin(), names.end(), m) == names.end())
      config_fail(doc.pos(n), "objective.measure",
                  "unknown measure (got " + describe_node(doc, n) + ", expected eta_prime, resources_collected or another "
                  "summary measure of docs/analysis.md)" + did_you_mean(m, names));
    spec.measure = m;
  }
  if (obj.count("statistic")) {
    const YAML::Node& n = obj["statistic"].value;
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    if (s == "ratio") spec.statistic = TuneStatistic::Ratio;
    else if (s == "mean") spec.statistic = TuneStatistic::Mean;
    else config_fail(doc.pos(n), "objective.statistic", "expected ratio or mean (got " + describe_node(doc, n) + ")");
  }
  const bool ratio = spec.statistic == TuneStatistic::Ratio;
  if (ratio && !obj.count("reference"))
    config_fail(doc.pos(on), "objective.reference",
                "missing (statistic: ratio divides the method's mean by a reference method's; or say statistic: mean)");
  if (!ratio)
    for (const char* k : {"reference", "reference_run"})
      if (obj.count(k))
        config_fail(doc.pos(obj[k].key_node), std::string("objective.") + k,
                    "only with statistic: ratio (got statistic: mean, which has no reference)");
  base.set("swarm.size", doc, obj["swarm_size"].value, doc.pos(obj["swarm_size"].key_node));
  ConfigBuilder treatment = base;
  treatment.set("method", doc, obj["method"].value, doc.pos(obj["method"].key_node));
  treatment.validate();
  spec.treatment = treatment.config;
  if (ratio) {
    ConfigBuilder reference = base;
    reference.set("method", doc, obj["reference"].value, doc.pos(obj["reference"].key_node));
    if (obj.count("reference_run")) {
      const YAML::Node& n = obj["reference_run"].value;
      if (!n.IsMap())
        config_fail(doc.pos(n), "objective.reference_run",
                    "expected a mapping of run config keys for the reference's runs (got " + describe_node(doc, n) + ")");
      reference.apply_mapping(doc, n, "");
    }
    reference.validate();
    spec.reference = reference.config;
    if (dump_run_config(spec.reference) == dump_run_config(spec.treatment))
      config_fail(doc.pos(obj["reference"].value), "objective.reference",
                  "the reference runs the same config as the method (expected another method, or reference_run)");
  }

  // the search keys
  const YAML::Node& sn = top["search"].value;
  if (!sn.IsMap() || sn.size() == 0)
    config_fail(doc.pos(sn), "search",
                "expected a mapping of key paths to ranges, e.g. adaptive.w1: [0.05, 1] (got " + describe_node(doc, sn) + ")");
  for (const YamlEntry& e : mapping_entries(doc, sn, "search")) {
    if (e.key == "method" || e.key == "swarm.size")
      config_fail(doc.pos(e.key_node), "search." + e.key, "fixed by the objective (expected a method parameter)");
    spec.keys.push_back(read_key(doc, e, treatment));
  }

  if (spec.keys.size() > kMaxKeys)
    config_fail(doc.pos(sn), "search", "too many keys (got " + std::to_string(spec.keys.size()) + ", expected at most " +
                                           std::to_string(kMaxKeys) + ")");
  // the cross-field rules (EL_init + C_init <= 1, ...) are bounds on sums: they hold in the whole
  // box when they hold at its corners, so no point the search picks is refused mid-search
  for (size_t corner = 0; corner < (size_t(1) << spec.keys.size()); ++corner) {
    RunConfig c = spec.treatment;
    std::string at;
    for (size_t i = 0; i < spec.keys.size(); ++i) {
      const TuneKey& k = spec.keys[i];
      const double v = (corner >> i) & 1 ? k.hi : k.lo;
      apply_override(c, k.key + "=" + format_double(v));
      at += (i ? ", " : "") + k.key + " = " + format_double(v);
    }
    try {
      validate_run_config(c, path);
    } catch (const ConfigError& e) {
      std::string why = e.what();
      if (const size_t colon = why.find(": "); colon != std::string::npos) why = why.substr(colon + 2);
      config_fail(doc.pos(sn), "search",
                  "the ranges reach configs the run loader refuses (at " + at + ": " + why +
                      "; expected ranges whose every combination is valid)");
    }
  }

  spec.search_seeds = read_seeds(doc, top["search_seeds"].value, "search_seeds");
  spec.validation_seeds = read_seeds(doc, top["validation_seeds"].value, "validation_seeds");
  const std::set<uint64_t> search(spec.search_seeds.begin(), spec.search_seeds.end());
  for (uint64_t s : spec.validation_seeds)
    if (search.count(s))
      config_fail(doc.pos(top["validation_seeds"].value), "validation_seeds",
                  "overlaps search_seeds (got seed " + std::to_string(s) +
                      " in both, expected fresh seeds that the search never ran, so that overfitting to them shows)");

  if (top.count("algorithm")) {
    const YAML::Node& n = top["algorithm"].value;
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    const auto& names = tune_algorithms();
    if (std::find(names.begin(), names.end(), s) == names.end())
      config_fail(doc.pos(n), "algorithm",
                  "not an NLopt derivative-free algorithm a tune takes (got " + describe_node(doc, n) + ", expected one of " +
                      join_list(names) + ")" + did_you_mean(s, names));
    spec.algorithm = s;
    // NLopt's quadratic-model methods need two keys at least (they refuse one)
    if ((s == "LN_BOBYQA" || s == "LN_NEWUOA_BOUND") && spec.keys.size() < 2)
      config_fail(doc.pos(n), "algorithm",
                  s + " needs at least 2 search keys (got 1, expected LN_SBPLX, LN_NELDERMEAD or GN_DIRECT_L for one key)");
  } else if (spec.keys.size() == 1) {
    spec.algorithm = "GN_DIRECT_L";  // one key: a global search of its interval costs few evaluations
  }
  if (top.count("max_evaluations"))
    spec.max_evaluations = int(whole(doc, top["max_evaluations"].value, "max_evaluations", 1, kMaxEvaluations));
  return spec;
}

}  // namespace battswarm
