// Batch folder files: CSV, atomic writes, runs.csv from the manifest and each run's summary.csv.
#include "app/batch_files.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string_view>
#include <unordered_set>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "battswarm_libs.h"
#include "battswarm_version.h"
#include "analysis/csv.h"
#include "app/folder_lock.h"
#include "app/sha256.h"
#include "sim/config_yaml.h"
#include "sim/formats.h"
#include "sim/count_text.h"
#include "sim/message_text.h"
#include "sim/temp_name.h"

namespace battswarm {

namespace fs = std::filesystem;

std::string csv_cell(const std::string& s) { return formats::csv_cell(s); }

std::string csv_row(const std::vector<std::string>& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += csv_cell(cells[i]);
  }
  out += '\n';
  return out;
}

std::vector<std::string> csv_split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  cells.push_back(cur);
  return cells;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string() + ": " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool read_text_if_exists(const fs::path& file, std::string& out) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return false;
  out = read_text(file);
  return true;
}

void write_text_atomic(const fs::path& file, const std::string& text, bool sync) {
  try {
    analysis::write_text_atomic(file.string(), text, sync);
  } catch (const analysis::TemporaryTaken& e) {
    throw TemporaryTaken(e.what());  // the verbs that write batch files report bad input as ConfigError
  }
}

const std::vector<std::string>& summary_columns() { return formats::summary_columns(); }

namespace {
constexpr char kVersionHeader[] =
    "# The build that started this batch folder: `battswarm batch` and `merge` take runs of this build only.\n";
}  // namespace

std::string version_record() {
  static const std::pair<const char*, const char*> libs[] = {BATTSWARM_LIB_VERSIONS};
  std::string r = kVersionHeader;
  r += "battswarm_version: " BATTSWARM_VERSION "\n";
  r += "git_commit: " BATTSWARM_GIT_COMMIT "\n";
  r += std::string("git_dirty: ") + (BATTSWARM_GIT_DIRTY ? "true" : "false") + "\n";
  r += "compiler: " BATTSWARM_COMPILER "\n";
  for (const auto& [name, version] : libs) r += std::string(name) + ": " + version + "\n";
  return r;
}

void check_same_version(const fs::path& file, const std::string& found, const std::string& expected,
                        const std::string& advice) {
  // (line number, text) of each line that is not a comment
  const auto entries = [](const std::string& text) {
    std::vector<std::pair<int, std::string>> out;
    std::stringstream ss(text);
    int n = 0;
    for (std::string l; std::getline(ss, l);)
      if (++n, !l.starts_with("#")) out.push_back({n, l});
    return out;
  };
  const auto got = entries(found), want = entries(expected);
  for (size_t i = 0; i < std::max(got.size(), want.size()); ++i) {
    const std::string g = i < got.size() ? got[i].second : "", w = i < want.size() ? want[i].second : "";
    if (g == w) continue;
    const int line = i < got.size() ? got[i].first : (got.empty() ? 1 : got.back().first + 1);
    const std::string& named = w.empty() ? g : w;
    const std::string key = named.substr(0, std::min(named.find(": "), named.size()));
    const auto value = [&](const std::string& l) {
      if (l.empty()) return std::string("nothing");
      return l.starts_with(key + ": ") ? l.substr(key.size() + 2) : "\"" + l + "\"";
    };
    config_fail({file.string(), line, 1}, key,
                "the folder holds runs of another build (got " + message_text(value(g)) + ", expected " +
                    message_text(value(w)) + ", " + advice + ")");
  }
}

void ensure_version_record(const fs::path& dir) {
  const std::string expected = version_record();
  const fs::path file = dir / "version.yaml";
  std::string found;
  if (read_text_if_exists(file, found)) {
    check_same_version(file, found, expected,
                       "this build's; resume with the build that started the folder, or use another -o folder");
    return;
  }
  std::error_code ec;
  if (fs::exists(dir / "batch.yaml", ec))
    config_fail({file.string(), 1, 1}, "",
                "no such file: the folder was written by a battswarm that recorded no version "
                "(expected one written by this build, " BATTSWARM_VERSION " " BATTSWARM_GIT_COMMIT
                "; use another -o folder)");
  write_text_atomic(file, expected);
}

