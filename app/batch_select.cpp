#include "app/batch_select.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "app/batch_files.h"
#include "sim/message_text.h"
#include "sim/nearest_name.h"

namespace battswarm {

namespace fs = std::filesystem;

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// A manifest cell or a where value as a number, when all of it reads as one.
bool as_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool same_value(const std::string& cell, const std::string& wanted) {
  if (cell == wanted) return true;
  double a = 0, b = 0;
  return as_number(cell, a) && as_number(wanted, b) && a == b;
}

}  // namespace

std::map<std::string, std::string> parse_where(const std::string& where, const std::string& verb) {
  const std::string who = "battswarm " + verb + ": --where: ";
  std::vector<std::string> terms;
  size_t from = 0;
  while (from <= where.size() && !where.empty()) {
    size_t comma = where.find(',', from);
    // a comma ends the term only when the text after it reads "key=..." before the next comma
    while (comma != std::string::npos) {
      const size_t next = where.find(',', comma + 1);
      const std::string after = where.substr(comma + 1, next == std::string::npos ? std::string::npos : next - comma - 1);
      if (after.find('=') != std::string::npos) break;
      comma = next;
    }
    terms.push_back(where.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  std::map<std::string, std::string> out;
  for (const auto& t : terms) {
    const size_t eq = t.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument(who + "expected KEY=VALUE terms separated by commas (got \"" + message_text(t) + "\")");
    if (!out.emplace(t.substr(0, eq), t.substr(eq + 1)).second)
      throw std::invalid_argument(who + "key '" + message_text(t.substr(0, eq)) + "' is given twice");
  }
  return out;
}

std::vector<SelectedRun> select_runs(const fs::path& batch_dir, const std::string& where, const std::string& verb,
                                     int* skipped) {
  const std::map<std::string, std::string> terms = parse_where(where, verb);
  if (folder_kind(batch_dir) != FolderKind::Batch)
    throw std::runtime_error("battswarm " + verb + ": " + path_text(batch_dir.string()) +
                             ": not a batch folder (no version.yaml written by battswarm batch)");
  if (const std::string problem = batch_parts_problem(batch_dir); !problem.empty())
    throw std::runtime_error("battswarm " + verb + ": " + problem);
  const fs::path manifest_file = batch_dir / "manifest.csv";
  std::string text;
  if (!read_text_if_exists(manifest_file, text))
    throw std::runtime_error("battswarm " + verb + ": " + path_text(manifest_file.string()) + ": no such file");
  Manifest m;
  try {
    m = parse_manifest(text);
  } catch (const std::exception& e) {
    throw std::runtime_error("battswarm " + verb + ": " + path_text(manifest_file.string()) + ": " + e.what());
  }
  const std::vector<std::string> keys(m.header.begin() + 1, m.header.end());
  std::vector<size_t> cols;
  for (const auto& [key, value] : terms) {
    const auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      const std::string near = nearest_name(key, keys);
      throw std::invalid_argument("battswarm " + verb + ": --where: unknown key '" + message_text(key) + "'" +
                                  (near.empty() ? "" : " (did you mean " + near + "?)") + "; this batch's keys are " +
                                  joined(keys));
    }
    cols.push_back(size_t(it - keys.begin()) + 1);
  }
  std::vector<SelectedRun> out;
  int left_out = 0;
  for (const auto& row : m.rows) {
    bool match = true;
    size_t k = 0;
    for (const auto& [key, value] : terms) match = match && same_value(row[cols[k++]], value);
    if (!match) continue;
    const fs::path dir = batch_dir / "runs" / row[0];
    std::error_code ec;
    if (!fs::is_directory(dir, ec) || !finished_run_problem(dir).empty()) {
      ++left_out;
      continue;
    }
    SelectedRun s;
    s.run_id = row[0];
    s.dir = dir;
    for (size_t c = 1; c < m.header.size(); ++c) s.values[m.header[c]] = row[c];
    out.push_back(std::move(s));
  }
  if (skipped) *skipped = left_out;
  return out;
}

}  // namespace battswarm
