// The one reading of battswarm's temporary names, for every place that must tell a temporary it may
// remove from a user's file it must keep: NAME.tmp-PID (a folder or file being written, renamed onto
// NAME when whole) and STEM.tmp-PID.EXT (a staged video or still: FFmpeg picks the container by the
// extension). PID is written by std::to_string(::getpid()): decimal digits, no sign, no leading zero,
// a pid_t. A name that only looks so ("x.tmp-1-notes.txt", "x.tmp-007", "x.tmp-99999999999") is not one.
#pragma once

#include <climits>
#include <optional>
#include <string_view>

namespace battswarm {

struct TempName {
  std::string_view base;  // NAME, or STEM for a staged file
  long pid = 0;           // the writer's process id, > 0
};

// The pid `digits` spell as battswarm writes one, or nullopt.
inline std::optional<long> temp_pid(std::string_view digits) {
  if (digits.empty() || digits.size() > 10 || digits[0] < '1' || digits[0] > '9') return std::nullopt;
  long v = 0;
  for (const char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    v = 10 * v + (c - '0');
  }
  if (v > INT_MAX) return std::nullopt;
  return v;
}

// `name` read as NAME.tmp-PID, or nullopt.
inline std::optional<TempName> split_temp_name(std::string_view name) {
  const size_t at = name.rfind(".tmp-");
  if (at == std::string_view::npos) return std::nullopt;
  const std::optional<long> pid = temp_pid(name.substr(at + 5));
  if (!pid) return std::nullopt;
  return TempName{name.substr(0, at), *pid};
}

// `name` read as STEM.tmp-PID`ext` (ext with its dot, e.g. ".mp4"), or nullopt.
inline std::optional<TempName> split_staged_name(std::string_view name, std::string_view ext) {
  if (ext.empty() || name.size() <= ext.size() || !name.ends_with(ext)) return std::nullopt;
  return split_temp_name(name.substr(0, name.size() - ext.size()));
}

}  // namespace battswarm