int open_own_log(const fs::path& file, bool truncate) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    const bool other = err == ELOOP || err == ENXIO;  // a link there, or a FIFO nobody reads
    throw std::runtime_error((other ? path_text(file.string()) + ": " + (err == ELOOP ? "a symbolic link" : "a FIFO") +
                                          ", not battswarm's log; it is left as it is (remove it yourself)"
                                    : "cannot write " + path_text(file.string()) + ": " + std::strerror(err)));
  }
  struct stat st {};
  const char* what = ::fstat(fd, &st) != 0 ? "unreadable" : !S_ISREG(st.st_mode) ? "not a regular file"
                                                        : st.st_nlink != 1       ? "a hard link to another file"
                                                                                 : nullptr;
  if (!what && truncate && ::ftruncate(fd, 0) != 0) what = "not truncatable";
  if (what) {
    ::close(fd);
    throw std::runtime_error(path_text(file.string()) + ": " + what + ", not battswarm's log; it is left as it is (remove it yourself)");
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return fd;
}

bool is_link_path(const fs::path& path) {
  std::string s = path.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  std::error_code ec;
  return fs::is_symlink(fs::symlink_status(s, ec));
}

std::string batch_parts_problem(const fs::path& dir) {
  for (const char* part : {"runs", "configs", "batch.yaml", "manifest.csv", kResolvedFile, "runs.csv", "provenance.json"}) {
    struct stat st {};
    const fs::path p = dir / part;
    if (::lstat(p.c_str(), &st) != 0) continue;  // absent: written later, or not needed
    const bool folder = std::string_view(part).find('.') == std::string_view::npos;
    if (S_ISLNK(st.st_mode))
      return path_text(p.string()) + ": is a symbolic link, and a batch folder's own files and folders are never "
                                     "links (battswarm would read or write through it); remove it, or give another folder";
    if (folder && !S_ISDIR(st.st_mode))
      return path_text(p.string()) + ": is not a folder (expected the batch folder's own " + part + "/)";
  }
  return "";
}

FolderKind folder_kind(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (ec || !fs::exists(st)) return FolderKind::Absent;
  if (!fs::is_directory(fs::status(dir, ec))) return FolderKind::NotFolder;
  bool empty = true;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::error_code st_ec;
    // the lock file counts as nothing only when it can be one: a link or a FIFO there is a user's
    if (e.path().filename() != FolderLock::kFileName || !e.is_regular_file(st_ec) || e.is_symlink(st_ec))
      empty = false;
  }
  if (ec) return FolderKind::Other;  // unreadable: never taken for a batch
  if (empty) return FolderKind::Empty;
  // the marker: a regular version.yaml whose first line is the one this program writes
  const fs::path marker = dir / "version.yaml";
  if (!fs::is_regular_file(fs::symlink_status(marker, ec))) return FolderKind::Other;
  std::FILE* f = std::fopen(marker.c_str(), "rb");
  if (!f) return FolderKind::Other;
  char head[sizeof kVersionHeader] = {};
  const size_t n = std::fread(head, 1, sizeof kVersionHeader - 1, f);
  std::fclose(f);
  return n == sizeof kVersionHeader - 1 && std::memcmp(head, kVersionHeader, n) == 0 ? FolderKind::Batch
                                                                                    : FolderKind::Other;
}

std::string resolved_digest_text(const BatchSpec& spec) {
  std::vector<std::string> configs;
  for (const BatchRun& r : spec.runs) configs.push_back(dump_run_config(r.config));
  return resolved_digest_text(manifest_csv(spec), configs);
}

std::string resolved_digest_text(const std::string& manifest, const std::vector<std::string>& run_configs,
                                 const std::function<void()>& poll) {
  Sha256 h;
  // each part framed by its length, so that no two different sequences hash the same bytes
  const auto part = [&h](const std::string& s) {
    h.add(std::to_string(s.size()) + ":");
    h.add(s);
  };
  part(manifest);
  for (const std::string& c : run_configs) {
    if (poll) poll();
    part(c);
  }
  // the manifest alone too: a lone shard holds too few configs to check the first line
  return h.hex() + "  manifest and " + std::to_string(run_configs.size()) + " resolved run configs\n" +
         sha256_hex(manifest) + "  manifest.csv\n";
}

std::string config_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.yaml", index);
  return name;
}

