// Chart layout and drawing: ranges and ticks, a data layer, axes, and a legend placed in the
// corner the data leave empty (found by rasterizing the data layer), or above the plot.
#include "analysis/plot.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <stdexcept>

#include "analysis/csv.h"
namespace battswarm::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kFont = "DejaVu Sans";
constexpr double kTickFont = 7, kLabelFont = 8, kLegendFont = 6.5;  // pt
constexpr double kTickLen = 2.5, kPad = 3;                          // pt
constexpr double kSwatch = 12, kEntryH = 8;                         // pt
constexpr double kAxisWidth = 0.6, kBarWidth = 0.6, kMarkerR = 1.6; // pt

struct Ticks {
  std::vector<double> at;
  std::vector<std::string> labels;
};

// the plot area in pt and the data window it shows
struct Frame {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pt; y0 is the top
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;  // data units (log2 of x when log2x)
  bool log2x = false, categorical = false, log10y = false;  // ymin, ymax: log10 of y when log10y
  double px(double x) const {
    const double u = log2x ? std::log2(x) : x;
    return x0 + (u - xmin) / (xmax - xmin) * (x1 - x0);
  }
  double py(double y) const {
    if (log10y && !(y > 0)) return y1 + (y1 - y0);  // below the frame: clipped away
    const double u = log10y ? std::log10(y) : y;
    return y1 - (u - ymin) / (ymax - ymin) * (y1 - y0);
  }
};

// the text of an SVG being drawn: labels are collected here and written as <text> elements
struct TextItem {
  std::string text;
  double x = 0, y = 0, angle = 0, size = 0, ax = 0;  // pt, degrees; ax as draw_text's
};
thread_local std::vector<TextItem>* g_svg_text = nullptr;

void set_font(cairo_t* cr, double size) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// text with one-character superscripts written "E^L": splits into (text, is_superscript) runs
std::vector<std::pair<std::string, bool>> runs_of(const std::string& s) {
  std::vector<std::pair<std::string, bool>> out;
  std::string cur;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '^' && i + 1 < s.size()) {
      if (!cur.empty()) out.push_back({cur, false});
      cur.clear();
      size_t len = 1;  // one UTF-8 character
      const unsigned char c = static_cast<unsigned char>(s[i + 1]);
      if (c >= 0xF0) len = 4;
      else if (c >= 0xE0) len = 3;
      else if (c >= 0xC0) len = 2;
      out.push_back({s.substr(i + 1, len), true});
      i += len;
    } else {
      cur += s[i];
    }
  }
  if (!cur.empty()) out.push_back({cur, false});
  return out;
}

double text_width(cairo_t* cr, const std::string& s, double size) {
  double w = 0;
  for (const auto& [t, sup] : runs_of(s)) {
    set_font(cr, sup ? size * 0.7 : size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, t.c_str(), &e);
    w += e.x_advance;
  }
  return w;
}

// draws s with its baseline at y; ax = 0 left, 0.5 centre, 1 right aligned at x
void draw_text(cairo_t* cr, const std::string& s, double x, double y, double size, double ax) {
  if (s.empty()) return;
  if (g_svg_text) {
    // Cairo 1.16's SVG surface has no text mode (glyphs become paths): keep the label as text
    double dx = x, dy = y;
    cairo_user_to_device(cr, &dx, &dy);
    cairo_matrix_t m;
    cairo_get_matrix(cr, &m);
    g_svg_text->push_back({s, dx, dy, std::atan2(m.yx, m.xx) * 180 / M_PI, size, ax});
    return;
  }
  double cx = x - ax * text_width(cr, s, size);
  for (const auto& [t, sup] : runs_of(s)) {
    set_font(cr, sup ? size * 0.7 : size);
    cairo_move_to(cr, cx, sup ? y - size * 0.4 : y);
    cairo_show_text(cr, t.c_str());
    cairo_text_extents_t e;
    cairo_text_extents(cr, t.c_str(), &e);
    cx += e.x_advance;
  }
}

std::string fmt_tick(double v, double step) {
  int decimals = 0;
  if (step < 1) decimals = int(std::ceil(-std::log10(step) - 1e-9));
  const double mant = step / std::pow(10, std::floor(std::log10(step)));
  if (std::fabs(mant - 2.5) < 1e-6 && step < 10) ++decimals;
  if (std::fabs(v) < step * 1e-9) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

double nice_step(double range, double target) {
  const double raw = range / target;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw * (1 - 1e-9)) return m * mag;
  return 10 * mag;
}

Ticks linear_ticks(double lo, double hi, double step) {
  Ticks t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    t.at.push_back(v);
    t.labels.push_back(fmt_tick(v, step));
  }
  return t;
}

