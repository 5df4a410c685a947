// battswarm plot: figures of a batch or run folder (or of each batch in a folder of them), drawn by
// analysis/ from the recorded CSVs.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "analysis/csv.h"
#include "analysis/figures.h"
#include "analysis/study.h"
#include "app/commands.h"
#include "app/folder_lock.h"

namespace battswarm {

namespace {

constexpr const char* kUsage =
    "usage: battswarm plot DIR [--figure NAME|all] [--format png,svg,pdf]  "
    "(batch: fig1 fig2 eta collected sensitivity fig1_fidelity; run: resources energy thresholds states; "
    "a folder of batch folders: each of them)";

int bad(const std::string& msg) {
  std::fprintf(stderr, "battswarm plot: %s (see battswarm plot --help)\n", msg.c_str());
  return 2;
}

// Locks a batch folder (runs.csv) that the plot writes into: one battswarm writes a batch folder at
// a time (a batch resuming there, another plot or report). A folder that cannot take the lock file
// cannot take the figures either, and that write fails with its own message after the data is checked.
std::unique_ptr<FolderLock> lock_batch(const std::string& d) {
  if (!std::filesystem::exists(std::filesystem::path(d) / "runs.csv")) return nullptr;
  try {
    return std::make_unique<FolderLock>(d, "plot");
  } catch (const FolderBusy&) {
    throw;
  } catch (const std::runtime_error&) {
    return nullptr;
  }
}

}  // namespace

int cmd_plot(const Args& args) {
  std::string dir, figure = "all";
  std::vector<std::string> formats = analysis::figure_formats();
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const std::string& flag, std::string& out) {
      if (a == flag) {
        if (i + 1 >= args.size()) return false;
        out = args[++i];
      } else {
        out = a.substr(flag.size() + 1);
      }
      return !out.empty();
    };
    std::string v;
    if (a == "--figure" || a.rfind("--figure=", 0) == 0) {
      if (!value("--figure", figure)) return bad("--figure needs a name");
    } else if (a == "--format" || a.rfind("--format=", 0) == 0) {
      if (!value("--format", v)) return bad("--format needs a list, e.g. png,svg");
      formats.clear();
      std::stringstream ss(v);
      for (std::string f; std::getline(ss, f, ',');) formats.push_back(f);
    } else if (a == "-h" || a == "--help") {
      std::printf("%s\n", kUsage);
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return bad("unknown option '" + a + "'");
    } else if (dir.empty()) {
      dir = a;
    } else {
      return bad("one folder only (got '" + dir + "' and '" + a + "')");
    }
  }
  if (dir.empty()) return bad("no folder given");
  try {
    // a folder of batch folders (a study): each batch's figures
    std::vector<std::string> dirs = {dir};
    const bool own = std::filesystem::exists(std::filesystem::path(dir) / "runs.csv") ||
                     std::filesystem::exists(std::filesystem::path(dir) / "summary.csv");
    if (!own && std::filesystem::is_directory(dir) && !analysis::study_folders(dir).empty())
      dirs = analysis::study_folders(dir);
    for (const auto& d : dirs) {
      const std::unique_ptr<FolderLock> lock = lock_batch(d);
      const analysis::PlotResult res = analysis::plot_dir(d, figure, formats);
      for (const auto& n : res.notes) std::printf("note: %s\n", n.c_str());
      for (const auto& w : res.written) std::printf("wrote %s\n", w.c_str());
    }
    return 0;
  } catch (const analysis::InputError& e) {
    // bad data, not bad usage: the one located line, without the usage text
    std::fprintf(stderr, "battswarm plot: %s\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {  // the environment, or a folder being written (FolderBusy)
    std::fprintf(stderr, "battswarm plot: %s\n", e.what());
    return 1;
  }
}

}  // namespace battswarm
