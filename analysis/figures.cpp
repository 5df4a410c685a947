// Figures from recorded files: batch figures from runs.csv's per-point statistics, run figures
// from timeseries.csv and rounds.csv. Every figure's data is written beside it as CSV.
#include "analysis/figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "analysis/csv.h"
#include "analysis/data.h"
#include "analysis/factors.h"
#include "analysis/proportion.h"
#include "analysis/sensitivity.h"
#include "sim/message_text.h"
#include "sim/state_palette.h"
#include "sim/count_text.h"

namespace battswarm::analysis {

namespace fs = std::filesystem;
namespace oi = okabe_ito;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxThresholdRobots = 4;  // more robots' own steps tangle: their median and quartiles instead

using Figure = FigureData;

}  // namespace

void emit_figure(const FigureData& given, const std::string& dir, const std::string& out_dir,
                 const std::string& name, const std::vector<std::string>& formats, PlotResult& res) {
  const fs::path out = out_dir.empty() ? fs::path(dir) / "figures" : fs::path(out_dir);
  fs::create_directories(out);
  const std::string base = (out / name).string();
  FigureData fig = given;
  fig.chart = single_level_layout(fig.chart);
  for (auto& p : fig.panels) p = single_level_layout(p);
  int series = 0, legend = 0;
  std::string where;
  if (fig.panels.empty()) {
    where = legend_place_name(render_chart(fig.chart, base, formats));
    series = int(fig.chart.series.size());
    for (const auto& s : fig.chart.series) legend += !s.label.empty();
  } else {
    render_panels(fig.panels, fig.columns, base, formats);
    where = "above the panels";
    std::set<std::string> labels;  // one shared entry per label
    for (const auto& p : fig.panels) {
      series += int(p.series.size());
      for (const auto& s : p.series)
        if (!s.label.empty()) labels.insert(s.label);
    }
    legend = int(labels.size());
  }
  std::vector<std::string> files;
  for (const auto& f : formats) files.push_back(base + "." + f);
  write_csv(base + ".csv", fig.csv_header, fig.csv_rows);
  files.push_back(base + ".csv");
  // listed as each figure is done, so a later failure leaves a folder the next plot still takes
  record_figures(out.string(), files);
  res.written.insert(res.written.end(), files.begin(), files.end());
  res.series_drawn += series;
  res.legend_entries += legend;
  res.notes.push_back(name + ": " + count_text(series, "series", "series") +
                      (fig.panels.empty() ? "" : " in " + count_text(long(fig.panels.size()), "panel")) + ", legend " +
                      where);
}

std::string figures_dir_refusal(const std::string& out_dir, bool default_folder) {
  std::string bare = out_dir;  // "link/" would make lstat follow the link
  while (bare.size() > 1 && bare.back() == '/') bare.pop_back();
  const fs::path out(bare);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(out, ec);
  if (!fs::exists(st) && !fs::is_symlink(st)) return "";
  if (fs::is_symlink(st))  // a dangling one too: the figures would be written wherever it points
    return out_dir + (default_folder ? ": is a symlink, and plot does not write its figures through one; remove it, or give -o DIR"
                                     : ": is a symlink, and plot does not write its figures through one; give the folder itself");
  if (!fs::is_directory(st))
    return out_dir + (default_folder ? ": exists and is not a folder; remove it, or give -o DIR" : ": exists and is not a folder; give another -o DIR");
  const std::set<std::string> ours = figures_list(out_dir);
  // sorted, so the foreign file named is the same on every machine
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(out, ec)) entries.push_back(e.path());
  if (ec) return out_dir + ": cannot list it (" + ec.message() + ")";
  std::sort(entries.begin(), entries.end());
  for (const auto& p : entries) {
    const std::string n = p.filename().string();
    if (n == kFiguresListName) continue;
    // the lock `plot -o` holds there (a link or a user's text is refused by the lock itself)
    if (n == ".battswarm.lock" && fs::is_regular_file(fs::symlink_status(p, ec))) continue;
    // only what an earlier plot listed is its own, in DIR/figures as in -o: a figure-named file
    // there without a list (made by hand, or by a version before the list) is the user's
    if (!fs::is_regular_file(fs::symlink_status(p, ec)) || !ours.count(n))
      return out_dir + ": holds " + p.string() +
             (default_folder ? ", which plot does not write; DIR/figures holds only the figures an earlier plot listed "
                               "(plot never writes beside a user's file), so move it, or give -o DIR"
                             : ", which no earlier battswarm plot wrote; -o writes into a new or empty folder or one of "
                               "earlier battswarm figures (it never replaces a user's file), so give another -o DIR");
  }
  return "";
}

