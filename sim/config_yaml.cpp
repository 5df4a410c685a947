// Strict config loading by visitors over visit_fields(): a reader (YAML node -> field), a
// dumper (field -> YAML text), a path finder (one key path) and a range checker.
#include "sim/config_yaml.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sim/formats.h"
#include "sim/nearest_name.h"
#include "sim/placement.h"
#include "sim/plugin.h"

namespace battswarm {
namespace {

const std::string kParamsPrefix = "method.params.";

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string join_list(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> segs;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    segs.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return segs;
}

// YAML words that a plain scalar would not read back as a string.
bool yaml_reserved(const std::string& s) {
  static const std::set<std::string> words = {"null", "Null", "NULL", "~",     "true", "True",
                                              "TRUE", "false", "False", "FALSE", "yes",  "Yes",
                                              "YES",  "no",    "No",    "NO",    "on",   "On",
                                              "ON",   "off",   "Off",   "OFF",   "y",    "Y",
                                              "n",    "N"};
  return words.count(s) > 0;
}

std::string yaml_quote(const std::string& s) {
  bool plain = !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_' ||
                              s[0] == '/' || s[0] == '.') &&
               !yaml_reserved(s);
  for (char ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && !std::strchr("_+./-", ch)) plain = false;
  if (plain) return s;
  // in double quotes, characters the loader refuses as text are written as escapes, so that a
  // dump always loads back (a C1 control or U+2028 comes from an escape like "\x85" or "\L")
  std::string out = "\"";
  for (size_t i = 0; i < s.size();) {
    uint32_t cp = 0;
    size_t len = utf8_sequence(s, i, &cp);
    if (len == 0) len = 1, cp = 0xFFFD;  // not UTF-8 (a config built in code): copied as it is
    char buf[12] = "";
    if (cp < 0x20 || cp == 0x7f) std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(cp));
    else if ((cp >= 0x80 && cp < 0xa0) || cp == 0x2028 || cp == 0x2029)
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(cp));
    if (buf[0]) out += buf;
    else if (cp == '"' || cp == '\\') out += std::string("\\") + static_cast<char>(cp);
    else out.append(s, i, len);
    i += len;
  }
  return out + "\"";
}

// Field values as YAML text, one overload per field type.
std::string value_text(int v) { return std::to_string(v); }
std::string value_text(uint64_t v) { return std::to_string(v); }
std::string value_text(double v) { return format_double(v); }
std::string value_text(bool v) { return v ? "true" : "false"; }
std::string value_text(const std::string& v) { return yaml_quote(v); }
std::string value_text(const Vec2& v) {
  return "{x: " + format_double(v.x) + ", y: " + format_double(v.y) + "}";
}
std::string param_text(const bsw_param& p, double v) {
  if (p.type == BSW_BOOL) return v != 0 ? "true" : "false";
  if (p.type == BSW_INTEGER) return std::to_string(static_cast<long long>(v));
  return format_double(v);
}
// A plugin's parameter declarations, found again from its loaded table (the config keeps values).
const bsw_param* declared_param(const MethodName& m, const std::string& name) {
  const PluginMethod pm = find_plugin_method(load_plugin(m.plugin.path), m);
  for (int i = 0; i < pm.param_count; ++i)
    if (name == pm.params[i].name) return &pm.params[i];
  return nullptr;
}
std::string params_text(const MethodName& m) {
  std::string out;
  for (const auto& [name, value] : m.plugin.params) {
    const bsw_param* p = declared_param(m, name);
    out += (out.empty() ? "" : ", ") + name + ": " + (p ? param_text(*p, value) : format_double(value));
  }
  return "{" + out + "}";
}
std::string value_text(const MethodName& v) {
  if (!v.is_plugin()) return yaml_quote(v);
  return "{plugin: " + yaml_quote(v.plugin.path) + ", sha256: " + v.plugin.sha256 + ", name: " + yaml_quote(v) +
         ", params: " + params_text(v) + "}";
}
std::string value_text(const std::vector<double>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format_double(v[i]);
  return out + "]";
}

template <class T> std::string type_text() {
  if constexpr (std::is_same_v<T, int>) return "integer";
  if constexpr (std::is_same_v<T, uint64_t>) return "non-negative integer";
  if constexpr (std::is_same_v<T, double>) return "number";
  if constexpr (std::is_same_v<T, bool>) return "bool";
  if constexpr (std::is_same_v<T, std::string>) return "string";
  if constexpr (std::is_same_v<T, MethodName>) return "name or plugin mapping";
  if constexpr (std::is_same_v<T, Vec2>) return "x/y mapping";
  if constexpr (std::is_same_v<T, std::vector<double>>) return "list of numbers";
  return "?";
}

std::string range_text(const Range& r) {
  const bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
  if (!lo && !hi) return "";
  if (!hi) return ">= " + format_double(r.min);
  if (!lo) return "<= " + format_double(r.max);
  return "[" + format_double(r.min) + ", " + format_double(r.max) + "]";
}

