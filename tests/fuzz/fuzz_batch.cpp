// libFuzzer: a batch file (written next to a base.yaml, as `battswarm batch` reads it) through
// the batch loader: sweep, zip, seeds and videos expanded and every run validated. The run
// limit is 1000, not 100000: at the full limit one input takes 40 s under ASan, and the limit's
// check is the same code either way.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/batch_spec.h"
#include "sim/config_yaml.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::ofstream(battswarm::fuzz::scratch_dir("batch") / "base.yaml") << "swarm: {size: 4}\nstop: {time_limit_s: 30}\n";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace battswarm;
  const std::filesystem::path& dir = fuzz::scratch_dir("batch");
  const std::string path = (dir / "batch.yaml").string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  try {
    const YamlDoc doc = YamlDoc::from_file(path);  // read once, as the command line does
    if (is_batch(doc)) manifest_csv(load_batch(doc, 1000));
  } catch (const ConfigError& e) {
    fuzz::expect_located(e.what(), {path.c_str(), (dir / "base.yaml").c_str()});
  }
  return 0;
}
