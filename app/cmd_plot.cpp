// battswarm plot: figures of a batch or run folder (or of each batch in a folder of them), drawn by
// analysis/ from the recorded CSVs.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include <unistd.h>

#include "analysis/csv.h"
#include "analysis/figures.h"
#include "analysis/plot_any.h"
#include "analysis/study.h"
#include "app/commands.h"
#include "app/folder_lock.h"
#include "sim/message_text.h"

namespace battswarm {

namespace {

constexpr const char* kUsage =
    "usage: battswarm plot DIR [--figure NAME|all] [--format png,svg,pdf] [-o OUTDIR]  "
    "(batch: fig1 fig2 eta collected sensitivity fig1_fidelity; run: resources energy thresholds states; "
    "a folder of batch folders: each of them)\n"
    "       battswarm plot DIR --x KEY --y MEASURE [--by KEY] [--facet KEY] [--logx] [--logy] [-o OUTDIR]\n"
    "       battswarm plot DIR --figure gain --of METHOD --over METHOD --x KEY [--y MEASURE] [--by KEY] "
    "[--facet KEY] [--logx] [--logy] [-o OUTDIR]";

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
  std::string dir, figure = "all", out;
  bool out_given = false;
  analysis::MeasurePlot mp;
  analysis::GainPlot gp;
  gp.y.clear();
  std::vector<std::string> any_flags;  // --x ... given, for the checks below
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
    // --x KEY and its kin: each takes one value
    const std::pair<const char*, std::string*> keyed[] = {{"--x", &mp.x},     {"--y", &mp.y},
                                                          {"--by", &mp.by},   {"--facet", &mp.facet},
                                                          {"--of", &gp.of},   {"--over", &gp.over}};
    bool took = false;
    for (const auto& [flag, slot] : keyed) {
      const std::string f = flag;
      if (a == f || a.rfind(f + "=", 0) == 0) {
        if (!value(f, *slot)) return bad(f + " needs a value");
        any_flags.push_back(f);
        took = true;
      }
    }
    if (took) continue;
    if (a == "--logx" || a == "--logy") {
      (a == "--logx" ? mp.logx : mp.logy) = true;
      any_flags.push_back(a);
    } else if (a == "-o" || a == "--out" || a.rfind("--out=", 0) == 0) {
      if (!value(a == "-o" ? "-o" : "--out", out)) return bad(a + " needs a folder");
      if (const std::string why = dash_value_refusal(a == "-o" ? "-o" : "--out", out, "a folder"); !why.empty()) return bad(why);
      out_given = true;
    } else if (a == "--figure" || a.rfind("--figure=", 0) == 0) {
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
      return bad("unknown option '" + a + "'" + option_hint("plot", a));
    } else if (dir.empty()) {
      dir = a;
    } else {
      return bad("one folder only (got '" + dir + "' and '" + a + "')");
    }
  }
  if (dir.empty()) return bad("no folder given");
  const bool gain = figure == "gain";
  const bool any = !mp.x.empty() || !mp.y.empty() || gain;
  auto given = [&](const char* f) { return std::find(any_flags.begin(), any_flags.end(), f) != any_flags.end(); };
  if (!gain && (given("--of") || given("--over"))) return bad("--of and --over belong to --figure gain");
  if (any && !gain && figure != "all") return bad("--x and --y draw their own figure; leave out --figure " + figure);
  if (!any && !any_flags.empty()) return bad(any_flags[0] + " needs --x KEY and --y MEASURE (or --figure gain)");
  if (gain && (gp.of.empty() || gp.over.empty() || mp.x.empty()))
    return bad("--figure gain needs --of METHOD --over METHOD --x KEY");
  if (any && !gain && (mp.x.empty() || mp.y.empty())) return bad(mp.x.empty() ? "--y needs --x KEY" : "--x needs --y MEASURE");
  if (out_given && out.empty()) return bad("-o needs a folder");
  // -o OUTDIR: one plot writes it at a time, so that two plots' figure lists never lose each other's
  struct OutLock {
    std::unique_ptr<FolderLock> lock;
    std::string dir;  // set when this plot created OUTDIR: a plot that then fails leaves no folder
    bool ok = false;
    ~OutLock() {
      lock.reset();
      if (ok || dir.empty()) return;
      std::error_code ec;
      const std::filesystem::path f = std::filesystem::path(dir) / FolderLock::kFileName;
      if (std::filesystem::is_regular_file(std::filesystem::symlink_status(f, ec)) && std::filesystem::file_size(f, ec) == 0)
        std::filesystem::remove(f, ec);
      ::rmdir(dir.c_str());  // only an empty folder: nothing written is lost
    }
  } out_lock;
  try {
    if (out_given) {
      if (const std::string why = analysis::figures_dir_refusal(out); !why.empty()) {
        std::fprintf(stderr, "battswarm plot: %s\n", message_line(why).c_str());
        return 2;
      }
      std::error_code ec;
      if (!std::filesystem::exists(std::filesystem::symlink_status(out, ec))) out_lock.dir = out;
      std::filesystem::create_directories(out, ec);
      if (ec) throw std::runtime_error("cannot create " + path_text(out) + ": " + ec.message());
      try {
        out_lock.lock = std::make_unique<FolderLock>(out, "plot");
      } catch (const LockRefused& e) {
        std::fprintf(stderr, "battswarm plot: %s\n", message_line(e.what()).c_str());
        return 2;
      }
      // another plot may have written there before this one took the lock
      if (const std::string why = analysis::figures_dir_refusal(out); !why.empty()) {
        std::fprintf(stderr, "battswarm plot: %s\n", message_line(why).c_str());
        return 2;
      }
    }
    if (any) {
      // one batch folder's runs, drawn into DIR/figures or OUTDIR
      if (!std::filesystem::exists(std::filesystem::path(dir) / "runs.csv"))
        throw analysis::InputError(dir + ": --x and --figure gain draw a batch folder's runs (runs.csv), and " +
                                   dir + " has none");
      const std::unique_ptr<FolderLock> lock = out_given ? nullptr : lock_batch(dir);
      if (!out_given)
        if (const std::string why = analysis::figures_dir_refusal((std::filesystem::path(dir) / "figures").string(), true); !why.empty())
          throw analysis::InputError(why);
      analysis::PlotResult res;
      if (gain) {
        gp.x = mp.x;
        if (!mp.y.empty()) gp.y = mp.y;
        else gp.y = "eta_prime";
        gp.by = mp.by;
        gp.facet = mp.facet;
        gp.logx = mp.logx;
        gp.logy = mp.logy;
        res = analysis::plot_gain(dir, gp, formats, out);
      } else {
        res = analysis::plot_measure(dir, mp, formats, out);
      }
      for (const auto& n : res.notes) std::printf("note: %s\n", n.c_str());
      for (const auto& w : res.written) std::printf("wrote %s\n", w.c_str());
      out_lock.ok = true;
      return 0;
    }
    // a folder of batch folders (a study): each batch's figures
    std::vector<std::string> dirs = {dir};
    const bool own = std::filesystem::exists(std::filesystem::path(dir) / "runs.csv") ||
                     std::filesystem::exists(std::filesystem::path(dir) / "summary.csv");
    if (!own && std::filesystem::is_directory(dir) && !analysis::study_folders(dir).empty())
      dirs = analysis::study_folders(dir);
    if (out_given && dirs.size() > 1)
      throw analysis::InputError(dir + ": -o takes the figures of one batch or run folder, and " + dir +
                                 " holds " + std::to_string(dirs.size()) + " batches; plot each with its own -o");
    // every batch's figures folder is checked before any is written
    if (!out_given)
      for (const auto& d : dirs)
        if (const std::string why = analysis::figures_dir_refusal((std::filesystem::path(d) / "figures").string(), true); !why.empty())
          throw analysis::InputError(why);
    for (const auto& d : dirs) {
      const std::unique_ptr<FolderLock> lock = out_given ? nullptr : lock_batch(d);
      const analysis::PlotResult res = analysis::plot_dir(d, figure, formats, out);
      for (const auto& n : res.notes) std::printf("note: %s\n", n.c_str());
      for (const auto& w : res.written) std::printf("wrote %s\n", w.c_str());
    }
    out_lock.ok = true;
    return 0;
  } catch (const analysis::InputError& e) {
    // bad data, not bad usage: the one located line, without the usage text
    std::fprintf(stderr, "battswarm plot: %s\n", message_line(e.what()).c_str());
    return 2;
  } catch (const std::runtime_error& e) {  // the environment, or a folder being written (FolderBusy)
    std::fprintf(stderr, "battswarm plot: %s\n", message_line(e.what()).c_str());
    return 1;
  }
}

}  // namespace battswarm
