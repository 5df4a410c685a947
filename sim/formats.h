// Column names of the recorded CSV files (docs/formats.md): the one list that the recorder
// writes, the batch runner collects and analysis reads. Header-only, no sim dependencies.
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace battswarm::formats {

// summary.csv, and the summary part of a batch's runs.csv, in order.
inline const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> cols = {
      "method",      "swarm_size",  "seed",      "ticks",       "sim_seconds",
      "stop_reason", "resources_collected", "energy_used", "energy_left", "energy_in",
      "eta",         "eta_prime",   "robots_lost", "robots_retired", "rounds",
      "energy_start", "energy_charged", "equal_work_seconds", "equal_work_energy_in",
      "eta_prime_equal_work", "resources_existed"};
  return cols;
}

// A number in a machine-read file (CSV, JSON): the shortest text that reads back as the same
// double (12.8, not 12.800000000000001), in plain decimals from 1e-4 to 1e15 and with an
// exponent outside (1e-12), so strtod or any CSV reader gets the exact value.
inline std::string number(double v) {
  char buf[400];
  const double mag = std::fabs(v);
  const bool fixed = v == 0.0 || (mag >= 1e-4 && mag < 1e15);
  const auto res = fixed ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                         : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// A time of the clock (ticks x dt, s) in a machine-read file: the number() of the time at 1 ns
// resolution, so tick 3 at dt 0.2 reads 0.6 and never 0.6000000000000001 (a tick is >= 1 us).
inline std::string time_number(double t_s) {
  return number(std::isfinite(t_s) && std::fabs(t_s) < 1e6 ? std::round(t_s * 1e9) / 1e9 : t_s);
}

// The comma-joined header row of a column list.
inline std::string header_row(const std::vector<std::string>& cols) {
  std::string row;
  for (const std::string& c : cols) row += (row.empty() ? "" : ",") + c;
  return row;
}

// One CSV cell: quoted (with doubled quotes) only when it holds a comma, quote or newline.
inline std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace battswarm::formats
