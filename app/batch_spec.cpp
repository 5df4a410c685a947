// Batch loading: base + inline run config, then the sweep grid x seeds, each run validated.
#include "app/batch_spec.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include <unistd.h>

#include "analysis/csv.h"
#include "analysis/declared.h"
#include "app/batch_files.h"
#include "app/stop_signals.h"
#include "sim/nearest_name.h"
#include "render/outputs.h"
#include "sim/config_yaml.h"
#include "sim/sha256.h"

namespace battswarm {
const std::vector<std::string>& batch_keys() {
  static const std::vector<std::string> keys = {"name", "base", "run", "sweep", "seeds", "videos", "slurm", "analysis", "overrides"};
  return keys;
}

namespace {

namespace fs = std::filesystem;

// One grid dimension: a single swept key, or a zip group of keys varying together.
struct Dim {
  std::vector<std::string> keys;
  std::vector<SourcePos> key_pos;
  std::vector<std::vector<YAML::Node>> nodes;   // [key][level]
  std::vector<std::vector<std::string>> texts;  // [key][level], dump form
  std::vector<std::vector<double>> bytes;       // [key][level], a run's bytes it adds to the base's
  size_t levels() const { return nodes.empty() ? 0 : nodes[0].size(); }
};

// a stop signal ends the loading between two values or runs
void poll_stop() {
  if (const int sig = stop_signal()) throw BatchStopped(sig);
}

// The heap bytes of a config's strings and lists, per key path (visit_fields walks them all, so a
// list added to the config is counted without a change here).
struct HeapBytes {
  std::string prefix;
  std::map<std::string, double>* by_key = nullptr;
  double total = 0;
  template <class T> static double bytes(const T&) { return 0; }
  static double bytes(const std::string& s) { return double(s.size()); }
  template <class T> static double bytes(const std::vector<T>& v) {
    double b = double(v.size() * sizeof(T));
    for (const T& x : v) b += bytes(x);
    return b;
  }
  template <class T, class... Rest> void operator()(const char* key, T& value, Rest&&...) {
    const double b = bytes(value);
    if (b == 0) return;
    total += b;
    if (by_key) (*by_key)[prefix + key] += b;
  }
  template <class S> void section(const char* key, S& sub) {
    HeapBytes inner{prefix + key + ".", by_key, 0};
    visit_fields(inner, sub);
    total += inner.total;
  }
};

double heap_bytes(RunConfig c, std::map<std::string, double>* by_key = nullptr) {
  HeapBytes h{"", by_key, 0};
  visit_fields(h, c);
  return h.total;
}

// One expanded run in memory apart from its lists and swept values: the structs, and an id of
// at most about 200 bytes.
constexpr double kRunFixedBytes = double(sizeof(BatchRun)) + 256;

std::string bytes_text(double b) {
  char buf[32];
  if (b >= 1e9) std::snprintf(buf, sizeof buf, "%.1f GB", b / 1e9);
  else if (b >= 1e6) std::snprintf(buf, sizeof buf, "%.1f MB", b / 1e6);
  else if (b >= 1e3) std::snprintf(buf, sizeof buf, "%.1f kB", b / 1e3);
  else std::snprintf(buf, sizeof buf, "%.0f bytes", b);
  return buf;
}

// Whether one key path lies inside the other's section ("arena" and "arena.size_x"), or they
// are the same: setting both sets one setting twice.
bool overlapping(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() <= b.size() ? a : b;
  const std::string& longer = a.size() <= b.size() ? b : a;
  return longer.compare(0, shorter.size(), shorter) == 0 &&
         (longer.size() == shorter.size() || longer[shorter.size()] == '.');
}

const std::vector<std::string>& kBatchKeys = batch_keys();

std::string join_list(const std::vector<std::string>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

// A value as shown in ids and CSV cells: the dump form, strings without YAML quotes.
std::string display_value(const RunConfig& c, const std::string& key) {
  if (key == "method") return c.method;  // a plugin's method by its name, as summary.csv has it
  const std::string text = dump_value(c, key);
  if (text.size() >= 2 && text.front() == '"') return YAML::Load(text).as<std::string>();
  return text;
}

// Reads a swept list for one key: each value checked by setting it on a copy of the base.
void read_sweep_list(const YamlDoc& doc, const ConfigBuilder& base, double base_bytes, size_t max_runs,
                     const YamlEntry& e, const std::string& where, Dim& dim) {
  if (e.key == "seed")
    config_fail(doc.pos(e.key_node), where + "seed", "seeds are swept by `seeds:` (expected another key)");
  if (!is_config_key(e.key) && !is_method_param_key(base.config, e.key)) {
    ConfigBuilder probe = base;  // reuse the run loader's "unknown key" message
    probe.set(e.key, doc, e.value, doc.pos(e.key_node));
  }
  if (!e.value.IsSequence() || e.value.size() == 0)
    config_fail(doc.pos(e.value), where + e.key,
                "expected a non-empty list of values (got " +
                    (e.value.IsSequence() ? std::string("an empty list") : describe_node(doc, e.value)) + ")");
  // every value is a run at least: a longer list is refused before its values are checked
  if (e.value.size() > max_runs)
    config_fail(doc.pos(e.value), where + e.key,
                "too many runs (got " + std::to_string(e.value.size()) + " values, expected at most " +
                    std::to_string(max_runs) + " per batch file)");
  std::vector<YAML::Node> nodes;
  std::vector<std::string> texts;
  std::vector<double> bytes;
  std::set<std::string> seen;
  for (size_t i = 0; i < e.value.size(); ++i) {
    poll_stop();
    const YAML::Node v = e.value[i];
    ConfigBuilder probe = base;
    probe.set(e.key, doc, v, doc.pos(e.key_node));
    const std::string text = display_value(probe.config, e.key);
    if (!seen.insert(text).second)
      config_fail(doc.pos(v), where + e.key, "duplicate value in the sweep (got " + message_text(text) + " twice)");
    nodes.push_back(v);
    bytes.push_back(heap_bytes(probe.config) - base_bytes + double(text.size()));
    texts.push_back(text);
  }
  dim.keys.push_back(e.key);
  dim.key_pos.push_back(doc.pos(e.key_node));
  dim.nodes.push_back(nodes);
  dim.texts.push_back(texts);
  dim.bytes.push_back(bytes);
}

Dim read_zip_group(const YamlDoc& doc, const ConfigBuilder& base, double base_bytes, size_t max_runs,
                   const YAML::Node& group) {
  if (!group.IsMap())
    config_fail(doc.pos(group), "sweep.zip",
                "expected a mapping of key paths to equal-length lists (got " + describe_node(doc, group) + ")");
  Dim dim;
  std::string first_key;
  for (const YamlEntry& e : mapping_entries(doc, group, "sweep.zip")) {
    read_sweep_list(doc, base, base_bytes, max_runs, e, "sweep.zip.", dim);
    if (dim.keys.size() == 1) first_key = e.key;
    else if (dim.nodes.back().size() != dim.nodes.front().size())
      config_fail(doc.pos(e.value), "sweep.zip." + e.key,
                  "zipped lists differ in length (got " + std::to_string(dim.nodes.back().size()) +
                      ", expected " + std::to_string(dim.nodes.front().size()) + " like " + first_key + ")");
  }
  if (dim.keys.empty())
    config_fail(doc.pos(group), "sweep.zip", "empty zip group (expected at least one key)");
  return dim;
}

std::vector<uint64_t> read_seeds(const YamlDoc& doc, const YAML::Node& n, size_t max_count) {
  std::vector<uint64_t> seeds;
  const auto as_u64 = [&](const YAML::Node& v, const std::string& key, uint64_t max) {
    const std::string s = v.IsScalar() ? v.Scalar() : "";
    const bool digits = !s.empty() && s.size() <= 19 &&
                        std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!v.IsScalar() || v.Tag() == "!" || !digits || std::stoull(s) > max)
      config_fail(doc.pos(v), key,
                  "expected a count or a list of non-negative integers (got " + describe_node(doc, v) +
                      ", expected at most " + std::to_string(max) + ")");
    return std::stoull(s);
  };
  if (n.IsSequence()) {
    if (n.size() == 0) config_fail(doc.pos(n), "seeds", "expected at least one seed (got an empty list)");
    std::set<uint64_t> seen;
    for (size_t i = 0; i < n.size(); ++i) {
      const uint64_t s = as_u64(n[i], "seeds[" + std::to_string(i) + "]", UINT64_MAX / 2);
      if (!seen.insert(s).second)
        config_fail(doc.pos(n[i]), "seeds[" + std::to_string(i) + "]",
                    "duplicate seed (got " + std::to_string(s) + " twice)");
      seeds.push_back(s);
    }
    return seeds;
  }
  const uint64_t count = as_u64(n, "seeds", max_count);
  if (count == 0) config_fail(doc.pos(n), "seeds", "expected at least one seed (got 0)");
  for (uint64_t s = 0; s < count; ++s) seeds.push_back(s);
  return seeds;
}

// A video selector: key path -> value in dump form; "seed" allowed.
struct Selector {
  SourcePos pos;
  std::vector<std::pair<std::string, std::string>> match;
  bool used = false;
};

std::vector<Selector> read_videos(const YamlDoc& doc, const ConfigBuilder& base, const YAML::Node& n) {
  if (!n.IsSequence())
    config_fail(doc.pos(n), "videos", "expected a list of selectors like {method: null, seed: 0} (got " +
                                          describe_node(doc, n) + ")");
  if (n.size() > kMaxVideoSelectors)
    config_fail(doc.pos(n), "videos", "too many selectors (got " + std::to_string(n.size()) +
                                          ", expected at most " + std::to_string(kMaxVideoSelectors) + ")");
  std::vector<Selector> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string where = "videos[" + std::to_string(i) + "]";
    if (!n[i].IsMap() || n[i].size() == 0)
      config_fail(doc.pos(n[i]), where, "expected a non-empty mapping of key paths to values (got " +
                                            describe_node(doc, n[i]) + ")");
    Selector sel{doc.pos(n[i]), {}, false};
    for (const YamlEntry& e : mapping_entries(doc, n[i], where)) {
      poll_stop();
      for (const auto& [earlier, value] : sel.match)
        if (overlapping(earlier, e.key))
          config_fail(doc.pos(e.key_node), where + "." + e.key,
                      "a selector names a setting twice (got " + earlier + " and " + e.key +
                          ", expected a section or its keys, not both)");
      ConfigBuilder probe = base;
      probe.set(e.key, doc, e.value, doc.pos(e.key_node));
      sel.match.push_back({e.key, display_value(probe.config, e.key)});
    }
    out.push_back(sel);
  }
  return out;
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                      c == '+' || c == '-' || c == '=' || c == ',';
    out += safe ? c : '_';
  }
  return out;
}

