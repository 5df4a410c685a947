// A small Cairo chart renderer with one house style for every battswarm figure.
//
// SVG structure (documented so tests and users can count what was drawn): Cairo's SVG writer
// emits each stroke as a <path> whose style carries its miter limit. Every plotted series
// strokes exactly one path with miter limit kSeriesMiter, every legend entry exactly one with
// kLegendMiter; nothing else uses these values (round joins make the miter limit invisible).
// A series' markers are one path whose outline is stroked with miter limit kMarkerMiter (a legend
// entry's marker: kLegendMarkerMiter). SVG text is kept as <text> elements (one per label), not
// glyph paths, so that labels stay editable.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace battswarm::analysis {

inline constexpr double kSeriesMiter = 7;
inline constexpr double kLegendMiter = 6;
inline constexpr double kMarkerMiter = 5;
inline constexpr double kLegendMarkerMiter = 4;
// Marker shapes and line styles: a series' index in its figure picks one of each, so that a
// greyscale print tells the series apart without hue.
inline constexpr int kMarkerShapes = 8;  // filled circle, square, triangle, diamond, triangle down; open circle, square, triangle
inline constexpr int kLineStyles = 8;    // solid, dashed, dotted, dash-dot, long dash, dash-dot-dot, short dash, long dash-dot
inline constexpr double kFigureWidthPt = 252;    // pt: 3.5 in, one journal column
inline constexpr double kFigureHeightPt = 187.2;  // pt: 2.6 in
inline constexpr double kPngDpi = 300;

struct Rgb {
  double r = 0, g = 0, b = 0;
};
// The Okabe-Ito colour-blind-safe palette.
namespace okabe_ito {
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kOrange{0xE6 / 255.0, 0x9F / 255.0, 0x00 / 255.0};
inline constexpr Rgb kSkyBlue{0x56 / 255.0, 0xB4 / 255.0, 0xE9 / 255.0};
inline constexpr Rgb kGreen{0x00 / 255.0, 0x9E / 255.0, 0x73 / 255.0};
inline constexpr Rgb kYellow{0xF0 / 255.0, 0xE4 / 255.0, 0x42 / 255.0};
inline constexpr Rgb kBlue{0x00 / 255.0, 0x72 / 255.0, 0xB2 / 255.0};
inline constexpr Rgb kVermillion{0xD5 / 255.0, 0x5E / 255.0, 0x00 / 255.0};
inline constexpr Rgb kPurple{0xCC / 255.0, 0x79 / 255.0, 0xA7 / 255.0};
inline constexpr Rgb kGrey{0.6, 0.6, 0.6};
}  // namespace okabe_ito

struct Series {
  std::string label;          // legend text; empty: no legend entry (e.g. the 2nd..nth robot)
  Rgb color;
  bool dashed = false;        // line style 1 unless line_style says otherwise
  int line_style = -1;        // 0..kLineStyles-1; -1: dashed ? 1 : 0
  bool markers = false;       // a marker of marker_shape at each point
  int marker_shape = 0;       // 0..kMarkerShapes-1
  bool band = false;          // lo..hi drawn as a shaded band under the line, not as error bars
  bool step = false;          // hold each y until the next x (thresholds between rounds)
  double width = 1.0;         // pt
  double alpha = 1.0;
  std::vector<double> x, y;   // NaN y breaks the line
  std::vector<double> lo, hi; // error bar ends per point (empty or NaN: no bar)
  double x_dodge = 0;         // octaves (log2 x only): shifts this series sideways for legibility
  std::vector<double> dot_x, dot_y;  // the runs behind the points: faint dots, dodged like the series
};

// Gives series i of k its own marker shape and line style (both cycle after 8).
void style_series(Series& s, int i);

// The sideways shift of series i of k: `per` apart, but all k together span at most `max_total`
// (octaves on a log2 axis, category widths on a categorical one), so 8 series stay near their x.
double dodge_offset(int i, int k, double per, double max_total);

struct Chart {
  std::string xlabel, ylabel;  // with units, e.g. "swarm size (robots)"
  std::string title;           // above the plot area (panels); empty: none
  bool log2x = false;
  bool log10y = false;         // log10 y axis: values <= 0 are not drawn
  bool x_from_zero = true;     // a linear x axis starts at 0 when all x are >= 0 (time axes)
  // categories of the x axis: x values are their indexes 0..k-1, evenly spaced, each tick labelled
  // with its category; x_dodge is then in category widths
  std::vector<std::string> xcategories;
  bool stacked = false;        // series are layers of a stacked area plot (same x for all)
  bool y_from_zero = true;     // the y axis starts at 0 when all data are >= 0
  double y_min = NAN, y_max = NAN;  // a fixed y window when both are finite (panels share one)
  std::vector<double> hlines;  // thin grey reference lines at these y (e.g. gain 1)
  std::vector<Series> series;
};

// A chart whose series all sit at one x value (one swarm size, one level) laid out as a dot plot:
// the series become the x categories, each tick labelled with its series' label (no legend), and
// the x label names the one value, e.g. "swarm size (robots): 32". Names too long to slant
// within a third of the figure's height keep their legend entries, the ticks then unlabelled.
// Other charts are returned as they are.
Chart single_level_layout(const Chart& chart);

// Where the legend ended up, for tests and notes.
enum class LegendPlace { None, TopLeft, TopRight, BottomLeft, BottomRight, Above };
const char* legend_place_name(LegendPlace p);

// Draws `chart` into `base`.{png,svg,pdf} for each format in `formats` ("png", "svg", "pdf").
// PNG: 300 dpi, 1050 px wide, with a pHYs chunk saying so. Returns the legend placement.
// Throws std::runtime_error when a file cannot be written.
LegendPlace render_chart(const Chart& chart, const std::string& base,
                         const std::vector<std::string>& formats);

// Draws `panels` as one figure, `columns` panels per row, each panel a kFigureWidthPt x
// kFigureHeightPt cell, under one shared legend strip (the labelled series of all panels, each
// label once). SVG counting as above: every panel's series, and one legend entry per label.
void render_panels(const std::vector<Chart>& panels, int columns, const std::string& base,
                   const std::vector<std::string>& formats);

}  // namespace battswarm::analysis
