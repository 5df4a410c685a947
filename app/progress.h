// Progress for long jobs (a batch's runs, a run's simulated seconds). On a terminal a live
// line rewritten with \r; otherwise a plain line at most every 10 s or every 10% of the work.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace battswarm {

class Progress {
 public:
  // `unit` names what is counted ("runs", "s"); out is usually stderr.
  Progress(std::string label, double total, std::string unit, FILE* out = stderr);
  // Ends a live line left without finish() (the job stopped early), so what follows starts on
  // a line of its own.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // Reports `done` units so far and `failed` failures; prints only when due.
  void update(double done, int failed = 0);
  // Prints the final line (and the newline that ends a live line).
  void finish(double done, int failed = 0);
  // The final line of a job that ended before its total (a run's early stop): what it reached
  // and why, never a rate and ETA towards a total it will not reach.
  void finish_early(double done, const std::string& why);
  // Prints a line of its own (a failure, a warning) above the live line, which the next update
  // draws again.
  void note(const std::string& line);

  // The text of one line, e.g. "batch: 12/48 runs, 1 failed, 5.3 runs/min, ETA 6m48s".
  static std::string format(const std::string& label, double done, double total,
                            const std::string& unit, int failed, double elapsed_s);
  // "run: stopped early at 1292/20000 s (all_collected), took 12s".
  static std::string format_early(const std::string& label, double done, double total, const std::string& unit,
                                  const std::string& why, double elapsed_s);
  // Whether a plain (non-terminal) line is due: 10 s since the last, or a new 10% step.
  static bool plain_due(double now_s, double last_s, double done, double last_done, double total);

 private:
  double elapsed() const;
  std::string label_, unit_;
  double total_;
  FILE* out_;
  bool tty_;
  bool live_line_ = false;  // a \r line is on the terminal without its newline
  std::chrono::steady_clock::time_point start_;
  double last_s_ = -1e9, last_done_ = 0;
};

}  // namespace battswarm