std::set<std::string> figures_list(const std::string& out_dir) {
  const fs::path list = fs::path(out_dir) / kFiguresListName;
  std::error_code ec;
  std::set<std::string> names;
  if (!fs::is_regular_file(fs::symlink_status(list, ec))) return names;
  const std::string text = read_text_bounded(list.string(), kMaxProvenanceBytes);
  size_t from = 0;
  while (from < text.size()) {
    const size_t end = std::min(text.find('\n', from), text.size());
    if (end > from) names.insert(text.substr(from, end - from));
    from = end + 1;
  }
  return names;
}

void record_figures(const std::string& out_dir, const std::vector<std::string>& written) {
  std::set<std::string> names = figures_list(out_dir);
  for (const auto& w : written) names.insert(fs::path(w).filename().string());
  std::string out;
  for (const auto& n : names) out += n + "\n";
  write_text_atomic((fs::path(out_dir) / kFiguresListName).string(), out);
}

namespace {

// ---- batch figures ----

struct BatchFigureSpec {
  std::string name;
  std::vector<std::string> methods;  // empty: every method in the data
  std::string measure;
  double scale = 1;                  // divides the measure
  std::string ylabel;
  bool fidelity_overlay = false;     // one series per fidelity, planar dashed (fig1_fidelity)
};

const std::vector<BatchFigureSpec>& batch_specs() {
  static const std::vector<BatchFigureSpec> specs = {
      {"fig1", {"well", "ill", "null", "baseline"}, "eta_prime", 1, "η′ (resources / battery)", false},
      {"fig2", {"labella", "labella+null", "liu", "liu+null"}, "eta_prime", 1, "η′ (resources / battery)", false},
      {"eta", {}, "eta", 1, "η (resources / s)", false},
      {"collected", {}, "completion", 1, "completion (r / resources that existed)", false},
      {"fig1_fidelity", {"well", "ill", "null", "baseline"}, "eta_prime", 1, "η′ (resources / battery)", true},
  };
  return specs;
}

std::optional<Figure> batch_figure(const BatchFigureSpec& given, const BatchData& batch,
                                   const std::vector<Group>& groups, std::vector<std::string>& notes) {
  BatchFigureSpec spec = given;
  if (spec.measure == "completion" && !batch.has_resources_existed) {
    // an older runs.csv: the resources that existed are unknown, and dividing by a constant would guess
    notes.push_back(spec.name + ": " + (fs::path(batch.dir) / "runs.csv").string() +
                    " has no resources_existed column (an older batch), so completion is unknown; drawing r "
                    "(resources collected) instead");
    spec.measure = "resources_collected";
    spec.ylabel = "resources collected";
  }
  std::set<std::string> present;
  for (const auto& g : groups)
    if (g.n_ok > 0) present.insert(g.key.method);
  std::vector<std::string> methods = spec.methods;
  if (methods.empty()) {
    methods.assign(present.begin(), present.end());
    std::sort(methods.begin(), methods.end(), [](const std::string& a, const std::string& b) {
      return method_rank(a) != method_rank(b) ? method_rank(a) < method_rank(b) : a < b;
    });
  }
  std::vector<std::string> absent, used;
  for (const auto& m : methods) (present.count(m) ? used : absent).push_back(m);
  if (used.empty()) {
    std::string list;
    for (const auto& m : methods) list += (list.empty() ? "" : ", ") + m;
    notes.push_back(spec.name + ": skipped, none of its methods (" + list + ") has ok runs in the data");
    return std::nullopt;
  }
  if (!absent.empty()) {
    std::string list;
    for (const auto& m : absent) list += (list.empty() ? "" : ", ") + m;
    notes.push_back(spec.name + ": methods absent from the data: " + list);
  }
  Figure fig;
  fig.chart.xlabel = "swarm size (robots)";
  fig.chart.ylabel = spec.ylabel;
  fig.chart.log2x = true;
  fig.csv_header = {"method"};
  for (const auto& k : batch.extra_keys) fig.csv_header.push_back(k);
  for (const char* h : {"swarm_size", "n", "n_failed", "n_missing", "mean", "ci95_low", "ci95_high",
                        "std", "median", "q1", "q3"})
    fig.csv_header.push_back(h);
  // one series per (method, extra-key values), in method order
  std::vector<std::pair<std::string, std::vector<std::string>>> keys;
  for (const auto& m : used)
    for (const auto& g : groups)
      if (g.key.method == m && std::find(keys.begin(), keys.end(), std::make_pair(m, g.key.extra)) == keys.end())
        keys.push_back({m, g.key.extra});
  const int k = int(keys.size());
  // a zip's keys move together: its first key names the series alone
  std::vector<bool> named(batch.extra_keys.size(), true);
  for (const auto& f : batch_factors(batch))
    for (size_t j = 1; j < f.columns.size(); ++j) named[f.columns[j]] = false;
  const auto extras_of = [&](const std::vector<std::string>& values, size_t skip) {
    std::vector<std::string> ks, vs;
    for (size_t c = 0; c < batch.extra_keys.size(); ++c)
      if (named[c] && c != skip) ks.push_back(batch.extra_keys[c]), vs.push_back(values[c]);
    return extras_label(ks, vs);
  };
  std::map<std::string, int> nth_of_method;
  const auto fid = std::find(batch.extra_keys.begin(), batch.extra_keys.end(), kFidelityKey);
  const size_t fid_col = size_t(fid - batch.extra_keys.begin());
  for (int i = 0; i < k; ++i) {
    const auto& [m, extra] = keys[size_t(i)];
    Series s;
    s.label = method_label(m);
    s.color = method_color(m);
    s.markers = true;
    s.width = 1.1;
    style_series(s, i);
    // fig2 pairs each method with its +null by colour, and tells them apart by dash
    if (spec.name == "fig2") s.line_style = method_dashed(m) ? 1 : 0;
    if (spec.fidelity_overlay) {
      // the fidelity by dash (planar dashed, full solid), other swept keys in brackets
      const std::string ex = extras_of(extra, fid_col);
      s.label += ", " + extra[fid_col] + (ex.empty() ? "" : " (" + ex + ")");
      s.line_style = extra[fid_col] == "planar" ? 1 : 0;
    } else {
      const std::string ex = extras_of(extra, batch.extra_keys.size());
      if (!ex.empty()) s.label += " (" + ex + ")";
      // repeated methods (other swept keys) fade so that they stay apart
      s.alpha = std::max(0.35, 1.0 - 0.3 * nth_of_method[m]++);
    }
    s.x_dodge = dodge_offset(i, k, 0.06, 0.24);  // 8 series span a quarter octave at most
    for (const auto& g : groups) {
      if (g.key.method != m || g.key.extra != extra) continue;
      Stats st = g.stats.at(spec.measure);
      if (is_proportion(spec.measure)) {
        const Interval ci = proportion_ci(g.samples.at(spec.measure).values);  // inside [0, 1]
        st.ci_low = ci.low;
        st.ci_high = ci.high;
      }
      const double sc = spec.scale;
      s.x.push_back(double(g.key.swarm_size));
      s.y.push_back(g.n_ok && st.n ? st.mean / sc : kNaN);
      s.lo.push_back(st.ci_low / sc);
      s.hi.push_back(st.ci_high / sc);
      std::vector<std::string> row = {m};
      for (const auto& e : extra) row.push_back(e);
      for (double v : {double(g.key.swarm_size), double(g.n_ok), double(g.n_failed), double(g.n_missing),
                       st.mean / sc, st.ci_low / sc, st.ci_high / sc, st.std / sc, st.median / sc,
                       st.q1 / sc, st.q3 / sc})
        row.push_back(fmt_num(v));
      fig.csv_rows.push_back(std::move(row));
    }
    if (std::none_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v); })) {
      notes.push_back(spec.name + ": no ok runs for " + s.label + ", not drawn");
      continue;
    }
    fig.chart.series.push_back(std::move(s));
  }
  return fig;
}

