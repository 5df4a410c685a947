// libFuzzer: command-line overrides, one per input line, on top of a small base config, then
// validation. Errors must name an override (<override>:N:COL) or the base file.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/config_yaml.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace battswarm;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  for (size_t start = 0; start <= text.size() && overrides.size() < 64;) {
    const size_t end = std::min(text.find('\n', start), text.size());
    overrides.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  try {
    const RunConfig c = parse_run_config("swarm: {size: 4}\nstop: {time_limit_s: 30}\n", "base.yaml", overrides);
    const std::string dumped = dump_run_config(c);
    if (dump_run_config(parse_run_config(dumped, "dump.yaml")) != dumped) std::abort();
  } catch (const ConfigError& e) {
    fuzz::expect_located(e.what(), {"<override>:", "base.yaml:"});
  }
  return 0;
}