namespace {

// `name` without a trailing ".tmp-PID" (sim/temp_name.h), or nullopt when it has none.
std::optional<std::string_view> without_tmp(std::string_view name) {
  if (const std::optional<TempName> t = split_temp_name(name)) return t->base;
  return std::nullopt;
}

// `name` without `suffix`, or nullopt when it does not end so.
std::optional<std::string_view> without(std::string_view name, std::string_view suffix) {
  if (!name.ends_with(suffix)) return std::nullopt;
  return name.substr(0, name.size() - suffix.size());
}

// A name in runs/ that a batch, its worker, --reuse or merge made for a run and had not yet
// renamed: <id>.tmp-N (a run folder, or a failure record <id>.failed.tmp-N), <id>.tmp-N.log,
// <id>.tmp-N.tmp-M (the worker's own `run` sibling), <id>.tmp-merge.
bool is_run_temporary(std::string_view name, const std::unordered_set<std::string_view>& ids) {
  const auto id = [&](std::optional<std::string_view> s) { return s && ids.count(*s) > 0; };
  if (ids.count(name)) return false;  // a finished run, whatever its id holds
  if (const auto base = without_tmp(name)) {
    if (id(base) || id(without(*base, ".failed"))) return true;
    if (const auto inner = without_tmp(*base); id(inner)) return true;
  }
  if (const auto log = without(name, ".log"); log && id(without_tmp(*log))) return true;
  return id(without(name, ".tmp-merge"));
}

// The files of a batch folder's own that are written under a temporary sibling.
constexpr const char* kOwnFiles[] = {"version.yaml", "batch.yaml", "manifest.csv", kResolvedFile,
                                     "runs.csv",     "jobs.log",   "provenance.json"};

}  // namespace

bool holds_only_an_unfinished_marker(const fs::path& dir) {
  std::error_code ec;
  bool marker = false;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == FolderLock::kFileName) continue;
    const auto base = without_tmp(name);
    std::error_code st_ec;  // lstat: a link named like the marker is a user's, never taken as ours
    if (!base || *base != "version.yaml" || !fs::is_regular_file(fs::symlink_status(e.path(), st_ec))) return false;
    marker = true;
  }
  return marker && !ec;
}

std::vector<fs::path> stale_temporaries(const fs::path& dir, const std::vector<std::string>& run_ids) {
  std::vector<fs::path> out;
  std::error_code ec;
  const std::unordered_set<std::string_view> ids(run_ids.begin(), run_ids.end());
  for (const auto& e : fs::directory_iterator(dir / "runs", ec))
    if (is_run_temporary(e.path().filename().native(), ids)) out.push_back(e.path());
  for (const auto& e : fs::directory_iterator(dir / "configs", ec)) {
    // NNNNNN.yaml.tmp-N of a manifest index
    const std::string name = e.path().filename().string();
    const auto base = without_tmp(name);
    if (!base || base->size() != 11 || !base->ends_with(".yaml")) continue;
    int index = 0;
    bool digits = true;
    for (const char c : base->substr(0, 6)) digits = digits && c >= '0' && c <= '9', index = index * 10 + (c - '0');
    if (digits && size_t(index) < run_ids.size() && *base == config_file_name(index)) out.push_back(e.path());
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto base = without_tmp(name);
    for (const char* own : kOwnFiles)
      if (base && *base == own) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line))
    if (!line.empty() && line != "\r") lines.push_back(line);
  return lines;
}
}  // namespace

Manifest parse_manifest(const std::string& csv_text) {
  Manifest m;
  const std::vector<std::string> lines = split_lines(csv_text);
  if (lines.empty()) throw std::runtime_error("manifest.csv is empty");
  m.header = csv_split(lines[0]);
  if (m.header.size() < 2 || m.header.front() != "run_id" || m.header.back() != "seed")
    throw std::runtime_error("manifest.csv: header must be run_id,...,seed");
  for (size_t i = 1; i < lines.size(); ++i) {
    m.rows.push_back(csv_split(lines[i]));
    if (m.rows.back().size() != m.header.size())
      throw std::runtime_error("manifest.csv: line " + std::to_string(i + 1) + " has " +
                               count_text(long(m.rows.back().size()), "cell") + ", expected " +
                               std::to_string(m.header.size()));
  }
  return m;
}

