// libFuzzer: bytes as a run's trajectory.bin, read the way `render` reads it (alone, then against
// a run's config): every sample is read, and any problem must be one located TrajectoryError,
// with no allocation beyond what the bytes can hold.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/config.h"
#include "sim/trajectory.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace battswarm;
  const std::filesystem::path file = fuzz::scratch_dir("trajectory") / "trajectory.bin";
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  RunConfig config;  // the corpus seeds were recorded with 2 robots, 3 s, stride 1 s
  config.swarm.size = 2;
  config.stop.time_limit_s = 3;
  for (const bool with_config : {false, true}) {
    try {
      TrajectoryReader reader = with_config ? TrajectoryReader(file, config) : TrajectoryReader(file);
      Snapshot s;
      while (reader.next(s)) {
      }
    } catch (const TrajectoryError& e) {
      fuzz::expect_located(e.what(), {file.c_str()});
    }
  }
  return 0;
}
