// The chart strip: recorded curves -> a Cairo plot per frame (static axes cached once).
#include "render/chart_strip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <cairo.h>
#include <opencv2/imgproc.hpp>

#include "sim/trajectory.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFont = "DejaVu Sans";  // the figures' font (analysis/plot.cpp)
constexpr int kPlots = 4;                     // r, states, energy, battery

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

// The columns `want` of a CSV file, as numbers, one vector per column; empty when the file or
// a column is missing (the strip then draws what the trajectory has).
std::vector<std::vector<double>> read_columns(const fs::path& file, const std::vector<std::string>& want,
                                              const std::string& filter_col = "", double filter_value = 0) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return {};
  const std::vector<std::string> head = split_csv(line);
  std::vector<int> idx;
  for (const std::string& w : want) {
    const auto it = std::find(head.begin(), head.end(), w);
    if (it == head.end()) return {};
    idx.push_back(int(it - head.begin()));
  }
  int fidx = -1;
  if (!filter_col.empty()) {
    const auto it = std::find(head.begin(), head.end(), filter_col);
    if (it == head.end()) return {};
    fidx = int(it - head.begin());
  }
  std::vector<std::vector<double>> cols(want.size());
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split_csv(line);
    if (fidx >= 0 && (size_t(fidx) >= f.size() || std::strtod(f[size_t(fidx)].c_str(), nullptr) != filter_value)) continue;
    bool ok = true;
    std::vector<double> row;
    for (int i : idx) {
      if (size_t(i) >= f.size()) { ok = false; break; }
      char* end = nullptr;
      row.push_back(std::strtod(f[size_t(i)].c_str(), &end));
      ok = ok && end != f[size_t(i)].c_str() && std::isfinite(row.back());
    }
    if (!ok) continue;
    for (size_t c = 0; c < row.size(); ++c) cols[c].push_back(row[c]);
  }
  return cols;
}

// 1, 2 or 5 times a power of ten, giving about `n` steps over [lo, hi]
double nice_step(double lo, double hi, int n) {
  const double raw = std::max(hi - lo, 1e-12) / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string tick_text(double v, double step) {
  char buf[32];
  if (step >= 1 || v == 0) std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (step >= 0.1) std::snprintf(buf, sizeof buf, "%.1f", v);
  else std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

void rgb(cairo_t* cr, Srgb8 c, double a = 1) { cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, a); }

void dash(cairo_t* cr, int style, double w) {
  static const double kDash[] = {4, 2.5}, kDot[] = {1.2, 2}, kDashDot[] = {4, 2, 1.2, 2};
  double d[4];
  switch (style % 4) {
    case 1: for (int i = 0; i < 2; ++i) d[i] = kDash[i] * w; cairo_set_dash(cr, d, 2, 0); break;
    case 2: for (int i = 0; i < 2; ++i) d[i] = kDot[i] * w; cairo_set_dash(cr, d, 2, 0); break;
    case 3: for (int i = 0; i < 4; ++i) d[i] = kDashDot[i] * w; cairo_set_dash(cr, d, 4, 0); break;
    default: cairo_set_dash(cr, nullptr, 0, 0);
  }
}

// the panel's marker: circle, square, triangle, diamond (shape as well as colour)
void marker(cairo_t* cr, int style, double x, double y, double s) {
  cairo_new_path(cr);
  switch (style % 4) {
    case 0: cairo_arc(cr, x, y, s, 0, 2 * M_PI); break;
    case 1: cairo_rectangle(cr, x - s, y - s, 2 * s, 2 * s); break;
    case 2: cairo_move_to(cr, x, y - 1.2 * s); cairo_line_to(cr, x + 1.1 * s, y + 0.8 * s); cairo_line_to(cr, x - 1.1 * s, y + 0.8 * s); cairo_close_path(cr); break;
    default: cairo_move_to(cr, x, y - 1.3 * s); cairo_line_to(cr, x + 1.1 * s, y); cairo_line_to(cr, x, y + 1.3 * s); cairo_line_to(cr, x - 1.1 * s, y); cairo_close_path(cr);
  }
}

void text(cairo_t* cr, const std::string& s, double x, double y, double size, double align_x = 0, double align_y = 0) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align_x * e.x_advance, y + align_y * size * 0.72);
  cairo_show_text(cr, s.c_str());
}

