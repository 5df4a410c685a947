// Strict YAML loading of RunConfig: unknown keys, wrong types, out-of-range and contradictory
// values are errors that name FILE:LINE:COL and the key path. Hydra-style key=value overrides.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/config.h"

namespace battswarm {

// Bad input. what() is one line: "FILE:LINE:COL: key.path: what is wrong (got X, expected Y)".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads a run config file, then applies overrides ("swarm.size=64", "method=null"), then
// validates the whole (ranges, names, cross-field rules). Throws ConfigError.
RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides = {});

// Parses a run config from YAML text; `source` names it in error messages.
RunConfig parse_run_config(const std::string& yaml_text, const std::string& source,
                           const std::vector<std::string>& overrides = {});

// Applies one override "key.path=value" to a config (validation is separate). Throws ConfigError.
void apply_override(RunConfig& config, const std::string& override_text);

// Cross-field and name checks on a complete config; throws ConfigError naming the key.
void validate_run_config(const RunConfig& config, const std::string& source);

// The fully resolved config as YAML: every key, in field order; loads back to the same config.
std::string dump_run_config(const RunConfig& config);

}  // namespace battswarm
