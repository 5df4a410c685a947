// Loading method plugins (include/battswarm/plugin.h): dlopen once per process, the ABI version
// check, the library's SHA-256 and declared version, and the lookup of a method by name.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <battswarm/plugin.h>

namespace battswarm {

// A plugin that cannot be used; what() is one line naming the library and the reason.
struct PluginError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LoadedPlugin {
  std::string path;     // absolute, as given to dlopen
  std::string sha256;   // of the file's bytes
  std::string version;  // the plugin's declared version
  const bsw_plugin* table = nullptr;
};

// Loads the library at absolute `path` (once per process; later calls return the same entry
// while the file's SHA-256 is unchanged). Throws PluginError: cannot open, no battswarm_plugin,
// another ABI version (naming both), a malformed table.
const LoadedPlugin& load_plugin(const std::string& path);

// A method of a plugin: exactly one of policy and controller is set.
struct PluginMethod {
  const LoadedPlugin* plugin = nullptr;
  const bsw_policy* policy = nullptr;
  const bsw_controller* controller = nullptr;
  const bsw_param* params = nullptr;
  int param_count = 0;
};
// The method called `name`, or one with plugin == nullptr.
PluginMethod find_plugin_method(const LoadedPlugin& plugin, const std::string& name);
// The names a plugin offers, for "expected one of ...".
std::vector<std::string> plugin_method_names(const LoadedPlugin& plugin);

}  // namespace battswarm