double text_width(cairo_t* cr, const std::string& s, double size) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// the index of the last sample at or before t (0 when none)
size_t upto(const std::vector<double>& ts, double t) {
  const auto it = std::upper_bound(ts.begin(), ts.end(), t + 1e-9);
  return it == ts.begin() ? 0 : size_t(it - ts.begin());
}

}  // namespace

Srgb8 panel_color(int i) {
  static const Srgb8 k[] = {okabe_ito_srgb::kBlue, okabe_ito_srgb::kVermillion, okabe_ito_srgb::kGreen, okabe_ito_srgb::kPurple};
  return k[i % 4];
}

RunSeries read_run_series(const fs::path& run_dir, const RunConfig& cfg, int follow, double from_s, double to_s) {
  RunSeries s;
  s.swarm = cfg.swarm.size;
  s.follow = std::clamp(follow, 0, std::max(0, cfg.swarm.size - 1));
  TrajectoryReader reader(run_dir / "trajectory.bin", cfg);
  Snapshot snap;
  while (reader.next(snap)) {
    s.end_s = snap.time_s;
    if (snap.time_s < from_s - 1e-9 || snap.time_s > to_s + 1e-9) continue;
    s.t.push_back(snap.time_s);
    // resources that existed so far: collected ones and those on the field or carried
    const double existed = double(snap.resources_collected) + double(snap.resources.size());
    s.r.push_back(existed > 0 ? snap.resources_collected / existed : 0.0);
    std::array<int, kNumStates> n{};
    for (const RobotSnapshot& r : snap.robots) ++n[size_t(r.state)];
    s.states.push_back(n);
    const RobotSnapshot& f = snap.robots[size_t(std::min<int>(s.follow, int(snap.robots.size()) - 1))];
    s.battery.push_back(f.battery);
    s.eu.push_back(f.EU);
  }
  const auto ts = read_columns(run_dir / "timeseries.csv", {"time_s", "energy_in"});
  if (!ts.empty() && !ts[0].empty()) {
    for (size_t i = 0; i < ts[0].size(); ++i)
      if (ts[0][i] >= from_s - 1e-9 && ts[0][i] <= to_s + 1e-9) {
        s.energy_t.push_back(ts[0][i]);
        s.energy.push_back(ts[1][i]);
      }
  } else {
    // no timeseries.csv: what the trajectory has is the energy used
    s.energy_in = false;
    TrajectoryReader again(run_dir / "trajectory.bin", cfg);
    while (again.next(snap))
      if (snap.time_s >= from_s - 1e-9 && snap.time_s <= to_s + 1e-9) {
        s.energy_t.push_back(snap.time_s);
        s.energy.push_back(snap.energy_used);
      }
  }
  // E^L: before the first round EL_before, after each return EL_after
  const auto rounds = read_columns(run_dir / "rounds.csv", {"t_return_s", "EL_before", "EL_after"}, "robot", s.follow);
  if (!rounds.empty() && !rounds[0].empty()) {
    s.el_t.push_back(0);
    s.el.push_back(rounds[1][0]);
    for (size_t i = 0; i < rounds[0].size(); ++i) {
      s.el_t.push_back(rounds[0][i]);
      s.el.push_back(rounds[2][i]);
    }
  }
  return s;
}

struct ChartStrip::Impl {
  int w, h;
  double t0, t1, k;
  struct Box { double x, y, w, h, y0, y1; };
  Box plot[kPlots];
  cairo_surface_t* base = nullptr;   // the static parts, drawn once
  cairo_surface_t* frame = nullptr;  // base + curves + cursor, per frame
  double legend_y = 0;
  double px(const Box& b, double t) const { return b.x + (t - t0) / std::max(t1 - t0, 1e-9) * b.w; }
  double py(const Box& b, double v) const { return b.y + b.h - (v - b.y0) / std::max(b.y1 - b.y0, 1e-12) * b.h; }
};

