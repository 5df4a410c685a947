// Any measure against any swept key: runs are split into cells by (facet, by, x) values, each cell
// drawn as its mean with a CI and its runs as dots; or as the gain of one method over another.
#include "analysis/plot_any.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "analysis/bootstrap.h"
#include "analysis/csv.h"
#include "analysis/factors.h"
#include "analysis/proportion.h"
#include "sim/message_text.h"
#include "sim/count_text.h"

namespace battswarm::analysis {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string runs_csv(const BatchData& b) { return (fs::path(b.dir) / "runs.csv").string(); }

// a key as the user may write it: swarm_size is the summary column's name for swarm.size
std::string canonical_key(const std::string& k) { return k == "swarm_size" ? "swarm.size" : k; }

void check_key(const BatchData& b, const std::string& flag, const std::string& key) {
  const auto keys = allowed_keys(b);
  if (std::find(keys.begin(), keys.end(), key) == keys.end())
    throw InputError(flag + ": '" + message_text(key) + "' is not a key of " + runs_csv(b) + " (choose from " +
                     join(keys) + ")");
}

void check_measure(const BatchData& b, const std::string& flag, const std::string& m) {
  const auto& ms = measure_names();
  if (std::find(ms.begin(), ms.end(), m) == ms.end())
    throw InputError(flag + ": '" + message_text(m) + "' is not a measure (choose from " + join(ms) + ")");
  if ((m == "completion" || m == "resources_existed") && !b.has_resources_existed)
    throw InputError(flag + ": " + m + " needs the resources_existed column, which " + runs_csv(b) +
                     " lacks (an older batch); choose another measure or rerun the batch");
  if ((m == "eta_charged" || m == "eta_charged_equal_work") && !b.has_added_columns)
    throw InputError(flag + ": " + m + " needs the energy_start and energy_charged columns, which " + runs_csv(b) +
                     " lacks (an older batch); choose another measure or rerun the batch");
}

std::string value_of(const BatchData& b, const RunRow& r, const std::string& key) {
  if (key == "method") return r.method;
  if (key == "swarm.size") return r.swarm_size > 0 ? std::to_string(r.swarm_size) : "";
  const auto it = std::find(b.extra_keys.begin(), b.extra_keys.end(), key);
  return r.extra[size_t(it - b.extra_keys.begin())];
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

// a key's values over the batch's runs: ascending when all are numbers, methods in the paper's
// order, others in the order runs.csv first gives them
struct Levels {
  std::vector<std::string> values;
  std::vector<double> numbers;  // when numeric
  bool numeric = true;
  int index(const std::string& v) const {
    const auto it = std::find(values.begin(), values.end(), v);
    return it == values.end() ? -1 : int(it - values.begin());
  }
};

Levels levels_of(const BatchData& b, const std::string& key) {
  Levels L;
  if (key.empty()) {
    L.values = {""};
    L.numeric = false;
    return L;
  }
  for (const auto& r : b.runs) {
    const std::string v = value_of(b, r, key);
    if (!v.empty() && L.index(v) < 0) L.values.push_back(v);
  }
  double x = 0;
  for (const auto& v : L.values) L.numeric = L.numeric && parse_number(v, x);
  if (L.numeric) {
    std::sort(L.values.begin(), L.values.end(), [](const std::string& a, const std::string& c) {
      return std::strtod(a.c_str(), nullptr) < std::strtod(c.c_str(), nullptr);
    });
    for (const auto& v : L.values) L.numbers.push_back(std::strtod(v.c_str(), nullptr));
  } else if (key == "method") {
    std::stable_sort(L.values.begin(), L.values.end(), [](const std::string& a, const std::string& c) {
      return method_rank(a) < method_rank(c);
    });
  }
  return L;
}

std::string safe_name(const std::string& s) {
  std::string o;
  for (char ch : s)
    o += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '+' || ch == '-') ? ch : '_';
  return o;
}

std::string name_tail(const std::string& x, const std::string& by, const std::string& facet, bool logx, bool logy) {
  return "_vs_" + safe_name(x) + (by.empty() ? "" : "_by_" + safe_name(by)) +
         (facet.empty() ? "" : "_facet_" + safe_name(facet)) + (logx ? "_logx" : "") + (logy ? "_logy" : "");
}

std::string measure_label(const std::string& m) {
  static const std::map<std::string, std::string> labels = {
      {"eta_prime", "η′ (resources / battery)"},
      {"eta", "η (resources / s)"},
      {"resources_collected", "resources collected"},
      {"resources_existed", "resources that existed"},
      {"completion", "completion (r / resources that existed)"},
      {"energy_in", "energy put in (batteries)"},
      {"energy_start", "energy at the start (batteries)"},
      {"energy_charged", "energy charged (batteries)"},
      {"energy_used", "energy used (batteries)"},
      {"energy_left", "energy left (batteries)"},
      {"energy_per_resource", "energy per resource (batteries)"},
      {"equal_work_seconds", "time to equal work (s)"},
      {"equal_work_energy_in", "energy in at equal work (batteries)"},
      {"eta_prime_equal_work", "η′ at equal work (resources / battery)"},
      {"eta_charged", "r / energy charged (resources / battery)"},
      {"eta_used", "r / energy used (resources / battery)"},
      {"eta_charged_equal_work", "r / energy charged at equal work (resources / battery)"},
      {"ticks", "ticks"},
      {"sim_seconds", "simulated time (s)"}};
  const auto it = labels.find(m);
  return it == labels.end() ? m : it->second;
}

std::string key_label(const std::string& key, const std::vector<Factor>& factors) {
  if (key == "swarm.size") return "swarm size (robots)";
  // a zip's other keys move with this one: named when the label still fits a column's width
  for (const auto& f : factors)
    if (f.keys.size() > 1 && std::find(f.keys.begin(), f.keys.end(), key) != f.keys.end()) {
      std::vector<std::string> others;
      for (const auto& k : f.keys)
        if (k != key) others.push_back(k);
      const std::string full = key + " (with " + join(others) + ")";
      return full.size() <= 48 ? full : key + " (zip)";
    }
  return key;
}

std::string series_label(const std::string& by, const std::string& v) {
  return by == "method" ? method_label(v) : by + " = " + v;
}

Rgb series_color(const std::string& by, const std::string& v, int i) {
  static const Rgb palette[] = {okabe_ito::kBlack, okabe_ito::kOrange,     okabe_ito::kSkyBlue, okabe_ito::kGreen,
                                okabe_ito::kBlue,  okabe_ito::kVermillion, okabe_ito::kPurple,  okabe_ito::kYellow};
  return by == "method" ? method_color(v) : palette[i % 8];
}

// the split of a figure: the keys named, their levels, and the swept dimensions left pooled
struct Design {
  std::string x, by, facet;
  Levels xl, bl, fl;
  std::vector<Factor> factors;
  bool categorical = false;
};

Design design(const BatchData& b, const std::string& x, const std::string& by, const std::string& facet, bool logx,
              bool gain, std::vector<std::string>& notes) {
  Design d;
  d.x = canonical_key(x);
  d.by = canonical_key(by);
  d.facet = canonical_key(facet);
  check_key(b, "--x", d.x);
  if (!d.by.empty()) check_key(b, "--by", d.by);
  if (!d.facet.empty()) check_key(b, "--facet", d.facet);
  if (gain)
    for (const auto& [flag, k] : {std::pair{"--x", d.x}, std::pair{"--by", d.by}, std::pair{"--facet", d.facet}})
      if (k == "method")
        throw InputError(std::string(flag) + ": the gain figure compares two methods already (--of, --over); "
                                             "choose another key (choose from " +
                         join([&] {
                           auto ks = allowed_keys(b);
                           ks.erase(ks.begin());
                           return ks;
                         }()) +
                         ")");
  if (!d.by.empty() && d.by == d.x) throw InputError("--by: '" + d.by + "' is already --x; give another key");
  if (!d.facet.empty() && (d.facet == d.x || d.facet == d.by))
    throw InputError("--facet: '" + d.facet + "' is already " + (d.facet == d.x ? "--x" : "--by") + "; give another key");
  d.factors = batch_factors(b);
  d.xl = levels_of(b, d.x);
  if (d.xl.values.empty()) throw InputError("--x: " + runs_csv(b) + " has no runs with a value of " + d.x);
  if (logx) {
    if (!d.xl.numeric)
      throw InputError("--logx: " + d.x + " is not a number in every run (got '" + message_text(d.xl.values[0]) +
                       "'), so it has no log axis");
    for (double v : d.xl.numbers)
      if (!(v > 0))
        throw InputError("--logx: " + d.x + " takes the value " + fmt_num(v) + ", which has no logarithm");
  }
  d.categorical = !d.xl.numeric;
  d.bl = levels_of(b, d.by);
  d.fl = levels_of(b, d.facet);
  // what varies but is not named is pooled: say so (a zip's other keys move with the named one)
  const std::set<std::string> named = {d.x, d.by, d.facet};
  for (const auto& f : d.factors)
    if (std::none_of(f.keys.begin(), f.keys.end(), [&](const std::string& k) { return named.count(k) > 0; }))
      notes.push_back("pooled over " + f.name() + " (" + std::to_string(f.levels.size()) +
                      " levels): give --by or --facet to split by it");
  for (const char* k : {"method", "swarm.size"}) {
    if (gain && std::string(k) == "method") continue;
    if (!named.count(k) && levels_of(b, k).values.size() > 1)
      notes.push_back(std::string("pooled over ") + k + " (" + std::to_string(levels_of(b, k).values.size()) +
                      " levels): give --by or --facet to split by it");
  }
  return d;
}

// the sideways shift of series i of k, in the x axis's own units
double x_dodge(const Design& d, bool logx, int i, int k) {
  if (d.categorical) return dodge_offset(i, k, 0.12, 0.4);
  double gap = std::numeric_limits<double>::infinity();
  for (size_t j = 1; j < d.xl.numbers.size(); ++j)
    gap = std::min(gap, logx ? std::log2(d.xl.numbers[j] / d.xl.numbers[j - 1]) : d.xl.numbers[j] - d.xl.numbers[j - 1]);
  if (!std::isfinite(gap)) gap = logx ? 1 : std::max(1.0, std::fabs(d.xl.numbers[0]));
  return dodge_offset(i, k, 0.06 * gap, 0.3 * gap);
}

double x_of(const Design& d, int xi) { return d.categorical ? double(xi) : d.xl.numbers[size_t(xi)]; }

// cell index of a run: (facet, by, x), or -1 parts when a run has no value there
struct CellKey {
  int f = 0, b = 0, x = 0;
  bool operator<(const CellKey& o) const { return std::tie(f, b, x) < std::tie(o.f, o.b, o.x); }
};

bool cell_of(const BatchData& bd, const Design& d, const RunRow& r, CellKey& k) {
  k.x = d.xl.index(value_of(bd, r, d.x));
  k.b = d.by.empty() ? 0 : d.bl.index(value_of(bd, r, d.by));
  k.f = d.facet.empty() ? 0 : d.fl.index(value_of(bd, r, d.facet));
  return k.x >= 0 && k.b >= 0 && k.f >= 0;
}

Chart base_chart(const Design& d, bool logx, bool logy, const std::string& ylabel) {
  Chart c;
  c.xlabel = key_label(d.x, d.factors);
  c.ylabel = ylabel;
  c.log2x = logx;
  c.log10y = logy;
  c.x_from_zero = false;
  if (d.categorical)
    for (const auto& v : d.xl.values) c.xcategories.push_back(d.x == "method" ? method_label(v) : v);
  return c;
}

std::vector<std::string> key_columns(const Design& d) {
  std::vector<std::string> h;
  if (!d.facet.empty()) h.push_back(d.facet);
  if (!d.by.empty()) h.push_back(d.by);
  h.push_back(d.x);
  return h;
}

std::vector<std::string> key_cells(const Design& d, const CellKey& k) {
  std::vector<std::string> row;
  if (!d.facet.empty()) row.push_back(d.fl.values[size_t(k.f)]);
  if (!d.by.empty()) row.push_back(d.bl.values[size_t(k.b)]);
  row.push_back(d.xl.values[size_t(k.x)]);
  return row;
}

// panels share one y window, so facets compare; one facet is the chart itself
FigureData assemble(const Design& d, std::vector<Chart> charts) {
  FigureData fig;
  if (charts.size() == 1) {
    fig.chart = std::move(charts[0]);
    return fig;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& c : charts)
    for (const auto& s : c.series) {
      for (size_t i = 0; i < s.y.size(); ++i)
        for (double v : {s.y[i], i < s.lo.size() ? s.lo[i] : kNaN, i < s.hi.size() ? s.hi[i] : kNaN})
          if (std::isfinite(v) && (!c.log10y || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
      for (double v : s.dot_y)
        if (std::isfinite(v) && (!c.log10y || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  for (size_t i = 0; i < charts.size(); ++i) {
    charts[i].title = d.facet == "method" ? method_label(d.fl.values[i]) : d.facet + " = " + d.fl.values[i];
    if (std::isfinite(lo)) charts[i].y_min = lo, charts[i].y_max = hi;
  }
  fig.panels = std::move(charts);
  fig.columns = 2;
  return fig;
}

}  // namespace

std::vector<std::string> allowed_keys(const BatchData& batch) {
  std::vector<std::string> k = {"method", "swarm.size"};
  for (const auto& s : batch.swept_keys)
    if (s != "seed" && s != "method" && s != "swarm.size" && s != "swarm_size") k.push_back(s);
  return k;
}

std::string measure_figure_name(const MeasurePlot& p) {
  return safe_name(p.y) + name_tail(canonical_key(p.x), canonical_key(p.by), canonical_key(p.facet), p.logx, p.logy);
}

std::string gain_figure_name(const GainPlot& p) {
  return "gain_" + safe_name(p.of) + "_over_" + safe_name(p.over) + "_" + safe_name(p.y) +
         name_tail(canonical_key(p.x), canonical_key(p.by), canonical_key(p.facet), p.logx, p.logy);
}

// The series of the --by level `bi` of `k`: its label, colour, marker, line style and offset.
Series by_series(const Design& d, int bi, int k, bool logx) {
  Series s;
  if (!d.by.empty()) s.label = series_label(d.by, d.bl.values[size_t(bi)]);
  s.color = series_color(d.by, d.bl.values[size_t(bi)], bi);
  s.markers = true;
  s.width = 1.1;
  style_series(s, bi);
  s.x_dodge = x_dodge(d, logx, bi, k);
  return s;
}

PlotResult plot_measure(const std::string& dir, const MeasurePlot& given, const std::vector<std::string>& formats,
                        const std::string& out_dir) {
  check_formats(formats);
  const BatchData b = load_batch(dir);
  MeasurePlot p = given;
  check_measure(b, "--y", p.y);
  // methods are told apart by default when they vary, as in every other battswarm figure
  if (p.by.empty() && canonical_key(p.x) != "method" && canonical_key(p.facet) != "method" &&
      levels_of(b, "method").values.size() > 1)
    p.by = "method";
  PlotResult res;
  const Design d = design(b, p.x, p.by, p.facet, p.logx, false, res.notes);
  std::map<CellKey, std::vector<double>> values;
  std::map<CellKey, int> not_ok;
  int dropped = 0;
  for (const auto& r : b.runs) {
    CellKey k;
    if (!cell_of(b, d, r, k)) continue;
    const auto v = r.values.find(p.y);
    if (r.status != "ok" || v == r.values.end()) {
      not_ok[k] += r.status != "ok";
      continue;
    }
    if (p.logy && !(v->second > 0)) {
      ++dropped;
      continue;
    }
    values[k].push_back(v->second);
  }
  if (dropped) res.notes.push_back(count_text(dropped, "run") + " with " + p.y + " <= 0 " + (dropped == 1 ? "is" : "are") + " not drawn on the log axis");
  if (values.empty()) throw InputError("--y: no ok run of " + runs_csv(b) + " has a value of " + p.y);
  const bool proportion = is_proportion(p.y);
  std::vector<Chart> charts;
  FigureData csv;
  csv.csv_header = key_columns(d);
  for (const char* h : {"n", "n_not_ok", "mean", "ci95_low", "ci95_high", "ci", "std", "median", "q1", "q3"})
    csv.csv_header.push_back(h);
  const int k = int(d.bl.values.size());
  for (int fi = 0; fi < int(d.fl.values.size()); ++fi) {
    Chart c = base_chart(d, p.logx, p.logy, measure_label(p.y));
    for (int bi = 0; bi < k; ++bi) {
      Series s = by_series(d, bi, k, p.logx);
      for (int xi = 0; xi < int(d.xl.values.size()); ++xi) {
        const CellKey key{fi, bi, xi};
        const auto it = values.find(key);
        const int bad = not_ok.count(key) ? not_ok.at(key) : 0;
        if (it == values.end() && !bad) continue;
        const std::vector<double> v = it == values.end() ? std::vector<double>{} : it->second;
        Stats st = describe(v);
        if (proportion) {
          const Interval ci = proportion_ci(v);
          st.ci_low = ci.low;
          st.ci_high = ci.high;
        }
        s.x.push_back(x_of(d, xi));
        s.y.push_back(st.n ? st.mean : kNaN);
        s.lo.push_back(st.n > 1 ? st.ci_low : kNaN);
        s.hi.push_back(st.n > 1 ? st.ci_high : kNaN);
        for (double y : v) {
          s.dot_x.push_back(x_of(d, xi));
          s.dot_y.push_back(y);
        }
        std::vector<std::string> row = key_cells(d, key);
        row.push_back(std::to_string(st.n));
        row.push_back(std::to_string(bad));
        for (double x : {st.n ? st.mean : kNaN, st.ci_low, st.ci_high}) row.push_back(fmt_num(x));
        row.push_back(proportion ? "bca_bootstrap" : "student_t");
        for (double x : {st.std, st.median, st.q1, st.q3}) row.push_back(fmt_num(st.n ? x : kNaN));
        csv.csv_rows.push_back(std::move(row));
      }
      if (std::any_of(s.y.begin(), s.y.end(), [](double y) { return std::isfinite(y); })) c.series.push_back(std::move(s));
    }
    charts.push_back(std::move(c));
  }
  FigureData fig = assemble(d, std::move(charts));
  fig.csv_header = std::move(csv.csv_header);
  fig.csv_rows = std::move(csv.csv_rows);
  emit_figure(fig, dir, out_dir, measure_figure_name(p), formats, res);
  return res;
}

PlotResult plot_gain(const std::string& dir, const GainPlot& p, const std::vector<std::string>& formats,
                     const std::string& out_dir) {
  check_formats(formats);
  const BatchData b = load_batch(dir);
  check_measure(b, "--y", p.y);
  const Levels methods = levels_of(b, "method");
  std::set<std::string> with_ok;
  for (const auto& r : b.runs)
    if (r.status == "ok") with_ok.insert(r.method);
  std::vector<std::string> ok_methods;
  for (const auto& m : methods.values)
    if (with_ok.count(m)) ok_methods.push_back(m);
  for (const auto& [flag, m] : {std::pair{"--of", p.of}, std::pair{"--over", p.over}})
    if (!with_ok.count(m))
      throw InputError(std::string(flag) + ": method '" + message_text(m) + "' has no ok runs in " + runs_csv(b) +
                       " (choose from " + join(ok_methods) + ")");
  if (p.of == p.over) throw InputError("--over: '" + p.over + "' is also --of; a method's gain over itself is 1");
  PlotResult res;
  const Design d = design(b, p.x, p.by, p.facet, p.logx, true, res.notes);
  std::map<CellKey, std::pair<std::vector<double>, std::vector<double>>> values;  // of's runs, over's runs
  for (const auto& r : b.runs) {
    CellKey k;
    if (r.status != "ok" || (r.method != p.of && r.method != p.over) || !cell_of(b, d, r, k)) continue;
    const auto v = r.values.find(p.y);
    if (v == r.values.end()) continue;
    (r.method == p.of ? values[k].first : values[k].second).push_back(v->second);
  }
  FigureData csv;
  csv.csv_header = key_columns(d);
  for (const char* h : {"n_of", "n_over", "mean_of", "mean_over", "gain", "ci95_low", "ci95_high"})
    csv.csv_header.push_back(h);
  std::vector<Chart> charts;
  const int k = int(d.bl.values.size());
  int missing = 0;
  for (int fi = 0; fi < int(d.fl.values.size()); ++fi) {
    const std::string symbol = p.y == "eta_prime" ? "η′" : p.y == "eta" ? "η" : p.y;
    Chart c = base_chart(d, p.logx, p.logy, symbol + " ratio: " + method_label(p.of) + " / " + method_label(p.over));
    c.hlines = {1};  // no gain
    for (int bi = 0; bi < k; ++bi) {
      Series s = by_series(d, bi, k, p.logx);
      for (int xi = 0; xi < int(d.xl.values.size()); ++xi) {
        const CellKey key{fi, bi, xi};
        const auto it = values.find(key);
        if (it == values.end() || it->second.first.empty() || it->second.second.empty()) {
          missing += it != values.end();
          continue;
        }
        const Samples two = {it->second.first, it->second.second};
        const double g = ratio_of_means(two);
        const Interval ci = bootstrap_bca(two, ratio_of_means);
        s.x.push_back(x_of(d, xi));
        s.y.push_back(g);
        s.lo.push_back(ci.low);
        s.hi.push_back(ci.high);
        std::vector<std::string> row = key_cells(d, key);
        row.push_back(std::to_string(two[0].size()));
        row.push_back(std::to_string(two[1].size()));
        for (double v : {describe(two[0]).mean, describe(two[1]).mean, g, ci.low, ci.high}) row.push_back(fmt_num(v));
        csv.csv_rows.push_back(std::move(row));
      }
      if (std::any_of(s.y.begin(), s.y.end(), [](double y) { return std::isfinite(y); })) c.series.push_back(std::move(s));
    }
    charts.push_back(std::move(c));
  }
  if (missing) res.notes.push_back(count_text(missing, "point") + (missing == 1 ? " has" : " have") + " runs of only one of " + p.of + " and " + p.over + ", not drawn");
  if (csv.csv_rows.empty())
    throw InputError("--figure gain: no level of " + d.x + " has ok runs of both " + p.of + " and " + p.over + " in " +
                     runs_csv(b));
  FigureData fig = assemble(d, std::move(charts));
  fig.csv_header = std::move(csv.csv_header);
  fig.csv_rows = std::move(csv.csv_rows);
  emit_figure(fig, dir, out_dir, gain_figure_name(p), formats, res);
  return res;
}

}  // namespace battswarm::analysis
