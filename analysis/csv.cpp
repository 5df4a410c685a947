// Strict CSV parsing: recorded files are machine-written, so anything unexpected is an error.
#include "analysis/csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sim/formats.h"
#include "sim/input_stop.h"
#include "sim/message_text.h"
#include "sim/count_text.h"

namespace battswarm::analysis {

namespace fs = std::filesystem;

namespace {

// Splits CSV bytes into records as they arrive, so a garbled file fails at its first bad byte
// with at most one record (kMaxCsvRecordBytes) in memory, whatever the file's size.
class RecordSplitter {
 public:
  explicit RecordSplitter(const std::string& path) : path_(path) {}

  void feed(const char* data, size_t n) {
    for (size_t i = 0; i < n; ++i) byte(static_cast<unsigned char>(data[i]));
  }

  // Ends the input; a file cut inside a record, a quoted cell or a character is truncated.
  void finish() {
    if (quote_pending_) close_quote();
    if (utf8_need_ > 0) fail(line_, "file ends inside a UTF-8 character (truncated file?)");
    if (cr_pending_) fail(line_, "bare carriage return");
    if (quoted_) fail(rec_line_, "file ends inside a quoted cell (truncated file?)");
    if (!cell_.empty() || !rec_.empty() || after_quote_)
      fail(rec_line_, "last line has no newline (truncated file?)");
    if (records.empty()) throw InputError(path_ + ": empty file (no header)");
  }

  std::vector<std::vector<std::string>> records;
  std::vector<int> record_lines;

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
  }

  void byte(unsigned char ch) {
    ++col_;
    if (++rec_bytes_ > kMaxCsvRecordBytes)
      fail(rec_line_, "record longer than " + std::to_string(kMaxCsvRecordBytes) +
                          " bytes (expected CSV lines of at most 1 MiB; a garbled file?)");
    check_text(ch);
    if (cr_pending_) {
      cr_pending_ = false;
      if (ch != '\n') fail(line_, "bare carriage return");
      end_record();
      return;
    }
    if (quote_pending_) {
      quote_pending_ = false;
      if (ch == '"') {  // "" inside quotes is one quote
        cell_ += '"';
        return;
      }
      close_quote();
    }
    if (quoted_) {
      if (ch == '"') {
        quote_pending_ = true;
      } else {
        if (ch == '\n') new_line();
        cell_ += static_cast<char>(ch);
      }
      return;
    }
    if (ch == '"') {
      if (!cell_.empty() || after_quote_) fail(line_, "stray quote inside a cell");
      quoted_ = true;
    } else if (ch == ',') {
      end_cell();
    } else if (ch == '\r') {
      cr_pending_ = true;
    } else if (ch == '\n') {
      end_record();
    } else {
      if (after_quote_) fail(line_, "text after a closing quote");
      cell_ += static_cast<char>(ch);
    }
  }