// the y values a point reaches, for the range (stacked: the cumulative top)
void y_extent(const Chart& c, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  if (c.stacked) {
    size_t n = 0;
    for (const auto& s : c.series) n = std::max(n, s.y.size());
    for (size_t i = 0; i < n; ++i) {
      double sum = 0;
      for (const auto& s : c.series)
        if (i < s.y.size() && std::isfinite(s.y[i])) sum += s.y[i];
      lo = std::min(lo, sum);
      hi = std::max(hi, sum);
    }
    lo = std::min(lo, 0.0);
    return;
  }
  auto take = [&](double v) {
    if (std::isfinite(v) && (!c.log10y || v > 0)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  for (const auto& s : c.series) {
    for (size_t i = 0; i < s.y.size(); ++i)
      for (double v : {s.y[i], i < s.lo.size() ? s.lo[i] : kNaN, i < s.hi.size() ? s.hi[i] : kNaN}) take(v);
    for (double v : s.dot_y) take(v);
  }
}

// ticks of a log10 axis over [lo, hi] (log10 units): decades, or 1-2-5 steps on a short range
Ticks log10_ticks(double lo, double hi) {
  Ticks t;
  for (const auto& mants : std::vector<std::vector<double>>{{1}, {1, 2, 5}, {1, 1.5, 2, 3, 5, 7}, {1, 1.5, 2, 3, 4, 5, 6, 7, 8, 9}}) {
    t = {};
    for (double e = std::floor(lo) - 1; e <= std::ceil(hi) + 1e-9; ++e)
      for (double m : mants) {
        const double v = m * std::pow(10, e), u = std::log10(v);
        if (u < lo - 1e-9 || u > hi + 1e-9) continue;
        t.at.push_back(v);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        t.labels.push_back(buf);
      }
    if (t.at.size() >= 3) break;
  }
  return t;
}

// where a chart sits on the page (pt): the whole figure, or one panel of it
struct Cell {
  double x = 0, y = 0, w = kFigureWidthPt, h = kFigureHeightPt;
};

struct Layout {
  Cell cell;
  Frame frame;
  Ticks xt, yt;
  LegendPlace legend = LegendPlace::None;
  double legend_x = 0, legend_y = 0, legend_w = 0, legend_h = 0;  // pt, the legend's box
  int legend_cols = 1;
  double legend_col_w = 0;
  bool xlabels_slanted = false;  // category labels too wide for their slot, drawn at 45 degrees
};

std::vector<const Series*> legend_entries(const Chart& c) {
  std::vector<const Series*> out;
  for (const auto& s : c.series)
    if (!s.label.empty()) out.push_back(&s);
  return out;
}

void set_color(cairo_t* cr, Rgb c, double alpha = 1) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

int line_style_of(const Series& s) { return s.line_style >= 0 ? s.line_style % kLineStyles : (s.dashed ? 1 : 0); }

void set_series_stroke(cairo_t* cr, const Series& s, double miter) {
  // dash patterns (pt): solid, dashed, dotted, dash-dot, long dash, dash-dot-dot, short dash, long dash-dot
  static const std::vector<std::vector<double>> kDashes = {
      {}, {3.0, 1.8}, {1.0, 1.2}, {3.0, 1.2, 1.0, 1.2}, {5.5, 1.8}, {3.0, 1.2, 1.0, 1.2, 1.0, 1.2}, {1.8, 1.2},
      {5.5, 1.5, 1.0, 1.5}};
  const auto& dash = kDashes[size_t(line_style_of(s))];
  set_color(cr, s.color, s.alpha);
  cairo_set_line_width(cr, s.width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, dash.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  cairo_set_miter_limit(cr, miter);
  cairo_set_dash(cr, dash.data(), int(dash.size()), 0);
}

// adds marker `shape` centred at (x, y) as a sub-path; r: the circle's radius (pt), other shapes
// scaled to a similar area
void marker_path(cairo_t* cr, int shape, double x, double y, double r) {
  const int k = shape % kMarkerShapes;
  cairo_new_sub_path(cr);
  auto polygon = [&](std::initializer_list<std::pair<double, double>> pts) {
    bool first = true;
    for (const auto& [u, v] : pts) {
      (first ? cairo_move_to : cairo_line_to)(cr, x + u * r, y + v * r);
      first = false;
    }
    cairo_close_path(cr);
  };
  switch (k) {
    case 0: case 5: cairo_arc(cr, x, y, r, 0, 2 * M_PI); cairo_close_path(cr); break;
    case 1: case 6: polygon({{-0.9, -0.9}, {0.9, -0.9}, {0.9, 0.9}, {-0.9, 0.9}}); break;
    case 2: case 7: polygon({{0, -1.3}, {1.15, 0.75}, {-1.15, 0.75}}); break;
    case 3: polygon({{0, -1.3}, {1.1, 0}, {0, 1.3}, {-1.1, 0}}); break;
    default: polygon({{0, 1.3}, {1.15, -0.75}, {-1.15, -0.75}}); break;
  }
}

// one path of all of a series' markers: filled shapes filled and outlined, open ones white inside
void stroke_markers(cairo_t* cr, const Series& s, double miter) {
  const bool open = s.marker_shape % kMarkerShapes >= 5;
  if (open) cairo_set_source_rgb(cr, 1, 1, 1);
  else set_color(cr, s.color, s.alpha);
  cairo_fill_preserve(cr);
  set_color(cr, s.color, s.alpha);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_width(cr, open ? 0.6 : 0.3);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_miter_limit(cr, miter);
  cairo_stroke(cr);
}

void reset_stroke(cairo_t* cr, double width) {
  cairo_set_line_width(cr, width);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_miter_limit(cr, 10);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

double dodged(const Frame& f, const Series& s, double x) {
  if (f.log2x) return x * std::exp2(s.x_dodge);
  return x + s.x_dodge;  // categories' widths, or the linear axis's own units
}

// thin grey dashed reference lines across the plot area, under the data
void draw_hlines(cairo_t* cr, const Chart& c, const Frame& f) {
  for (double y : c.hlines) {
    if (y < f.ymin || y > f.ymax) continue;
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    cairo_set_line_width(cr, 0.5);
    const double dash[] = {1.5, 1.5};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, f.x0, f.py(y));
    cairo_line_to(cr, f.x1, f.py(y));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

// the data layer: bands of stacked layers, lines, error bars, markers (clipped to the frame)
void draw_data(cairo_t* cr, const Chart& c, const Frame& f) {
  cairo_save(cr);
  cairo_rectangle(cr, f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0);
  cairo_clip(cr);
  if (c.stacked) {
    size_t n = c.series.empty() ? 0 : c.series[0].x.size();
    std::vector<double> below(n, 0.0);
    for (const auto& s : c.series) {
      std::vector<double> top(n);
      for (size_t i = 0; i < n; ++i) top[i] = below[i] + (std::isfinite(s.y[i]) ? s.y[i] : 0);
      for (size_t i = 0; i < n; ++i)
        (i ? cairo_line_to : cairo_move_to)(cr, f.px(s.x[i]), f.py(top[i]));
      for (size_t i = n; i-- > 0;) cairo_line_to(cr, f.px(s.x[i]), f.py(below[i]));
      cairo_close_path(cr);
      set_color(cr, s.color, 0.85);
      cairo_fill(cr);
      // the layer's top edge is its one series path
      for (size_t i = 0; i < n; ++i)
        (i ? cairo_line_to : cairo_move_to)(cr, f.px(s.x[i]), f.py(top[i]));
      set_series_stroke(cr, s, kSeriesMiter);
      cairo_stroke(cr);
      below = top;
    }
    cairo_restore(cr);
    return;
  }
  // the runs behind the points first, faint, under every series' line
  for (const auto& s : c.series) {
    if (s.dot_x.empty()) continue;
    for (size_t i = 0; i < s.dot_x.size() && i < s.dot_y.size(); ++i) {
      if (!std::isfinite(s.dot_y[i])) continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, f.px(dodged(f, s, s.dot_x[i])), f.py(s.dot_y[i]), 0.7, 0, 2 * M_PI);
    }
    set_color(cr, s.color, 0.3 * s.alpha);
    cairo_fill(cr);
  }
  for (const auto& s : c.series) {
    if (!s.band) continue;
    // the band: hi from left to right, lo back, over each run of points with both ends
    for (size_t i = 0; i < s.x.size();) {
      auto ok = [&](size_t j) { return j < s.lo.size() && j < s.hi.size() && std::isfinite(s.lo[j]) && std::isfinite(s.hi[j]); };
      if (!ok(i)) { ++i; continue; }
      size_t j = i;
      while (j < s.x.size() && ok(j)) ++j;
      for (size_t q = i; q < j; ++q) {
        (q == i ? cairo_move_to : cairo_line_to)(cr, f.px(dodged(f, s, s.x[q])), f.py(s.hi[q]));
        if (s.step && q + 1 < j) cairo_line_to(cr, f.px(dodged(f, s, s.x[q + 1])), f.py(s.hi[q]));
      }
      for (size_t q = j; q-- > i;) {
        if (s.step && q + 1 < j) cairo_line_to(cr, f.px(dodged(f, s, s.x[q + 1])), f.py(s.lo[q]));
        cairo_line_to(cr, f.px(dodged(f, s, s.x[q])), f.py(s.lo[q]));
      }
      cairo_close_path(cr);
      i = j;
    }
    set_color(cr, s.color, 0.22 * s.alpha);
    cairo_fill(cr);
  }
  for (const auto& s : c.series) {
    // one path per series: NaN points break it into sub-paths
    bool pen = false;
    double prev_y = kNaN;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        pen = false;
        continue;
      }
      const double x = f.px(dodged(f, s, s.x[i])), y = f.py(s.y[i]);
      if (!pen) {
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x, y);  // a lone point is still a stroked path: the series stays countable
        pen = true;
      } else {
        if (s.step) cairo_line_to(cr, x, f.py(prev_y));
        cairo_line_to(cr, x, y);
      }
      prev_y = s.y[i];
    }
    set_series_stroke(cr, s, kSeriesMiter);
    cairo_stroke(cr);
    reset_stroke(cr, kBarWidth);
    set_color(cr, s.color, s.alpha);
    for (size_t i = 0; i < s.x.size() && !s.band; ++i) {
      if (i >= s.lo.size() || i >= s.hi.size() || !std::isfinite(s.lo[i]) || !std::isfinite(s.hi[i])) continue;
      const double x = f.px(dodged(f, s, s.x[i]));
      cairo_move_to(cr, x, f.py(s.lo[i]));
      cairo_line_to(cr, x, f.py(s.hi[i]));
      for (double v : {s.lo[i], s.hi[i]}) {
        cairo_move_to(cr, x - 1.5, f.py(v));
        cairo_line_to(cr, x + 1.5, f.py(v));
      }
    }
    cairo_stroke(cr);
    if (s.markers) {
      for (size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.y[i])) marker_path(cr, s.marker_shape, f.px(dodged(f, s, s.x[i])), f.py(s.y[i]), kMarkerR);
      stroke_markers(cr, s, kMarkerMiter);
      reset_stroke(cr, kBarWidth);
    }
  }
  cairo_restore(cr);
}