// The `analysis:` section, read strictly and checked against the batch's swept keys and values.
// It is kept out of the runs (so out of manifest.csv, the configs and resolved.sha256): a report
// reads it back from the folder's batch.yaml.
void check_analysis(const YamlDoc& doc, const YAML::Node& node, const BatchSpec& spec) {
  analysis::BatchData b;
  b.dir = doc.source();
  for (const auto& k : spec.swept_keys)
    if (k != "method" && k != "swarm.size") b.extra_keys.push_back(k);
  for (const BatchRun& r : spec.runs) {
    analysis::RunRow row;
    row.method = r.config.method;
    row.swarm_size = r.config.swarm.size;
    for (size_t i = 0; i < spec.swept_keys.size(); ++i)
      if (spec.swept_keys[i] != "method" && spec.swept_keys[i] != "swarm.size") row.extra.push_back(r.values[i]);
    b.runs.push_back(std::move(row));
  }
  try {
    analysis::check_declaration(analysis::parse_declaration_text(node, doc.source(), "analysis.", doc.text()), b);
  } catch (const analysis::InputError& e) {
    throw ConfigError(e.what());
  }
}


}  // namespace

// `base: NAME` found through the search path (config_search_path); a missing one names every
// place looked in, in one line.
std::string find_base(const YamlDoc& doc, const YAML::Node& n) {
  if (!n.IsScalar() || n.Scalar().empty())
    config_fail(doc.pos(n), "base", "expected a run config file name (got " + describe_node(doc, n) + ")");
  const std::string name = n.Scalar();
  std::error_code ec;
  if (fs::path(name).is_absolute()) {
    if (fs::is_regular_file(name, ec)) return name;
    config_fail(doc.pos(n), "base", "no such run config file (got \"" + path_text(name) + "\")");
  }
  std::string looked;
  for (const std::string& dir : config_search_path(doc.source())) {
    const fs::path p = fs::path(dir) / name;
    if (fs::is_regular_file(p, ec)) return p.string();
    looked += (looked.empty() ? "" : ", ") + path_text(p.string());
  }
  config_fail(doc.pos(n), "base", "no such run config file (got \"" + path_text(name) + "\", looked in " + looked +
                                      "; BATTSWARM_CONFIG_PATH adds folders)");
}

