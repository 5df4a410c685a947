// Strict CSV parsing: recorded files are machine-written, so anything unexpected is an error.
#include "analysis/csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/formats.h"

namespace battswarm::analysis {

CsvTable CsvTable::read(const std::string& path, bool allow_duplicate_names) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path, allow_duplicate_names);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& path,
                         bool allow_duplicate_names) {
  CsvTable t;
  t.path_ = path;
  if (text.empty()) throw InputError(path + ": empty file (no header)");
  // split into records: cells may be quoted, quotes doubled inside
  std::vector<std::vector<std::string>> records;
  std::vector<int> record_lines;
  std::vector<std::string> rec;
  std::string cell;
  int line = 1, rec_line = 1;
  bool quoted = false, after_quote = false;
  size_t i = 0;
  for (; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
          after_quote = true;
        }
      } else {
        if (ch == '\n') ++line;
        cell += ch;
      }
      continue;
    }
    if (ch == '"') {
      if (!cell.empty() || after_quote)
        throw InputError(path + ":" + std::to_string(line) + ": stray quote inside a cell");
      quoted = true;
    } else if (ch == ',') {
      rec.push_back(cell);
      cell.clear();
      after_quote = false;
    } else if (ch == '\n' || ch == '\r') {
      if (ch == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))
        throw InputError(path + ":" + std::to_string(line) + ": bare carriage return");
      if (ch == '\r') ++i;
      rec.push_back(cell);
      cell.clear();
      after_quote = false;
      if (rec.size() == 1 && rec[0].empty())
        throw InputError(path + ":" + std::to_string(line) + ": empty line");
      records.push_back(std::move(rec));
      record_lines.push_back(rec_line);
      rec.clear();
      ++line;
      rec_line = line;
    } else {
      if (after_quote)
        throw InputError(path + ":" + std::to_string(line) + ": text after a closing quote");
      cell += ch;
    }
  }
  if (quoted)
    throw InputError(path + ":" + std::to_string(rec_line) +
                     ": file ends inside a quoted cell (truncated file?)");
  if (!cell.empty() || !rec.empty())
    throw InputError(path + ":" + std::to_string(rec_line) +
                     ": last line has no newline (truncated file?)");
  if (records.empty()) throw InputError(path + ": empty file (no header)");

  t.header_ = std::move(records[0]);
  std::set<std::string> seen;
  for (size_t c = 0; c < t.header_.size(); ++c) {
    const std::string& name = t.header_[c];
    if (name.empty())
      throw InputError(path + ":1: header column " + std::to_string(c + 1) + " has no name");
    if (!seen.insert(name).second && !allow_duplicate_names)
      throw InputError(path + ":1: header names column '" + name + "' twice");
  }
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.header_.size()) {
      const size_t got = records[r].size();
      std::string msg = path + ":" + std::to_string(record_lines[r]) + ": expected " +
                        std::to_string(t.header_.size()) + " cells, got " + std::to_string(got);
      if (got < t.header_.size()) msg += " (row truncated; missing column '" + t.header_[got] + "')";
      throw InputError(msg);
    }
    t.cells_.push_back(std::move(records[r]));
    t.lines_.push_back(record_lines[r]);
  }
  return t;
}

bool CsvTable::has(const std::string& name) const {
  for (const auto& h : header_)
    if (h == name) return true;
  return false;
}

size_t CsvTable::col(const std::string& name) const {
  for (size_t c = 0; c < header_.size(); ++c)
    if (header_[c] == name) return c;
  throw InputError(path_ + ":1: no column '" + name + "' in the header");
}

void CsvTable::require(const std::vector<std::string>& names) const {
  std::string missing;
  for (const auto& n : names)
    if (!has(n)) missing += (missing.empty() ? "'" : ", '") + n + "'";
  if (!missing.empty()) throw InputError(path_ + ":1: header lacks column(s) " + missing);
}

std::string CsvTable::where(size_t r, size_t c) const {
  return path_ + ":" + std::to_string(lines_[r]) + ": column '" + header_[c] + "'";
}

std::optional<double> CsvTable::num_opt(size_t r, size_t c) const {
  const std::string& s = cells_[r][c];
  if (s.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || s.find_first_of(" \t") != std::string::npos)
    throw InputError(where(r, c) + ": expected a number, got \"" + s + "\"");
  if (errno == ERANGE && std::isinf(v))
    throw InputError(where(r, c) + ": number out of range \"" + s + "\"");
  return v;
}

double CsvTable::num(size_t r, size_t c) const {
  const auto v = num_opt(r, c);
  if (!v) throw InputError(where(r, c) + ": empty cell where a number is required");
  return *v;
}

long long CsvTable::integer(size_t r, size_t c) const {
  const std::string& s = cells_[r][c];
  if (s.empty()) throw InputError(where(r, c) + ": empty cell where an integer is required");
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE)
    throw InputError(where(r, c) + ": expected an integer, got \"" + s + "\"");
  return v;
}

void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write file");
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << formats::csv_cell(cells[i]);
    out << '\n';
  };
  line(header);
  for (const auto& r : rows) line(r);
  if (!out) throw std::runtime_error(path + ": write failed");
}

std::string fmt_num(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace battswarm::analysis
