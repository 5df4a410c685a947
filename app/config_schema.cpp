#include "app/config_schema.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "analysis/declared.h"
#include "app/batch_spec.h"
#include "app/config_docs.h"
#include "app/provenance.h"
#include "app/slurm_options.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

// A JSON value in the order it was built: an object, an array, or finished JSON text.
struct J {
  enum Kind { Obj, Arr, Text } kind = Obj;
  std::vector<std::pair<std::string, J>> members;
  std::vector<J> items;
  std::string text;

  J& set(const std::string& key, J value) {
    members.emplace_back(key, std::move(value));
    return *this;
  }
};
J text(const std::string& json) { return J{J::Text, {}, {}, json}; }
// built by append: GCC 12 warns falsely (-Wrestrict) on "\"" + std::string
J str(const std::string& s) { return text(std::string(1, '"').append(json_escape(s)).append(1, '"')); }
J num(double v) { return text(format_double(v)); }
J arr(std::vector<J> items) { return J{J::Arr, {}, std::move(items), ""}; }
J strs(const std::vector<std::string>& v) {
  std::vector<J> out;
  for (const std::string& s : v) out.push_back(str(s));
  return arr(out);
}
J ref(const std::string& name) { return J{}.set("$ref", str("#/definitions/" + name)); }

void dump(const J& j, int indent, std::string& out) {
  const std::string pad(indent + 2, ' ');
  if (j.kind == J::Text) {
    out += j.text;
  } else if (j.kind == J::Arr) {
    bool flat = true;  // a list of scalars on one line
    for (const J& i : j.items) flat = flat && i.kind == J::Text;
    out += "[";
    for (size_t i = 0; i < j.items.size(); ++i) {
      if (flat) out += i ? ", " : "";
      else out.append(i ? ",\n" : "\n").append(pad);
      dump(j.items[i], indent + 2, out);
    }
    if (!flat && !j.items.empty()) out.append("\n").append(indent, ' ');
    out += "]";
  } else {
    out += "{";
    for (size_t i = 0; i < j.members.size(); ++i) {
      out.append(i ? ",\n" : "\n").append(pad).append(1, '"').append(json_escape(j.members[i].first)).append("\": ");
      dump(j.members[i].second, indent + 2, out);
    }
    if (!j.members.empty()) out.append("\n").append(indent, ' ');
    out += "}";
  }
}

// key path -> the meaning column of docs/config.md's table ("| `key` | type | default | range | meaning |")
const std::map<std::string, std::string>& key_docs() {
  static const std::map<std::string, std::string> docs = [] {
    std::map<std::string, std::string> out;
    const std::string table = kConfigKeyTable;
    size_t start = 0;
    while (start < table.size()) {
      size_t end = table.find('\n', start);
      if (end == std::string::npos) end = table.size();
      const std::string line = table.substr(start, end - start);
      start = end + 1;
      if (line.rfind("| `", 0) != 0) continue;
      std::vector<std::string> cells(1);
      for (size_t i = 1; i < line.size(); ++i) {
        if (line[i] == '|' && line[i - 1] != '\\') cells.emplace_back();
        else cells.back() += line[i];
      }
      if (cells.size() < 6) continue;
      const auto trim = [](std::string s) {
        while (!s.empty() && s.front() == ' ') s.erase(s.begin());
        while (!s.empty() && s.back() == ' ') s.pop_back();
        for (size_t at; (at = s.find("\\|")) != std::string::npos;) s.erase(at, 1);  // markdown's escaped |
        return s;
      };
      std::string key = trim(cells[0]);
      if (key.size() > 2 && key.front() == '`' && key.back() == '`') out[key.substr(1, key.size() - 2)] = trim(cells[4]);
    }
    return out;
  }();
  return docs;
}

