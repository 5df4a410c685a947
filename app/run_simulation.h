// One run from config to output folder: the wiring of sim (world, tick), recordings (CSVs,
// trajectory) and, when asked, the live renderer. Used by `battswarm run` (and so by batches).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/recorder.h"

namespace battswarm {

struct RunOptions {
  bool progress = false;                // a live progress line on stderr (terminals only)
  std::vector<std::string> command;     // argv, for provenance
};

// Runs `config` and writes every output into `dir` (created if needed). Throws
// std::runtime_error naming the file on any output failure.
RunSummary run_simulation(const RunConfig& config, const std::filesystem::path& dir,
                          const RunOptions& options);

}  // namespace battswarm
