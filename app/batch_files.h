// Files of a batch folder: CSV helpers, atomic writes and runs.csv assembly (shared by
// `batch` and `merge`, so a merged folder's runs.csv matches an unsharded batch's byte for byte).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/batch_spec.h"
#include "sim/config_yaml.h"

namespace battswarm {

std::string csv_cell(const std::string& s);  // quoted only when needed
std::string csv_row(const std::vector<std::string>& cells);
std::vector<std::string> csv_split(const std::string& line);  // one line, RFC 4180 quotes

// Whole-file helpers; throw std::runtime_error naming the file and the OS reason.
std::string read_text(const std::filesystem::path& file);
bool read_text_if_exists(const std::filesystem::path& file, std::string& out);
// The temporary name a write needs (FILE.tmp-PID) is taken by something this process did not create:
// bad input, exit 2; it is left untouched.
struct TemporaryTaken : ConfigError {
  using ConfigError::ConfigError;
};
// Writes a sibling then renames it over `file`; sync=true also fsyncs (survives power loss). The
// sibling is created exclusively (never through a link); throws TemporaryTaken when its name is taken.
void write_text_atomic(const std::filesystem::path& file, const std::string& text, bool sync = true);

// version.yaml: the build that started a batch folder (battswarm version, git commit and dirty
// flag, compiler, and the libraries that shape outputs). Two builds may give different bytes
// for the same config and seed, so a folder takes runs of one build only.
std::string version_record();
// Accepts `dir` for this build: writes dir/version.yaml when the folder has neither it nor a
// batch.yaml yet. Throws ConfigError ("DIR/version.yaml:LINE:1: key: ...", bad input, exit 2)
// when the folder's record differs, or when it has a batch.yaml but no record (a folder
// written before battswarm recorded versions).
void ensure_version_record(const std::filesystem::path& dir);
// Throws ConfigError naming `file` and its first line that differs from `expected`:
// "FILE:LINE:1: key: the folder holds runs of another build (got X, expected Y, ADVICE)".
void check_same_version(const std::filesystem::path& file, const std::string& found,
                        const std::string& expected, const std::string& advice);

// What a folder is to `batch` and `merge`, from its own marker only: a batch folder holds a
// version.yaml that this program wrote (its first line is version_record()'s header). Names such as
// configs/ or runs/ say nothing: a user's project folder may hold them too.
enum class FolderKind {
  Absent,     // nothing at the path
  Empty,      // a folder holding nothing, or only the lock file (FolderLock)
  Batch,      // a batch folder
  Other,      // a folder holding anything else (a run's, a user's project)
  NotFolder,  // a file or anything but a folder
};
FolderKind folder_kind(const std::filesystem::path& dir);
// Opens a log battswarm writes (jobs.log, tune.log, a worker's log) for writing, appended or
// emptied: never through a link, never a FIFO (whose open would block), never a hard link to
// another file (whose other name would get the lines, or be emptied). Throws std::runtime_error
// naming the file otherwise; the file is left as it is.
int open_own_log(const std::filesystem::path& file, bool truncate);

// Whether the output path itself is a symbolic link (a trailing '/' does not hide it): a batch or
// tune writes into the folder named, never through a link to somewhere else.
bool is_link_path(const std::filesystem::path& path);
// Why batch folder `dir` may not be read or written ("" when it may): one of its own parts (runs/,
// configs/, batch.yaml, manifest.csv, resolved.sha256, runs.csv, provenance.json) is a symbolic
// link, or runs/ or configs/ is not a folder. Through such a link a batch would write its runs into
// a user's folder, a merge would take another batch's, and a resume would delete what is there.
std::string batch_parts_problem(const std::filesystem::path& dir);
// Whether `dir` holds nothing but the lock file and version.yaml.tmp-N: a batch killed while it
// wrote its marker, the first thing it writes, which `batch` takes as an empty folder.
bool holds_only_an_unfinished_marker(const std::filesystem::path& dir);

// The file of a batch folder that names its resolved configs, and its text: the SHA-256 of the
// manifest and of every run's resolved config in manifest order, then that of manifest.csv alone. Two folders hold runs of one
// batch only when these agree; a base file edited between two shards, or a default changed by
// another build, changes it even where batch.yaml is the same text.
inline constexpr const char* kResolvedFile = "resolved.sha256";
std::string resolved_digest_text(const BatchSpec& spec);
// The same from the manifest's text and each run's dump_run_config, for a caller that has them;
// `poll` is called between the parts (a caller's stop check may throw from it).
std::string resolved_digest_text(const std::string& manifest, const std::vector<std::string>& run_configs,
                                 const std::function<void()>& poll = {});

// configs/<name>: the worker's input of manifest run `index` ("000042.yaml").
std::string config_file_name(int index);

// The temporaries that a killed batch (its workers, --reuse) or merge leaves in batch folder
// `dir`, matched exactly against the names they make for the manifest's `run_ids` and the
// folder's own files: runs/<id>.tmp-N, runs/<id>.tmp-N.log, runs/<id>.tmp-N.tmp-M,
// runs/<id>.tmp-merge, runs/<id>.failed.tmp-N, configs/<NNNNNN>.yaml.tmp-N and
// <own file>.tmp-N (N, M: pids). Nothing else is ever one, whatever its name holds: a run id or a
// user's file may contain ".tmp-".
std::vector<std::filesystem::path> stale_temporaries(const std::filesystem::path& dir,
                                                     const std::vector<std::string>& run_ids);

// The summary columns of docs/formats.md, in order.
const std::vector<std::string>& summary_columns();

// A parsed manifest.csv: header (run_id, swept keys..., seed) and one row per run.
struct Manifest {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
Manifest parse_manifest(const std::string& csv_text);

// runs.csv over the manifest rows for which include(index) holds: run_id,status,swept keys,
// summary columns; status ok (runs/<id>/summary.csv), failed (runs/<id>.failed) or missing.
struct RunsTable {
  std::string csv;
  int ok = 0, failed = 0, missing = 0;
  std::vector<int> failed_rows, missing_rows;  // manifest indices
};
RunsTable runs_csv(const std::filesystem::path& batch_dir, const Manifest& manifest,
                   const std::function<bool(int)>& include);

// What is wrong with a finished run's folder runs/<id> (its summary.csv missing, cut short, or
// not a header and one full row), as "FILE: what; delete DIR to run it again", or "" when it is
// whole. A run folder appears only once complete (renamed into place), so this is damage done
// afterwards; runs_csv throws it, and `batch` refuses to resume over it.
std::string finished_run_problem(const std::filesystem::path& run_dir);
// What keeps finished run folder `run_dir` from being taken as the run whose resolved config
// dumps to `config_text` (dump_run_config): finished_run_problem's damage, or a config.yaml that
// is missing or another config ("FILE:LINE:1: ...; delete DIR to run it again"); "" when none.
std::string run_result_problem(const std::filesystem::path& run_dir, const std::string& config_text);

}  // namespace battswarm
