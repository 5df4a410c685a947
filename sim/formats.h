// Column names of the recorded CSV files (docs/formats.md): the one list that the recorder
// writes, the batch runner collects and analysis reads. Header-only, no sim dependencies.
#pragma once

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