// every method's gain over the baseline against the factor's level, one panel per swarm size
std::optional<Figure> sensitivity_figure(const BatchData& batch, const std::vector<Group>& groups,
                                         std::vector<std::string>& notes) {
  const Factor f = sensitivity_factor(batch);
  const std::vector<Gain> gains = gains_over_baseline(groups, f);
  if (gains.empty()) {
    notes.push_back("sensitivity: skipped, no (level, size) has both the baseline and another method with ok runs");
    return std::nullopt;
  }
  std::vector<std::string> methods;
  std::set<long long> sizes;
  for (const auto& g : gains) {
    if (std::find(methods.begin(), methods.end(), g.method) == methods.end()) methods.push_back(g.method);
    sizes.insert(g.size);
  }
  Figure fig;
  fig.csv_header = {"method"};
  for (const auto& key : f.keys) fig.csv_header.push_back(key);
  for (const char* h : {"swarm_size", "n", "n_baseline", "gain", "ci95_low", "ci95_high", "p_welch", "p_holm"})
    fig.csv_header.push_back(h);
  double lo = 1, hi = 1;  // the shared y window always shows "no gain"
  for (long long size : sizes) {
    Chart c;
    c.title = count_text(size, "robot");
    c.xlabel = f.name();
    c.ylabel = "gain over baseline (η′ ratio)";
    c.xcategories = f.levels;
    c.hlines = {1};  // no gain (a line at the paper's 2x would stretch every other batch's axis to 2)
    const int k = int(methods.size());
    for (int i = 0; i < k; ++i) {
      Series s;
      s.label = method_label(methods[size_t(i)]);
      s.color = method_color(methods[size_t(i)]);
      s.markers = true;
      s.width = 1.1;
      style_series(s, i);
      s.x_dodge = dodge_offset(i, k, 0.12, 0.4);  // within 0.4 of a category's width
      for (size_t level = 0; level < f.levels.size(); ++level) {
        s.x.push_back(double(level));
        s.y.push_back(kNaN);
        s.lo.push_back(kNaN);
        s.hi.push_back(kNaN);
      }
      for (const auto& g : gains) {
        if (g.method != methods[size_t(i)] || g.size != size) continue;
        const size_t at = size_t(g.level);
        s.y[at] = g.c.ratio;
        s.lo[at] = g.c.ratio_ci.low;
        s.hi[at] = g.c.ratio_ci.high;
        for (double v : {g.c.ratio, g.c.ratio_ci.low, g.c.ratio_ci.high})
          if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
      if (std::any_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v); })) c.series.push_back(std::move(s));
    }
    fig.panels.push_back(std::move(c));
  }
  for (auto& p : fig.panels) {
    p.y_min = 0;
    p.y_max = hi;
  }
  (void)lo;
  for (const auto& g : gains) {
    std::vector<std::string> row = {g.method};
    for (size_t col : f.columns) row.push_back(g.point->key.extra[col]);
    for (double v : {double(g.size), double(g.c.a.n), double(g.c.b.n), g.c.ratio, g.c.ratio_ci.low, g.c.ratio_ci.high,
                     g.c.welch.p, g.c.p_holm})
      row.push_back(fmt_num(v));
    fig.csv_rows.push_back(std::move(row));
  }
  return fig;
}