// Digits only (after an optional sign): hand-written, since std::regex recurses once per
// character and overflows the stack on a long scalar.
bool all_digits(const std::string& s, size_t from) {
  if (from >= s.size()) return false;
  for (size_t i = from; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

bool in_range(double v, const Range& r) { return v >= r.min && v <= r.max; }

std::string expected_in(const Range& r) {
  const std::string t = range_text(r);
  return t.empty() ? "any value" : (t[0] == '[' ? "a value in " + t : "a value " + t);
}

// The names each string key takes (the method's are method_names()), for validation and the key list.
const std::vector<std::pair<std::string, std::vector<std::string>>>& key_choices() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> choices = {
      {"method", method_names()},
      {"resources.distribution", {"single_source", "uniform", "clusters", "powerlaw"}},
      {"swarm.placement", {"nest", "scatter"}},
      {"swarm.fidelity", {"planar", "full"}},
      {"energy.initial_rule", {"auto", "own", "same"}},
      {"render.camera", {"top", "overview", "follow"}}};
  return choices;
}
const std::vector<std::string>& choices_of(const std::string& path) {
  static const std::vector<std::string> none;
  for (const auto& [key, names] : key_choices())
    if (key == path) return names;
  return none;
}

// "; did you mean swarm.size?" for key `key` under section `path`, among that section's `names`.
std::string suggestion(const std::string& path, const std::string& key, const std::vector<std::string>& names) {
  const std::string near = nearest_name(key, names);
  return near.empty() ? "" : "; did you mean " + (path.empty() ? near : path + "." + near) + "?";
}

// The key names a struct's visit_fields() lists, for "unknown key (expected one of ...)".
struct NameVisitor {
  std::vector<std::string> names;
  template <class T> void operator()(const char* key, T&, Range = kAny) { names.push_back(key); }
  template <class S> void section(const char* key, S&) { names.push_back(key); }
};
template <class S> std::vector<std::string> names_of() {
  S tmp{};
  NameVisitor nv;
  visit_fields(nv, tmp);
  return nv.names;
}

// Reads one YAML node into one field, strictly, and records where it was set.
struct Reader {
  ConfigBuilder& b;
  const YamlDoc& doc;
  std::optional<YAML::Mark> key_mark = std::nullopt;  // the key of the value being read, if any

  // An empty value (`swarm:`) has no text of its own: yaml-cpp marks the token after it, on
  // the next line, so its key is named instead.
  SourcePos where(const YAML::Node& n) const {
    if (key_mark && n.IsNull() && doc.scalar_text(n).empty()) return doc.pos(*key_mark);
    return doc.pos(n);
  }
  [[noreturn]] void bad(const YAML::Node& n, const std::string& path, const std::string& expected) {
    config_fail(where(n), path, "expected " + expected + " (got " + describe_node(doc, n) + ")");
  }
  std::string plain_scalar(const YAML::Node& n, const std::string& path,
                           const std::string& expected) {
    // a quoted "16" is a string on purpose; numbers and bools must be plain
    if (!n.IsScalar() || n.Tag() == "!") bad(n, path, expected);
    return n.Scalar();
  }
  void check_range(const YAML::Node& n, const std::string& path, double v, const Range& r) {
    if (!in_range(v, r))
      config_fail(doc.pos(n), path,
                  "out of range (got " + message_text(n.Scalar()) + ", expected " + expected_in(r) + ")");
  }
  void mark(const YAML::Node& n, const std::string& path) { b.mark(path, where(n)); }

  void read(const YAML::Node& n, const std::string& path, int& v, const Range& r) {
    const std::string s = plain_scalar(n, path, "an integer");
    if (!all_digits(s, !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0)) bad(n, path, "an integer");
    long long x = 0;
    const char* first = s.data() + (s[0] == '+' ? 1 : 0);
    const auto res = std::from_chars(first, s.data() + s.size(), x);
    if (res.ec != std::errc() || x < std::numeric_limits<int>::min() ||
        x > std::numeric_limits<int>::max())
      config_fail(doc.pos(n), path, "out of range (got " + message_text(s) + ", expected " + expected_in(r) + ")");
    check_range(n, path, static_cast<double>(x), r);
    v = static_cast<int>(x);
    mark(n, path);
  }
  void read(const YAML::Node& n, const std::string& path, uint64_t& v, const Range& r) {
    const std::string s = plain_scalar(n, path, "a non-negative integer");
    if (!all_digits(s, !s.empty() && s[0] == '+' ? 1 : 0)) bad(n, path, "a non-negative integer");
    unsigned long long x = 0;
    const char* first = s.data() + (s[0] == '+' ? 1 : 0);
    const auto res = std::from_chars(first, s.data() + s.size(), x);
    if (res.ec != std::errc())
      config_fail(doc.pos(n), path, "out of range (got " + message_text(s) + ", expected at most 2^64-1)");
    check_range(n, path, static_cast<double>(x), r);
    v = x;
    mark(n, path);
  }
  double number(const YAML::Node& n, const std::string& path, const Range& r) {
    const std::string s = plain_scalar(n, path, "a number");
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    const bool hex = s.find_first_of("xX") != std::string::npos;
    if (s.empty() || end != s.c_str() + s.size() || hex) bad(n, path, "a number");
    if (!std::isfinite(x)) bad(n, path, "a finite number");
    // underflow: strtod would round it to (almost) zero without a word
    if (errno == ERANGE)
      config_fail(doc.pos(n), path, "out of range (got " + message_text(s) + ", too small for a double; expected " +
                                        expected_in(r) + ")");
    check_range(n, path, x, r);
    return x;
  }
  void read(const YAML::Node& n, const std::string& path, double& v, const Range& r) {
    v = number(n, path, r);
    mark(n, path);
  }
  void read(const YAML::Node& n, const std::string& path, bool& v, const Range&) {
    const std::string s = plain_scalar(n, path, "true or false");
    if (s == "true" || s == "True" || s == "TRUE") v = true;
    else if (s == "false" || s == "False" || s == "FALSE") v = false;
    else bad(n, path, "true or false");
    mark(n, path);
  }
  void read(const YAML::Node& n, const std::string& path, std::string& v, const Range&) {
    if (!n.IsScalar() && !n.IsNull()) bad(n, path, "a string");
    v = doc.scalar_text(n);
    // the text was UTF-8, but yaml-cpp turns the escapes \_ and \N into the lone bytes A0, 85
    for (size_t i = 0; i < v.size();) {
      uint32_t cp = 0;
      const size_t len = utf8_sequence(v, i, &cp);
      if (len == 0)
        config_fail(where(n), path, "not UTF-8 text (got \"" + message_text(v) +
                                        "\", expected UTF-8; write the character itself, not \\_ or \\N)");
      i += len;
    }
    mark(n, path);
  }
  // A built-in's name, or a plugin's method: {plugin: PATH, name: NAME, params: {..}, sha256: HEX}.
  // PATH is relative to the file that names it; every declared parameter is checked here and
  // the ones left out take their defaults.
  void read(const YAML::Node& n, const std::string& path, MethodName& v, const Range& r) {
    if (!n.IsMap()) {
      std::string name;
      read(n, path, name, r);
      v = name;
      return;
    }
    std::map<std::string, YamlEntry> e;
    for (const YamlEntry& x : mapping_entries(doc, n, path)) {
      static const std::vector<std::string> keys = {"plugin", "name", "params", "sha256"};
      if (std::find(keys.begin(), keys.end(), x.key) == keys.end())
        config_fail(doc.pos(x.key_node), join(path, x.key), "unknown key (expected one of " + join_list(keys) + ")");
      e[x.key] = x;
    }
    for (const char* required : {"plugin", "name"})
      if (!e.count(required))
        config_fail(where(n), join(path, required), "missing (expected method: {plugin: lib.so, name: NAME, params: {...}})");
    std::string lib, name;
    read(e["plugin"].value, join(path, "plugin"), lib, r);
    read(e["name"].value, join(path, "name"), name, r);
    namespace fs = std::filesystem;
    // a file's own folder anchors a relative path; an override's is the working folder
    fs::path file = lib;
    const bool from_file = doc.source().empty() || doc.source()[0] != '<';
    if (file.is_relative() && from_file) file = fs::path(doc.source()).parent_path() / file;
    std::error_code ec;
    const fs::path abs = fs::absolute(file, ec).lexically_normal();
    const SourcePos lib_pos = doc.pos(e["plugin"].value);
    if (!fs::exists(abs, ec))
      config_fail(lib_pos, join(path, "plugin"), "no such file (got " + path_text(abs.string()) +
                                                     ", expected a plugin library; a relative path starts at the file naming it)");
    if (!fs::is_regular_file(abs, ec))
      config_fail(lib_pos, join(path, "plugin"), "not a regular file (got " + path_text(abs.string()) +
                                                     ", expected a plugin library, a .so file)");
    const LoadedPlugin* loaded = nullptr;
    try {
      loaded = &load_plugin(abs.string());
    } catch (const PluginError& err) {
      config_fail(lib_pos, join(path, "plugin"), path_text(abs.string()) + ": " + err.what());
    }
    if (e.count("sha256")) {
      std::string want;
      read(e["sha256"].value, join(path, "sha256"), want, r);
      if (want != loaded->sha256)
        config_fail(doc.pos(e["sha256"].value), join(path, "sha256"),
                    "the plugin binary changed since this config was resolved (got " + loaded->sha256 + " for " +
                        path_text(abs.string()) + ", expected " + message_text(want) + ")");
    }
    const PluginMethod pm = find_plugin_method(*loaded, name);
    if (!pm.plugin)
      config_fail(doc.pos(e["name"].value), join(path, "name"),
                  "no such method in the plugin (got \"" + message_text(name) + "\", expected one of " +
                      join_list(plugin_method_names(*loaded)) + ")");
    if (std::find(method_names().begin(), method_names().end(), name) != method_names().end())
      config_fail(doc.pos(e["name"].value), join(path, "name"),
                  "a built-in method's name (got \"" + message_text(name) + "\", expected a name of its own)");
    MethodName out = name;
    out.plugin.path = abs.string();
    out.plugin.sha256 = loaded->sha256;
    for (int i = 0; i < pm.param_count; ++i) out.plugin.params.push_back({pm.params[i].name, pm.params[i].deflt});
    v = out;
    mark(n, path);
    if (e.count("params")) {
      const YAML::Node& pn = e["params"].value;
      const std::string ppath = join(path, "params");
      if (!pn.IsMap()) bad(pn, ppath, "a mapping of the plugin's parameters");
      for (const YamlEntry& x : mapping_entries(doc, pn, ppath)) read_param(x.value, v, x.key, doc.pos(x.key_node));
    }
  }
  // One declared parameter of a plugin method, by its declared type and range.
  void read_param(const YAML::Node& n, MethodName& m, const std::string& key, const SourcePos& key_pos) {
    const std::string path = "method.params." + key;
    const bsw_param* p = declared_param(m, key);
    if (!p) {
      std::vector<std::string> names;
      for (const auto& kv : m.plugin.params) names.push_back(kv.first);
      config_fail(key_pos, path, names.empty() ? "unknown key (the method declares no parameters)"
                                               : "unknown key (expected one of " + join_list(names) + ")");
    }
    double value = 0;
    if (p->type == BSW_BOOL) {
      bool b = false;
      read(n, path, b, kAny);
      value = b ? 1 : 0;
    } else if (p->type == BSW_INTEGER) {
      int i = 0;
      read(n, path, i, Range{p->min, p->max});
      value = i;
    } else {
      value = number(n, path, Range{p->min, p->max});
      mark(n, path);
    }
    for (auto& kv : m.plugin.params)
      if (kv.first == key) kv.second = value;
  }
  void read(const YAML::Node& n, const std::string& path, Vec2& v, const Range&) {
    if (!n.IsMap()) bad(n, path, "a mapping {x: .., y: ..}");
    read_section(n, path, v);
    mark(n, path);
  }
  void read(const YAML::Node& n, const std::string& path, std::vector<double>& v, const Range& r) {
    if (!n.IsSequence()) bad(n, path, "a list of numbers");
    if (n.size() > kMaxListItems)
      config_fail(doc.pos(n), path, "too many items (got " + std::to_string(n.size()) + ", expected at most " +
                                        std::to_string(kMaxListItems) + ")");
    std::vector<double> out;
    for (size_t i = 0; i < n.size(); ++i)
      out.push_back(number(n[i], path + "[" + std::to_string(i) + "]", r));
    v = out;
    mark(n, path);
  }
  template <class S> void read_section(const YAML::Node& n, const std::string& path, S& s);
};

// Applies the entries of one mapping to the fields of one struct.
struct LoadVisitor {
  Reader& rd;
  std::string prefix;
  std::map<std::string, YamlEntry> values;
  template <class T> void operator()(const char* key, T& v, Range r = kAny) {
    const auto it = values.find(key);
    if (it == values.end()) return;
    rd.key_mark = it->second.key_node.Mark();
    rd.read(it->second.value, join(prefix, key), v, r);
    rd.key_mark.reset();
  }
  template <class S> void section(const char* key, S& s) {
    const auto it = values.find(key);
    if (it == values.end()) return;
    rd.key_mark = it->second.key_node.Mark();
    rd.read_section(it->second.value, join(prefix, key), s);
    rd.key_mark.reset();
  }
};

template <class S> void Reader::read_section(const YAML::Node& n, const std::string& path, S& s) {
  // `swarm:` with nothing under it, `swarm=` and `swarm: {}` set nothing: a slip, not a choice
  if (!n.IsMap()) bad(n, path, "a mapping");
  if (n.size() == 0) config_fail(doc.pos(n), path, "expected a mapping of keys (got an empty mapping)");
  const std::vector<std::string> names = names_of<S>();
  LoadVisitor lv{*this, path, {}};
  for (const YamlEntry& e : mapping_entries(doc, n, path)) {
    if (std::find(names.begin(), names.end(), e.key) == names.end())
      config_fail(doc.pos(e.key_node), join(path, e.key),
                  "unknown key (expected one of " + join_list(names) + ")" + suggestion(path, e.key, names));
    lv.values[e.key] = e;
  }
  visit_fields(lv, s);
}

// Finds one key path and hands the field to F (leaf or section).
template <class F> struct PathVisitor {
  const std::vector<std::string>& segs;
  size_t depth;
  F& f;
  std::string prefix;
  bool found = false;
  template <class T> void operator()(const char* key, T& v, Range r = kAny) {
    if (found || segs[depth] != key) return;
    const std::string path = join(prefix, key);
    if (depth + 1 == segs.size()) {
      found = true;
      f.leaf(path, v, r);
    } else if constexpr (std::is_same_v<T, Vec2>) {
      PathVisitor sub{segs, depth + 1, f, path};
      visit_fields(sub, v);
      found = sub.found;
    }
  }
  template <class S> void section(const char* key, S& s) {
    if (found || segs[depth] != key) return;
    const std::string path = join(prefix, key);
    if (depth + 1 == segs.size()) {
      found = true;
      f.section(path, s);
      return;
    }
    PathVisitor sub{segs, depth + 1, f, path};
    visit_fields(sub, s);
    found = sub.found;
  }
};

template <class F> bool visit_path(RunConfig& c, const std::string& path, F& f) {
  const std::vector<std::string> segs = split_path(path);
  PathVisitor<F> pv{segs, 0, f, ""};
  visit_fields(pv, c);
  return pv.found;
}

struct SetAction {
  Reader& rd;
  const YAML::Node& node;
  template <class T> void leaf(const std::string& path, T& v, const Range& r) {
    rd.read(node, path, v, r);
  }
  template <class S> void section(const std::string& path, S& s) { rd.read_section(node, path, s); }
};

// Dumps in block style for files, flow style for single values.
struct DumpVisitor {
  std::string out;
  int indent = 0;
  template <class T> void operator()(const char* key, T& v, Range = kAny) {
    out += std::string(indent, ' ') + key + ": " + value_text(v) + "\n";
  }
  template <class S> void section(const char* key, S& s) {
    out += std::string(indent, ' ') + key + ":\n";
    indent += 2;
    visit_fields(*this, s);
    indent -= 2;
  }
};
struct FlowVisitor {
  std::string out;
  template <class T> void operator()(const char* key, T& v, Range = kAny) {
    out += (out.empty() ? "" : ", ") + std::string(key) + ": " + value_text(v);
  }
  template <class S> void section(const char* key, S& s) {
    FlowVisitor sub;
    visit_fields(sub, s);
    out += (out.empty() ? "" : ", ") + std::string(key) + ": {" + sub.out + "}";
  }
};
struct ValueTextAction {
  std::string text;
  template <class T> void leaf(const std::string&, T& v, const Range&) { text = value_text(v); }
  template <class S> void section(const std::string&, S& s) {
    FlowVisitor fv;
    visit_fields(fv, s);
    text = "{" + fv.out + "}";
  }
};

struct KeysVisitor {
  std::vector<ConfigKey> keys;
  std::string prefix;
  template <class T> void operator()(const char* key, T& v, Range r = kAny) {
    const std::string path = join(prefix, key);
    std::string range = range_text(r);
    if constexpr (std::is_same_v<T, uint64_t>) range = "[0, 18446744073709551615]";  // the type's own
    if constexpr (std::is_same_v<T, std::vector<double>>) range += ", at most " + std::to_string(kMaxListItems) + " items";
    keys.push_back({path, type_text<T>(), value_text(v), range, false, r, choices_of(path)});
    if constexpr (std::is_same_v<T, Vec2>) {
      keys.push_back({path + ".x", "number", format_double(v.x), range_text(r), false, r, {}});
      keys.push_back({path + ".y", "number", format_double(v.y), range_text(r), false, r, {}});
    }
  }
  template <class S> void section(const char* key, S& s) {
    const std::string path = join(prefix, key);
    keys.push_back({path, "section", "", "", true, kAny, {}});
    const std::string saved = prefix;
    prefix = path;
    visit_fields(*this, s);
    prefix = saved;
  }
};

// Re-checks every range on a complete config (configs built in code never went through Reader).
struct RangeVisitor {
  const ConfigBuilder& b;
  std::string prefix;
  void check(const std::string& path, double v, const Range& r) {
    if (!in_range(v, r))
      config_fail(b.where(path), path,
                  "out of range (got " + format_double(v) + ", expected " + expected_in(r) + ")");
  }
  template <class T> void operator()(const char* key, T& v, Range r = kAny) {
    const std::string path = join(prefix, key);
    if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double> ||
                  std::is_same_v<T, uint64_t>) {
      check(path, static_cast<double>(v), r);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      if (v.size() > kMaxListItems)
        config_fail(b.where(path), path, "too many items (got " + std::to_string(v.size()) +
                                             ", expected at most " + std::to_string(kMaxListItems) + ")");
      for (size_t i = 0; i < v.size(); ++i) check(path + "[" + std::to_string(i) + "]", v[i], r);
    } else if constexpr (std::is_same_v<T, Vec2>) {
      check(path + ".x", v.x, r);
      check(path + ".y", v.y, r);
    }
  }
  template <class S> void section(const char* key, S& s) {
    RangeVisitor sub{b, join(prefix, key)};
    visit_fields(sub, s);
  }
};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (char ch : text) {
    if (ch == '\n') {
      lines.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  lines.push_back(cur);
  return lines;
}

// [-+]? (digits [. digits?] | . digits) ([eE] [-+]? digits)?, by hand (see all_digits).
bool looks_numeric(const std::string& s) {
  size_t i = s[0] == '-' || s[0] == '+' ? 1 : 0;
  const auto digits = [&] {
    const size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > start;
  };
  const bool whole = digits();
  bool frac = false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    frac = digits();
  }
  if (!whole && !frac) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}

}  // namespace