void draw_legend_entry(cairo_t* cr, const Chart& c, const Series& s, double x, double y) {
  // (x, y): left end of the swatch at the entry's vertical centre
  if (c.stacked) {
    cairo_rectangle(cr, x + 2, y - 2.5, kSwatch - 4, 5);
    set_color(cr, s.color, 0.85);
    cairo_fill_preserve(cr);
    set_series_stroke(cr, s, kLegendMiter);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
  } else {
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + kSwatch, y);
    set_series_stroke(cr, s, kLegendMiter);
    cairo_set_line_width(cr, std::max(s.width, 1.0));
    cairo_stroke(cr);
    if (s.markers) {
      marker_path(cr, s.marker_shape, x + kSwatch / 2, y, kMarkerR);
      stroke_markers(cr, s, kLegendMarkerMiter);
    }
  }
  reset_stroke(cr, kAxisWidth);
  cairo_set_source_rgb(cr, 0, 0, 0);
  draw_text(cr, s.label, x + kSwatch + 2.5, y + kLegendFont * 0.35, kLegendFont, 0);
}

void draw_panel(cairo_t* cr, const Chart& c, const Layout& L) {
  const Frame& f = L.frame;
  const Cell& cell = L.cell;
  draw_hlines(cr, c, f);
  draw_data(cr, c, f);
  // axes: left and bottom spines with outward ticks
  reset_stroke(cr, kAxisWidth);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, f.x0, f.y0);
  cairo_line_to(cr, f.x0, f.y1);
  cairo_line_to(cr, f.x1, f.y1);
  cairo_stroke(cr);
  if (!c.title.empty()) draw_text(cr, c.title, 0.5 * (f.x0 + f.x1), cell.y + kPad + kLabelFont * 0.8, kLabelFont, 0.5);
  for (size_t i = 0; i < L.xt.at.size(); ++i) {
    const double x = f.log2x ? f.px(std::exp2(L.xt.at[i])) : f.px(L.xt.at[i]);
    cairo_move_to(cr, x, f.y1);
    cairo_line_to(cr, x, f.y1 + kTickLen);
    cairo_stroke(cr);
    if (L.xlabels_slanted) {
      // right end under the tick, rising to the left
      cairo_save(cr);
      cairo_translate(cr, x + kTickFont * 0.3, f.y1 + kTickLen + kTickFont * 0.5);
      cairo_rotate(cr, -M_PI / 4);
      draw_text(cr, L.xt.labels[i], 0, 0, kTickFont, 1);
      cairo_restore(cr);
    } else {
      draw_text(cr, L.xt.labels[i], x, f.y1 + kTickLen + kTickFont, kTickFont, 0.5);
    }
  }
  for (size_t i = 0; i < L.yt.at.size(); ++i) {
    const double y = f.py(L.yt.at[i]);  // log10 axes keep the value, py takes its log
    cairo_move_to(cr, f.x0, y);
    cairo_line_to(cr, f.x0 - kTickLen, y);
    cairo_stroke(cr);
    draw_text(cr, L.yt.labels[i], f.x0 - kTickLen - 1.5, y + kTickFont * 0.35, kTickFont, 1);
  }
  draw_text(cr, c.xlabel, 0.5 * (f.x0 + f.x1), cell.y + cell.h - kPad, kLabelFont, 0.5);
  cairo_save(cr);
  cairo_translate(cr, cell.x + kPad + kLabelFont * 0.8, 0.5 * (f.y0 + f.y1));
  cairo_rotate(cr, -M_PI / 2);
  draw_text(cr, c.ylabel, 0, 0, kLabelFont, 0.5);
  cairo_restore(cr);
  // legend
  const auto entries = legend_entries(c);
  if (L.legend == LegendPlace::None) return;
  for (size_t i = 0; i < entries.size(); ++i) {
    const int col = int(i) % L.legend_cols, row = int(i) / L.legend_cols;
    draw_legend_entry(cr, c, *entries[i], L.legend_x + 2 + col * L.legend_col_w,
                      L.legend_y + 2 + kEntryH * (row + 0.5));
  }
}