namespace {

// One `overrides:` entry of the file ("key=value"), applied with its place in the file.
void apply_file_override(ConfigBuilder& b, const YamlDoc& doc, const YAML::Node& n, size_t i) {
  const std::string where = "overrides[" + std::to_string(i) + "]";
  const std::string text = n.IsScalar() ? n.Scalar() : "";
  const size_t eq = text.find('=');
  if (!n.IsScalar() || eq == std::string::npos || eq == 0)
    config_fail(doc.pos(n), where, "expected a key.path=value override (got " + describe_node(doc, n) + ")");
  const SourcePos at = doc.pos(n);
  const std::string key = text.substr(0, eq);
  const YamlDoc value = YamlDoc::from_text(text.substr(eq + 1), doc.source(), at.line, at.col + int(eq), key);
  b.set(key, value, value.root(), at);
}

// The key of an override "key=value" ("" when it has none).
std::string override_key(const std::string& o) {
  const size_t eq = o.find('=');
  return eq == std::string::npos ? "" : o.substr(0, eq);
}

// A YAML double-quoted scalar of any text, for the recorded `overrides:` list.
std::string yaml_quoted(const std::string& s) {
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  return e.c_str();
}

// The folder the running binary lies in ("" when /proc/self/exe cannot be read).
fs::path exe_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::vector<std::string> config_search_path(const std::string& batch_path) {
  std::vector<std::string> dirs;
  const fs::path folder = fs::path(batch_path).parent_path();
  dirs.push_back(folder.empty() ? "." : folder.string());
  // installed: PREFIX/bin/battswarm beside PREFIX/share/battswarm/configs; a build tree's binary
  // uses the configs/ of the source it was built from
  std::error_code ec;
  const fs::path installed = exe_dir().parent_path() / "share" / "battswarm" / "configs";
  if (!exe_dir().empty() && fs::is_directory(installed, ec)) dirs.push_back(installed.string());
#ifdef BATTSWARM_CONFIGS_DIR
  else dirs.push_back(BATTSWARM_CONFIGS_DIR);
#endif
  if (const char* env = std::getenv("BATTSWARM_CONFIG_PATH")) {
    const std::string s = env;
    for (size_t at = 0; at <= s.size();) {
      const size_t colon = std::min(s.find(':', at), s.size());
      if (colon > at) dirs.push_back(s.substr(at, colon - at));  // an empty entry adds nothing
      at = colon + 1;
    }
  }
  return dirs;
}

std::vector<std::string> split_sweep_values(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(cur);
  return out;
}

std::string multirun_batch_text(const std::string& config_path, const std::vector<std::string>& overrides,
                                uint64_t seeds) {
  // each value checked as a plain override of the config first, so that a bad one is named as
  // the user typed it, never at a place in a generated file
  const YamlDoc base_doc = YamlDoc::from_file(config_path);
  refuse_batch_for_run(base_doc);
  std::vector<std::string> fixed;
  std::vector<std::pair<std::string, std::vector<std::string>>> swept;
  for (size_t i = 0; i < overrides.size(); ++i) {
    const std::string& o = overrides[i];
    const std::string key = override_key(o);
    if (key.empty())
      config_fail({"<override>", int(i) + 1, 1}, "", "expected key.path=value (got \"" + message_text(o) + "\")");
    const std::vector<std::string> values = split_sweep_values(o.substr(key.size() + 1));
    if (values.size() == 1) {
      fixed.push_back(o);
      continue;
    }
    if (key == "seed")
      config_fail({"<override>", int(i) + 1, 1}, "seed", "seeds are swept by seeds=N or --seeds N (got \"" +
                                                               message_text(o) + "\")");
    size_t col = key.size() + 1;  // where each value starts in the override's text (0-based)
    for (const std::string& v : values) {
      if (v.empty())
        config_fail({"<override>", int(i) + 1, int(col) + 1}, key,
                    "an empty value in the sweep (got \"" + message_text(o) + "\")");
      ConfigBuilder probe;
      probe.apply(base_doc);
      const YamlDoc value = YamlDoc::from_text(v, "<override>", int(i) + 1, int(col), key);
      probe.set(key, value, value.root(), {"<override>", int(i) + 1, 1});
      col += v.size() + 1;
    }
    for (const auto& [k, vs] : swept)
      if (k == key) config_fail({"<override>", int(i) + 1, 1}, key, "key swept twice (expected each key once)");
    swept.push_back({key, values});
  }
  if (swept.empty())
    config_fail({"<override>", 1, 1}, "", "-m needs at least one swept override key=a,b (got " +
                                              (overrides.empty() ? std::string("none") : "only fixed ones") + ")");
  std::error_code ec;
  const fs::path abs = fs::absolute(config_path, ec).lexically_normal();
  std::string t = "# battswarm run -m: a batch without a file, generated from the command line\n";
  std::string name = fs::path(config_path).stem().string().substr(0, 80);
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && !std::strchr("_.+-", ch)) ch = '_';
  t += "name: " + (name.empty() ? std::string("config") : name) + "-multirun\n";
  t += "base: " + yaml_quoted(abs.string()) + "\n";
  // with seeds=N, a seed= override only says where the seeds start (below), so it is not recorded twice
  std::vector<std::string> recorded;
  for (const std::string& o : fixed)
    if (seeds == 0 || override_key(o) != "seed") recorded.push_back(o);
  if (!recorded.empty()) {
    t += "overrides:\n";
    for (const std::string& o : recorded) t += "  - " + yaml_quoted(o) + "\n";
  }
  t += "sweep:\n";
  for (const auto& [key, values] : swept) {
    t += "  " + key + ":\n";
    for (const std::string& v : values) t += "    - " + v + "\n";
  }
  // seeds=N: N seeds from the config's own (after the fixed overrides), as `seeds: N` counts from 0
  if (seeds > 0) {
    const uint64_t first = load_run_config(base_doc, fixed).seed;
    if (first == 0) {
      t += "seeds: " + std::to_string(seeds) + "\n";
    } else {
      t += "seeds: [";
      for (uint64_t k = 0; k < seeds; ++k) t += (k ? ", " : "") + std::to_string(first + k);
      t += "]\n";
    }
  }
  return t;
}

