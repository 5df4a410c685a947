// The compact recorded trajectory (trajectory.bin): a small header, then one record per sample
// of the world (poses, states, batteries) every render.stride_s of simulated time, then an end
// record (how many samples, the last one's tick and time), so that a file cut short at a record
// boundary is told from a whole one. The run loop writes it through TrajectoryWriter;
// `battswarm render` reads it back to re-render a run without simulating. Format:
// docs/formats.md, "trajectory.bin".
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/snapshot.h"

namespace battswarm {

// A missing, truncated or corrupt trajectory file; what() is one line naming the file.
class TrajectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// 2: the end record. Version 1 files (no end record) are refused: a cut one looks whole.
inline constexpr uint32_t kTrajectoryVersion = 2;

struct TrajectoryHeader {
  uint32_t version = kTrajectoryVersion;
  uint32_t robots = 0;    // swarm size of the run
  double stride_s = 0.0;  // s of simulated time between samples
  std::string method;
};

// The end record: what the writer wrote in all.
struct TrajectoryEnd {
  int64_t samples = 0;
  int64_t last_tick = 0;
  double last_time_s = 0.0;  // s
};

// Writes samples at render.stride_s: call due(time) every tick and add() when it says so.
class TrajectoryWriter {
 public:
  // Creates (truncates) `file` and writes the header. Throws TrajectoryError.
  TrajectoryWriter(const std::filesystem::path& file, const RunConfig& cfg);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  // True at the first call and then once per stride: at the first time >= k * stride_s.
  bool due(double time_s) const;
  // Appends one sample (whether due or not) and moves the next due time past it.
  void add(const Snapshot& snap);
  // Writes the end record, flushes and closes; later add() calls throw. Throws
  // TrajectoryError on a write failure.
  void close();
  int64_t samples() const { return samples_; }
  int64_t last_tick() const { return last_tick_; }  // of the last sample added

 private:
  std::filesystem::path file_;
  std::ofstream out_;
  double stride_s_;
  int64_t next_k_ = 0;  // the next sample is due at next_k_ * stride_s_
  int64_t samples_ = 0;
  int64_t last_tick_ = 0;
  double last_time_s_ = 0.0;
  std::vector<unsigned char> buf_;  // one record, reused
};

// Streams a trajectory one sample at a time (a long run's file may not fit in memory as
// Snapshots). Every field is checked before use: counts and sizes against the bytes left in the
// file and sane limits (before anything is allocated), numbers finite and in range, ticks and
// times increasing, the end record present and agreeing. With the run's config, the header and
// every record must also agree with it (swarm size, method, arena, tick length, time limit).
// Every error is a TrajectoryError of one line: the file, the record and its byte offset (or
// the header field), what is wrong.
class TrajectoryReader {
 public:
  explicit TrajectoryReader(const std::filesystem::path& file);
  TrajectoryReader(const std::filesystem::path& file, const RunConfig& config);
  const TrajectoryHeader& header() const { return header_; }
  // Read from the end record when the file is opened: a file cut short fails here, at once.
  const TrajectoryEnd& end() const { return end_; }
  // Reads the next sample into `snap` (reusing its vectors); false after the last one.
  bool next(Snapshot& snap);

 private:
  // What the records must agree with, from the header and (when given) the run's config.
  struct Limits {
    double x_min, x_max, y_min, y_max, z_min, z_max;  // m, robot and resource positions
    uint32_t max_resources;
    double dt = 0.0;            // s per tick, 0 = not known
    double time_limit_s = 0.0;  // s, 0 = not known
  };
  void open(const std::optional<RunConfig>& config);
  void read_end();
  [[noreturn]] void locate_cut();  // why a file has no end record: where it was cut or broken
  std::string at() const;          // "FILE: record K at byte B: "
  // a record's payload bytes against the header's swarm size, before anything is allocated;
  // `where` locates the record ("FILE: record K at byte B: ")
  void check_record_size(uint32_t payload, const std::string& where) const;
  void check_record(const Snapshot& s) const;

  std::filesystem::path file_;
  std::ifstream in_;
  TrajectoryHeader header_;
  TrajectoryEnd end_;
  Limits limits_{};
  uint64_t file_size_ = 0;
  uint64_t data_end_ = 0;  // where the end record starts
  int64_t record_ = 0;
  uint64_t offset_ = 0;  // bytes read so far
  int64_t prev_tick_ = -1;
  double prev_time_ = 0.0, prev_energy_ = 0.0;
  int prev_collected_ = 0;
  std::vector<unsigned char> buf_;
};

// Reads a whole trajectory. Throws TrajectoryError.
std::vector<Snapshot> read_trajectory(const std::filesystem::path& file);

}  // namespace battswarm
