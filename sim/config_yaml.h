// Strict YAML loading of RunConfig: unknown keys, wrong types, out-of-range and contradictory
// values are errors that name FILE:LINE:COL and the key path. Hydra-style key=value overrides.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/config.h"
#include "sim/input_stop.h"
#include "sim/message_text.h"

namespace battswarm {

// Bad input. what() is one line: "FILE:LINE:COL: key.path: what is wrong (got X, expected Y)".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads a run config file, then applies overrides ("swarm.size=64", "method=null"), then
// validates the whole (ranges, names, cross-field rules). Throws ConfigError.
RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides = {});

class YamlDoc;
// The same from a file already read and parsed (YamlDoc::from_file): a file is read once.
RunConfig load_run_config(const YamlDoc& doc, const std::vector<std::string>& overrides = {});

// Parses a run config from YAML text; `source` names it in error messages.
RunConfig parse_run_config(const std::string& yaml_text, const std::string& source,
                           const std::vector<std::string>& overrides = {});

// Applies one override "key.path=value" to a config (validation is separate). Throws ConfigError.
void apply_override(RunConfig& config, const std::string& override_text);

// Cross-field and name checks on a complete config; throws ConfigError naming the key.
void validate_run_config(const RunConfig& config, const std::string& source);

// The fully resolved config as YAML: every key, in field order; loads back to the same config.
std::string dump_run_config(const RunConfig& config);

// ---- Building blocks shared with the batch loader (app/batch_*). ----

// A place in an input: file (or "<override>"), 1-based line and column.
struct SourcePos {
  std::string file;
  int line = 1;
  int col = 1;
};

// Throws ConfigError "FILE:LINE:COL: key: what" (the key part is left out when key is empty).
[[noreturn]] void config_fail(const SourcePos& pos, const std::string& key, const std::string& what);

// Config and batch files larger than this are refused before parsing (a config is a few kB;
// parsing a 22 MB file took yaml-cpp 14 s and 1.3 GB).
inline constexpr size_t kMaxConfigBytes = size_t(1) << 20;

// The whole of a named input, read once: a regular file, or a pipe, FIFO or terminal
// (`<(cat x.yaml)`, /dev/stdin), waited for until its writer closes it. Missing, unreadable
// inputs, folders and inputs larger than kMaxConfigBytes throw ConfigError; a stop signal
// (input_stop_signal()) during the wait throws InputInterrupted.
std::string read_input_file(const std::string& path);

// One parsed YAML text and its name, so any node of it can be turned into a SourcePos.
// Overrides are documents too: their "line" is the override's 1-based index on the command
// line and their columns count from the start of the "key=value" text.
class YamlDoc {
 public:
  // Reads (read_input_file) and parses a file; empty and malformed files throw ConfigError.
  static YamlDoc from_file(const std::string& path);
  // Parses text; `line`/`col_offset` shift positions and `key` names the text's root in
  // messages (used for overrides); empty text is null. Text that is not UTF-8 or holds control
  // characters, and explicitly tagged nodes (`!!str 4`, `!custom x`, anywhere, keys too) are
  // refused with their place.
  static YamlDoc from_text(const std::string& text, const std::string& source, int line = 0,
                           int col_offset = 0, const std::string& key = "");
  const YAML::Node& root() const { return root_; }
  const std::string& source() const { return source_; }
  const std::string& text() const { return text_; }  // the bytes parsed
  SourcePos pos(const YAML::Mark& mark) const;
  SourcePos pos(const YAML::Node& node) const { return pos(node.Mark()); }
  // A scalar's text as written; a YAML null keeps its spelling ("null" stays "null", so
  // `method: null` names the null-informed method).
  std::string scalar_text(const YAML::Node& node) const;

 private:
  std::string source_;
  std::string text_;
  std::vector<std::string> lines_;
  int line_ = 0;
  int col_offset_ = 0;
  YAML::Node root_;
};

// "a mapping", "a list", "\"abc\"", "1.5": how to name what was found in an error message.
std::string describe_node(const YamlDoc& doc, const YAML::Node& node);

// Iterates a mapping's entries in order, rejecting duplicate and non-scalar keys.
struct YamlEntry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
};
std::vector<YamlEntry> mapping_entries(const YamlDoc& doc, const YAML::Node& mapping,
                                       const std::string& path);

// Every settable key path of RunConfig ("seed", "swarm.size", "arena.nest_center",
// "arena.nest_center.x", ...), with its type name, default and range, in field order.
struct ConfigKey {
  std::string path;
  std::string type;     // "integer", "number", "bool", "string", "x/y mapping", "list of numbers"
  std::string deflt;    // default as YAML
  std::string range;    // "", ">= 0", "[1, 100000]", ...
  bool is_section = false;
  Range limits;                      // the range as numbers (kAny for strings, bools, sections)
  std::vector<std::string> choices;  // the names a string key takes (render.camera: top, ...); empty: any
};
const std::vector<ConfigKey>& config_keys();
// A plugin method's declared parameters as keys (method.params.NAME), for `show --keys CONFIG`.
std::vector<ConfigKey> method_param_keys(const RunConfig& config);
// Whether path is method.params.NAME and the config's method is a plugin (NAME is checked on set).
bool is_method_param_key(const RunConfig& config, const std::string& path);
bool is_config_key(const std::string& path);  // a leaf or a section path

// A config assembled in layers (a file, inline mappings, single values), remembering where
// each key was last set so that validation errors point at that place.
class ConfigBuilder {
 public:
  // Merges a whole document (a mapping of config keys), strictly.
  void apply(const YamlDoc& doc);
  // Merges a mapping at key path `prefix` ("" = the whole config).
  void apply_mapping(const YamlDoc& doc, const YAML::Node& mapping, const std::string& prefix);
  // Sets one key path (a leaf or a section) from a node; key_pos names the key if unknown.
  void set(const std::string& key_path, const YamlDoc& doc, const YAML::Node& value,
           const SourcePos& key_pos);
  // "key.path=value"; index is the override's 1-based position on the command line.
  void apply_override(const std::string& override_text, int index);
  // Ranges, names and cross-field rules; throws ConfigError at the place a key was set.
  void validate() const;
  // Where a key was set, or (file of the first layer, 1, 1) if it kept its default.
  SourcePos where(const std::string& key_path) const;
  // Records that key_path was set at pos (later calls count as set later).
  void mark(const std::string& key_path, const SourcePos& pos);

  RunConfig config;
  std::map<std::string, SourcePos> set_at;
  std::map<std::string, long> set_order;  // key path -> when it was last set
  long set_count = 0;
  std::string first_source = "<defaults>";
};

// The value of one key path in dump form ("0.1", "null", "{x: 2, y: 3}", "[1, 2]").
std::string dump_value(const RunConfig& config, const std::string& key_path);

// Shortest text that reads back as the same double ("0.1", "20000", "1e-12").
std::string format_double(double value);

}  // namespace battswarm