namespace {
}  // namespace

BatchStopped::BatchStopped(int sig)
    : std::runtime_error(std::string("stopped by ") + signal_name(sig) + " while the batch file was expanded"),
      signal(sig) {}

std::string make_run_id(const std::vector<std::string>& keys,
                        const std::vector<std::string>& values, uint64_t seed) {
  std::string id;
  for (size_t i = 0; i < keys.size(); ++i) id += keys[i] + "=" + values[i] + ",";
  id = sanitize(id + "seed=" + std::to_string(seed));
  if (id.size() > 200) {
    // folder names stop at 255 bytes: keep a readable prefix and a hash of the whole id
    uint64_t h = 1469598103934665603ull;
    for (char c : id) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    id = id.substr(0, 180) + "-" + hex;
  }
  return id;
}

bool is_batch_file(const std::string& path) { return is_batch(YamlDoc::from_file(path)); }

bool is_batch(const YamlDoc& doc) {
  if (!doc.root().IsMap()) return false;
  for (auto it = doc.root().begin(); it != doc.root().end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
    if (k == "base" || k == "run" || k == "sweep" || k == "seeds") return true;
  }
  return false;
}

void refuse_batch_for_run(const YamlDoc& doc) {
  if (!doc.root().IsMap()) return;
  for (auto it = doc.root().begin(); it != doc.root().end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
    if (k == "base" || k == "run" || k == "sweep" || k == "seeds")
      config_fail(doc.pos(it->first), k,
                  "a batch key: this is a batch file, not a run config; run it with battswarm batch " +
                      message_text(doc.source(), 200));
  }
}

