// A small strict CSV reader and writer for the recorded files (docs/formats.md).
// Every error names the file, the line and, where there is one, the column.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace battswarm::analysis {

// Bad input (missing file, malformed CSV, wrong schema): the commands exit 2 on it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A record (a line, or several when a quoted cell holds newlines) longer than this is refused:
// recorded lines are a few hundred bytes, and a garbled file must not be read whole.
inline constexpr size_t kMaxCsvRecordBytes = size_t(1) << 20;

// Every file the analysis reads has a size bound, checked before its first byte is read (and
// counted as it is read, for pipes and devices); docs/formats.md lists them.
// A CSV file: runs.csv of 100 000 runs is about 60 MB, a run's timeseries.csv a row per second.
inline constexpr size_t kMaxCsvBytes = size_t(256) << 20;
// provenance.json: a command line and a few times.
inline constexpr size_t kMaxProvenanceBytes = size_t(1) << 20;
// jobs.log: two lines of about 130 bytes per run and invocation, read a line at a time.
inline constexpr size_t kMaxJobsLogBytes = size_t(1) << 30;

// Throws InputError "PATH: file too large (got N bytes, expected at most M)" when the file is
// larger than max_bytes (a missing file passes: its reader reports it).
void check_file_size(const std::string& path, size_t max_bytes);
// A whole file of at most max_bytes; InputError on a larger or unreadable one.
std::string read_text_bounded(const std::string& path, size_t max_bytes);

// A parsed CSV file: a header and rows of text cells, all rows as wide as the header.
class CsvTable {
 public:
  // Reads and checks `path` as it streams in; throws InputError "FILE:LINE: ..." on a missing
  // file or a folder, an empty file, a blank or duplicated header name, a row with the wrong
  // number of cells, an unterminated quote or a last line without its newline (a truncated
  // file), a control byte other than tab and line ends or bytes that are not UTF-8 (a binary
  // file), a record longer than kMaxCsvRecordBytes, and a file larger than max_bytes. Memory
  // and time grow with the file's size only as far as it is well-formed.
  // `allow_duplicate_names` is for runs.csv, where a swept key (e.g. `method`) may repeat a
  // summary column's name; such files are read by position.
  static CsvTable read(const std::string& path, bool allow_duplicate_names = false,
                       size_t max_bytes = kMaxCsvBytes);
  // Parses `text` as if read from `path` (for tests and in-memory data).
  static CsvTable parse(const std::string& text, const std::string& path,
                        bool allow_duplicate_names = false);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  size_t rows() const { return cells_.size(); }
  // Line number (1-based) of row `r` in the file, for messages.
  int line(size_t r) const { return lines_[r]; }

  bool has(const std::string& name) const;
  // Index of the first column `name`; throws InputError naming the file if it is absent.
  size_t col(const std::string& name) const;
  // Throws InputError listing every name of `names` that the header lacks.
  void require(const std::vector<std::string>& names) const;

  const std::string& str(size_t r, size_t c) const { return cells_[r][c]; }
  // A finite number; throws InputError "file:line: column 'x': ..." on an empty or malformed cell
  // and on nan or inf.
  double num(size_t r, size_t c) const;
  // A finite number, or nullopt for an empty cell ("not applicable"); malformed cells, nan and
  // inf throw.
  std::optional<double> num_opt(size_t r, size_t c) const;
  // An integer (e.g. counts, swarm sizes); throws on an empty, malformed or fractional cell.
  long long integer(size_t r, size_t c) const;
  // An id, seed or tick: digits only, up to 2^64 - 1; throws on an empty cell, a sign (a negative
  // id), a fraction or anything else.
  uint64_t id(size_t r, size_t c) const;
  // Throws "file:line: column 'x': ..." at the first row whose number in column c is less than the
  // row before's (a time column that goes backwards), or whose cell is not a number.
  void require_ascending(size_t c) const;
  // "file:line: column 'name'" for row r, column c: the prefix of every cell error.
  std::string where(size_t r, size_t c) const;

 private:
  static CsvTable from_records(std::vector<std::vector<std::string>> records, std::vector<int> record_lines,
                               const std::string& path, bool allow_duplicate_names);

  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;
};

// The temporary name a write needs (FILE.tmp-PID) is taken by something this process did not create:
// bad input; it is left untouched.
struct TemporaryTaken : InputError {
  using InputError::InputError;
};
// Writes `text` to `path` through a temporary file (path.tmp-PID, created exclusively, never through
// a link) renamed over it, so a failed write (a full disk) leaves any earlier file whole and no
// part-written one; sync=true also fsyncs before the rename (survives power loss). Throws
// TemporaryTaken when the temporary's name is taken, else std::runtime_error naming the file and the
// OS reason. The one atomic writer: app's batch files use it too.
void write_text_atomic(const std::string& path, const std::string& text, bool sync = false);
// A file at a path the user chose already holds what is not ours to replace: nothing is written.
struct OutputTaken : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// write_text_atomic for a path the user chose (report -o FILE, a study's study.md): the file is
// placed only where nothing is (a hard link of the temporary: atomic, fails if a file appeared) or
// over a regular file that `replaceable` accepts, asked just before the rename. Anything else there,
// a link or a file that appeared while the text was made, is left as it is: OutputTaken.
void write_text_guarded(const std::string& path, const std::string& text,
                        const std::function<bool(const std::string&)>& replaceable);

// Writes rows of cells as CSV, quoting cells that need it, atomically (write_text_atomic).
void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows);

// Formats a number for CSV and tables: %.6g, empty for NaN.
std::string fmt_num(double v);

}  // namespace battswarm::analysis
