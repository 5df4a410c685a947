// A small Cairo chart renderer with one house style for every battswarm figure.
//
// SVG structure (documented so tests and users can count what was drawn): Cairo's SVG writer
// emits each stroke as a <path> whose style carries its miter limit. Every plotted series
// strokes exactly one path with miter limit kSeriesMiter, every legend entry exactly one with
// kLegendMiter; nothing else uses these values (round joins make the miter limit invisible).
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace battswarm::analysis {

inline constexpr double kSeriesMiter = 7;
inline constexpr double kLegendMiter = 6;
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
  bool dashed = false;
  bool markers = false;       // filled circle at each point
  bool step = false;          // hold each y until the next x (thresholds between rounds)
  double width = 1.0;         // pt
  double alpha = 1.0;
  std::vector<double> x, y;   // NaN y breaks the line
  std::vector<double> lo, hi; // error bar ends per point (empty or NaN: no bar)
  double x_dodge = 0;         // octaves (log2 x only): shifts this series sideways for legibility
};

struct Chart {
  std::string xlabel, ylabel;  // with units, e.g. "swarm size (robots)"
  std::string title;           // above the plot area (panels); empty: none
  bool log2x = false;
  // categories of the x axis: x values are their indexes 0..k-1, evenly spaced, each tick labelled
  // with its category; x_dodge is then in category widths
  std::vector<std::string> xcategories;
  bool stacked = false;        // series are layers of a stacked area plot (same x for all)
  bool y_from_zero = true;     // the y axis starts at 0 when all data are >= 0
  double y_min = NAN, y_max = NAN;  // a fixed y window when both are finite (panels share one)
  std::vector<double> hlines;  // thin grey reference lines at these y (e.g. gain 1 and 2)
  std::vector<Series> series;
};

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