void refuse_run_for_batch(const YamlDoc& doc) {
  if (!doc.root().IsMap() || doc.root().size() == 0 || is_batch(doc)) return;
  for (auto it = doc.root().begin(); it != doc.root().end(); ++it)
    if (!it->first.IsScalar() || !is_config_key(it->first.Scalar())) return;
  config_fail(doc.pos(doc.root()), "",
              "a run config, not a batch (it has none of base, run, sweep, seeds); run it with battswarm run " +
                  message_text(doc.source(), 200));
}

BatchSpec load_batch(const std::string& path, size_t max_runs) {
  return load_batch(YamlDoc::from_file(path), max_runs);
}

BatchSpec load_batch(const YamlDoc& doc, size_t max_runs) { return load_batch(doc, {}, max_runs); }

BatchSpec load_batch(const YamlDoc& doc, const std::vector<std::string>& overrides, size_t max_runs) {
  const std::string& path = doc.source();
  refuse_run_for_batch(doc);
  if (!doc.root().IsMap())
    config_fail(doc.pos(doc.root()), "", "expected a batch mapping with base/run, sweep, seeds (got " +
                                             describe_node(doc, doc.root()) + ")");
  std::map<std::string, YamlEntry> top;
  for (const YamlEntry& e : mapping_entries(doc, doc.root(), "")) {
    if (std::find(kBatchKeys.begin(), kBatchKeys.end(), e.key) == kBatchKeys.end())
      config_fail(doc.pos(e.key_node), e.key,
                  "unknown batch key (expected one of " + join_list(kBatchKeys) +
                      (is_config_key(e.key) ? "; run config keys go under run:" : "") + ")" +
                      did_you_mean(e.key, kBatchKeys));
    top[e.key] = e;
  }
  BatchSpec spec;
  spec.path = path;
  spec.text = doc.text();
  // the name goes into messages, folder names and a Slurm job name (#SBATCH --job-name=...):
  // letters, digits and _ . + - only; a file name's other characters become _
  const auto name_char = [](unsigned char ch) { return std::isalnum(ch) || std::strchr("_.+-", ch); };
  spec.name = fs::path(path).stem().string();
  for (char& ch : spec.name)
    if (!name_char(static_cast<unsigned char>(ch))) ch = '_';
  if (top.count("name")) {
    const YAML::Node& n = top["name"].value;
    if (!n.IsScalar() || n.Scalar().empty())
      config_fail(doc.pos(n), "name", "expected a non-empty string (got " + describe_node(doc, n) + ")");
    const std::string& given = n.Scalar();
    if (given.size() > 100 || !std::all_of(given.begin(), given.end(), [&](char ch) { return name_char(ch); }))
      config_fail(doc.pos(n), "name",
                  "expected at most 100 letters, digits, _ . + or - (got " + describe_node(doc, n) + ")");
    spec.name = given;
  }

  if (top.count("slurm")) spec.slurm = read_slurm_section(doc, top["slurm"].value);
  // checked first: a folder's batch.yaml may name a base that is not on the search path from there
  if (top.count("overrides") && !overrides.empty())
    config_fail(doc.pos(top["overrides"].key_node), "overrides",
                "the file already lists overrides (a batch folder's recorded batch.yaml?), so overrides on the "
                "command line would make a second list (expected them in this list, or the original batch file)");

  // the base config: a file relative to the batch file, then the inline run config on top
  ConfigBuilder base;
  base.first_source = path;
  if (top.count("base")) {
    const YAML::Node& n = top["base"].value;
    const std::string base_path = find_base(doc, n);
    const YamlDoc base_doc = YamlDoc::from_file(base_path);
    base.apply(base_doc);
    base.first_source = base_path;
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(fs::absolute(base_path, ec), ec);
    spec.base_file = ec ? base_path : resolved.string();
    spec.base_sha256 = sha256_hex(base_doc.text());  // the bytes loaded, read once
  }
  if (top.count("run")) {
    const YAML::Node& n = top["run"].value;
    if (!n.IsMap())
      config_fail(doc.pos(n), "run", "expected a mapping of run config keys (got " + describe_node(doc, n) + ")");
    base.apply_mapping(doc, n, "");
  }
  // overrides on the base, as on a run: the file's `overrides:` (a recorded batch's), then the
  // command line's
  if (top.count("overrides")) {
    const YAML::Node& n = top["overrides"].value;
    if (!n.IsSequence())
      config_fail(doc.pos(n), "overrides", "expected a list of key.path=value texts (got " + describe_node(doc, n) + ")");
    for (size_t i = 0; i < n.size(); ++i) {
      poll_stop();
      apply_file_override(base, doc, n[i], i);
      spec.overrides.push_back(n[i].Scalar());
    }
  }
  std::vector<SourcePos> override_pos;  // each of spec.overrides, for the sweep's check below
  if (top.count("overrides"))
    for (size_t i = 0; i < top["overrides"].value.size(); ++i) override_pos.push_back(doc.pos(top["overrides"].value[i]));
  for (size_t i = 0; i < overrides.size(); ++i) {
    base.apply_override(overrides[i], int(i) + 1);
    spec.overrides.push_back(overrides[i]);
    override_pos.push_back({"<override>", int(i) + 1, 1});
  }

  std::map<std::string, double> base_parts;  // the base's lists and strings by key, for messages
  const double base_bytes = heap_bytes(base.config, &base_parts);
  std::vector<Dim> dims;
  if (top.count("sweep")) {
    const YAML::Node& n = top["sweep"].value;
    if (!n.IsMap())
      config_fail(doc.pos(n), "sweep", "expected a mapping of key paths to lists (got " + describe_node(doc, n) + ")");
    for (const YamlEntry& e : mapping_entries(doc, n, "sweep")) {
      if (e.key == "zip") {
        if (e.value.IsSequence()) {
          if (e.value.size() == 0)  // as `zip: {}` is: a zip that sweeps nothing is a mistake
            config_fail(doc.pos(e.value), "sweep.zip",
                        "expected a mapping of key paths to equal-length lists, or a list of them (got an empty list)");
          for (size_t i = 0; i < e.value.size(); ++i)
            dims.push_back(read_zip_group(doc, base, base_bytes, max_runs, e.value[i]));
        } else {
          dims.push_back(read_zip_group(doc, base, base_bytes, max_runs, e.value));
        }
        continue;
      }
      Dim d;
      read_sweep_list(doc, base, base_bytes, max_runs, e, "sweep.", d);
      dims.push_back(d);
    }
  }
  // one setting swept in two places (a key twice, or a section beside one of its keys, in the
  // sweep, a zip group or across groups) would run points labelled with a value they do not use
  std::set<std::string> swept;  // sorted, so that a key's sections and its own keys are looked up
  for (const Dim& d : dims)
    for (size_t k = 0; k < d.keys.size(); ++k) {
      const std::string& key = d.keys[k];
      if (swept.count(key))
        config_fail(d.key_pos[k], "sweep." + key, "key swept twice (expected each key once)");
      std::string earlier;  // a section of this key, or a key inside this section
      for (size_t dot = key.find('.'); dot != std::string::npos && earlier.empty(); dot = key.find('.', dot + 1))
        if (swept.count(key.substr(0, dot))) earlier = key.substr(0, dot);
      const auto inside = swept.lower_bound(key + ".");
      if (earlier.empty() && inside != swept.end() && overlapping(*inside, key)) earlier = *inside;
      if (!earlier.empty())
        config_fail(d.key_pos[k], "sweep." + key,
                    "a section swept beside one of its own keys (got " + earlier + " and " + key +
                        ", expected each setting swept once)");
      swept.insert(key);
      spec.swept_keys.push_back(key);
    }

  // an override sets the base, which the sweep then replaces in every run: refused, not ignored
  for (size_t i = 0; i < spec.overrides.size(); ++i) {
    const std::string key = override_key(spec.overrides[i]);
    for (const std::string& k : spec.swept_keys)
      if (overlapping(k, key))
        config_fail(override_pos[i], key,
                    "the batch sweeps " + k + ", so an override of the base would be replaced in every run "
                    "(expected a key the sweep does not set)");
    if (key == "seed" && top.count("seeds"))
      config_fail(override_pos[i], key,
                  "the batch sets its seeds with seeds:, so seed= would be replaced in every run (expected "
                  "another key)");
  }
  std::vector<uint64_t> seeds = {base.config.seed};
  SourcePos seeds_pos = base.where("seed");
  if (top.count("seeds")) {
    seeds = read_seeds(doc, top["seeds"].value, max_runs);
    seeds_pos = doc.pos(top["seeds"].value);
  }
  std::vector<Selector> videos;
  if (top.count("videos")) {
    videos = read_videos(doc, base, top["videos"].value);
    // a selected run gets render.video: true, whatever a swept render.video labelled it with
    for (size_t k = 0; k < spec.swept_keys.size(); ++k)
      if (overlapping(spec.swept_keys[k], "render.video"))
        config_fail(doc.pos(top["videos"].value), "videos",
                    "videos: sets render.video, which the sweep sweeps too (got sweep." + spec.swept_keys[k] +
                        ", expected one of the two)");
  }

  // the grid: first swept key outermost, seeds innermost; counted without overflow
  const SourcePos grid_pos = top.count("sweep") ? doc.pos(top["sweep"].value) : seeds_pos;
  size_t total = seeds.size();
  bool capped = false;  // stopped multiplying: the exact count does not matter past the limit
  std::string product = std::to_string(seeds.size()) + (seeds.size() == 1 ? " seed" : " seeds");
  for (const Dim& d : dims) {
    product += " x " + std::to_string(d.levels());
    if (total > max_runs) capped = true;
    else total *= d.levels();
  }
  if (total > max_runs)
    config_fail(grid_pos, top.count("sweep") ? "sweep" : "seeds",
                "too many runs (got " + product + " = " +
                    (capped ? "more than " + std::to_string(max_runs) : std::to_string(total)) +
                    ", expected at most " + std::to_string(max_runs) + " per batch file)");

  // the runs' memory, estimated before any is expanded: per run the base's lists and strings, plus
  // what each swept value adds (its list and its text); each level of a dimension is in
  // total / levels runs
  double estimate = double(total) * (kRunFixedBytes + base_bytes);
  std::map<std::string, double> per_run = base_parts;  // a run's largest bytes by key
  std::map<std::string, SourcePos> swept_pos;
  for (const Dim& d : dims)
    for (size_t k = 0; k < d.keys.size(); ++k) {
      double sum = 0, most = 0;
      for (double b : d.bytes[k]) sum += b, most = std::max(most, b);
      estimate += sum * double(total / d.levels());
      per_run[d.keys[k]] += std::max(0.0, most);
      swept_pos[d.keys[k]] = d.key_pos[k];
    }
  if (estimate > kMaxBatchBytes) {
    std::vector<std::pair<double, std::string>> largest;
    for (const auto& [key, b] : per_run) largest.push_back({b, key});
    std::sort(largest.rbegin(), largest.rend());
    // the keys that make it large: up to three, each at least a tenth of the largest
    while (largest.size() > 1 && (largest.size() > 3 || largest.back().first < largest.front().first / 10))
      largest.pop_back();
    std::string names;
    for (const auto& [b, key] : largest) names += (names.empty() ? "" : ", ") + key + " " + bytes_text(b);
    const std::string& key = largest.empty() ? std::string("seeds") : largest.front().second;
    const SourcePos pos = largest.empty() ? seeds_pos : (swept_pos.count(key) ? swept_pos[key] : base.where(key));
    config_fail(pos, key,
                "the batch's runs are too large to expand (got " + std::to_string(total) + " runs x about " +
                    bytes_text(estimate / double(total)) + " = " + bytes_text(estimate) +
                    "; largest in a run: " + names + "; expected at most 1 GiB" +
                    ": fewer seeds or swept values, or shorter lists)");
  }

  std::vector<size_t> level(dims.size(), 0);
  std::set<std::string> ids;
  RenderOutputClaims render_files;  // no two runs may write one video or still
  for (size_t r = 0; r < total; ++r) {
    poll_stop();
    size_t rest = r / seeds.size();
    for (size_t d = dims.size(); d-- > 0;) {
      level[d] = rest % dims[d].levels();
      rest /= dims[d].levels();
    }
    BatchRun run;
    run.index = static_cast<int>(r);
    run.seed = seeds[r % seeds.size()];
    ConfigBuilder b = base;
    for (size_t d = 0; d < dims.size(); ++d)
      for (size_t k = 0; k < dims[d].keys.size(); ++k) {
        b.set(dims[d].keys[k], doc, dims[d].nodes[k][level[d]], dims[d].key_pos[k]);
        run.values.push_back(dims[d].texts[k][level[d]]);
      }
    b.config.seed = run.seed;
    b.mark("seed", seeds_pos);
    std::map<std::string, std::string> shown;  // this run's value of each selector key, once
    for (Selector& sel : videos) {
      const bool match = std::all_of(sel.match.begin(), sel.match.end(), [&](const auto& kv) {
        auto it = shown.find(kv.first);
        if (it == shown.end()) it = shown.emplace(kv.first, display_value(b.config, kv.first)).first;
        return it->second == kv.second;
      });
      if (!match) continue;
      sel.used = true;
      b.config.render.video = true;
      b.mark("render.video", sel.pos);
    }
    run.id = make_run_id(spec.swept_keys, run.values, run.seed);
    try {
      b.validate();
    } catch (const ConfigError& e) {
      throw ConfigError(std::string(e.what()) + " [in run " + run.id + "]");
    }
    if (!ids.insert(run.id).second)
      config_fail(grid_pos, "sweep",
                  "two runs get the same id (got " + run.id + ", expected values that differ after sanitizing)");
    if (const auto clash = render_files.claim(b.config, run.id)) config_fail(b.where("render.dir"), "render.dir", *clash);
    run.config = b.config;
    spec.runs.push_back(std::move(run));
  }
  for (const Selector& sel : videos)
    if (!sel.used) config_fail(sel.pos, "videos", "selector matches no run of the batch (expected swept values)");
  if (top.count("analysis")) check_analysis(doc, top["analysis"].value, spec);
  if (!overrides.empty()) {
    // the batch as run: loading this text again gives the same runs (a flow-style root mapping
    // cannot take a block key after it, and is refused rather than recorded wrong)
    if (doc.root().Style() == YAML::EmitterStyle::Flow)
      config_fail(doc.pos(doc.root()), "",
                  "overrides need a batch file in block style, to be recorded in it (got a {...} mapping)");
    std::string t = spec.text;
    if (!t.empty() && t.back() != '\n') t += '\n';
    t += "# given on the command line (battswarm batch FILE key=value ...)\noverrides:\n";
    for (const std::string& o : overrides) t += "  - " + yaml_quoted(o) + "\n";
    spec.text = t;
  }
  return spec;
}

std::string manifest_csv(const BatchSpec& spec) {
  std::vector<std::string> header = {"run_id"};
  header.insert(header.end(), spec.swept_keys.begin(), spec.swept_keys.end());
  header.push_back("seed");
  std::string out = csv_row(header);
  for (const BatchRun& r : spec.runs) {
    std::vector<std::string> row = {r.id};
    row.insert(row.end(), r.values.begin(), r.values.end());
    row.push_back(std::to_string(r.seed));
    out += csv_row(row);
  }
  return out;
}

Shard parse_shard(const std::string& text) {
  // K/N, each 1 to 9 digits
  const size_t slash = text.find('/');
  const auto number = [](const std::string& s) {
    const bool ok = !s.empty() && s.size() <= 9 &&
                    std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    return ok ? std::stoi(s) : -1;
  };
  Shard s;
  if (slash != std::string::npos) {
    s.k = number(text.substr(0, slash));
    s.n = number(text.substr(slash + 1));
    if (s.k >= 0 && s.n >= 1 && s.k < s.n) return s;
  }
  config_fail({"command line", 1, 1}, "--shard",
              "bad shard (got \"" + message_text(text) + "\", expected K/N with 0 <= K < N)");
}

}  // namespace battswarm