  // Text only: no control bytes but tab and line ends, and well-formed UTF-8.
  void check_text(unsigned char ch) {
    const auto bad_byte = [&](const char* what, unsigned char byte, int col) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s (byte 0x%02x at column %d, expected CSV text)", what, byte, col);
      fail(line_, buf);
    };
    if (utf8_need_ > 0) {
      // name the byte that began the character, not the one that failed to continue it
      if ((ch & 0xC0) != 0x80) bad_byte("not UTF-8 text", utf8_lead_, utf8_col_);
      --utf8_need_;
      return;
    }
    if (ch < 0x80) {
      if ((ch < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') || ch == 0x7f) bad_byte("binary data", ch, col_);
      return;
    }
    utf8_lead_ = ch;
    utf8_col_ = col_;
    if (ch >= 0xC2 && ch <= 0xDF) utf8_need_ = 1;
    else if (ch >= 0xE0 && ch <= 0xEF) utf8_need_ = 2;
    else if (ch >= 0xF0 && ch <= 0xF4) utf8_need_ = 3;
    else bad_byte("not UTF-8 text", ch, col_);
  }

  void close_quote() {
    quoted_ = false;
    after_quote_ = true;
  }
  void new_line() {
    ++line_;
    col_ = 0;
  }
  void end_cell() {
    rec_.push_back(std::move(cell_));
    cell_.clear();
    after_quote_ = false;
  }
  void end_record() {
    end_cell();
    if (rec_.size() == 1 && rec_[0].empty()) fail(line_, "empty line");
    records.push_back(std::move(rec_));
    record_lines.push_back(rec_line_);
    rec_.clear();
    new_line();
    rec_line_ = line_;
    rec_bytes_ = 0;
  }

  std::string path_;
  std::vector<std::string> rec_;
  std::string cell_;
  int line_ = 1, rec_line_ = 1, col_ = 0;
  size_t rec_bytes_ = 0;
  int utf8_need_ = 0;  // continuation bytes still due
  unsigned char utf8_lead_ = 0;
  int utf8_col_ = 0;
  bool quoted_ = false, after_quote_ = false, quote_pending_ = false, cr_pending_ = false;
};

}  // namespace

namespace {

[[noreturn]] void too_large(const std::string& path, unsigned long long got, size_t max_bytes, bool at_least) {
  throw InputError(path + ": file too large (got " + (at_least ? "more than " : "") + std::to_string(got) +
                   " bytes, expected at most " + std::to_string(max_bytes) + ")");
}

// An open file for reading, refused when it is a folder or larger than max_bytes.
struct BoundedFile {
  BoundedFile(const std::string& path, size_t max_bytes) : path(path), max_bytes(max_bytes) {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
    struct stat st {};
    if (::fstat(fd, &st) == 0) {
      if (S_ISDIR(st.st_mode)) close_and_throw(path + ": cannot open file (it is a folder)");
      if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes) {
        ::close(fd);
        too_large(path, static_cast<unsigned long long>(st.st_size), max_bytes, false);
      }
    }
  }
  ~BoundedFile() { ::close(fd); }
  [[noreturn]] void close_and_throw(const std::string& what) {
    ::close(fd);
    throw InputError(what);
  }
  // Reads the next bytes into buf; 0 at the end. The bound holds for files that grow or have no
  // size (pipes, devices) too.
  size_t next(std::vector<char>& buf) {
    while (true) {
      const ssize_t n = ::read(fd, buf.data(), buf.size());
      if (n < 0 && errno == EINTR) {
        if (const int sig = input_stop_signal()) throw InputInterrupted(path, sig);  // not retried for ever
        continue;
      }
      if (n < 0) throw InputError(path + ": cannot read file (" + std::strerror(errno) + ")");
      total += static_cast<size_t>(n);
      if (total > max_bytes) too_large(path, max_bytes, max_bytes, true);
      return static_cast<size_t>(n);
    }
  }
  std::string path;
  size_t max_bytes;
  size_t total = 0;
  int fd = -1;
};

}  // namespace

void check_file_size(const std::string& path, size_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes)
    too_large(path, static_cast<unsigned long long>(st.st_size), max_bytes, false);
}

std::string read_text_bounded(const std::string& path, size_t max_bytes) {
  BoundedFile f(path, max_bytes);
  std::string text;
  std::vector<char> buf(1 << 16);
  for (size_t n; (n = f.next(buf)) > 0;) text.append(buf.data(), n);
  return text;
}

CsvTable CsvTable::read(const std::string& path, bool allow_duplicate_names, size_t max_bytes) {
  BoundedFile f(path, max_bytes);
  RecordSplitter split(path);
  std::vector<char> buf(1 << 16);
  for (size_t n; (n = f.next(buf)) > 0;) split.feed(buf.data(), n);
  split.finish();
  return from_records(std::move(split.records), std::move(split.record_lines), path, allow_duplicate_names);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& path,
                         bool allow_duplicate_names) {
  RecordSplitter split(path);
  split.feed(text.data(), text.size());
  split.finish();
  return from_records(std::move(split.records), std::move(split.record_lines), path, allow_duplicate_names);
}

CsvTable CsvTable::from_records(std::vector<std::vector<std::string>> records, std::vector<int> record_lines,
                                const std::string& path, bool allow_duplicate_names) {
  CsvTable t;
  t.path_ = path;
  t.header_ = std::move(records[0]);
  std::set<std::string> seen;
  for (size_t c = 0; c < t.header_.size(); ++c) {
    const std::string& name = t.header_[c];
    if (name.empty())
      throw InputError(path + ":1: header column " + std::to_string(c + 1) + " has no name");
    if (!seen.insert(name).second && !allow_duplicate_names)
      throw InputError(path + ":1: header names column '" + message_text(name) + "' twice");
  }
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.header_.size()) {
      const size_t got = records[r].size();
      std::string msg = path + ":" + std::to_string(record_lines[r]) + ": expected " +
                        count_text(long(t.header_.size()), "cell") + ", got " + std::to_string(got);
      if (got < t.header_.size()) msg += " (row truncated; missing column '" + message_text(t.header_[got]) + "')";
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
  throw InputError(path_ + ":1: no column '" + message_text(name) + "' in the header");
}

void CsvTable::require(const std::vector<std::string>& names) const {
  std::string missing;
  for (const auto& n : names)
    if (!has(n)) missing += (missing.empty() ? "'" : ", '") + n + "'";
  if (!missing.empty()) throw InputError(path_ + ":1: header lacks column(s) " + missing);
}

std::string CsvTable::where(size_t r, size_t c) const {
  return path_ + ":" + std::to_string(lines_[r]) + ": column '" + message_text(header_[c]) + "'";
}

