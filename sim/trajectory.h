// The compact recorded trajectory (trajectory.bin): a small header, then one record per sample
// of the world (poses, states, batteries) every render.stride_s of simulated time. The run loop
// writes it through TrajectoryWriter; `battswarm render` reads it back to re-render a run
// without simulating. Format: docs/formats.md, "trajectory.bin".
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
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

inline constexpr uint32_t kTrajectoryVersion = 1;

struct TrajectoryHeader {
  uint32_t version = kTrajectoryVersion;
  uint32_t robots = 0;    // swarm size of the run
  double stride_s = 0.0;  // s of simulated time between samples
  std::string method;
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
  // Flushes and closes; later add() calls throw. Throws TrajectoryError on a write failure.
  void close();
  int64_t samples() const { return samples_; }

 private:
  std::filesystem::path file_;
  std::ofstream out_;
  double stride_s_;
  int64_t next_k_ = 0;  // the next sample is due at next_k_ * stride_s_
  int64_t samples_ = 0;
  std::vector<unsigned char> buf_;  // one record, reused
};

// Streams a trajectory one sample at a time (a long run's file may not fit in memory as
// Snapshots). Every error is a TrajectoryError naming the file, the record and the byte offset.
class TrajectoryReader {
 public:
  explicit TrajectoryReader(const std::filesystem::path& file);
  const TrajectoryHeader& header() const { return header_; }
  // Reads the next sample into `snap` (reusing its vectors); false at a clean end of file.
  bool next(Snapshot& snap);

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  TrajectoryHeader header_;
  int64_t record_ = 0;
  uint64_t offset_ = 0;  // bytes read so far
  std::vector<unsigned char> buf_;
};

// Reads a whole trajectory. Throws TrajectoryError.
std::vector<Snapshot> read_trajectory(const std::filesystem::path& file);

}  // namespace battswarm