ChartStrip::ChartStrip(std::vector<RunSeries> runs, double t0_s, double t1_s, int width, int height)
    : impl_(std::make_unique<Impl>()), runs_(std::move(runs)) {
  Impl& m = *impl_;
  m.w = width;
  m.h = height;
  m.t0 = t0_s;
  m.t1 = std::max(t1_s, t0_s + 1e-6);
  m.k = std::max(0.6, height / 220.0);  // 1 at a 220 px strip (720p)
  const double k = m.k;
  const double tick = 10.5 * k, label = 11.5 * k;
  const double left = 46 * k, right = 10 * k, top = 20 * k, bottom = 26 * k, legend = 20 * k;
  m.legend_y = height - legend * 0.5;
  const double pw = (width - kPlots * (left + right)) / kPlots, ph = height - top - bottom - legend;
  double emax = 0.0;
  for (const RunSeries& r : runs_)
    for (double e : r.energy) emax = std::max(emax, e);
  int smax = 1;
  for (const RunSeries& r : runs_) smax = std::max(smax, r.swarm);
  const double ranges[kPlots][2] = {{0, 1}, {0, double(smax)}, {0, emax > 0 ? emax * 1.08 : 1}, {0, 1}};
  for (int i = 0; i < kPlots; ++i)
    m.plot[i] = {i * (left + right + pw) + left, top, pw, ph, ranges[i][0], ranges[i][1]};

  m.base = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  m.frame = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(m.base);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const bool any_energy_in = std::any_of(runs_.begin(), runs_.end(), [](const RunSeries& r) { return r.energy_in; });
  const char* titles[kPlots] = {"resources collected / existed, r", "robots per state",
                                any_energy_in ? "energy put in (battery fractions)" : "energy used (battery fractions)",
                                "battery of the followed robot"};
  for (int i = 0; i < kPlots; ++i) {
    const Impl::Box& b = m.plot[i];
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, titles[i], b.x, top - 6 * k, label);
    // y ticks and light grid (the states plot has one row per run, ticked 0 and N)
    const int rows = i == 1 ? int(runs_.size()) : 1;
    const double rh = b.h / rows;
    for (int row = 0; row < rows; ++row) {
      const double y1 = i == 1 ? runs_[size_t(row)].swarm : b.y1;
      const double step = i == 1 ? y1 : nice_step(b.y0, y1, 4);
      // a states row is ticked 0 and N, its 0 only in the bottom row (the rows touch)
      for (double v = (i == 1 && row + 1 < rows) ? step : b.y0; v <= y1 + 1e-9; v += step) {
        const double y = b.y + (row + 1) * rh - (v - b.y0) / std::max(y1 - b.y0, 1e-12) * rh * (i == 1 ? 0.94 : 1.0);
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_set_line_width(cr, 0.6 * k);
        cairo_move_to(cr, b.x, y);
        cairo_line_to(cr, b.x + b.w, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, tick_text(v, step), b.x - 4 * k, y, tick, 1.0, 0.5);
      }
      if (i == 1 && rows > 1) {
        // which run a row is: its panel's marker left of the row's middle
        rgb(cr, runs_[size_t(row)].color);
        marker(cr, runs_[size_t(row)].dash, b.x - 10 * k, b.y + (row + 0.55) * rh, 3.2 * k);
        cairo_fill(cr);
      }
    }
    // x ticks: simulated time
    const double step = nice_step(m.t0, m.t1, 4);
    for (double v = std::ceil(m.t0 / step) * step; v <= m.t1 + 1e-9; v += step) {
      const double x = m.px(b, v);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 0.8 * k);
      cairo_move_to(cr, x, b.y + b.h);
      cairo_line_to(cr, x, b.y + b.h + 3 * k);
      cairo_stroke(cr);
      text(cr, tick_text(v, step), x, b.y + b.h + 5 * k + tick * 0.75, tick, 0.5);
    }
    text(cr, "time (s)", b.x + b.w, b.y + b.h + 5 * k + tick * 0.75 + tick * 1.05, tick, 1.0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.9 * k);
    cairo_rectangle(cr, b.x, b.y, b.w, b.h);
    cairo_stroke(cr);
  }
  // legend row: the states (in stacking order, bottom first) and the runs
  double x = 8 * k;
  const double ly = m.legend_y, sw = 9 * k;
  for (int s = 0; s < kNumStates; ++s) {
    rgb(cr, state_color(RobotState(s)));
    cairo_rectangle(cr, x, ly - sw / 2, sw, sw);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 0.5 * k);
    cairo_rectangle(cr, x, ly - sw / 2, sw, sw);
    cairo_stroke(cr);
    x += sw + 3 * k;
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, state_name(RobotState(s)), x, ly, tick, 0, 0.5);
    x += text_width(cr, state_name(RobotState(s)), tick) + 9 * k;
  }
  x += 10 * k;
  for (const RunSeries& r : runs_) {
    rgb(cr, r.color);
    cairo_set_line_width(cr, 2 * k);
    dash(cr, r.dash, 2 * k);
    cairo_move_to(cr, x, ly);
    cairo_line_to(cr, x + 22 * k, ly);
    cairo_stroke(cr);
    dash(cr, 0, 1);
    marker(cr, r.dash, x + 11 * k, ly, 3.2 * k);
    cairo_fill(cr);
    x += 26 * k;
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, r.label, x, ly, tick, 0, 0.5);
    x += text_width(cr, r.label, tick) + 12 * k;
  }
  // the thresholds' line styles, at the right end
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  text(cr, "battery: thick; E^L: thin; E^U = E^L + C: thin dashed", m.w - 8 * k, ly, tick * 0.95, 1.0, 0.5);
  cairo_destroy(cr);
  cairo_surface_flush(m.base);
}