// ---- run figures ----

// timeseries.csv with every cell of its columns a finite number, ticks counts, and neither tick
// nor time_s going back from row to row (one row per simulated second, in time order)
CsvTable read_timeseries(const std::string& path) {
  CsvTable ts = CsvTable::read(path);
  const std::vector<std::string> cols = {"tick", "time_s", "searching", "collecting", "retreating", "charging",
                                         "resting", "retired", "lost", "resources_collected", "energy_in",
                                         "energy_used", "energy_left"};
  ts.require(cols);
  for (const auto& name : cols)
    for (size_t r = 0, c = ts.col(name); r < ts.rows(); ++r) ts.num(r, c);
  const size_t tick = ts.col("tick");
  for (size_t r = 0; r < ts.rows(); ++r) ts.id(r, tick);
  ts.require_ascending(tick);
  ts.require_ascending(ts.col("time_s"));
  return ts;
}

// rounds.csv with the columns the thresholds figure reads checked in every robot's rows (not only
// the ones drawn): finite numbers, robot and round ids, and no round that returns before it leaves
CsvTable read_rounds(const std::string& path) {
  CsvTable rd = CsvTable::read(path);
  const std::vector<std::string> cols = {"robot", "round", "t_leave_s", "t_return_s", "EL_before", "C_before",
                                         "EL_after", "EU_after"};
  rd.require(cols);
  for (const auto& name : cols)
    for (size_t r = 0, c = rd.col(name); r < rd.rows(); ++r) rd.num(r, c);
  const size_t c_robot = rd.col("robot"), c_round = rd.col("round"), c_leave = rd.col("t_leave_s"),
               c_ret = rd.col("t_return_s");
  for (size_t r = 0; r < rd.rows(); ++r) {
    rd.id(r, c_robot);
    rd.id(r, c_round);
    if (rd.num(r, c_ret) < rd.num(r, c_leave))
      throw InputError(rd.where(r, c_ret) + ": " + message_text(rd.str(r, c_ret)) + " is before t_leave_s " +
                       message_text(rd.str(r, c_leave)) + " (time must not go backwards)");
  }
  return rd;
}