void draw_all(cairo_t* cr, const Chart& c, const Layout& L) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw_panel(cr, c, L);
}

Layout layout(const Chart& c, cairo_t* measure, const Cell& cell = {}) {
  Layout L;
  L.cell = cell;
  Frame& f = L.frame;
  f.log2x = c.log2x;
  f.log10y = c.log10y;
  f.categorical = !c.xcategories.empty();
  // x window and ticks
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo;
  for (const auto& s : c.series)
    for (size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && (!c.log2x || s.x[i] > 0)) {
        xlo = std::min(xlo, s.x[i]);
        xhi = std::max(xhi, s.x[i]);
      }
  if (!std::isfinite(xlo)) xlo = c.log2x ? 1 : 0, xhi = c.log2x ? 2 : 1;
  if (f.categorical) {
    f.xmin = -0.5;
    f.xmax = double(c.xcategories.size()) - 0.5;
    for (size_t i = 0; i < c.xcategories.size(); ++i) {
      L.xt.at.push_back(double(i));
      L.xt.labels.push_back(c.xcategories[i]);
    }
  } else if (c.log2x) {
    const double a = std::floor(std::log2(xlo) + 1e-9), b = std::ceil(std::log2(xhi) - 1e-9);
    f.xmin = std::log2(xlo) - 0.35;
    f.xmax = std::max(std::log2(xhi), std::log2(xlo) + 1) + 0.35;
    const int every = (b - a) > 9 ? 2 : 1;  // keep labels apart on wide sweeps
    for (double e = a; e <= b + 1e-9; e += every) {
      if (e < f.xmin || e > f.xmax) continue;
      L.xt.at.push_back(e);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", std::exp2(e));  // 0.5, 1, 2 on a log axis of nest sizes
      L.xt.labels.push_back(buf);
    }
  } else {
    if (xlo > 0 && c.y_from_zero && c.x_from_zero) xlo = 0;  // time axes start at 0
    if (xhi <= xlo) xhi = xlo + 1;
    // a factor's axis: half a tenth of the range of room either side for the dodged points
    const double pad = c.x_from_zero ? 0 : 0.06 * (xhi - xlo);
    f.xmin = xlo - pad;
    f.xmax = xhi + pad;
    L.xt = linear_ticks(xlo, xhi, nice_step(xhi - xlo, 5));
  }
  // y window and ticks
  double ylo, yhi;
  y_extent(c, ylo, yhi);
  if (!std::isfinite(ylo)) ylo = 0, yhi = 1;
  for (double y : c.hlines) ylo = std::min(ylo, y), yhi = std::max(yhi, y);
  if (std::isfinite(c.y_min) && std::isfinite(c.y_max)) ylo = c.y_min, yhi = c.y_max;
  if (c.log10y) {
    // in decades, 5 % room either side; nothing drawn from 0
    if (!(ylo > 0)) ylo = yhi > 0 ? yhi / 10 : 1;
    if (!(yhi > 0)) yhi = ylo * 10;
    double a = std::log10(ylo), b = std::log10(yhi);
    if (b - a < 0.3) a -= 0.15, b += 0.15;
    f.ymin = a - 0.05 * (b - a);
    f.ymax = b + 0.05 * (b - a);
    L.yt = log10_ticks(f.ymin, f.ymax);
  }
  if (c.y_from_zero && ylo >= 0 && !c.log10y) ylo = 0;
  if (yhi - ylo <= 0) yhi = ylo + (ylo == 0 ? 1 : std::fabs(ylo) * 0.1);
  // 5% headroom above the data (and below it, when the axis does not start at 0)
  const double yrange = yhi - ylo;
  if (!c.log10y) {
    f.ymin = c.y_from_zero && ylo >= 0 ? 0 : ylo - 0.05 * yrange;
    f.ymax = yhi + 0.05 * yrange;
    const double ystep = nice_step(f.ymax - f.ymin, 4);
    L.yt = linear_ticks(f.ymin, f.ymax, ystep);
  }
  // margins from the text they hold
  double ytw = 0;
  for (const auto& s : L.yt.labels) ytw = std::max(ytw, text_width(measure, s, kTickFont));
  f.x0 = cell.x + kPad + kLabelFont * 1.2 + ytw + kTickLen + 2;
  f.x1 = cell.x + cell.w - kPad - 4;  // half a tick label of room for the last x tick
  f.y0 = cell.y + kPad + 2 + (c.title.empty() ? 0 : kLabelFont * 1.3);
  f.y1 = cell.y + cell.h - kPad - kLabelFont * 1.25 - kTickFont * 1.2 - kTickLen;
  if (f.categorical && !L.xt.labels.empty()) {
    // category labels wider than their slot are slanted, and the plot rises to make room
    double widest = 0;
    for (const auto& s : L.xt.labels) widest = std::max(widest, text_width(measure, s, kTickFont));
    if (widest > 0.92 * (f.x1 - f.x0) / double(L.xt.labels.size())) {
      L.xlabels_slanted = true;
      f.y1 -= std::min(widest * M_SQRT1_2 + kTickFont * 0.2, 0.35 * cell.h) - kTickFont * 0.9;
    }
  }
  // legend box for one column
  const auto entries = legend_entries(c);
  if (entries.empty()) return L;
  double tw = 0;
  for (const auto* s : entries) tw = std::max(tw, text_width(measure, s->label, kLegendFont));
  L.legend_col_w = kSwatch + 2.5 + tw + 5;
  L.legend_w = L.legend_col_w + 4;
  L.legend_h = kEntryH * double(entries.size()) + 4;
  return L;
}