void config_fail(const SourcePos& pos, const std::string& key, const std::string& what) {
  std::string msg = pos.file + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.col) + ": ";
  if (!key.empty()) msg += message_text(key, 200) + ": ";
  // one line whatever the input held: control characters in names and values are escaped
  throw ConfigError(message_text(msg + what, std::string::npos));
}

std::string format_double(double value) { return formats::number(value); }

// ---- YamlDoc ----

namespace {

std::string size_text(uintmax_t bytes) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%ju bytes = %.1f MiB", bytes, double(bytes) / (1 << 20));
  return buf;
}

// Waits until fd (a pipe, FIFO or terminal) has data or its writer has gone, looking at the
// stop request between short waits: a FIFO that never delivers must not outlast a Ctrl-C.
void wait_readable(int fd, const std::string& path) {
  while (true) {
    if (const int sig = input_stop_signal()) throw InputInterrupted(path, sig);
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, 250);
    if (r > 0) return;
    if (r < 0 && errno != EINTR) config_fail({path, 1, 1}, "", std::string("cannot read the file (") + std::strerror(errno) + ")");
  }
}

}  // namespace

std::string read_input_file(const std::string& path) {
  const auto fail = [&](const std::string& what) { config_fail({path, 1, 1}, "", what); };
  // O_NONBLOCK: a FIFO with no writer must not hang the open
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) fail(std::string("cannot open the file (") + std::strerror(errno) + ")");
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail(std::string("cannot read the file (") + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) fail("cannot open the file (it is a folder)");
  const auto too_large = [&](const std::string& got) {
    fail("file too large (got " + got + ", expected at most " + std::to_string(kMaxConfigBytes) +
         " bytes = 1 MiB; a config is a few kB)");
  };
  const bool regular = S_ISREG(st.st_mode);
  if (regular && static_cast<uintmax_t>(st.st_size) > kMaxConfigBytes)
    too_large(size_text(static_cast<uintmax_t>(st.st_size)));
  // pipes and devices have no size: read one byte past the limit to tell; they stay
  // non-blocking and are waited for (a FIFO's read() says end of file before a writer came)
  std::string text;
  char buf[1 << 16];
  while (text.size() <= kMaxConfigBytes) {
    if (!regular) wait_readable(fd, path);
    const ssize_t n = ::read(fd, buf, std::min(sizeof buf, kMaxConfigBytes + 1 - text.size()));
    if (n > 0) {
      text.append(buf, static_cast<size_t>(n));
      continue;
    }
    if (n == 0) break;
    if (errno == EAGAIN || errno == EWOULDBLOCK) continue;
    if (errno == EINTR) {
      if (const int sig = input_stop_signal()) throw InputInterrupted(path, sig);
      continue;
    }
    fail(std::string("cannot read the file (") + std::strerror(errno) + ")");
  }
  if (text.size() > kMaxConfigBytes) too_large("more than " + std::to_string(kMaxConfigBytes) + " bytes");
  return text;
}

