// One run from config to output folder: the wiring of sim (world, tick), recordings (CSVs,
// trajectory) and, when asked, the live renderer. Used by `battswarm run` (and so by batches).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/recorder.h"

namespace battswarm {

struct RunOptions {
  bool progress = false;                // a live progress line on stderr (terminals only)
  std::vector<std::string> command;     // argv, for provenance
};

// Thrown when SIGINT or SIGTERM asked the run to stop (app/stop_signals.h): its files are partial.
struct RunInterrupted : std::runtime_error {
  explicit RunInterrupted(int sig);
  int signal;
};

// Runs `config` and writes every output into `dir` (created if needed). Throws
// std::runtime_error naming the file on any output failure, or with the monitor's message
// ("physics monitor: tick T ...") when a physics monitor faults (sim/monitors.h), and
// RunInterrupted on a stop signal. After a throw, `dir` holds a partial run.
RunSummary run_simulation(const RunConfig& config, const std::filesystem::path& dir,
                          const RunOptions& options);

}  // namespace battswarm
