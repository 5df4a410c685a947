// A stop request as input readers see it: header-only, no sim or app dependencies, so the
// config reader (sim/) and the CSV reader (analysis/) can end a read that a signal interrupted,
// while the signal handlers stay in app/stop_signals.h.
#pragma once

#include <stdexcept>
#include <string>

namespace battswarm {

// Returns the stop signal received so far, or 0; the command line sets it to app's
// stop_signal(). Unset (in tests and fuzzers, where no handler runs), nothing is ever stopped.
inline int (*input_stop_check)() = nullptr;

inline int input_stop_signal() { return input_stop_check ? input_stop_check() : 0; }

// Thrown by a reader whose blocking read or wait (a pipe, a FIFO that never delivers, a
// terminal) a stop signal interrupted: the read ends instead of being retried for ever.
class InputInterrupted : public std::runtime_error {
 public:
  InputInterrupted(const std::string& path, int sig)
      : std::runtime_error("stopped while reading " + path), path(path), signal(sig) {}
  std::string path;
  int signal;
};

}  // namespace battswarm
