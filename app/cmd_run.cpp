// battswarm run CONFIG.yaml [-o DIR] [--quiet] [key=value ...]: one simulation, headless.
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/provenance.h"
#include "app/run_simulation.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

// A new folder under ./out/ named after the config and the seed; never an existing one.
std::filesystem::path default_out_dir(const std::string& config_path, uint64_t seed) {
  const std::string stem = std::filesystem::path(config_path).stem().string();
  std::string when = utc_now();
  for (char& c : when)
    if (c == ':') c = '-';
  std::filesystem::path base = std::filesystem::path("out") / (stem + "_seed" + std::to_string(seed) + "_" + when);
  std::filesystem::path dir = base;
  for (int k = 2; std::filesystem::exists(dir); ++k) dir = base.string() + "_" + std::to_string(k);
  return dir;
}

}  // namespace

int cmd_run(const Args& args) {
  std::string config_path, out;
  bool quiet = false;
  std::vector<std::string> overrides;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--out") {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "battswarm run: -o needs a folder\n");
        return 2;
      }
      out = args[++i];
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (a.find('=') != std::string::npos) {
      overrides.push_back(a);
    } else if (config_path.empty()) {
      config_path = a;
    } else {
      std::fprintf(stderr, "battswarm run: unexpected argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (config_path.empty()) {
    std::fprintf(stderr, "usage: battswarm run CONFIG.yaml [-o DIR] [--quiet] [key=value ...]\n");
    return 2;
  }
  RunConfig config;
  try {
    config = load_run_config(config_path, overrides);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const std::filesystem::path dir =
      out.empty() ? default_out_dir(config_path, config.seed) : std::filesystem::path(out);
  RunOptions options;
  options.progress = !quiet;
  options.command = {"battswarm", "run"};
  options.command.insert(options.command.end(), args.begin(), args.end());
  try {
    const RunSummary s = run_simulation(config, dir, options);
    if (!quiet)
      std::printf("%s: %s, %d robots, seed %llu: %s after %.1f s, %d resources, eta' %.4g -> %s\n",
                  config_path.c_str(), s.method.c_str(), s.swarm_size, (unsigned long long)s.seed,
                  s.stop_reason.c_str(), s.sim_seconds, s.resources_collected, s.eta_prime,
                  dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm run: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace battswarm
