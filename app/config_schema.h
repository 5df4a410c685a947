// `battswarm show --schema`: a JSON Schema (draft-07) of run configs, batch files and analysis
// declarations, for editors (the yaml-language-server of VS Code completes and checks with it).
// Generated from the loaders' own key tables: config_keys() for run keys (types, ranges,
// defaults, names), docs/config.md's key table for their doc lines, batch_keys(), slurm_keys()
// and analysis::declaration_keys(). Nothing in it is written by hand per key.
#pragma once

#include <string>

namespace battswarm {

// The schema as JSON text, ending in a newline; the same bytes for every build of one source.
std::string config_schema_json();

}  // namespace battswarm