// A key's default, given as YAML text in the key table, as JSON.
J yaml_to_json(const YAML::Node& n, const std::string& type) {
  if (n.IsMap()) {
    J o;
    for (const auto& kv : n) o.set(kv.first.Scalar(), yaml_to_json(kv.second, "number"));
    return o;
  }
  if (n.IsSequence()) {
    std::vector<J> items;
    for (const auto& item : n) items.push_back(yaml_to_json(item, "number"));
    return arr(items);
  }
  if (type == "string" || type == "name or plugin mapping") return str(n.IsNull() ? "" : n.Scalar());
  return text(n.Scalar());  // numbers and true/false are the same text in JSON
}

std::string with_facts(const ConfigKey& k, const std::string& doc) {
  std::string d = doc;
  if (k.deflt.empty()) return d;
  d.append(d.empty() ? "" : " ").append("(default ").append(k.deflt);
  if (!k.range.empty()) d.append("; range ").append(k.range);
  return d.append(")");
  return d;
}

J method_schema(const ConfigKey& k) {
  J plugin;
  plugin.set("type", str("object"))
      .set("description", str("a plugin's method (docs/extending.md)"))
      .set("additionalProperties", text("false"))
      .set("required", strs({"plugin", "name"}))
      .set("properties",
           J{}.set("plugin", J{}.set("type", str("string")).set("minLength", text("1"))
                                 .set("description", str("the shared library, relative to the file naming it")))
               .set("name", J{}.set("type", str("string")).set("minLength", text("1"))
                               .set("description", str("the library's method; its name in every output")))
               .set("params", J{}.set("type", str("object"))
                                 .set("description", str("the method's declared parameters (battswarm show --keys CONFIG)"))
                                 .set("additionalProperties", J{}.set("type", strs({"number", "boolean"}))))
               .set("sha256", J{}.set("type", str("string")).set("pattern", str("^[0-9a-f]{64}$"))
                                 .set("description", str("the library's SHA-256; refused once its bytes differ"))));
  J null_method;
  null_method.set("type", str("null")).set("description", str("null: the Null-informed method (YAML's null keeps its spelling)"));
  return J{}.set("anyOf", arr({J{}.set("type", str("string")).set("enum", strs(k.choices)), null_method, plugin}));
}

J range_facts(J j, const Range& r) {
  if (std::isfinite(r.min)) j.set("minimum", num(r.min));
  if (std::isfinite(r.max)) j.set("maximum", num(r.max));
  return j;
}

// The schema of one key's value: a leaf, an x/y mapping or a whole section.
J value_schema(const std::string& path);

J section_schema(const std::string& prefix, const std::string& doc) {
  J props;
  for (const ConfigKey& k : config_keys()) {
    if (!prefix.empty() && k.path.rfind(prefix + ".", 0) != 0) continue;
    const std::string rest = prefix.empty() ? k.path : k.path.substr(prefix.size() + 1);
    if (rest.find('.') != std::string::npos) continue;  // a child's child
    props.set(rest, value_schema(k.path));
  }
  J s;
  s.set("type", str("object")).set("description", str(doc)).set("additionalProperties", text("false"));
  // an empty section or x/y mapping sets nothing and is refused as a slip
  s.set("minProperties", text("1")).set("properties", props);
  return s;
}

J value_schema(const std::string& path) {
  const ConfigKey* key = nullptr;
  for (const ConfigKey& k : config_keys())
    if (k.path == path) key = &k;
  if (!key) throw std::logic_error("value_schema: no key " + path);
  const ConfigKey& k = *key;
  const auto doc_it = key_docs().find(path);
  const bool part = path.ends_with(".x") || path.ends_with(".y");  // an x/y mapping's x or y: its mapping's doc
  std::string doc = doc_it != key_docs().end() ? doc_it->second : "";
  if (part) doc = std::string(path.ends_with(".x") ? "x" : "y") + " of " + path.substr(0, path.size() - 2);
  if (k.is_section) return section_schema(path, "the " + path + " keys (docs/config.md)");
  J s;
  if (k.type == "integer") s = range_facts(J{}.set("type", str("integer")), k.limits);
  else if (k.type == "non-negative integer")
    s.set("type", str("integer")).set("minimum", text("0")).set("maximum", text(std::to_string(UINT64_MAX)));
  else if (k.type == "number") s = range_facts(J{}.set("type", str("number")), k.limits);
  else if (k.type == "bool") s.set("type", str("boolean"));
  else if (k.type == "string" && !k.choices.empty()) s.set("type", str("string")).set("enum", strs(k.choices));
  else if (k.type == "string")  // any scalar is read as its text (a folder named 2026 too)
    s.set("type", strs({"string", "number", "boolean", "null"}));
  else if (k.type == "name or plugin mapping") s = method_schema(k);
  else if (k.type == "x/y mapping") s = section_schema(path, "");
  else if (k.type == "list of numbers")
    s.set("type", str("array"))
        .set("maxItems", text(std::to_string(kMaxListItems)))
        .set("items", range_facts(J{}.set("type", str("number")), k.limits));
  else throw std::logic_error("value_schema: no JSON type for " + k.type + " (" + path + ")");
  // description and default first, where an editor's hover looks
  J out;
  out.set("description", str(with_facts(k, doc)));
  if (!part) out.set("default", yaml_to_json(YAML::Load(k.deflt), k.type));
  for (auto& m : s.members)
    if (m.first != "description") out.set(m.first, std::move(m.second));
  return out;
}

