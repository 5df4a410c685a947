// battswarm view RUN_DIR [-o FILE] [--stride S] [--window A:B] [--robots LIST] [--max-mb N],
// or view BATCH_DIR --where KEY=VALUE,... (exactly one finished run must match): one self-contained HTML page that replays a recorded run in a browser, offline (viewer/).
// Every input is checked before anything is written; the page is put in place in one rename, and
// replaces only an earlier page of view's own in RUN_DIR/view.html unless --force is given.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "analysis/csv.h"
#include "app/batch_select.h"
#include "app/commands.h"
#include "sim/config_yaml.h"
#include "sim/message_text.h"
#include "sim/trajectory.h"
#include "viewer/view_page.h"
#include "sim/count_text.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

int usage() {
  std::fprintf(stderr,
               "battswarm view: no run folder given (usage: battswarm view RUN_DIR | BATCH_DIR --where KEY=VALUE,... "
               "[-o FILE] [--force] [--stride S] [--window A:B] [--robots LIST] [--max-mb N])\n");
  return 2;
}

int refuse(const std::string& what) {
  std::fprintf(stderr, "battswarm view: %s\n", what.c_str());
  return 2;
}

// A finite number, all of `text`; false otherwise.
bool parse_number(const std::string& text, double& out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno == 0 && std::isfinite(out) && text.find_first_of("xXnN") == std::string::npos;
}

// "0-15,40" -> ids ascending; "" when well-formed, else what is wrong.
std::string parse_ids(const std::string& text, std::vector<int>& ids) {
  std::set<int> seen;
  size_t i = 0;
  const auto number = [&](long& v) {
    const size_t start = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == start || i - start > 6) return false;
    v = std::stol(text.substr(start, i - start));
    return true;
  };
  while (i < text.size() || seen.empty()) {
    long a = 0, b = 0;
    if (!number(a)) return "not a robot id";
    b = a;
    if (i < text.size() && text[i] == '-') {
      ++i;
      if (!number(b)) return "not a robot id after '-'";
      if (b < a) return "a range that goes down";
    }
    for (long v = a; v <= b; ++v) seen.insert(int(v));
    if (i == text.size()) break;
    if (text[i] != ',') return "unexpected '" + message_text(text.substr(i, 1)) + "'";
    ++i;
  }
  ids.assign(seen.begin(), seen.end());
  return "";
}

// "" when the page may be put at `file`, else why not: an existing file is replaced only with
// --force, or when it is the run folder's own view.html of an earlier view (never a symlink).
std::string not_replaceable(const fs::path& file, bool own_default, bool force) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(file, ec);
  if (force || !fs::exists(st)) return "";
  if (own_default && fs::is_regular_file(st)) {
    static const std::string head = "<!DOCTYPE html>\n<!-- battswarm view:";
    std::string got(head.size(), '\0');
    std::FILE* f = std::fopen(file.c_str(), "rb");
    const size_t n = f ? std::fread(got.data(), 1, got.size(), f) : 0;
    if (f) std::fclose(f);
    if (n == head.size() && got == head) return "";
  }
  return path_text(file.string()) + ": exists; view does not replace it (give -o another file, or --force)";
}

}  // namespace