// fraction of the data layer's coverage inside rectangle (pt) of an A8 raster at `scale` px/pt
double coverage(cairo_surface_t* a8, double scale, double x, double y, double w, double h) {
  cairo_surface_flush(a8);
  const unsigned char* data = cairo_image_surface_get_data(a8);
  const int stride = cairo_image_surface_get_stride(a8);
  const int W = cairo_image_surface_get_width(a8), H = cairo_image_surface_get_height(a8);
  const int i0 = std::max(0, int(x * scale)), i1 = std::min(W, int((x + w) * scale) + 1);
  const int j0 = std::max(0, int(y * scale)), j1 = std::min(H, int((y + h) * scale) + 1);
  double sum = 0;
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) sum += data[j * stride + i];
  return sum;
}

void place_legend(const Chart& c, Layout& L) {
  const auto entries = legend_entries(c);
  if (entries.empty()) return;
  Frame& f = L.frame;
  // rasterize the data layer and pick the corner it leaves empty
  const double scale = 2;
  cairo_surface_t* a8 = cairo_image_surface_create(CAIRO_FORMAT_A8, int(kFigureWidthPt * scale) + 1,
                                                   int(kFigureHeightPt * scale) + 1);
  cairo_t* cr = cairo_create(a8);
  cairo_scale(cr, scale, scale);
  draw_data(cr, c, f);
  cairo_destroy(cr);
  const double in = 2, margin = 2;  // pt: inset from the axes; clearance around the box
  const double w = L.legend_w, h = L.legend_h;
  struct Cand {
    LegendPlace p;
    double x, y;
  };
  const Cand cands[] = {{LegendPlace::TopRight, f.x1 - in - w, f.y0 + in},
                        {LegendPlace::TopLeft, f.x0 + in + 4, f.y0 + in},
                        {LegendPlace::BottomRight, f.x1 - in - w, f.y1 - in - h},
                        {LegendPlace::BottomLeft, f.x0 + in + 4, f.y1 - in - h}};
  double best = std::numeric_limits<double>::infinity();
  const Cand* pick = nullptr;
  if (w < (f.x1 - f.x0) * 0.6 && h < (f.y1 - f.y0) * 0.6)
    for (const Cand& k : cands) {
      const double cov = coverage(a8, scale, k.x - margin, k.y - margin, w + 2 * margin, h + 2 * margin);
      if (cov < best) best = cov, pick = &k;
    }
  cairo_surface_destroy(a8);
  if (pick && best == 0) {
    L.legend = pick->p;
    L.legend_x = pick->x;
    L.legend_y = pick->y;
    return;
  }
  // no empty corner: legend rows above the plot area, which shrinks to make room
  const double avail = kFigureWidthPt - 2 * kPad;
  L.legend_cols = std::max(1, std::min(int(entries.size()), int(avail / L.legend_col_w)));
  const int rows = int((entries.size() + size_t(L.legend_cols) - 1) / size_t(L.legend_cols));
  L.legend = LegendPlace::Above;
  L.legend_x = std::max(kPad, 0.5 * (f.x0 + f.x1) - 0.5 * L.legend_cols * L.legend_col_w);
  L.legend_y = kPad - 1;
  L.legend_w = L.legend_cols * L.legend_col_w;
  L.legend_h = rows * kEntryH + 4;
  f.y0 = L.legend_y + L.legend_h + 3;
}