std::optional<double> CsvTable::num_opt(size_t r, size_t c) const {
  const std::string& s = cells_[r][c];
  if (s.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  // the recorders print decimals only: strtod's hexadecimal floats are garbage here
  if (end != s.c_str() + s.size() || s.find_first_of(" \txX") != std::string::npos)
    throw InputError(where(r, c) + ": expected a number, got \"" + message_text(s) + "\"");
  if (errno == ERANGE && std::isinf(v))
    throw InputError(where(r, c) + ": number out of range \"" + message_text(s) + "\"");
  // nan and inf are never recorded (a run that produced one fails its physics monitor)
  if (!std::isfinite(v))
    throw InputError(where(r, c) + ": expected a finite number, got \"" + message_text(s) + "\"");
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
  if (end != s.c_str() + s.size() || errno == ERANGE || s.find_first_of(" \t") != std::string::npos)
    throw InputError(where(r, c) + ": expected an integer, got \"" + message_text(s) + "\"");
  return v;
}

uint64_t CsvTable::id(size_t r, size_t c) const {
  const std::string& s = cells_[r][c];
  if (s.empty()) throw InputError(where(r, c) + ": empty cell where a non-negative integer is required");
  // digits only: strtoull would take a sign (and wrap "-7"), spaces and a leading "+"
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.find_first_not_of("0123456789") != std::string::npos || end != s.c_str() + s.size())
    throw InputError(where(r, c) + ": expected a non-negative integer, got \"" + message_text(s) + "\"");
  if (errno == ERANGE)
    throw InputError(where(r, c) + ": integer out of range \"" + message_text(s) + "\" (at most 18446744073709551615)");
  return v;
}

void CsvTable::require_ascending(size_t c) const {
  for (size_t r = 1; r < rows(); ++r) {
    const double prev = num(r - 1, c), cur = num(r, c);
    if (cur < prev)
      throw InputError(where(r, c) + ": " + message_text(cells_[r][c]) + " is before the previous row's " +
                       message_text(cells_[r - 1][c]) + " (the column must not go backwards)");
  }
}

namespace {

// Writes `text` into path's temporary (path.tmp-PID, created new) and returns its name.
std::string write_temporary(const std::string& path, const std::string& text, bool sync) {
  // named by this process, so two writers of one file (two reports of a run) never share it
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  // created new or not at all: a file or link already under that name is a user's, never written through
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0 && errno == EEXIST)
    throw TemporaryTaken(path_text(path) + ": its temporary " + path_text(tmp) +
                         " already exists and is not battswarm's; it is left as it is (remove it yourself)");
  if (fd < 0) throw std::runtime_error(path + ": cannot write file: " + std::strerror(errno));
  const auto fail = [&](int err) {
    ::unlink(tmp.c_str());  // ours: created exclusively above
    return std::runtime_error(path + ": cannot write file: " + std::strerror(err));
  };
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw fail(err);
    }
    done += size_t(n);
  }
  // a full disk may only show at fsync or close (delayed allocation)
  const bool synced = !sync || ::fsync(fd) == 0;
  int err = synced ? 0 : errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (err) throw fail(err);
  return tmp;
}

// Renames the temporary onto path; on failure removes it and throws naming the OS reason.
void rename_into_place(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) == 0) return;
  const int err = errno;
  ::unlink(tmp.c_str());
  throw std::runtime_error(path + ": cannot write file: " + std::strerror(err));
}

}  // namespace

void write_text_atomic(const std::string& path, const std::string& text, bool sync) {
  rename_into_place(write_temporary(path, text, sync), path);
}

void write_text_guarded(const std::string& path, const std::string& text,
                        const std::function<bool(const std::string&)>& replaceable) {
  const std::string tmp = write_temporary(path, text, false);
  const auto refuse = [&](const std::string& why) {
    ::unlink(tmp.c_str());
    return OutputTaken(path_text(path) + ": " + why + "; it is left as it is (give another -o FILE or remove it)");
  };
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (::link(tmp.c_str(), path.c_str()) == 0) {
      ::unlink(tmp.c_str());
      return;
    }
    if (errno != EEXIST) break;  // no hard links here (some network file systems): checked and renamed below
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) continue;  // gone again: place it where nothing is
    if (!S_ISREG(st.st_mode)) throw refuse("appeared while writing and is not a regular file");
    if (!replaceable(path)) throw refuse("holds a file that is not battswarm's");
    if (std::rename(tmp.c_str(), path.c_str()) == 0) return;
    break;
  }
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && (!S_ISREG(st.st_mode) || !replaceable(path)))
    throw refuse("holds a file that is not battswarm's");
  rename_into_place(tmp, path);
}

void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
  std::string text;
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i) text += ',';
      text += formats::csv_cell(cells[i]);
    }
    text += '\n';
  };
  line(header);
  for (const auto& r : rows) line(r);
  write_text_atomic(path, text);
}

std::string fmt_num(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace battswarm::analysis