int cmd_view(const Args& args) {
  if (args.empty()) return usage();
  std::string run_arg, out_arg, where;
  bool where_given = false, force = false;
  viewer::Options opt;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    const auto value = [&]() -> const std::string& { return args[++i]; };
    if (a == "-o" || a == "--out" || a == "--stride" || a == "--window" || a == "--robots" || a == "--max-mb" ||
        a == "--where") {
      if (!has_value) return refuse(a + ": missing value");
      const std::string& v = value();
      double x = 0;
      if (a == "--where") {
        where = v, where_given = true;
      } else if (a == "-o" || a == "--out") {
        if (v.empty()) return refuse(a + ": empty file name");
        out_arg = v;
      } else if (a == "--stride") {
        if (!parse_number(v, x) || x <= 0)
          return refuse("--stride: not a time step (got '" + message_text(v) + "', expected seconds > 0)");
        opt.stride_s = x;
      } else if (a == "--max-mb") {
        if (!parse_number(v, x) || x < 1 || x > 2000)
          return refuse("--max-mb: not a page size (got '" + message_text(v) + "', expected megabytes from 1 to 2000)");
        opt.max_bytes = size_t(x * 1e6);
      } else if (a == "--window") {
        const size_t colon = v.find(':');
        double from = 0, to = 0;
        if (colon == std::string::npos || !parse_number(v.substr(0, colon), from) ||
            !parse_number(v.substr(colon + 1), to) || from < 0 || to <= from)
          return refuse("--window: not a time window (got '" + message_text(v) + "', expected A:B seconds, 0 <= A < B)");
        opt.from_s = from, opt.to_s = to, opt.window_given = true;
      } else {
        if (const std::string why = parse_ids(v, opt.robots); !why.empty())
          return refuse("--robots: " + why + " (got '" + message_text(v) + "', expected ids and ranges such as 0-15,40)");
      }
    } else if (a == "--force") {
      force = true;
    } else if (!a.empty() && a[0] == '-') {
      return refuse("unknown option '" + message_text(a) +
                    "' (expected -o, --force, --stride, --window, --robots, --max-mb, --where; battswarm help view)" +
                    option_hint("view", a));
    } else if (run_arg.empty()) {
      run_arg = a;
    } else {
      return refuse("unexpected argument '" + message_text(a) + "' (expected one RUN_DIR)");
    }
  }
  if (run_arg.empty()) return usage();
  fs::path run_dir = run_arg;
  std::error_code ec;
  const bool batch = fs::exists(run_dir / "manifest.csv", ec) && !fs::exists(run_dir / "config.yaml", ec);
  if (batch && !where_given)
    return refuse(run_dir.string() + " is a batch folder: pick one of its runs with --where KEY=VALUE,... (or give a run folder, " +
                  (run_dir / "runs" / "<run_id>").string() + ")");
  if (!batch && where_given)
    return refuse("--where: " + run_dir.string() + " is not a batch folder (no manifest.csv; --where picks a run of a batch)");
  if (batch) {
    // exactly one finished run of the batch must match
    std::vector<SelectedRun> runs;
    int skipped = 0;
    try {
      runs = select_runs(run_dir, where, "view", &skipped);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    } catch (const std::runtime_error& e) {
      return refuse(e.what());
    }
    if (runs.size() != 1) {
      std::string ids;
      for (size_t i = 0; i < runs.size() && i < 3; ++i) ids += (i ? ", " : "") + runs[i].run_id;
      return refuse("--where " + message_text(where) + ": " + std::to_string(runs.size()) + " finished runs of " +
                    run_dir.string() + " match (expected exactly one" +
                    (runs.size() > 1 ? "; add keys: " + ids + (runs.size() > 3 ? ", ..." : "") : "") +
                    (skipped ? "; " + std::to_string(skipped) + " matching runs are not finished" : "") + ")");
    }
    run_dir = runs[0].dir;
  }
  const fs::path config_file = run_dir / "config.yaml";
  const fs::path traj_file = run_dir / "trajectory.bin";
  if (!fs::exists(config_file, ec))
    return refuse(config_file.string() + ": no such file (is " + run_dir.string() + " a run folder?)");
  if (!fs::exists(traj_file, ec))
    return refuse(traj_file.string() + ": no such file (record it with output.trajectory=true)");
  const fs::path out = out_arg.empty() ? run_dir / "view.html" : fs::path(out_arg);
  if (const std::string why = not_replaceable(out, out_arg.empty(), force); !why.empty()) return refuse(why + "; nothing written");

  RunConfig cfg;
  try {
    cfg = load_run_config(config_file.string());
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  opt.title = fs::absolute(run_dir, ec).lexically_normal().filename().string();
  if (opt.title.empty()) opt.title = fs::absolute(run_dir, ec).lexically_normal().parent_path().filename().string();

  viewer::Page page;
  try {
    page = viewer::build_page(run_dir, cfg, opt);
  } catch (const TrajectoryError& e) {
    return refuse(std::string(e.what()) + "; nothing written");
  } catch (const analysis::InputError& e) {
    return refuse(std::string(e.what()) + "; nothing written");
  } catch (const viewer::ViewError& e) {
    return refuse(std::string(e.what()) + "; nothing written");
  }
  // the inputs are good: only now does a build without three.js say so
  if (!viewer::available()) {
    std::fprintf(stderr,
                 "battswarm view: this battswarm was built without three.js (no npm or node at build time, or -DBATTSWARM_VIEWER=OFF): "
                 "install them (scripts/install-deps.sh) and build again, which runs npm ci into the build tree\n");
    return 1;
  }
  try {
    analysis::write_text_atomic(out.string(), page.html);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm view: %s\n", e.what());
    return 1;
  }
  for (const std::string& note : page.notes) std::fprintf(stderr, "battswarm view: %s: %s\n", out.c_str(), note.c_str());
  std::printf("%s: %.1f MB, %s, %d of %s (every %s s), three.js %s\n", out.c_str(),
              double(page.html.size()) / 1e6, count_text(page.robots, "robot").c_str(), page.samples,
              count_text(page.recorded_samples, "sample").c_str(),
              format_double(page.stride_s).c_str(), viewer::three_version());
  return 0;
}

}  // namespace battswarm
