// battswarm check / show: validate a run or batch config, print the resolved config.
#include <algorithm>
#include <cstdio>
#include <string>

#include "app/batch_spec.h"
#include "app/commands.h"
#include "app/config_schema.h"
#include "sim/config_yaml.h"
#include "sim/count_text.h"

namespace battswarm {
namespace {

struct ConfigArgs {
  std::string path;
  std::vector<std::string> overrides;  // on a run config, or on a batch's base
  bool keys = false;
  bool schema = false;
};

// Returns false (after printing the error) on bad arguments.
bool parse(const char* verb, const Args& args, ConfigArgs& out) {
  for (const std::string& a : args) {
    if (a == "--keys" && std::string(verb) == "show") out.keys = true;
    else if (a == "--schema" && std::string(verb) == "show") out.schema = true;
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "battswarm %s: unknown option '%s'%s\n", verb, message_text(a).c_str(),
                   option_hint(verb, a).c_str());
      return false;
    } else if (a.find('=') != std::string::npos) out.overrides.push_back(a);
    else if (out.path.empty()) out.path = a;
    else {
      std::fprintf(stderr, "battswarm %s: unexpected argument '%s' (overrides look like key.path=value)\n",
                   verb, message_text(a).c_str());
      return false;
    }
  }
  if (out.schema && (out.keys || !out.path.empty() || !out.overrides.empty())) {
    std::fprintf(stderr, "battswarm %s: --schema takes no config, overrides or --keys (it describes every config)\n", verb);
    return false;
  }
  if (out.path.empty() && !out.keys && !out.schema) {
    std::fprintf(stderr, "battswarm %s: no config file given (usage: battswarm %s CONFIG.yaml [key=value ...])\n", verb, verb);
    return false;
  }
  return true;
}

// Every key with its type, default and range, as a Markdown table (docs/config.md).
// With a config whose method is a plugin, its declared parameters follow `method`.
void print_keys(const RunConfig* config = nullptr) {
  std::printf("| key | type | default | range |\n| --- | --- | --- | --- |\n");
  std::vector<ConfigKey> keys = config_keys();
  if (config) {
    const std::vector<ConfigKey> extra = method_param_keys(*config);
    const auto at = std::find_if(keys.begin(), keys.end(), [](const ConfigKey& k) { return k.path == "method"; });
    keys.insert(at == keys.end() ? keys.end() : at + 1, extra.begin(), extra.end());
  }
  for (const ConfigKey& k : keys) {
    if (k.is_section || k.path.ends_with(".x") || k.path.ends_with(".y")) continue;
    std::printf("| `%s` | %s | `%s` | %s |\n", k.path.c_str(), k.type.c_str(), k.deflt.c_str(),
                k.range.c_str());
  }
}

}  // namespace

// The file read once (a FIFO or <(...) gives its bytes only once), then loaded as a batch or a
// run config; overrides apply to run configs only.
int cmd_check(const Args& args) {
  ConfigArgs a;
  if (!parse("check", args, a)) return 2;
  try {
    const YamlDoc doc = YamlDoc::from_file(a.path);
    if (is_batch(doc)) {
      const BatchSpec spec = load_batch(doc, a.overrides);  // overrides on its base, as batch takes them
      std::printf("ok: %s (batch of %s)\n", a.path.c_str(), count_text(long(spec.runs.size()), "run").c_str());
      return 0;
    }
    load_run_config(doc, a.overrides);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("ok: %s\n", a.path.c_str());
  return 0;
}

int cmd_show(const Args& args) {
  ConfigArgs a;
  if (!parse("show", args, a)) return 2;
  if (a.schema) {
    std::fputs(config_schema_json().c_str(), stdout);
    return 0;
  }
  if (a.keys && a.path.empty()) {
    print_keys();
    return 0;
  }
  try {
    const YamlDoc doc = YamlDoc::from_file(a.path);
    if (is_batch(doc)) {
      // a batch shows its manifest: one line per run (overrides apply to its base)
      std::fputs(manifest_csv(load_batch(doc, a.overrides)).c_str(), stdout);
      return 0;
    }
    const RunConfig config = load_run_config(doc, a.overrides);
    if (a.keys) {  // show --keys CONFIG: the keys, with its plugin method's parameters
      print_keys(&config);
      return 0;
    }
    std::fputs(dump_run_config(config).c_str(), stdout);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace battswarm
