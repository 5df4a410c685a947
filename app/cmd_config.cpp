// battswarm check / show: validate a run or batch config, print the resolved config.
#include <cstdio>
#include <string>

#include "app/batch_spec.h"
#include "app/commands.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

struct ConfigArgs {
  std::string path;
  std::vector<std::string> overrides;
  bool keys = false;
};

// Returns false (after printing the error) on bad arguments.
bool parse(const char* verb, const Args& args, ConfigArgs& out) {
  for (const std::string& a : args) {
    if (a == "--keys" && std::string(verb) == "show") out.keys = true;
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
  if (out.path.empty() && !out.keys) {
    std::fprintf(stderr, "usage: battswarm %s CONFIG.yaml [key=value ...]\n", verb);
    return false;
  }
  return true;
}

// Every key with its type, default and range, as a Markdown table (docs/config.md).
void print_keys() {
  std::printf("| key | type | default | range |\n| --- | --- | --- | --- |\n");
  for (const ConfigKey& k : config_keys()) {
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
      if (!a.overrides.empty()) {
        std::fprintf(stderr, "battswarm check: overrides apply to run configs, not to a batch (%s)\n",
                     message_text(a.path).c_str());
        return 2;
      }
      const BatchSpec spec = load_batch(doc);
      std::printf("ok: %s (batch of %zu runs)\n", a.path.c_str(), spec.runs.size());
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
  if (a.keys) {
    print_keys();
    return 0;
  }
  try {
    const YamlDoc doc = YamlDoc::from_file(a.path);
    if (is_batch(doc)) {
      // a batch shows its manifest: one line per run
      if (!a.overrides.empty()) {
        std::fprintf(stderr, "battswarm show: overrides apply to run configs, not to a batch (%s)\n",
                     message_text(a.path).c_str());
        return 2;
      }
      std::fputs(manifest_csv(load_batch(doc)).c_str(), stdout);
      return 0;
    }
    std::fputs(dump_run_config(load_run_config(doc, a.overrides)).c_str(), stdout);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace battswarm