// The key's schema where the run config holds it: #/definitions/run/properties/arena/properties/nest_center.
J key_ref(const std::string& path) {
  std::string pointer = "#/definitions/run";
  for (size_t start = 0;;) {
    const size_t dot = path.find('.', start);
    pointer.append("/properties/").append(path.substr(start, dot == std::string::npos ? dot : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return J{}.set("$ref", str(pointer));
}

// sweep: key path -> the values it takes; zip groups hold the same lists
J sweep_lists(bool with_zip) {
  J props;
  for (const ConfigKey& k : config_keys()) {
    if (k.path == "seed") continue;  // swept by seeds:
    props.set(k.path, J{}.set("description", str("values of " + k.path + " to sweep"))
                          .set("type", str("array"))
                          .set("minItems", text("1"))
                          .set("uniqueItems", text("true"))
                          .set("items", key_ref(k.path)));
  }
  if (with_zip) {
    props.set("zip", J{}.set("anyOf", arr({ref("zip_group"), J{}.set("type", str("array"))
                                                                 .set("minItems", text("1"))
                                                                 .set("items", ref("zip_group"))})));
  }
  J s;
  s.set("type", str("object"))
      .set("description", str(with_zip ? "key path -> non-empty list; a full grid, first key outermost"
                                       : "lists of equal length varying together: one grid dimension"))
      .set("minProperties", text("1"))
      .set("additionalProperties", text("false"))
      .set("properties", props)
      .set("patternProperties",
           J{}.set("^method\\.params\\.[A-Za-z_][A-Za-z0-9_]*$",
                   J{}.set("description", str("values of a plugin method's parameter"))
                       .set("type", str("array"))
                       .set("minItems", text("1"))
                       .set("items", J{}.set("type", strs({"number", "boolean"})))));
  return s;
}

J slurm_schema() {
  J props;
  for (const SlurmKey& k : slurm_keys()) {
    J s;
    s.set("description", str(k.doc));
    if (k.kind == SlurmKey::Text) s.set("type", strs({"string", "number"})).set("minLength", text("1"));
    else if (k.kind == SlurmKey::List)
      s.set("type", str("array")).set("minItems", text("1")).set("items", J{}.set("type", str("string")).set("minLength", text("1")));
    else if (k.kind == SlurmKey::Flag) s.set("type", str("boolean"));
    else s.set("type", str("integer")).set("minimum", text(std::to_string(k.min))).set("maximum", text(std::to_string(k.max)));
    props.set(k.name, s);
  }
  return J{}
      .set("type", str("object"))
      .set("description", str("cluster options for battswarm slurm; its flags win (docs/cluster.md)"))
      .set("minProperties", text("1"))
      .set("additionalProperties", text("false"))
      .set("properties", props);
}

J declaration_schema(const char* doc) {
  J props;
  for (const std::string& k : analysis::declaration_keys()) props.set(k, J{}.set("description", str(k + " (docs/analysis.md)")));
  return J{}
      .set("type", str("object"))
      .set("description", str(doc))
      .set("minProperties", text("1"))
      .set("additionalProperties", text("false"))
      .set("properties", props);
}

J batch_schema() {
  std::map<std::string, J> keys;
  keys["name"] = J{}.set("description", str("the batch's name; default the file's stem"))
                     .set("type", str("string"))
                     .set("pattern", str("^[A-Za-z0-9_.+-]{1,100}$"));
  keys["base"] = J{}.set("description", str("a run config, relative to this file"))
                     .set("type", str("string"))
                     .set("minLength", text("1"));
  keys["run"] = ref("run");
  keys["run"].set("description", str("run config keys applied on top of base"));
  keys["sweep"] = sweep_lists(true);
  keys["seeds"] = J{}.set("description", str("a count (seeds 0..N-1) or a list of seeds; default: the base's seed"))
                      .set("anyOf", arr({J{}.set("type", str("integer")).set("minimum", text("1"))
                                             .set("maximum", text(std::to_string(kMaxBatchRuns))),
                                         J{}.set("type", str("array")).set("minItems", text("1")).set("uniqueItems", text("true"))
                                             .set("items", J{}.set("type", str("integer")).set("minimum", text("0"))
                                                               .set("maximum", text(std::to_string(UINT64_MAX / 2))))}));
  std::vector<std::string> selectable = {"seed"};
  for (const ConfigKey& k : config_keys())
    if (k.path != "seed") selectable.push_back(k.path);
  keys["videos"] = J{}.set("description", str("runs matching every key of a selector get render.video: true"))
                       .set("type", str("array"))
                       .set("maxItems", text(std::to_string(kMaxVideoSelectors)))
                       .set("items", J{}.set("type", str("object")).set("minProperties", text("1"))
                                         .set("propertyNames", J{}.set("anyOf", arr({J{}.set("enum", strs(selectable)),
                                                                                     J{}.set("pattern", str("^method\\.params\\."))}))));
  keys["slurm"] = slurm_schema();
  keys["overrides"] = J{}.set("description", str("key=value overrides applied to the base, as on the command line"))
                          .set("type", str("array"))
                          .set("items", J{}.set("type", str("string")).set("pattern", str("^[^=]+=")));
  keys["analysis"] = declaration_schema("declared comparisons, equivalences and factor effects (docs/analysis.md)");
  J props;
  for (const std::string& k : batch_keys()) {
    const auto it = keys.find(k);
    if (it == keys.end()) throw std::logic_error("config_schema: the batch key " + k + " has no schema");
    props.set(k, it->second);
  }
  return J{}
      .set("type", str("object"))
      .set("description", str("a batch: a base run config, a sweep and seeds (docs/config.md)"))
      .set("additionalProperties", text("false"))
      .set("properties", props);
}

// "any of these keys is present"
J has_any(const std::vector<std::string>& keys) {
  std::vector<J> alts;
  for (const std::string& k : keys) alts.push_back(J{}.set("required", strs({k})));
  return J{}.set("anyOf", arr(alts));
}

}  // namespace

std::string config_schema_json() {
  J run = section_schema("", "a run config: every key optional, with the default shown (docs/config.md)");
  J root;
  root.set("$schema", str("http://json-schema.org/draft-07/schema#"))
      .set("title", str("battswarm config"))
      .set("description", str("A battswarm run config, batch file or analysis declaration; written by battswarm show --schema"))
      .set("type", str("object"))
      // what makes a file a batch for the loader (is_batch): base, run, sweep or seeds at the top
      .set("if", has_any({"base", "run", "sweep", "seeds"}))
      .set("then", ref("batch"))
      .set("else", J{}.set("if", has_any(analysis::declaration_keys())).set("then", ref("analysis")).set("else", ref("run")))
      .set("definitions", J{}.set("run", run).set("batch", batch_schema())
                              .set("zip_group", sweep_lists(false))
                              .set("analysis", declaration_schema("an analysis declaration (report --analysis FILE; docs/analysis.md)")));
  std::string out;
  dump(root, 0, out);
  return out + "\n";
}

}  // namespace battswarm