namespace {

// The first character YAML text may not hold, as (byte offset, what is wrong), or npos. A NUL
// made yaml-cpp say "unknown escape character", it breaks lines at a lone CR, NEL, U+2028 and
// U+2029 where these messages count none, and it copies bytes that are not UTF-8 into values.
std::pair<size_t, std::string> bad_character(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    uint32_t cp = 0;
    const size_t len = utf8_sequence(text, i, &cp);
    const auto got = [&] { return message_text(text.substr(i, std::max<size_t>(len, 1))); };
    if (len == 0) return {i, "not UTF-8 text (got byte " + got() + ", expected a config in UTF-8)"};
    if (cp == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))
      return {i, "a carriage return without a newline (got \\r, expected \\n or \\r\\n line ends)"};
    if (cp == 0x85 || cp == 0x2028 || cp == 0x2029)
      return {i, "a Unicode line break (got " + got() + ", expected \\n or \\r\\n line ends)"};
    if ((cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r') || (cp >= 0x7f && cp < 0xa0))
      return {i, "a control character in the text (got " + got() +
                     ", expected printable UTF-8; write it as an escape in a double-quoted string)"};
    i += len;
  }
  return {std::string::npos, ""};
}

// "!!str" for yaml-cpp's "tag:yaml.org,2002:str": the tag as the user wrote it.
std::string tag_text(const std::string& tag) {
  const std::string core = "tag:yaml.org,2002:";
  return tag.rfind(core, 0) == 0 ? "!!" + tag.substr(core.size()) : tag;
}

// Refuses every explicitly tagged node, keys included, by one pass over the parser's events
// (aliases are not expanded, so the pass is linear in the text). A tag would override the
// key's type: `!!str 4` read as a size, `!!binary`, `!custom` taken silently.
struct TagFinder : YAML::EventHandler {
  const YamlDoc& doc;
  const std::vector<std::string>& lines;
  struct Frame {
    bool map;
    bool want_key = true;
    std::string key;  // a mapping's current key
    size_t index = 0;  // a list's current item
  };
  std::vector<Frame> stack;

  std::string root;  // the key path of the text's root ("" for a file)

  TagFinder(const YamlDoc& d, const std::vector<std::string>& l, const std::string& r) : doc(d), lines(l), root(r) {}