ChartStrip::~ChartStrip() {
  if (impl_) {
    if (impl_->base) cairo_surface_destroy(impl_->base);
    if (impl_->frame) cairo_surface_destroy(impl_->frame);
  }
}

double ChartStrip::x_of(double t_s) const { return impl_->px(impl_->plot[0], t_s); }

void ChartStrip::draw(double time_s, cv::Mat& out) {
  Impl& m = *impl_;
  const double k = m.k;
  cairo_surface_flush(m.frame);
  std::memcpy(cairo_image_surface_get_data(m.frame), cairo_image_surface_get_data(m.base),
              size_t(cairo_image_surface_get_stride(m.base)) * size_t(m.h));
  cairo_surface_mark_dirty(m.frame);
  cairo_t* cr = cairo_create(m.frame);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // a curve up to time_s (and its run's end), at most about one point per pixel
  const auto curve = [&](const Impl::Box& b, const std::vector<double>& ts, const std::vector<double>& vs,
                         const RunSeries& r, double width, int style, bool head, bool hold = false) {
    const size_t n = upto(ts, time_s);
    if (n == 0) return;
    const size_t every = std::max<size_t>(1, size_t(double(ts.size()) / std::max(1.0, b.w)));
    cairo_new_path(cr);
    for (size_t i = 0; i < n; i += every) cairo_line_to(cr, m.px(b, ts[i]), m.py(b, vs[i]));
    cairo_line_to(cr, m.px(b, ts[n - 1]), m.py(b, vs[n - 1]));
    // a step function holds its value up to now (or the run's end)
    if (hold) cairo_line_to(cr, m.px(b, std::min(time_s, r.end_s)), m.py(b, vs[n - 1]));
    rgb(cr, r.color);
    cairo_set_line_width(cr, width);
    dash(cr, style, width);
    cairo_stroke(cr);
    dash(cr, 0, 1);
    if (head) {
      marker(cr, r.dash, m.px(b, ts[n - 1]), m.py(b, vs[n - 1]), 3.2 * k);
      cairo_fill(cr);
    }
  };
  for (const RunSeries& r : runs_) {
    const double lw = std::max(1.6, 2.0 * k);  // px, a run's curve
    curve(m.plot[0], r.t, r.r, r, lw, r.dash, true);
    curve(m.plot[2], r.energy_t, r.energy, r, lw, r.dash, true);
    // battery (thick), E^U (thin dashed), E^L (thin), clipped to the plot
    cairo_save(cr);
    cairo_rectangle(cr, m.plot[3].x, m.plot[3].y, m.plot[3].w, m.plot[3].h);
    cairo_clip(cr);
    std::vector<double> el_ts, el_vs;  // the steps drawn as a staircase up to the end
    for (size_t i = 0; i < r.el_t.size(); ++i) {
      if (i > 0) { el_ts.push_back(r.el_t[i]); el_vs.push_back(r.el[i - 1]); }
      el_ts.push_back(r.el_t[i]);
      el_vs.push_back(r.el[i]);
    }
    curve(m.plot[3], el_ts, el_vs, r, 0.9 * k, 0, false, true);  // E^L: thin solid
    curve(m.plot[3], r.t, r.eu, r, 0.9 * k, 1, false);           // E^U: thin dashed
    curve(m.plot[3], r.t, r.battery, r, lw, r.dash, true);
    cairo_restore(cr);
  }
  // robots per state: one row per run, stacked areas, searching at the bottom
  {
    const Impl::Box& b = m.plot[1];
    const double rh = b.h / double(std::max<size_t>(1, runs_.size()));
    for (size_t ri = 0; ri < runs_.size(); ++ri) {
      const RunSeries& r = runs_[ri];
      const size_t n = upto(r.t, time_s);
      if (n == 0) continue;
      const double base_y = b.y + double(ri + 1) * rh, scale = 0.94 * rh / std::max(1, r.swarm);
      const size_t every = std::max<size_t>(1, size_t(double(r.t.size()) / std::max(1.0, b.w)));
      std::vector<size_t> idx;
      for (size_t i = 0; i < n; i += every) idx.push_back(i);
      if (idx.back() != n - 1) idx.push_back(n - 1);
      std::vector<double> below(idx.size(), 0.0);
      for (int s = 0; s < kNumStates; ++s) {
        cairo_new_path(cr);
        for (size_t j = 0; j < idx.size(); ++j)
          cairo_line_to(cr, m.px(b, r.t[idx[j]]), base_y - (below[j] + r.states[idx[j]][size_t(s)]) * scale);
        for (size_t j = idx.size(); j-- > 0;) cairo_line_to(cr, m.px(b, r.t[idx[j]]), base_y - below[j] * scale);
        cairo_close_path(cr);
        rgb(cr, state_color(RobotState(s)));
        cairo_fill(cr);
        for (size_t j = 0; j < idx.size(); ++j) below[j] += r.states[idx[j]][size_t(s)];
      }
    }
  }
  // the cursor: now, across every plot
  for (const Impl::Box& b : m.plot) {
    const double x = m.px(b, std::clamp(time_s, m.t0, m.t1));
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, std::max(2.0, 1.4 * k));  // survives H.264 at small sizes
    cairo_move_to(cr, x, b.y - 2 * k);
    cairo_line_to(cr, x, b.y + b.h);
    cairo_stroke(cr);
  }
  cairo_destroy(cr);
  cairo_surface_flush(m.frame);
  const cv::Mat bgra(m.h, m.w, CV_8UC4, cairo_image_surface_get_data(m.frame),
                     size_t(cairo_image_surface_get_stride(m.frame)));
  cv::cvtColor(bgra, out, cv::COLOR_BGRA2BGR);
}

}  // namespace battswarm
