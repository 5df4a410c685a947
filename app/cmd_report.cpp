// battswarm report: DIR/report.md with the statistics behind the figures and the paper's claims;
// over several batch folders (or a folder of them), a study report.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "analysis/csv.h"
#include "analysis/report.h"
#include "analysis/study.h"
#include "app/commands.h"
#include "sim/message_text.h"
#include "app/folder_lock.h"
#include "app/progress.h"

namespace battswarm {

namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "usage: battswarm report DIR [--analysis FILE]   (a batch folder with runs.csv or a run folder: DIR/report.md;\n"
    "         the batch's declared analyses from FILE, else from its batch.yaml's analysis: section)\n"
    "       battswarm report DIR... [-o FILE]   (a study over batch folders, or one folder holding them: "
    "FILE, default study.md in their parent)";

int bad(const std::string& msg) {
  std::fprintf(stderr, "battswarm report: %s (see battswarm report --help)\n", msg.c_str());
  return 2;
}

// Locks each batch folder (runs.csv) of `dirs` that the report writes into: one battswarm writes a
// batch folder at a time (a batch resuming there, another report or plot). A folder that cannot
// take the lock file cannot take report.md either, and that write fails with its own message
// after the data is checked.
std::vector<std::unique_ptr<FolderLock>> lock_batches(const std::vector<std::string>& dirs) {
  std::vector<std::unique_ptr<FolderLock>> locks;
  for (const auto& d : dirs) {
    if (!fs::exists(fs::path(d) / "runs.csv")) continue;
    try {
      locks.push_back(std::make_unique<FolderLock>(d, "report"));
    } catch (const FolderBusy&) {
      throw;
    } catch (const std::runtime_error&) {
    }
  }
  return locks;
}

bool is_batch_or_run(const std::string& d) {
  return fs::exists(fs::path(d) / "runs.csv") || fs::exists(fs::path(d) / "summary.csv");
}

int refuse(const std::string& why) {
  std::fprintf(stderr, "battswarm report: %s\n", message_line(why).c_str());
  return 2;
}

// A report replaces only an earlier report: a file whose first line is a battswarm report's or
// study's title. "" when `file` may be written, else why not (a user's thesis.md given as -o).
std::string not_replaceable(const fs::path& file) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(file, ec);
  if (!fs::exists(st)) return "";
  if (!fs::is_regular_file(st)) return file.string() + ": exists and is not a file; give another -o FILE";
  if (analysis::is_report_file(file.string())) return "";
  return file.string() + ": exists and is not a battswarm report, so it is not replaced; give another -o FILE or remove it";
}

}  // namespace

int cmd_report(const Args& args) {
  std::vector<std::string> dirs;
  std::string out, analysis_file;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::printf("%s\n", kUsage);
      return 0;
    } else if (a == "-o") {
      if (i + 1 >= args.size() || args[i + 1].empty()) return bad("-o needs a file name");
      out = args[++i];
      if (const std::string why = dash_value_refusal(a, out, "a file name"); !why.empty()) return bad(why);
    } else if (a == "--analysis") {
      if (i + 1 >= args.size() || args[i + 1].empty()) return bad("--analysis needs a file name");
      if (!analysis_file.empty()) return bad("--analysis given twice");
      analysis_file = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return bad("unknown option '" + a + "'");
    } else {
      dirs.push_back(a);
    }
  }
  if (dirs.empty()) return bad("no folder given");
  for (size_t i = 0; i < dirs.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (fs::absolute(dirs[i]).lexically_normal() == fs::absolute(dirs[j]).lexically_normal())
        return bad("folder '" + dirs[i] + "' given twice");
  try {
    // one batch or run folder: its own report, in DIR/report.md or where -o says
    if (dirs.size() == 1 && (is_batch_or_run(dirs[0]) || !fs::is_directory(dirs[0]))) {
      const auto locks = lock_batches(dirs);
      const std::string file = out.empty() ? (fs::path(dirs[0]) / "report.md").string() : out;
      if (const std::string why = not_replaceable(file); !why.empty()) return refuse(why);
      std::printf("wrote %s\n", analysis::write_report_to(dirs[0], analysis_file, file).c_str());
      return 0;
    }
    if (!analysis_file.empty()) return bad("--analysis applies to one batch folder (a study reports each batch's own)");
    // a study: the batch folders given, or those inside the one folder given
    std::vector<std::string> batches = dirs;
    if (dirs.size() == 1 && !is_batch_or_run(dirs[0])) {
      batches = analysis::study_folders(dirs[0]);
      if (batches.empty())
        return bad(dirs[0] + ": neither a batch folder (runs.csv), a run folder (summary.csv), nor a folder of batch folders");
      if (out.empty()) out = (fs::path(dirs[0]) / "study.md").string();
    }
    if (out.empty()) {
      const fs::path parent = fs::absolute(batches[0]).lexically_normal().parent_path();
      for (const auto& b : batches)
        if (fs::absolute(b).lexically_normal().parent_path() != parent)
          return bad("the batch folders have different parents; say where the study goes with -o FILE");
      out = (parent / "study.md").string();
    }
    const auto locks = lock_batches(batches);
    for (const auto& b : batches)
      if (const std::string why = not_replaceable(fs::path(b) / "report.md"); !why.empty()) return refuse(why);
    if (const std::string why = not_replaceable(out); !why.empty()) return refuse(why);
    Progress progress("report", 2.0 * double(batches.size()), "steps");
    analysis::write_study_report(batches, out, [&](int done, int) { progress.update(done); });
    progress.finish(2.0 * double(batches.size()));
    for (const auto& b : batches) std::printf("wrote %s\n", (fs::path(b) / "report.md").c_str());
    std::printf("wrote %s\n", out.c_str());
    return 0;
  } catch (const analysis::InputError& e) {
    // bad data, not bad usage: the one located line, without the usage text
    std::fprintf(stderr, "battswarm report: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const analysis::OutputTaken& e) {  // a user's file appeared at -o while the report was made
    return refuse(e.what());
  } catch (const std::runtime_error& e) {  // the environment, or a folder being written (FolderBusy)
    std::fprintf(stderr, "battswarm report: %s\n", message_line(e.what()).c_str());
    return 1;
  }
}

}  // namespace battswarm