Figure resources_figure(const CsvTable& ts) {
  Figure fig;
  fig.chart.xlabel = "time (s)";
  fig.chart.ylabel = "resources collected";
  Series s;
  s.label = "collected";
  s.color = oi::kBlue;
  s.width = 1.2;
  const size_t t = ts.col("time_s"), r = ts.col("resources_collected");
  fig.csv_header = {"time_s", "resources_collected"};
  for (size_t i = 0; i < ts.rows(); ++i) {
    s.x.push_back(ts.num(i, t));
    s.y.push_back(ts.num(i, r));
    fig.csv_rows.push_back({ts.str(i, t), ts.str(i, r)});
  }
  fig.chart.series.push_back(std::move(s));
  return fig;
}

Figure energy_figure(const CsvTable& ts) {
  Figure fig;
  fig.chart.xlabel = "time (s)";
  fig.chart.ylabel = "swarm energy (batteries)";
  const std::vector<std::pair<std::string, std::pair<std::string, Rgb>>> cols = {
      {"energy_in", {"put in", oi::kBlue}},
      {"energy_used", {"used", oi::kVermillion}},
      {"energy_left", {"left", oi::kGreen}}};
  fig.csv_header = {"time_s"};
  const size_t t = ts.col("time_s");
  std::vector<size_t> idx;
  for (const auto& [col, style] : cols) {
    idx.push_back(ts.col(col));
    fig.csv_header.push_back(col);
    Series s;
    s.label = style.first;
    s.color = style.second;
    s.width = 1.2;
    fig.chart.series.push_back(s);
  }
  for (size_t i = 0; i < ts.rows(); ++i) {
    std::vector<std::string> row = {ts.str(i, t)};
    for (size_t k = 0; k < idx.size(); ++k) {
      fig.chart.series[k].x.push_back(ts.num(i, t));
      fig.chart.series[k].y.push_back(ts.num(i, idx[k]));
      row.push_back(ts.str(i, idx[k]));
    }
    fig.csv_rows.push_back(std::move(row));
  }
  return fig;
}

// a robot's threshold as a step function: the value at time t is the last y at or before t
double step_at(const Series& s, double t) {
  const auto it = std::upper_bound(s.x.begin(), s.x.end(), t);
  return it == s.x.begin() ? kNaN : s.y[size_t(it - s.x.begin()) - 1];
}

// the median and quartiles over robots at each time of `grid` (robots not yet started left out)
void summarise(const std::vector<Series>& robots, const std::vector<double>& grid, Series& median) {
  for (double t : grid) {
    std::vector<double> v;
    for (const auto& r : robots)
      if (const double y = step_at(r, t); std::isfinite(y)) v.push_back(y);
    std::sort(v.begin(), v.end());
    median.x.push_back(t);
    median.y.push_back(v.empty() ? kNaN : quantile7(v, 0.5));
    median.lo.push_back(v.empty() ? kNaN : quantile7(v, 0.25));
    median.hi.push_back(v.empty() ? kNaN : quantile7(v, 0.75));
  }
}