// inserts a pHYs chunk (pixels per metre) after IHDR so viewers and journals see 300 dpi
std::string with_dpi(const std::string& png, double dpi) {
  static uint32_t table[256];
  if (!table[1])
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      table[n] = c;
    }
  auto be32 = [](uint32_t v) {
    return std::string{char(v >> 24), char((v >> 16) & 0xFF), char((v >> 8) & 0xFF), char(v & 0xFF)};
  };
  const uint32_t ppm = uint32_t(std::lround(dpi / 0.0254));
  std::string body = "pHYs" + be32(ppm) + be32(ppm) + std::string(1, '\1');
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char ch : body) crc = table[(crc ^ ch) & 0xFF] ^ (crc >> 8);
  const std::string chunk = be32(9) + body + be32(crc ^ 0xFFFFFFFFu);
  constexpr size_t kAfterIhdr = 8 + 8 + 13 + 4;  // signature, IHDR length+type, data, CRC
  return png.substr(0, kAfterIhdr) + chunk + png.substr(kAfterIhdr);
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int len) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), len);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_surface_t* s, const std::string& path) {
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": " + cairo_status_to_string(cairo_surface_status(s)));
}

}  // namespace

const char* legend_place_name(LegendPlace p) {
  switch (p) {
    case LegendPlace::None: return "none";
    case LegendPlace::TopLeft: return "top left";
    case LegendPlace::TopRight: return "top right";
    case LegendPlace::BottomLeft: return "bottom left";
    case LegendPlace::BottomRight: return "bottom right";
    case LegendPlace::Above: return "above the plot";
  }
  return "?";
}