  // yaml-cpp gives a quoted or block scalar the tag "!" too: only the text tells `! 4` from "4"
  bool written_tag(const YAML::Mark& m) const {
    size_t line = static_cast<size_t>(std::max(m.line, 0)), col = static_cast<size_t>(std::max(m.column, 0));
    if (line < lines.size() && col < lines[line].size() && lines[line][col] == '&')
      while (col < lines[line].size() && !std::isspace(static_cast<unsigned char>(lines[line][col]))) ++col;
    while (line < lines.size()) {
      const std::string& l = lines[line];
      while (col < l.size() && (l[col] == ' ' || l[col] == '\t' || l[col] == '\r')) ++col;
      if (col < l.size() && l[col] != '#') return l[col] == '!';
      ++line;
      col = 0;
    }
    return false;
  }
  std::string path() const {
    std::string out = root;
    for (size_t i = 0; i < stack.size(); ++i) {
      const Frame& f = stack[i];
      if (!f.map) out += "[" + std::to_string(f.index) + "]";
      else if (!f.want_key) out += (out.empty() ? "" : ".") + f.key;
    }
    return out;
  }
  void check(const YAML::Mark& m, const std::string& tag, bool scalar) {
    if (tag.empty() || tag == "?" || (tag == "!" && scalar && !written_tag(m))) return;
    config_fail(doc.pos(m), path(), "a YAML tag (got " + message_text(tag_text(tag)) +
                                        ", expected a value without a tag: the key's type says how it is read)");
  }
  // a node ended: what follows is its value, the mapping's next key or the list's next item
  void next(const std::string& key) {
    if (stack.empty()) return;
    Frame& f = stack.back();
    if (!f.map) ++f.index;
    else if (f.want_key) f.key = key, f.want_key = false;
    else f.want_key = true;
  }
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { next("null"); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { next("*"); }
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t, const std::string& value) override {
    check(m, tag, true);
    next(value);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t, YAML::EmitterStyle::value) override {
    check(m, tag, false);
    stack.push_back(Frame{false, true, "", 0});
  }
  void OnSequenceEnd() override {
    stack.pop_back();
    next("?");
  }
  void OnMapStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t, YAML::EmitterStyle::value) override {
    check(m, tag, false);
    stack.push_back(Frame{true, true, "", 0});
  }
  void OnMapEnd() override {
    stack.pop_back();
    next("?");
  }
};

}  // namespace

YamlDoc YamlDoc::from_file(const std::string& path) {
  YamlDoc doc = from_text(read_input_file(path), path);
  if (doc.root_.IsNull() && doc.scalar_text(doc.root_).empty())
    config_fail({path, 1, 1}, "", "the file is empty (expected a mapping of config keys)");
  return doc;
}

YamlDoc YamlDoc::from_text(const std::string& text, const std::string& source, int line,
                           int col_offset, const std::string& key) {
  YamlDoc doc;
  doc.source_ = source;
  doc.text_ = text;
  doc.lines_ = split_lines(text);
  doc.line_ = line;
  doc.col_offset_ = col_offset;
  if (const auto [at, what] = bad_character(text); at != std::string::npos) {
    YAML::Mark m;
    m.line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    m.column = static_cast<int>(at - (text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1));
    config_fail(doc.pos(m), key, what);
  }
  // One config per file: YAML::Load reads the first document and drops the rest, so a second
  // one (after ---) or text after the end marker (...) is refused here. Document markers are
  // only ever at the start of a line, even inside scalars, so a scan of the lines finds them
  // (parsing every document instead would let a later one cost what the first is denied).
  bool started = false, ended = false;
  for (size_t i = 0; i < doc.lines_.size(); ++i) {
    const std::string& l = doc.lines_[i];
    const auto marker = [&](const char* m) {
      return l.compare(0, 3, m) == 0 && (l.size() == 3 || std::isspace(static_cast<unsigned char>(l[3])));
    };
    YAML::Mark at;
    at.line = static_cast<int>(i);
    if (marker("---")) {
      if (started || ended) config_fail(doc.pos(at), key, "a second YAML document (expected one config per file)");
      started = true;
      continue;
    }
    if (marker("...")) {
      ended = true;
      continue;
    }
    const size_t first = l.find_first_not_of(" \t\r");
    if (first == std::string::npos || l[first] == '#' || (!started && l[0] == '%')) continue;
    if (ended) config_fail(doc.pos(at), key, "text after the end of the YAML document (...; expected one config per file)");
    started = true;
  }
  try {
    doc.root_ = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    config_fail(doc.pos(e.mark), key, "YAML nested too deeply (got more than " + std::to_string(e.depth()) +
                                         " levels, expected a config a few levels deep)");
  } catch (const YAML::Exception& e) {
    config_fail(doc.pos(e.mark), key, "YAML syntax error: " + e.msg);
  }
  std::istringstream in(text);
  YAML::Parser parser(in);
  TagFinder tags(doc, doc.lines_, key);
  try {
    parser.HandleNextDocument(tags);
  } catch (const YAML::Exception& e) {  // the text parsed once already: not expected
    config_fail(doc.pos(e.mark), key, "YAML syntax error: " + e.msg);
  }
  return doc;
}

SourcePos YamlDoc::pos(const YAML::Mark& m) const {
  if (m.is_null() || m.line < 0) return {source_, line_ > 0 ? line_ : 1, col_offset_ + 1};
  if (line_ > 0) return {source_, line_, (m.line == 0 ? col_offset_ : 0) + m.column + 1};
  return {source_, m.line + 1, m.column + 1};
}

std::string YamlDoc::scalar_text(const YAML::Node& n) const {
  if (n.IsScalar()) return n.Scalar();
  if (!n.IsNull()) return "";
  // yaml-cpp forgets how a null was spelled: read the token at its mark
  const YAML::Mark m = n.Mark();
  if (m.is_null() || m.line < 0 || static_cast<size_t>(m.line) >= lines_.size()) return "";
  const std::string& l = lines_[static_cast<size_t>(m.line)];
  size_t end = static_cast<size_t>(m.column);
  while (end < l.size() && !std::isspace(static_cast<unsigned char>(l[end])) &&
         !std::strchr(",]}#", l[end]))
    ++end;
  const std::string tok = m.column <= static_cast<int>(l.size()) ? l.substr(static_cast<size_t>(m.column), end - static_cast<size_t>(m.column)) : "";
  return (tok == "null" || tok == "Null" || tok == "NULL" || tok == "~") ? tok : "";
}

std::string describe_node(const YamlDoc& doc, const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) {
    const std::string t = doc.scalar_text(n);
    return t.empty() ? "an empty value" : t;
  }
  if (!n.IsScalar()) return "nothing";
  const std::string s = n.Scalar();
  if (n.Tag() != "!" && (looks_numeric(s) || s == "true" || s == "false")) return message_text(s);
  return "\"" + message_text(s) + "\"";
}

std::vector<YamlEntry> mapping_entries(const YamlDoc& doc, const YAML::Node& mapping,
                                       const std::string& path) {
  std::vector<YamlEntry> out;
  std::set<std::string> seen;
  for (auto it = mapping.begin(); it != mapping.end(); ++it) {
    const YAML::Node k = it->first;
    if (!k.IsScalar())
      config_fail(doc.pos(k), path, "expected a key name (got " + describe_node(doc, k) + ")");
    const std::string key = k.Scalar();
    if (!seen.insert(key).second)
      config_fail(doc.pos(k), join(path, key), "duplicate key (expected each key once)");
    out.push_back({key, k, it->second});
  }
  return out;
}

