// libFuzzer: CSV text through the analysis reader (every cell read as a number and an integer),
// through a batch folder's runs.csv schema checks, and through the batch runner's manifest parser.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/csv.h"
#include "analysis/data.h"
#include "app/batch_files.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace battswarm;
  using analysis::InputError;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool duplicates : {false, true}) {
    try {
      const analysis::CsvTable t = analysis::CsvTable::parse(text, "fuzz.csv", duplicates);
      for (size_t r = 0; r < t.rows(); ++r)
        for (size_t c = 0; c < t.header().size(); ++c) {
          try {
            t.num_opt(r, c);
          } catch (const InputError& e) {
            fuzz::expect_located(e.what(), {"fuzz.csv:"});
          }
          try {
            t.integer(r, c);
          } catch (const InputError& e) {
            fuzz::expect_located(e.what(), {"fuzz.csv:"});
          }
        }
    } catch (const InputError& e) {
      fuzz::expect_located(e.what(), {"fuzz.csv"});
    }
  }
  // the same bytes as a batch folder's runs.csv, read the way `report` and `plot` read it
  const std::filesystem::path& dir = fuzz::scratch_dir("csv");
  std::ofstream(dir / "runs.csv", std::ios::binary | std::ios::trunc).write(text.data(),
                                                                              static_cast<std::streamsize>(size));
  try {
    analysis::aggregate(analysis::load_batch(dir.string()));
  } catch (const InputError& e) {
    fuzz::expect_located(e.what(), {(dir / "runs.csv").c_str()});
  }
  try {
    parse_manifest(text);
  } catch (const std::runtime_error& e) {
    fuzz::expect_located(e.what(), {"manifest.csv"});
  }
  return 0;
}