void style_series(Series& s, int i) {
  s.marker_shape = i % kMarkerShapes;
  s.line_style = i % kLineStyles;
}

double dodge_offset(int i, int k, double per, double max_total) {
  if (k <= 1) return 0;
  const double step = std::min(per, max_total / double(k - 1));
  return step * (i - (k - 1) / 2.0);
}

Chart single_level_layout(const Chart& c) {
  if (c.stacked || c.series.size() < 2) return c;
  // the one x value every drawn point has
  double only = kNaN;
  for (const auto& s : c.series) {
    if (s.label.empty()) return c;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (i < s.y.size() && !std::isfinite(s.y[i])) continue;
      if (std::isnan(only)) only = s.x[i];
      else if (s.x[i] != only) return c;
    }
  }
  if (std::isnan(only)) return c;
  // names that would need more than a third of the height slanted stay in a legend, the
  // categories unlabelled (the legend goes into a corner or above, never beside the data)
  double widest = 0;
  {
    cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 4, 4);
    cairo_t* cr = cairo_create(surf);
    for (const auto& s : c.series) widest = std::max(widest, text_width(cr, s.label, kTickFont));
    cairo_destroy(cr);
    cairo_surface_destroy(surf);
  }
  const bool ticks_name = widest * M_SQRT1_2 <= kFigureHeightPt / 3;
  Chart out = c;
  out.xcategories.clear();
  out.log2x = false;
  std::string level;
  if (!c.xcategories.empty()) {
    level = c.xcategories[size_t(std::lround(only))];
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", only);
    level = buf;
  }
  out.xlabel = c.xlabel + ": " + level;
  for (size_t k = 0; k < out.series.size(); ++k) {
    Series& s = out.series[k];
    out.xcategories.push_back(ticks_name ? s.label : "");
    if (ticks_name) s.label.clear();  // the tick names it
    s.x_dodge = 0;
    for (double& x : s.x) x = double(k);
    for (double& x : s.dot_x) x = double(k);
  }
  return out;
}