// ---- keys ----

const std::vector<ConfigKey>& config_keys() {
  static const std::vector<ConfigKey> keys = [] {
    RunConfig c;
    KeysVisitor kv;
    visit_fields(kv, c);
    return kv.keys;
  }();
  return keys;
}

bool is_config_key(const std::string& path) {
  for (const ConfigKey& k : config_keys())
    if (k.path == path) return true;
  return false;
}

bool is_method_param_key(const RunConfig& config, const std::string& path) {
  return config.method.is_plugin() && path.rfind(kParamsPrefix, 0) == 0 && path.size() > kParamsPrefix.size();
}

std::vector<ConfigKey> method_param_keys(const RunConfig& config) {
  std::vector<ConfigKey> out;
  if (!config.method.is_plugin()) return out;
  const PluginMethod pm = find_plugin_method(load_plugin(config.method.plugin.path), config.method);
  for (int i = 0; i < pm.param_count; ++i) {
    const bsw_param& p = pm.params[i];
    const char* type = p.type == BSW_BOOL ? "bool" : p.type == BSW_INTEGER ? "integer" : "number";
    const std::string range = p.type == BSW_BOOL ? "" : range_text(Range{p.min, p.max});
    out.push_back({kParamsPrefix + p.name, type, param_text(p, p.deflt), range, false,
                   p.type == BSW_BOOL ? kAny : Range{p.min, p.max}, {}});
  }
  return out;
}

std::string dump_value(const RunConfig& config, const std::string& key_path) {
  if (is_method_param_key(config, key_path)) {
    const std::string name = key_path.substr(kParamsPrefix.size());
    for (const auto& [k, v] : config.method.plugin.params)
      if (k == name) {
        const bsw_param* p = declared_param(config.method, k);
        return p ? param_text(*p, v) : format_double(v);
      }
    throw std::logic_error("dump_value: no key " + key_path);
  }
  RunConfig c = config;
  ValueTextAction a;
  if (!visit_path(c, key_path, a)) throw std::logic_error("dump_value: no key " + key_path);
  return a.text;
}

// ---- ConfigBuilder ----

void ConfigBuilder::apply(const YamlDoc& doc) {
  if (first_source == "<defaults>") first_source = doc.source();
  const YAML::Node& root = doc.root();
  if (!root.IsMap())
    config_fail(doc.pos(root), "",
                "expected a mapping of config keys (got " + describe_node(doc, root) + ")");
  apply_mapping(doc, root, "");
}

void ConfigBuilder::apply_mapping(const YamlDoc& doc, const YAML::Node& mapping,
                                  const std::string& prefix) {
  Reader rd{*this, doc};
  if (prefix.empty()) {
    if (!mapping.IsMap()) rd.bad(mapping, "", "a mapping of config keys");
    // `{}` sets nothing, as an empty file or `swarm: {}` would: refused the same way
    if (mapping.size() == 0)
      config_fail(doc.pos(mapping), "", "expected a mapping of config keys (got an empty mapping)");
    const std::vector<std::string> names = names_of<RunConfig>();
    LoadVisitor lv{rd, "", {}};
    for (const YamlEntry& e : mapping_entries(doc, mapping, "")) {
      if (std::find(names.begin(), names.end(), e.key) == names.end())
        config_fail(doc.pos(e.key_node), e.key,
                    "unknown key (expected one of " + join_list(names) + ")" + suggestion("", e.key, names));
      lv.values[e.key] = e;
    }
    visit_fields(lv, config);
    return;
  }
  set(prefix, doc, mapping, doc.pos(mapping));
}

void ConfigBuilder::set(const std::string& key_path, const YamlDoc& doc, const YAML::Node& value,
                        const SourcePos& key_pos) {
  if (key_path.rfind(kParamsPrefix, 0) == 0 && !config.method.is_plugin())
    config_fail(key_pos, key_path, "a built-in method takes no method.params (got method " + message_text(config.method) +
                                       "; the built-ins read adaptive, baseline, labella and liu; a plugin method declares its own)");
  if (is_method_param_key(config, key_path)) {  // method.params.NAME of a plugin method
    Reader rd{*this, doc};
    rd.key_mark = std::nullopt;
    rd.read_param(value, config.method, key_path.substr(kParamsPrefix.size()), key_pos);
    return;
  }
  if (!is_config_key(key_path)) {
    // name the keys one level up, so a typo shows its neighbours: the longest known prefix,
    // looked for only among prefixes as short as a key (a path of 10^5 dots stays linear)
    size_t longest = 0;
    for (const ConfigKey& k : config_keys()) longest = std::max(longest, k.path.size());
    std::string parent;
    for (size_t dot = key_path.find('.'); dot != std::string::npos && dot <= longest; dot = key_path.find('.', dot + 1))
      if (is_config_key(key_path.substr(0, dot))) parent = key_path.substr(0, dot);
    std::vector<std::string> near;
    for (const ConfigKey& k : config_keys()) {
      const std::string rest = parent.empty() ? k.path : (k.path.rfind(parent + ".", 0) == 0 ? k.path.substr(parent.size() + 1) : "");
      if (!rest.empty() && rest.find('.') == std::string::npos) near.push_back(rest);
    }
    // the suggestion is a whole key path: a typo anywhere in it ("swarm.sise", "swram.size")
    std::vector<std::string> paths;
    for (const ConfigKey& k : config_keys()) paths.push_back(k.path);
    config_fail(key_pos, key_path, "unknown key (expected one of " + join_list(near) +
                                       (parent.empty() ? "" : " under " + parent) + ")" +
                                       did_you_mean(key_path, paths));
  }
  Reader rd{*this, doc};
  SetAction a{rd, value};
  visit_path(config, key_path, a);
}

void ConfigBuilder::apply_override(const std::string& text, int index) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    config_fail({"<override>", index, 1}, "",
                "expected key.path=value (got \"" + message_text(text) + "\")");
  const std::string key = text.substr(0, eq);
  const YamlDoc doc =
      YamlDoc::from_text(text.substr(eq + 1), "<override>", index, static_cast<int>(eq) + 1, key);
  set(key, doc, doc.root(), {"<override>", index, 1});
}

void ConfigBuilder::mark(const std::string& key_path, const SourcePos& pos) {
  set_at[key_path] = pos;
  set_order[key_path] = ++set_count;
}

SourcePos ConfigBuilder::where(const std::string& key_path) const {
  const auto it = set_at.find(key_path);
  if (it != set_at.end()) return it->second;
  return {first_source, 1, 1};
}

namespace {

// Of several keys, the one set last, so a cross-field error points at the latest change. A
// key's parts count as the key: `arena.nest_center.x=100` is where arena.nest_center changed.
std::pair<std::string, SourcePos> where_any(const ConfigBuilder& b,
                                            const std::vector<std::string>& keys) {
  std::string best = keys.front();
  long best_order = -1;
  for (const std::string& k : keys)
    for (auto it = b.set_order.lower_bound(k); it != b.set_order.end(); ++it) {
      const std::string& path = it->first;
      if (path.rfind(k, 0) != 0) break;  // past every path that starts with k
      if (path.size() > k.size() && path[k.size()] != '.') continue;
      if (it->second > best_order) {
        best = path;
        best_order = it->second;
      }
    }
  return {best, b.where(best)};
}

void check_name(const ConfigBuilder& b, const std::string& key, const std::string& value,
                const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    config_fail(b.where(key), key,
                "unknown name (got \"" + message_text(value) + "\", expected one of " + join_list(allowed) + ")");
}

std::string f(double v) { return format_double(v); }

}  // namespace

