// Run recordings: timeseries.csv, rounds.csv, robots.csv, summary.json and summary.csv
// (schemas in docs/formats.md). Reads the world and the tick's events; never changes them.
#pragma once

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "sim/model.h"
#include "sim/world.h"

namespace battswarm {

// The end of the tick at which a run collected its output.equal_work_resources-th resource.
struct EqualWork {
  bool reached = false;
  int64_t tick = 0;      // ticks
  Energy energy_in = 0;  // swarm energy put in up to the end of that tick
};

struct RunSummary {
  std::string method;
  int swarm_size = 0;
  uint64_t seed = 0;
  int64_t ticks = 0;
  double sim_seconds = 0;
  std::string stop_reason;
  int resources_collected = 0;
  int resources_existed = 0;  // resources put in the arena by the end (on_field, then respawns)
  double energy_used = 0, energy_left = 0, energy_in = 0;  // battery fractions, swarm totals
  double eta = 0, eta_prime = 0;
  int robots_lost = 0, robots_retired = 0;
  int rounds = 0;
  double energy_start = 0, energy_charged = 0;  // energy_in split: starting charges, charged later
  // the equal-work view (output.equal_work_resources); unset when the run never got there
  std::optional<double> equal_work_seconds, equal_work_energy_in, eta_prime_equal_work;
  int numerical_faults = 0;  // not in the CSV: tests assert it is 0
};

RunSummary summarize(const Model& model, const World& world, int rounds, const EqualWork& equal_work = {});

// Opens a CSV for writing; throws std::runtime_error naming the file on failure.
class CsvFile {
 public:
  explicit CsvFile(const std::filesystem::path& path);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  std::FILE* get() { return f_; }
  // Flushes and closes; throws (naming the file) if any write failed, e.g. a full disk.
  void close();

 private:
  std::filesystem::path path_;
  std::FILE* f_ = nullptr;
};

class Recorder {
 public:
  Recorder(const Model& model, const std::filesystem::path& dir);
  // Called once before the first tick: the timeseries row of tick 0.
  void begin(const World& world);
  // Called after every tick: writes this tick's rounds and, once per second, a timeseries row.
  void after_tick(const World& world);
  // Writes the last timeseries row, robots.csv and the summaries; closes every file.
  RunSummary finish(const World& world);

 private:
  void timeseries_row(const World& world);
  void write_round(const RoundRecord& r);
  const Model& model_;
  std::filesystem::path dir_;
  std::optional<CsvFile> timeseries_, rounds_;  // per output.timeseries / output.rounds
  bool with_P_ = false, with_Ts_ = false;
  int rounds_count_ = 0;
  EqualWork equal_work_;
  int64_t last_row_tick_ = -1;
};

void write_summary(const RunSummary& s, const std::filesystem::path& dir);

}  // namespace battswarm