namespace {

std::string svg_escape(const std::string& t) {
  std::string o;
  for (char ch : t) {
    if (ch == '&') o += "&amp;";
    else if (ch == '<') o += "&lt;";
    else if (ch == '>') o += "&gt;";
    else if (ch == '"') o += "&quot;";
    else o += ch;
  }
  return o;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::fabs(v) < 5e-4 ? 0.0 : v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

// the labels as SVG <text> elements (superscripts as <tspan>s), black, in the house font
std::string svg_text_layer(const std::vector<TextItem>& items) {
  // xml:space keeps the space after a superscript ("E^L (retreat)")
  std::string out = "<g font-family=\"" + std::string(kFont) + "\" fill=\"rgb(0%,0%,0%)\" xml:space=\"preserve\">\n";
  for (const auto& t : items) {
    const char* anchor = t.ax < 0.25 ? "start" : (t.ax > 0.75 ? "end" : "middle");
    out += "<text transform=\"translate(" + num(t.x) + "," + num(t.y) + ")" +
           (std::fabs(t.angle) > 1e-6 ? " rotate(" + num(t.angle) + ")" : "") + "\" font-size=\"" + num(t.size) +
           "\" text-anchor=\"" + anchor + "\">";
    const double rise = t.size * 0.4;
    bool up = false;
    for (const auto& [run, sup] : runs_of(t.text)) {
      if (sup) out += "<tspan dy=\"" + num(-rise) + "\" font-size=\"" + num(t.size * 0.7) + "\">";
      else out += up ? "<tspan dy=\"" + num(rise) + "\">" : "<tspan>";
      out += svg_escape(run) + "</tspan>";
      up = sup;
    }
    out += "</text>\n";
  }
  return out + "</g>\n";
}

// writes one drawing of w x h pt in each format: PNG at kPngDpi with its pHYs chunk, SVG, PDF
void write_formats(const std::string& base, const std::vector<std::string>& formats, double w, double h,
                   const std::function<void(cairo_t*)>& draw) {
  for (const std::string& fmt : formats) {
    const std::string path = base + "." + fmt;
    if (fmt == "png") {
      const double s = kPngDpi / 72.0;
      cairo_surface_t* surf =
          cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(std::lround(w * s)), int(std::lround(h * s)));
      cairo_t* cr = cairo_create(surf);
      cairo_scale(cr, s, s);
      draw(cr);
      cairo_destroy(cr);
      std::string bytes;
      const cairo_status_t st = cairo_surface_write_to_png_stream(surf, append_bytes, &bytes);
      cairo_surface_destroy(surf);
      if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(path + ": " + cairo_status_to_string(st));
      write_text_atomic(path, with_dpi(bytes, kPngDpi));
    } else if (fmt == "svg" || fmt == "pdf") {
      // drawn into memory, then written whole: a full disk leaves any earlier figure as it was
      std::string bytes;
      cairo_surface_t* surf = fmt == "svg" ? cairo_svg_surface_create_for_stream(append_bytes, &bytes, w, h)
                                           : cairo_pdf_surface_create_for_stream(append_bytes, &bytes, w, h);
      check(surf, path);
      cairo_t* cr = cairo_create(surf);
      std::vector<TextItem> text;
      if (fmt == "svg") g_svg_text = &text;
      draw(cr);
      g_svg_text = nullptr;
      cairo_destroy(cr);
      cairo_surface_finish(surf);
      const cairo_status_t st = cairo_surface_status(surf);
      cairo_surface_destroy(surf);
      if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(path + ": " + cairo_status_to_string(st));
      if (fmt == "svg") {
        const size_t end = bytes.rfind("</svg>");
        if (end == std::string::npos) throw std::runtime_error(path + ": Cairo wrote no </svg>");
        bytes.insert(end, svg_text_layer(text));
      }
      write_text_atomic(path, bytes);
    } else {
      throw std::invalid_argument("unknown figure format '" + fmt + "'");
    }
  }
}

// a scratch context for measuring text
struct Measure {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 4, 4);
  cairo_t* cr = cairo_create(surface);
  ~Measure() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
};

}  // namespace

LegendPlace render_chart(const Chart& chart, const std::string& base, const std::vector<std::string>& formats) {
  Layout L;
  {
    Measure m;
    L = layout(chart, m.cr);
  }
  place_legend(chart, L);
  write_formats(base, formats, kFigureWidthPt, kFigureHeightPt, [&](cairo_t* cr) { draw_all(cr, chart, L); });
  return L.legend;
}

void render_panels(const std::vector<Chart>& panels, int columns, const std::string& base,
                   const std::vector<std::string>& formats) {
  columns = std::max(1, std::min(columns, int(panels.size())));
  const int rows = int((panels.size() + size_t(columns) - 1) / size_t(columns));
  const double w = columns * kFigureWidthPt;
  // the shared legend: each label once, in the order the panels first show it
  std::vector<const Series*> entries;
  for (const auto& p : panels)
    for (const auto* s : legend_entries(p))
      if (std::none_of(entries.begin(), entries.end(), [&](const Series* e) { return e->label == s->label; }))
        entries.push_back(s);
  Measure m;
  double tw = 0;
  for (const auto* s : entries) tw = std::max(tw, text_width(m.cr, s->label, kLegendFont));
  const double col_w = kSwatch + 2.5 + tw + 5;
  const int legend_cols = std::max(1, std::min(int(entries.size()), int((w - 2 * kPad) / col_w)));
  const int legend_rows = entries.empty() ? 0 : int((entries.size() + size_t(legend_cols) - 1) / size_t(legend_cols));
  const double strip = entries.empty() ? 0 : legend_rows * kEntryH + 6;
  const double h = strip + rows * kFigureHeightPt;
  std::vector<Layout> layouts;
  for (size_t i = 0; i < panels.size(); ++i) {
    const Cell cell{double(int(i) % columns) * kFigureWidthPt, strip + double(int(i) / columns) * kFigureHeightPt,
                    kFigureWidthPt, kFigureHeightPt};
    layouts.push_back(layout(panels[i], m.cr, cell));
    layouts.back().legend = LegendPlace::None;
  }
  const double legend_x = std::max(kPad, 0.5 * w - 0.5 * legend_cols * col_w);
  write_formats(base, formats, w, h, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (size_t i = 0; i < panels.size(); ++i) draw_panel(cr, panels[i], layouts[i]);
    for (size_t i = 0; i < entries.size(); ++i)
      draw_legend_entry(cr, panels[0], *entries[i], legend_x + 2 + double(int(i) % legend_cols) * col_w,
                        kPad + kEntryH * (double(int(i) / legend_cols) + 0.5));
  });
}

}  // namespace battswarm::analysis