// t_end: the run's length (s), to which each robot's last thresholds are held; NaN if unknown
std::optional<Figure> thresholds_figure(const CsvTable& rd, double t_end, std::vector<std::string>& notes) {
  if (rd.rows() == 0) {
    notes.push_back("thresholds: skipped, " + rd.path() + " has no rounds");
    return std::nullopt;
  }
  const size_t c_robot = rd.col("robot"), c_round = rd.col("round"), c_leave = rd.col("t_leave_s"),
               c_ret = rd.col("t_return_s"), c_elb = rd.col("EL_before"), c_cb = rd.col("C_before"),
               c_ela = rd.col("EL_after"), c_eua = rd.col("EU_after");
  // rounds per robot, in round order
  std::map<uint64_t, std::vector<size_t>> by_robot;
  for (size_t i = 0; i < rd.rows(); ++i) by_robot[rd.id(i, c_robot)].push_back(i);
  Figure fig;
  fig.chart.xlabel = "time (s)";
  fig.chart.ylabel = "threshold (battery)";
  std::vector<Series> lows, ups;
  std::vector<uint64_t> ids;
  std::vector<std::vector<std::string>> robot_rows;
  for (auto& [robot, rows] : by_robot) {
    std::sort(rows.begin(), rows.end(), [&](size_t a, size_t b) { return rd.id(a, c_round) < rd.id(b, c_round); });
    Series lo, up;
    lo.color = oi::kBlue;
    up.color = oi::kVermillion;
    up.dashed = true;
    lo.step = up.step = true;
    lo.width = up.width = 0.8;
    lo.alpha = up.alpha = 0.8;
    // start from the thresholds the robot left with in its first round
    const size_t first = rows.front();
    const double el0 = rd.num(first, c_elb);
    lo.x.push_back(rd.num(first, c_leave));
    lo.y.push_back(el0);
    up.x.push_back(rd.num(first, c_leave));
    up.y.push_back(el0 + rd.num(first, c_cb));
    for (size_t r : rows) {
      lo.x.push_back(rd.num(r, c_ret));
      lo.y.push_back(rd.num(r, c_ela));
      up.x.push_back(rd.num(r, c_ret));
      up.y.push_back(rd.num(r, c_eua));
      robot_rows.push_back({rd.str(r, c_robot), rd.str(r, c_round), rd.str(r, c_ret), rd.str(r, c_ela), rd.str(r, c_eua)});
    }
    if (t_end > lo.x.back()) {
      lo.x.push_back(t_end);
      lo.y.push_back(lo.y.back());
      up.x.push_back(t_end);
      up.y.push_back(up.y.back());
    }
    ids.push_back(robot);
    lows.push_back(std::move(lo));
    ups.push_back(std::move(up));
  }
  if (int(ids.size()) <= kMaxThresholdRobots) {
    // a few robots: each one's own steps
    fig.csv_header = {"robot", "round", "t_return_s", "EL_after", "EU_after"};
    fig.csv_rows = std::move(robot_rows);
    lows.front().label = "E^L (retreat)";
    ups.front().label = "E^U (charge to)";
    for (auto& s : lows) fig.chart.series.push_back(std::move(s));
    for (auto& s : ups) fig.chart.series.push_back(std::move(s));
    return fig;
  }
  // many robots: the median over robots with its interquartile band, and three robots drawn thin
  std::set<double> times;
  for (const auto& s : lows) times.insert(s.x.begin(), s.x.end());
  const std::vector<double> grid(times.begin(), times.end());
  Series med_lo, med_up;
  med_lo.label = "E^L (retreat), median and quartiles";
  med_up.label = "E^U (charge to), median and quartiles";
  med_lo.color = oi::kBlue;
  med_up.color = oi::kVermillion;
  med_up.dashed = true;
  for (Series* m : {&med_lo, &med_up}) {
    m->step = m->band = true;
    m->width = 1.2;
  }
  summarise(lows, grid, med_lo);
  summarise(ups, grid, med_up);
  const size_t picks[] = {0, ids.size() / 2, ids.size() - 1};  // the lowest, a middle and the highest id
  std::string picked;
  for (size_t k : picks) picked += (picked.empty() ? "" : ", ") + std::to_string(ids[k]);
  notes.push_back("thresholds: " + count_text(long(ids.size()), "robot") + " as the median and quartiles, robots " +
                  picked + " drawn thin");
  fig.chart.series.push_back(med_lo);
  fig.chart.series.push_back(med_up);
  for (size_t k : picks) {
    for (Series* s : {&lows[k], &ups[k]}) {
      s->color = oi::kGrey;
      s->width = 0.5;
      s->alpha = 1;
    }
    if (k == picks[0]) lows[k].label = "robots " + picked;
    fig.chart.series.push_back(lows[k]);
    fig.chart.series.push_back(ups[k]);
  }
  fig.csv_header = {"time_s", "EL_median", "EL_q1", "EL_q3", "EU_median", "EU_q1", "EU_q3"};
  for (size_t i = 0; i < grid.size(); ++i)
    fig.csv_rows.push_back({fmt_num(grid[i]), fmt_num(med_lo.y[i]), fmt_num(med_lo.lo[i]), fmt_num(med_lo.hi[i]),
                            fmt_num(med_up.y[i]), fmt_num(med_up.lo[i]), fmt_num(med_up.hi[i])});
  return fig;
}

