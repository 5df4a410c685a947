// A study over several batch folders, e.g. the sensitivity study (one folder per factor under one
// parent): per factor, each method's gain over the baseline per level and size with its CI and
// verdict, the claims' verdicts per level, where a gain reaches 2x, and the study's cost.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace battswarm::analysis {

// The batch folders directly under `dir` (those with runs.csv), sorted by name; empty if none.
std::vector<std::string> study_folders(const std::string& dir);

// A batch's cost as its files record it.
struct BatchCost {
  int runs = 0, ok = 0, failed = 0, missing = 0;
  int copied = 0;          // ok runs copied in with --reuse (provenance.json names reused_from)
  double robot_ticks = 0;  // sum over the ok runs simulated here (not copied) of ticks x swarm_size
  double wall_s = -1;      // provenance.json ended_at - started_at; -1 when not recorded
  double logged_s = -1;    // jobs.log: the sum of each batch start .. batch end; -1 without one
  int invocations = 0;     // "batch start" lines in jobs.log (more than 1: resumed)
  bool merged = false;     // provenance.json was written by battswarm merge
};
BatchCost batch_cost(const std::string& dir);

// Seconds since the epoch of "2026-12-15T10:00:00Z"; -1 when it is not that form.
double parse_utc(const std::string& iso);

// Called after each step of a long report with (steps done, steps in all).
using StepDone = std::function<void(int, int)>;

// The study report's Markdown for `dirs` (batch folders), its links relative to the folder
// `out_dir` it is written into; throws InputError on bad input. Calls `step` once per folder.
std::string study_report(const std::vector<std::string>& dirs, const std::string& out_dir, const StepDone& step = {});

// Writes each batch's report.md, then the study report to `out`; returns out. `step` is called
// 2 x dirs.size() times in all.
std::string write_study_report(const std::vector<std::string>& dirs, const std::string& out, const StepDone& step = {});

}  // namespace battswarm::analysis
