// libFuzzer: a run config file's text through the strict loader and validation. A config that
// loads must dump and load back to the same config; one that does not gives a located error.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/config_yaml.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace battswarm;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::string dumped = dump_run_config(parse_run_config(text, "fuzz.yaml"));
    if (dump_run_config(parse_run_config(dumped, "dump.yaml")) != dumped) std::abort();
  } catch (const ConfigError& e) {
    fuzz::expect_located(e.what(), {"fuzz.yaml:"});
  }
  return 0;
}