std::optional<Figure> states_figure(const CsvTable& ts, std::vector<std::string>& notes) {
  // the one palette (sim/state_palette.h), as the video's LEDs and the viewer show the states
  std::vector<std::pair<std::string, Rgb>> states;
  for (int k = 0; k < kNumStates; ++k) {
    const Srgb8 c = kStateColors[size_t(k)];
    states.push_back({state_name(RobotState(k)), Rgb{c.r / 255.0, c.g / 255.0, c.b / 255.0}});
  }
  Figure fig;
  fig.chart.xlabel = "time (s)";
  fig.chart.ylabel = "robots";
  fig.chart.stacked = true;
  const size_t t = ts.col("time_s");
  fig.csv_header = {"time_s"};
  std::vector<size_t> idx;
  for (const auto& [name, color] : states) {
    const size_t c = ts.col(name);
    idx.push_back(c);
    fig.csv_header.push_back(name);
    double any = 0;
    for (size_t i = 0; i < ts.rows(); ++i) any = std::max(any, ts.num(i, c));
    if (any <= 0) continue;  // a state no robot ever took would only add a legend entry
    Series s;
    s.label = name;
    s.color = color;
    s.width = 0.5;
    for (size_t i = 0; i < ts.rows(); ++i) {
      s.x.push_back(ts.num(i, t));
      s.y.push_back(ts.num(i, c));
    }
    fig.chart.series.push_back(std::move(s));
  }
  for (size_t i = 0; i < ts.rows(); ++i) {
    std::vector<std::string> row = {ts.str(i, t)};
    for (size_t c : idx) row.push_back(ts.str(i, c));
    fig.csv_rows.push_back(std::move(row));
  }
  if (fig.chart.series.empty()) {
    notes.push_back("states: skipped, " + ts.path() + " has no robots in any state");
    return std::nullopt;
  }
  return fig;
}

std::string join_names(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

std::string method_label(const std::string& m) {
  static const std::map<std::string, std::string> names = {
      {"baseline", "baseline"},     {"well", "Well-informed"},       {"ill", "Ill-informed"},
      {"null", "Null-informed"},    {"labella", "Labella"},          {"liu", "Liu"},
      {"labella+null", "Labella + Null"}, {"liu+null", "Liu + Null"}, {"random_walk", "random walk"}};
  const auto it = names.find(m);
  return it == names.end() ? m : it->second;
}

Rgb method_color(const std::string& m) {
  static const std::map<std::string, Rgb> colors = {
      {"baseline", oi::kBlack},    {"well", oi::kOrange},        {"ill", oi::kSkyBlue},
      {"null", oi::kGreen},        {"labella", oi::kBlue},       {"labella+null", oi::kBlue},
      {"liu", oi::kVermillion},    {"liu+null", oi::kVermillion}, {"random_walk", oi::kPurple}};
  const auto it = colors.find(m);
  return it == colors.end() ? oi::kGrey : it->second;
}

bool method_dashed(const std::string& m) { return m == "labella" || m == "liu"; }

DirKind detect_dir(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir + ": no such folder");
  if (fs::exists(fs::path(dir) / "runs.csv")) return DirKind::Batch;
  if (fs::exists(fs::path(dir) / "summary.csv")) return DirKind::Run;
  throw InputError(dir + ": neither a batch folder (runs.csv) nor a run folder (summary.csv)");
}

const std::vector<std::string>& figure_names(DirKind kind) {
  static const std::vector<std::string> batch = {"fig1", "fig2", "eta", "collected", "sensitivity", "fig1_fidelity"};
  static const std::vector<std::string> run = {"resources", "energy", "thresholds", "states"};
  return kind == DirKind::Batch ? batch : run;
}

