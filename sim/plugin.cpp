#include "sim/plugin.h"

#include <dlfcn.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>

#include "sim/sha256.h"

namespace battswarm {

namespace {

std::mutex g_mutex;
std::deque<LoadedPlugin> g_loaded;  // a deque: entries keep their address as more are loaded

bool good_name(const char* s) {
  if (!s || !*s || std::strlen(s) > 64) return false;
  for (const char* p = s; *p; ++p)
    if (!(std::isalnum(static_cast<unsigned char>(*p)) || std::strchr("_+-.", *p))) return false;
  return true;
}

// The table's own promises, checked once so the loader and the tick can trust it.
void check_params(const std::string& where, const bsw_param* params, int count) {
  if (count < 0 || count > BSW_MAX_PARAMS || (count > 0 && !params))
    throw PluginError(where + ": bad parameter table (got " + std::to_string(count) + " parameters, expected 0 to " +
                      std::to_string(BSW_MAX_PARAMS) + ")");
  for (int i = 0; i < count; ++i) {
    const bsw_param& p = params[i];
    const std::string name = p.name ? p.name : "";
    bool ok = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
    for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!ok) throw PluginError(where + ": parameter " + std::to_string(i) + " has a bad name (expected [A-Za-z_][A-Za-z0-9_]*)");
    if (p.type != BSW_NUMBER && p.type != BSW_INTEGER && p.type != BSW_BOOL)
      throw PluginError(where + ": parameter " + name + " has an unknown type (got " + std::to_string(int(p.type)) + ")");
    const bool boolean = p.type == BSW_BOOL;
    if (!boolean && !(std::isfinite(p.min) && std::isfinite(p.max) && p.min <= p.max && p.deflt >= p.min && p.deflt <= p.max))
      throw PluginError(where + ": parameter " + name + " has a bad range or default (expected finite min <= default <= max)");
    if (boolean && p.deflt != 0 && p.deflt != 1)
      throw PluginError(where + ": parameter " + name + " is a bool with default other than 0 or 1");
    for (int j = 0; j < i; ++j)
      if (std::strcmp(params[j].name, p.name) == 0) throw PluginError(where + ": parameter " + name + " declared twice");
  }
}

void check_table(const std::string& path, const bsw_plugin* t) {
  for (int i = 0; i < t->policy_count; ++i) {
    const bsw_policy& m = t->policies[i];
    if (!good_name(m.name)) throw PluginError(path + ": policy " + std::to_string(i) + " has a bad name (expected 1 to 64 of A-Za-z0-9_+-.)");
    const std::string where = path + ": policy " + m.name;
    if (!m.start || !m.round_end) throw PluginError(where + ": start or round_end is missing");
    if (m.state_size > BSW_MAX_STATE_BYTES)
      throw PluginError(where + ": per-robot state too large (got " + std::to_string(m.state_size) +
                        " bytes, expected at most " + std::to_string(BSW_MAX_STATE_BYTES) + ")");
    if (m.stop_rule < BSW_STOP_NEVER || m.stop_rule > BSW_STOP_ALL_IN_ENDGAME_HOME)
      throw PluginError(where + ": unknown stop_rule");
    check_params(where, m.params, m.param_count);
  }
  for (int i = 0; i < t->controller_count; ++i) {
    const bsw_controller& m = t->controllers[i];
    if (!good_name(m.name)) throw PluginError(path + ": controller " + std::to_string(i) + " has a bad name");
    const std::string where = path + ": controller " + m.name;
    if (!m.start || !m.step) throw PluginError(where + ": start or step is missing");
    if (m.state_size > BSW_MAX_STATE_BYTES)
      throw PluginError(where + ": per-robot state too large (got " + std::to_string(m.state_size) +
                        " bytes, expected at most " + std::to_string(BSW_MAX_STATE_BYTES) + ")");
    check_params(where, m.params, m.param_count);
  }
}

}  // namespace

const LoadedPlugin& load_plugin(const std::string& path) {
#ifdef BATTSWARM_FUZZING
  // a fuzzed config names arbitrary files: loading one would run its constructors
  throw PluginError("plugins are not loaded by the fuzz targets (got " + path + ")");
#endif
  std::string sha;
  try {
    sha = sha256_file_hex(path);
  } catch (const std::exception& e) {
    throw PluginError(std::string("cannot read the plugin (") + e.what() + ")");
  }
  std::lock_guard<std::mutex> lock(g_mutex);
  for (const LoadedPlugin& p : g_loaded)
    if (p.path == path && p.sha256 == sha) return p;
  // RTLD_LOCAL: two plugins' symbols never mix; RTLD_NOW: a missing symbol fails here, not mid-run
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = ::dlerror();
    throw PluginError(std::string("cannot load the plugin (") + (e ? e : "unknown error") + ")");
  }
  using Entry = const bsw_plugin* (*)();
  const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "battswarm_plugin"));
  if (!entry) throw PluginError("not a battswarm plugin (no battswarm_plugin symbol; declare it extern \"C\")");
  const bsw_plugin* t = entry();
  if (!t) throw PluginError("battswarm_plugin() returned NULL");
  if (t->abi_version != BSW_ABI_VERSION)
    throw PluginError("plugin built for another interface (got ABI version " + std::to_string(t->abi_version) +
                      ", expected " + std::to_string(BSW_ABI_VERSION) + ", this battswarm's; rebuild it against this battswarm's headers)");
  if (t->policy_count < 0 || t->controller_count < 0 || (t->policy_count > 0 && !t->policies) ||
      (t->controller_count > 0 && !t->controllers) || t->policy_count + t->controller_count == 0)
    throw PluginError("the plugin's table names no method (expected policies or controllers)");
  check_table(path, t);
  // the handle stays open for the process: the tick calls into it until the run ends
  g_loaded.push_back({path, sha, t->version ? t->version : "", t});
  return g_loaded.back();
}

PluginMethod find_plugin_method(const LoadedPlugin& p, const std::string& name) {
  const bsw_plugin* t = p.table;
  for (int i = 0; i < t->policy_count; ++i)
    if (name == t->policies[i].name)
      return {&p, &t->policies[i], nullptr, t->policies[i].params, t->policies[i].param_count};
  for (int i = 0; i < t->controller_count; ++i)
    if (name == t->controllers[i].name)
      return {&p, nullptr, &t->controllers[i], t->controllers[i].params, t->controllers[i].param_count};
  return {};
}

std::vector<std::string> plugin_method_names(const LoadedPlugin& p) {
  std::vector<std::string> out;
  for (int i = 0; i < p.table->policy_count; ++i) out.push_back(p.table->policies[i].name);
  for (int i = 0; i < p.table->controller_count; ++i) out.push_back(p.table->controllers[i].name);
  return out;
}

}  // namespace battswarm