// Margin (m) added to the robot radius in the packing rule: room to move between robots.
constexpr double kPackingMargin = 0.05;
// Arena area in robot-diameter squares: 1.35e5 m^2 (a 367 m square) for the s-bot's 0.058 m.
constexpr double kMaxPlacementCells = 1e7;
// The length of render.dir (PATH_MAX less the file names under it).
constexpr size_t kMaxDirBytes = 4000;

void ConfigBuilder::validate() const {
  const RunConfig& c = config;
  RunConfig copy = c;
  RangeVisitor rv{*this, ""};
  visit_fields(rv, copy);

  if (!c.method.is_plugin()) check_name(*this, "method", c.method, choices_of("method"));
  check_name(*this, "resources.distribution", c.resources.distribution, choices_of("resources.distribution"));
  check_name(*this, "swarm.placement", c.swarm.placement, choices_of("swarm.placement"));
  check_name(*this, "swarm.fidelity", c.swarm.fidelity, choices_of("swarm.fidelity"));
  check_name(*this, "energy.initial_rule", c.energy.initial_rule, choices_of("energy.initial_rule"));
  check_name(*this, "render.camera", c.render.camera, choices_of("render.camera"));

  // fail(keys, what): the error points at the last-set of the involved keys
  auto fail = [&](const std::vector<std::string>& keys, const std::string& what) {
    const auto [key, pos] = where_any(*this, keys);
    config_fail(pos, key, what);
  };
  const AdaptiveConfig& a = c.adaptive;
  if (a.EL_init + a.C_init > 1.0)
    fail({"adaptive.EL_init", "adaptive.C_init"},
         "EL_init + C_init exceeds a full battery (got " + f(a.EL_init) + " + " + f(a.C_init) +
             " = " + f(a.EL_init + a.C_init) + ", expected <= 1)");
  if (a.EL_min + a.C_min > 1.0)
    fail({"adaptive.EL_min", "adaptive.C_min"},
         "EL_min + C_min exceeds a full battery (got " + f(a.EL_min) + " + " + f(a.C_min) +
             ", expected <= 1)");
  if (a.EL_init < a.EL_min)
    fail({"adaptive.EL_min", "adaptive.EL_init"},
         "EL_init is below EL_min (got " + f(a.EL_init) + " < " + f(a.EL_min) + ", expected EL_min <= EL_init)");
  if (a.C_init < a.C_min)
    fail({"adaptive.C_min", "adaptive.C_init"},
         "C_init is below C_min (got " + f(a.C_init) + " < " + f(a.C_min) + ", expected C_min <= C_init)");

  const double ib = c.energy.initial_battery;
  if (ib != -1.0 && ib <= 0.0)
    fail({"energy.initial_battery"}, "a robot cannot start empty (got " + f(ib) +
                                         ", expected -1 for each method's own E^U, or a value in (0, 1])");
  // own and same scale or replace E^U by a level, so -1 ("no level") means nothing under them
  if (c.energy.initial_rule != "auto" && ib == -1.0)
    fail({"energy.initial_rule", "energy.initial_battery"},
         "initial_rule " + c.energy.initial_rule + " needs a starting level (got initial_battery -1, expected " +
             "initial_battery in (0, 1], or initial_rule auto)");
  // an onset beyond the re-arm distance would fire again every tick the pair stays between them
  if (2 * c.robot.radius + c.robot.encounter_range >= c.robot.encounter_reset)
    fail({"robot.radius", "robot.encounter_reset", "robot.encounter_range"},
         "encounters would never stay armed (got 2 * radius + encounter_range = " +
             f(2 * c.robot.radius + c.robot.encounter_range) + " m, expected < encounter_reset " +
             f(c.robot.encounter_reset) + " m)");

  const ArenaConfig& ar = c.arena;
  const double nx0 = ar.nest_center.x - ar.nest_size.x / 2, nx1 = ar.nest_center.x + ar.nest_size.x / 2;
  const double ny0 = ar.nest_center.y - ar.nest_size.y / 2, ny1 = ar.nest_center.y + ar.nest_size.y / 2;
  if (nx0 < 0 || ny0 < 0 || nx1 > ar.size_x || ny1 > ar.size_y)
    fail({"arena.size_x", "arena.size_y", "arena.nest_size", "arena.nest_center"},
         "the nest is not inside the arena (got nest x in [" + f(nx0) + ", " + f(nx1) + "], y in [" +
             f(ny0) + ", " + f(ny1) + "], expected within [0, " + f(ar.size_x) + "] x [0, " +
             f(ar.size_y) + "])");

  const ResourcesConfig& rs = c.resources;
  if (2 * rs.wall_margin >= std::min(ar.size_x, ar.size_y))
    fail({"resources.wall_margin"}, "wall margin leaves no floor (got " + f(rs.wall_margin) +
                                        ", expected < half the arena's smaller side)");
  if (rs.distribution == "single_source") {
    if (rs.band_x_min > rs.band_x_max)
      fail({"resources.band_x_min", "resources.band_x_max"},
           "empty resource band (got band_x_min " + f(rs.band_x_min) + " > band_x_max " +
               f(rs.band_x_max) + ", expected min <= max)");
    if (rs.band_x_min < rs.wall_margin || rs.band_x_max > ar.size_x - rs.wall_margin)
      fail({"arena.size_x", "resources.wall_margin", "resources.band_x_min", "resources.band_x_max"},
           "resource band outside the arena (got [" + f(rs.band_x_min) + ", " + f(rs.band_x_max) +
               "], expected within [" + f(rs.wall_margin) + ", " + f(ar.size_x - rs.wall_margin) +
               "], the arena less the wall margin)");
    if (rs.band_x_min >= nx0 && rs.band_x_max <= nx1 && ny0 <= rs.wall_margin &&
        ny1 >= ar.size_y - rs.wall_margin)
      fail({"resources.band_x_min", "resources.band_x_max"},
           "the resource band lies inside the nest (got [" + f(rs.band_x_min) + ", " +
               f(rs.band_x_max) + "], expected some floor outside the nest)");
  }

  const SwarmConfig& sw = c.swarm;
  double free_area = ar.size_x * ar.size_y;
  if (sw.placement == "scatter") {
    const Vec2 lo = sw.scatter_min, hi = sw.scatter_max;
    if (lo.x >= hi.x || lo.y >= hi.y)
      fail({"swarm.scatter_min", "swarm.scatter_max"},
           "empty scatter box (got min " + value_text(lo) + ", max " + value_text(hi) +
               ", expected min < max in x and y)");
    if (lo.x < 0 || lo.y < 0 || hi.x > ar.size_x || hi.y > ar.size_y)
      fail({"arena.size_x", "arena.size_y", "swarm.scatter_min", "swarm.scatter_max"},
           "scatter box outside the arena (got " + value_text(lo) + " to " + value_text(hi) +
               ", expected within [0, " + f(ar.size_x) + "] x [0, " + f(ar.size_y) + "])");
    free_area = (hi.x - lo.x) * (hi.y - lo.y);
  }
  // placement lays out every free spot of the arena before choosing (sim/placement.cpp):
  // bound them by robot-diameter cells so the layout stays a few hundred MB at most
  const double cells = (ar.size_x / (2 * c.robot.radius)) * (ar.size_y / (2 * c.robot.radius));
  if (cells > kMaxPlacementCells)
    fail({"robot.radius", "arena.size_x", "arena.size_y"},
         "arena too large for the robot size (got " + f(ar.size_x) + " x " + f(ar.size_y) + " m = " +
             std::to_string(static_cast<long long>(cells)) + " squares of one robot diameter " +
             f(2 * c.robot.radius) + " m, expected at most " +
             std::to_string(static_cast<long long>(kMaxPlacementCells)) + ")");
  const double per_robot = std::numbers::pi * std::pow(c.robot.radius + kPackingMargin, 2);
  const int max_robots = static_cast<int>(std::floor(0.5 * free_area / per_robot));
  if (sw.size > max_robots) {
    // the placement area is the arena's, or the scatter box's when robots are scattered
    std::vector<std::string> keys = {"robot.radius", "swarm.size"};
    if (sw.placement == "scatter")
      keys.insert(keys.end(), {"swarm.placement", "swarm.scatter_min", "swarm.scatter_max"});
    else
      keys.insert(keys.end(), {"arena.size_x", "arena.size_y"});
    fail(keys,
         std::string("more robots than fit in the ") + (sw.placement == "scatter" ? "scatter box" : "arena") +
             " (got " + std::to_string(sw.size) +
             ", expected at most " + std::to_string(max_robots) +
             ": N*pi*(radius+0.05 m)^2 <= half of the " + f(free_area) + " m^2 placement area)");
  }
  // and as many start spots as placement lays out there (a box narrower than the wall margin has none)
  const size_t spots = robot_start_spots(c, size_t(sw.size));
  if (spots < size_t(sw.size))
    fail(sw.placement == "scatter"
             ? std::vector<std::string>{"robot.radius", "arena.size_x", "arena.size_y", "swarm.size",
                                        "swarm.placement", "swarm.scatter_min", "swarm.scatter_max"}
             : std::vector<std::string>{"robot.radius", "arena.size_x", "arena.size_y", "swarm.size"},
         std::string("more robots than start spots in the ") + (sw.placement == "scatter" ? "scatter box" : "arena") +
             " (got " + std::to_string(sw.size) + ", expected at most " + std::to_string(spots) +
             ": a lattice 2*radius+0.04 m apart, at least radius+0.02 m from the walls)");
  // resources: spawning draws until a point is clear, which stays cheap while they cover a quarter of their floor
  const ResourceRoom room = resource_room(c);
  if (rs.on_field > room.max_on_field) {
    char floor[32];
    std::snprintf(floor, sizeof floor, "%.4g", room.floor_m2);
    fail(room.keys, "more resources than fit on their floor (got " + std::to_string(rs.on_field) +
                        ", expected at most " + std::to_string(room.max_on_field) +
                        ": on_field*pi*(1.5*size)^2 <= the " + floor + " m^2 they are drawn on)");
  }

  if (c.robot.speed > c.robot.max_wheel_speed)
    fail({"robot.max_wheel_speed", "robot.speed"},
         "cruise speed above the wheel speed limit (got " + f(c.robot.speed) + " > " +
             f(c.robot.max_wheel_speed) + ", expected speed <= max_wheel_speed)");

  const LabellaConfig& lb = c.labella;
  if (!(lb.P_min <= lb.P_init && lb.P_init <= lb.P_max))
    fail({"labella.P_min", "labella.P_max", "labella.P_init"},
         "P_init outside [P_min, P_max] (got " + f(lb.P_min) + " <= " + f(lb.P_init) + " <= " +
             f(lb.P_max) + " false, expected P_min <= P_init <= P_max)");
  const LiuConfig& lu = c.liu;
  if (!(lu.Ts_min_s <= lu.Ts_init_s && lu.Ts_init_s <= lu.Ts_max_s))
    fail({"liu.Ts_min_s", "liu.Ts_max_s", "liu.Ts_init_s"},
         "Ts_init_s outside [Ts_min_s, Ts_max_s] (got " + f(lu.Ts_min_s) + " <= " +
             f(lu.Ts_init_s) + " <= " + f(lu.Ts_max_s) +
             " false, expected Ts_min_s <= Ts_init_s <= Ts_max_s)");

  if (c.stop.time_limit_s * c.physics.control_hz < 1.0)
    fail({"physics.control_hz", "stop.time_limit_s"},
         "the run would have no tick (got " + f(c.stop.time_limit_s) + " s at " +
             f(c.physics.control_hz) + " Hz, expected time_limit_s * control_hz >= 1)");

  const RenderConfig& rn = c.render;
  if (rn.camera == "follow" && rn.follow_robot >= sw.size)
    fail({"swarm.size", "render.follow_robot"},
         "no such robot to follow (got " + std::to_string(rn.follow_robot) + ", expected < swarm.size " +
             std::to_string(sw.size) + ")");
  if (rn.dir.size() > kMaxDirBytes)
    fail({"render.dir"}, "folder name too long (got " + std::to_string(rn.dir.size()) +
                             " bytes, expected at most " + std::to_string(kMaxDirBytes) + ")");
  // a NUL would cut the folder's name short, and control bytes do not survive the config as run
  if (std::any_of(rn.dir.begin(), rn.dir.end(), [](unsigned char ch) { return ch < 0x20 || ch == 0x7f; }))
    fail({"render.dir"}, "expected a folder name without control characters (got \"" + path_text(rn.dir) + "\")");
  for (size_t i = 0; i < rn.frames_at_s.size(); ++i)
    if (rn.frames_at_s[i] > c.stop.time_limit_s)
      fail({"stop.time_limit_s", "render.frames_at_s"},
           "a still after the end of the run (got render.frames_at_s[" + std::to_string(i) +
               "] = " + f(rn.frames_at_s[i]) + ", expected <= stop.time_limit_s " +
               f(c.stop.time_limit_s) + ")");
  // blame the odd one (of both, the one set last)
  std::vector<std::string> odd;
  if (rn.width % 2) odd.push_back("render.width");
  if (rn.height % 2) odd.push_back("render.height");
  if (rn.video && !odd.empty())
    fail(odd,
         "H.264 video needs an even frame size (got " + std::to_string(rn.width) + "x" +
             std::to_string(rn.height) + ", expected even width and height)");
}