std::string finished_run_problem(const fs::path& run_dir) {
  const fs::path file = run_dir / "summary.csv";
  std::string text, what;
  if (!read_text_if_exists(file, text)) {
    what = "missing";
  } else if (text.empty() || text.back() != '\n') {
    what = "cut short (no newline at the end)";
  } else if (const std::vector<std::string> lines = split_lines(text); lines.size() != 2) {
    what = "expected a header and one row (got " + count_text(long(lines.size()), "line") + ")";
  } else if (const size_t names = csv_split(lines[0]).size(), cells = csv_split(lines[1]).size(); cells != names) {
    what = "line 2: " + count_text(long(cells), "cell") + ", expected " + std::to_string(names);
  }
  if (what.empty()) return "";
  return file.string() + ": " + what + "; delete " + run_dir.string() + " to run it again";
}

std::string run_result_problem(const fs::path& run_dir, const std::string& config_text) {
  if (std::string problem = finished_run_problem(run_dir); !problem.empty()) return problem;
  const fs::path file = run_dir / "config.yaml";
  const std::string again = "; delete " + run_dir.string() + " to run it again";
  std::string text;
  if (!read_text_if_exists(file, text)) return file.string() + ": missing" + again;
  if (text == config_text) return "";
  // the first line that differs, so that the user sees which setting is not this batch's
  std::stringstream got(text), want(config_text);
  int line = 0;
  for (std::string g, w;;) {
    ++line;
    const bool more_g = bool(std::getline(got, g)), more_w = bool(std::getline(want, w));
    if (!more_g && !more_w) break;  // same lines, different line ends
    if (more_g && more_w && g == w) continue;
    const auto shown = [](bool more, const std::string& l) {
      return more ? "\"" + message_text(l) + "\"" : std::string("the end of the file");
    };
    return file.string() + ":" + std::to_string(line) + ":1: not this batch's config for the run (got " +
           shown(more_g, g) + ", expected " + shown(more_w, w) + ")" + again;
  }
  return file.string() + ": not this batch's config for the run" + again;
}

RunsTable runs_csv(const fs::path& dir, const Manifest& manifest,
                   const std::function<bool(int)>& include) {
  RunsTable t;
  const std::vector<std::string>& cols = summary_columns();
  std::vector<std::string> header = {"run_id", "status"};
  header.insert(header.end(), manifest.header.begin() + 1, manifest.header.end() - 1);
  // a summary column named like a swept key (method), or swarm_size beside a swept swarm.size,
  // would repeat the same value: the swept column holds it (docs/formats.md)
  const auto swept = [&](const std::string& key) {
    return std::find(manifest.header.begin() + 1, manifest.header.end() - 1, key) != manifest.header.end() - 1;
  };
  std::vector<size_t> used;
  for (size_t c = 0; c < cols.size(); ++c)
    if (!swept(cols[c]) && !(cols[c] == "swarm_size" && swept("swarm.size"))) {
      used.push_back(c);
      header.push_back(cols[c]);
    }
  t.csv = csv_row(header);
  for (size_t i = 0; i < manifest.rows.size(); ++i) {
    if (!include(static_cast<int>(i))) continue;
    const std::vector<std::string>& m = manifest.rows[i];
    const std::string& id = m[0];
    std::vector<std::string> row = {id, "missing"};
    row.insert(row.end(), m.begin() + 1, m.end() - 1);
    std::vector<std::string> summary(cols.size());
    std::string text;
    std::error_code ec;
    if (fs::is_directory(dir / "runs" / id, ec)) {
      if (const std::string problem = finished_run_problem(dir / "runs" / id); !problem.empty())
        throw std::runtime_error(problem);
      read_text_if_exists(dir / "runs" / id / "summary.csv", text);
      const std::vector<std::string> lines = split_lines(text);
      const std::vector<std::string> names = csv_split(lines[0]), cells = csv_split(lines[1]);
      std::map<std::string, std::string> by_name;
      for (size_t c = 0; c < names.size() && c < cells.size(); ++c) by_name[names[c]] = cells[c];
      for (size_t c = 0; c < cols.size(); ++c) summary[c] = by_name.count(cols[c]) ? by_name[cols[c]] : "";
      row[1] = "ok";
      ++t.ok;
    } else if (fs::exists(dir / "runs" / (id + ".failed"), ec)) {
      row[1] = "failed";
      ++t.failed;
      t.failed_rows.push_back(static_cast<int>(i));
    } else {
      ++t.missing;
      t.missing_rows.push_back(static_cast<int>(i));
    }
    for (size_t c : used) row.push_back(summary[c]);
    t.csv += csv_row(row);
  }
  return t;
}

}  // namespace battswarm