void check_formats(const std::vector<std::string>& formats) {
  if (formats.empty()) throw InputError("no figure format given; choose from " + join_names(figure_formats()));
  for (const auto& f : formats)
    if (std::find(figure_formats().begin(), figure_formats().end(), f) == figure_formats().end())
      throw InputError("unknown figure format '" + f + "'; choose from " + join_names(figure_formats()));
}

const std::vector<std::string>& figure_formats() {
  static const std::vector<std::string> f = {"png", "svg", "pdf"};
  return f;
}

PlotResult plot_dir(const std::string& dir, const std::string& figure, const std::vector<std::string>& formats,
                    const std::string& out_dir) {
  const DirKind kind = detect_dir(dir);
  const auto& names = figure_names(kind);
  const char* kind_name = kind == DirKind::Batch ? "a batch folder" : "a run folder";
  if (figure != "all" && std::find(names.begin(), names.end(), figure) == names.end())
    throw InputError("unknown figure '" + figure + "' for " + kind_name + " (" + dir + "); choose from " +
                     join_names(names) + ", all");
  check_formats(formats);
  auto wanted = [&](const std::string& n) { return figure == "all" || figure == n; };
  PlotResult res;
  if (kind == DirKind::Batch) {
    const BatchData batch = load_batch(dir);
    const std::vector<Group> groups = aggregate(batch);
    for (const auto& spec : batch_specs()) {
      if (!wanted(spec.name)) continue;
      if (spec.fidelity_overlay) {
        // only for a batch that sweeps the fidelity over two or more values
        const auto fs = batch_factors(batch);
        const bool sweeps = std::any_of(fs.begin(), fs.end(), [](const Factor& f) {
          return std::find(f.keys.begin(), f.keys.end(), kFidelityKey) != f.keys.end();
        });
        if (!sweeps) {
          const std::string why = spec.name + ": " + dir + " does not sweep " + kFidelityKey +
                                  " over two or more values; the figure overlays the fidelities";
          if (figure == spec.name) throw InputError(why);
          res.notes.push_back(why + " (not drawn)");
          continue;
        }
      }
      if (auto fig = batch_figure(spec, batch, groups, res.notes)) emit_figure(*fig, dir, out_dir, spec.name, formats, res);
    }
    if (wanted("sensitivity")) {
      try {
        if (auto fig = sensitivity_figure(batch, groups, res.notes)) emit_figure(*fig, dir, out_dir, "sensitivity", formats, res);
      } catch (const InputError& e) {
        if (figure == "sensitivity") throw;
        res.notes.push_back(std::string(e.what()) + " (not drawn)");
      }
    }
    return res;
  }
  // every file a figure needs is read and checked before the first figure is written
  const std::string ts_path = (fs::path(dir) / "timeseries.csv").string();
  std::optional<CsvTable> ts, rd;
  if (wanted("resources") || wanted("energy") || wanted("states")) ts = read_timeseries(ts_path);
  double t_end = kNaN;
  if (wanted("thresholds")) {
    rd = read_rounds((fs::path(dir) / "rounds.csv").string());
    const CsvTable summary = CsvTable::read((fs::path(dir) / "summary.csv").string());
    if (summary.rows() == 1) t_end = summary.num(0, summary.col("sim_seconds"));
  }
  for (const char* name : {"resources", "energy"}) {
    if (!wanted(name)) continue;
    if (ts->rows() == 0) {
      res.notes.push_back(std::string(name) + ": skipped, " + ts_path + " has no rows");
      continue;
    }
    emit_figure(std::string(name) == "resources" ? resources_figure(*ts) : energy_figure(*ts), dir, out_dir, name,
                formats, res);
  }
  if (rd)
    if (auto fig = thresholds_figure(*rd, t_end, res.notes)) emit_figure(*fig, dir, out_dir, "thresholds", formats, res);
  if (wanted("states") && ts->rows() == 0) res.notes.push_back("states: skipped, " + ts_path + " has no rows");
  else if (wanted("states"))
    if (auto fig = states_figure(*ts, res.notes)) emit_figure(*fig, dir, out_dir, "states", formats, res);
  return res;
}

}  // namespace battswarm::analysis