// ---- the original entry points ----

RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides) {
  return load_run_config(YamlDoc::from_file(path), overrides);
}

RunConfig load_run_config(const YamlDoc& doc, const std::vector<std::string>& overrides) {
  ConfigBuilder b;
  b.apply(doc);
  for (size_t i = 0; i < overrides.size(); ++i) b.apply_override(overrides[i], static_cast<int>(i) + 1);
  b.validate();
  return b.config;
}

RunConfig parse_run_config(const std::string& yaml_text, const std::string& source,
                           const std::vector<std::string>& overrides) {
  ConfigBuilder b;
  const YamlDoc doc = YamlDoc::from_text(yaml_text, source);
  if (!(doc.root().IsNull() && doc.scalar_text(doc.root()).empty())) b.apply(doc);
  b.first_source = source;
  for (size_t i = 0; i < overrides.size(); ++i) b.apply_override(overrides[i], static_cast<int>(i) + 1);
  b.validate();
  return b.config;
}

void apply_override(RunConfig& config, const std::string& override_text) {
  ConfigBuilder b;
  b.config = config;
  b.apply_override(override_text, 1);
  config = b.config;
}

void validate_run_config(const RunConfig& config, const std::string& source) {
  ConfigBuilder b;
  b.config = config;
  b.first_source = source;
  b.validate();
}

std::string dump_run_config(const RunConfig& config) {
  RunConfig c = config;
  DumpVisitor dv;
  visit_fields(dv, c);
  return dv.out;
}

}  // namespace battswarm
