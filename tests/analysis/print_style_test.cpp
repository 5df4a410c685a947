// Print-ready figures, read back from the SVG Cairo wrote: each series its own marker shape and
// dash pattern, sideways offsets bounded, labels kept as <text>, one-level charts as dot plots,
// and proportions' intervals inside [0, 1].
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "analysis/data.h"
#include "analysis/figures.h"
#include "analysis/plot.h"
#include "analysis/proportion.h"
#include "analysis/stats.h"
#include "sim/state_palette.h"
#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

using testing::read_file;

struct SvgPath {
  std::string style, d;
};

std::vector<SvgPath> paths_with(const std::string& svg, const std::string& style_part) {
  std::vector<SvgPath> out;
  static const std::regex re("<path style=\"([^\"]*)\" d=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    if ((*it)[1].str().find(style_part) != std::string::npos) out.push_back({(*it)[1].str(), (*it)[2].str()});
  return out;
}

std::string style_value(const std::string& style, const std::string& key) {
  const size_t p = style.find(key + ":");
  if (p == std::string::npos) return "";
  const size_t e = style.find(';', p);
  return style.substr(p + key.size() + 1, e - p - key.size() - 1);
}

// the commands and points of a path's first sub-path, the points relative to its bounding box's centre
struct SubPath {
  std::string commands;
  std::vector<std::pair<double, double>> points;
  double cx = 0, cy = 0;
};

SubPath first_subpath(const std::string& d) {
  SubPath s;
  std::stringstream ss(d);
  std::string tok;
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  while (ss >> tok) {
    if (tok == "Z") break;
    if (std::isalpha(static_cast<unsigned char>(tok[0]))) {
      s.commands += tok;
      continue;
    }
    double x = std::stod(tok), y = 0;
    ss >> y;
    s.points.push_back({x, y});
    xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  s.cx = 0.5 * (xmin + xmax);
  s.cy = 0.5 * (ymin + ymax);
  for (auto& [x, y] : s.points) x -= s.cx, y -= s.cy;
  return s;
}

// a shape's signature: open (white inside) or filled, its commands, its points to 0.1 pt
std::string shape_of(const SvgPath& p) {
  const SubPath s = first_subpath(p.d);
  std::string sig = style_value(p.style, "fill") == "rgb(100%,100%,100%)" ? "open:" : "filled:";
  sig += s.commands;
  char buf[48];
  for (const auto& [x, y] : s.points) {
    std::snprintf(buf, sizeof buf, " %.1f,%.1f", x + 0.0, y + 0.0);
    sig += buf;
  }
  return sig;
}

const Rgb kEight[] = {okabe_ito::kBlack, okabe_ito::kOrange,     okabe_ito::kSkyBlue, okabe_ito::kGreen,
                      okabe_ito::kBlue,  okabe_ito::kVermillion, okabe_ito::kPurple,  okabe_ito::kYellow};

Chart eight_series_chart() {
  Chart c;
  c.xlabel = "swarm size (robots)";
  c.ylabel = "η′ (resources / battery)";
  c.log2x = true;
  for (int i = 0; i < 8; ++i) {
    Series s;
    s.label = "method " + std::to_string(i);
    s.color = kEight[i];
    s.markers = true;
    style_series(s, i);
    s.x_dodge = dodge_offset(i, 8, 0.06, 0.24);
    for (double x : {2.0, 4.0, 8.0, 16.0}) {
      s.x.push_back(x);
      s.y.push_back(1 + 0.1 * i + 0.01 * x);
      s.lo.push_back(s.y.back() - 0.05);
      s.hi.push_back(s.y.back() + 0.05);
    }
    c.series.push_back(s);
  }
  return c;
}

TEST(PrintStyle, EachSeriesHasItsOwnMarkerAndDash) {
  const std::string dir = testing::temp_dir("eight");
  render_chart(eight_series_chart(), dir + "/eight", {"svg"});
  const std::string svg = read_file(dir + "/eight.svg");
  const auto markers = paths_with(svg, "stroke-miterlimit:5;");
  ASSERT_EQ(markers.size(), 8u);  // one marker path per series
  std::set<std::string> shapes;
  for (const auto& m : markers) shapes.insert(shape_of(m));
  EXPECT_EQ(shapes.size(), 8u) << *shapes.begin();
  // the legend shows the same 8 shapes
  std::set<std::string> legend_shapes;
  for (const auto& m : paths_with(svg, "stroke-miterlimit:4;")) legend_shapes.insert(shape_of(m));
  EXPECT_EQ(legend_shapes, shapes);
  const auto lines = paths_with(svg, "stroke-miterlimit:7;");
  ASSERT_EQ(lines.size(), 8u);
  std::set<std::string> dashes;
  for (const auto& l : lines) dashes.insert(style_value(l.style, "stroke-dasharray"));
  EXPECT_EQ(dashes.size(), 8u);  // 7 patterns and one solid line (no dasharray)
  EXPECT_EQ(dashes.count(""), 1u);
}

TEST(PrintStyle, EightSeriesStayWithinAQuarterOctave) {
  EXPECT_NEAR(dodge_offset(7, 8, 0.06, 0.24) - dodge_offset(0, 8, 0.06, 0.24), 0.24, 1e-12);
  EXPECT_NEAR(dodge_offset(1, 2, 0.06, 0.24) - dodge_offset(0, 2, 0.06, 0.24), 0.06, 1e-12);
  EXPECT_EQ(dodge_offset(0, 1, 0.06, 0.24), 0);
  // in the drawing: the 8 markers at x = 2 span at most a quarter of the distance from tick 2 to tick 4
  const std::string dir = testing::temp_dir("spread");
  render_chart(eight_series_chart(), dir + "/eight", {"svg"});
  const std::string svg = read_file(dir + "/eight.svg");
  auto tick_x = [&](const std::string& label) {
    const std::regex re("<text transform=\"translate\\(([0-9.]+),[0-9.]+\\)\"[^>]*><tspan>" + label + "</tspan>");
    std::smatch m;
    EXPECT_TRUE(std::regex_search(svg, m, re)) << label;
    return std::stod(m[1].str());
  };
  const double octave = tick_x("4") - tick_x("2");
  ASSERT_GT(octave, 10);
  double lo = 1e9, hi = -1e9;
  for (const auto& m : paths_with(svg, "stroke-miterlimit:5;")) {
    const double cx = first_subpath(m.d).cx;  // the first marker: x = 2
    lo = std::min(lo, cx), hi = std::max(hi, cx);
  }
  EXPECT_NEAR((hi - lo) / octave, 0.24, 0.01);
}

TEST(PrintStyle, SvgLabelsAreTextElements) {
  const std::string dir = testing::temp_dir("text");
  Chart c = eight_series_chart();
  c.series.resize(2);
  c.series[0].label = "E^L (retreat) & <more>";
  render_chart(c, dir + "/two", {"svg"});
  const std::string svg = read_file(dir + "/two.svg");
  EXPECT_EQ(svg.find("glyph"), std::string::npos);  // no text drawn as glyph outlines
  EXPECT_NE(svg.find("xml:space=\"preserve\""), std::string::npos);  // the space after a superscript stays
  EXPECT_NE(svg.find("><tspan>swarm size (robots)</tspan></text>"), std::string::npos);
  EXPECT_NE(svg.find("rotate(-90)\" font-size=\"8\" text-anchor=\"middle\"><tspan>η′ (resources / battery)</tspan>"),
            std::string::npos);
  EXPECT_NE(svg.find("<tspan>method 1</tspan>"), std::string::npos);
  // a superscript is a raised, smaller tspan; markup characters are escaped
  EXPECT_NE(svg.find("<tspan>E</tspan><tspan dy=\"-2.6\" font-size=\"4.55\">L</tspan><tspan dy=\"2.6\"> (retreat) "
                     "&amp; &lt;more&gt;</tspan>"),
            std::string::npos)
      << svg.substr(svg.find("<g font-family"));
  for (const char* tick : {">2<", ">4<", ">8<", ">16<"}) EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  // and the file stays well formed: every <text> closed
  int open = 0, close = 0;
  for (size_t p = svg.find("<text "); p != std::string::npos; p = svg.find("<text ", p + 1)) ++open;
  for (size_t p = svg.find("</text>"); p != std::string::npos; p = svg.find("</text>", p + 1)) ++close;
  EXPECT_EQ(open, close);
  EXPECT_GT(open, 10);
}

TEST(PrintStyle, OneLevelIsADotPlotWithoutALegend) {
  Chart c;
  c.xlabel = "swarm size (robots)";
  c.ylabel = "η′ (resources / battery)";
  c.log2x = true;
  for (int i = 0; i < 3; ++i) {
    Series s;
    s.label = "method " + std::to_string(i);
    s.markers = true;
    s.x = {32};
    s.y = {1.0 + i};
    s.lo = {0.5 + i};
    s.hi = {1.5 + i};
    s.x_dodge = dodge_offset(i, 3, 0.06, 0.24);
    c.series.push_back(s);
  }
  const Chart dot = single_level_layout(c);
  EXPECT_EQ(dot.xcategories, (std::vector<std::string>{"method 0", "method 1", "method 2"}));
  EXPECT_EQ(dot.xlabel, "swarm size (robots): 32");
  for (size_t i = 0; i < dot.series.size(); ++i) {
    EXPECT_TRUE(dot.series[i].label.empty());
    EXPECT_EQ(dot.series[i].x, std::vector<double>{double(i)});
  }
  const std::string dir = testing::temp_dir("one");
  EXPECT_EQ(render_chart(dot, dir + "/one", {"svg"}), LegendPlace::None);
  const std::string svg = read_file(dir + "/one.svg");
  EXPECT_EQ(testing::count_of(svg, "stroke-miterlimit:6;"), 0);
  EXPECT_NE(svg.find("<tspan>method 2</tspan>"), std::string::npos);
  EXPECT_NE(svg.find("<tspan>swarm size (robots): 32</tspan>"), std::string::npos);
  // names too long to slant keep their legend, the ticks unlabelled
  Chart wide = c;
  wide.series[1].label = "Null-informed (arena.nest_size.x=0.5, energy.alpha_s=0.02, w3=0.01)";
  const Chart kept = single_level_layout(wide);
  EXPECT_EQ(kept.xcategories, (std::vector<std::string>{"", "", ""}));
  EXPECT_EQ(kept.series[1].label, wide.series[1].label);
  EXPECT_NE(render_chart(kept, dir + "/wide", {"svg"}), LegendPlace::None);
  EXPECT_EQ(testing::count_of(read_file(dir + "/wide.svg"), "stroke-miterlimit:6;"), 3);
  // two levels: left as it is
  c.series[0].x = {64};
  EXPECT_TRUE(single_level_layout(c).xcategories.empty());
}

TEST(Proportion, BootstrapIntervalStaysInsideZeroOne) {
  const std::vector<double> near_one = {1, 1, 1, 0.96, 1, 0.92};
  const Stats t = describe(near_one);
  EXPECT_GT(t.ci_high, 1);  // the t interval of a share near 1 leaves [0, 1]: the reason for this
  const Interval ci = proportion_ci(near_one);
  EXPECT_LE(ci.high, 1.0);
  EXPECT_GE(ci.low, 0.9);
  EXPECT_LT(ci.low, t.mean);
  const Interval zero = proportion_ci({0, 0, 0.04, 0});
  EXPECT_GE(zero.low, 0.0);
  const Interval all = proportion_ci({1, 1, 1});
  EXPECT_EQ(all.low, 1);
  EXPECT_EQ(all.high, 1);
  EXPECT_TRUE(std::isnan(proportion_ci({0.5}).low));
  EXPECT_TRUE(is_proportion("completion"));
  EXPECT_FALSE(is_proportion("eta_prime"));
}

TEST(CollectedFigure, OldBatchDrawsRWithANoteNeverOver125) {
  const std::string dir = testing::temp_dir("legacy");
  testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {4, 8};
  spec.eta_prime = testing::paper_like;
  testing::write_batch(dir, spec);
  const PlotResult res = plot_dir(dir, "collected", {"svg"});
  bool noted = false;
  for (const auto& n : res.notes) noted |= n.find("has no resources_existed column (an older batch)") != std::string::npos;
  EXPECT_TRUE(noted);
  const CsvTable fig = CsvTable::read(dir + "/figures/collected.csv");
  const BatchData b = load_batch(dir);
  const std::vector<Group> groups = aggregate(b);
  ASSERT_EQ(fig.rows(), groups.size());
  for (size_t r = 0; r < fig.rows(); ++r)
    EXPECT_NEAR(fig.num(r, fig.col("mean")), groups[r].stats.at("resources_collected").mean, 1e-4);
  EXPECT_NE(read_file(dir + "/figures/collected.svg").find("<tspan>resources collected</tspan>"), std::string::npos);
}

}  // namespace
}  // namespace battswarm::analysis

namespace battswarm::analysis {
namespace {

// the states figure draws each state in its colour of sim/state_palette.h, the video's and viewer's
TEST(StatesFigure, UsesTheOnePalette) {
  const std::string dir = testing::temp_dir("states");
  testing::write_run(dir, 6, 2);
  plot_dir(dir, "states", {"svg"});
  const std::string svg = read_file(dir + "/figures/states.svg");
  const std::regex re("stroke:rgb\\(([0-9.]+)%,([0-9.]+)%,([0-9.]+)%\\);[^\"]*stroke-miterlimit:7;");
  int matched = 0, series = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it, ++series) {
    const double r = std::stod((*it)[1].str()) * 2.55, g = std::stod((*it)[2].str()) * 2.55,
                 b = std::stod((*it)[3].str()) * 2.55;
    for (const Srgb8& c : kStateColors)
      if (std::fabs(r - c.r) < 0.5 && std::fabs(g - c.g) < 0.5 && std::fabs(b - c.b) < 0.5) {
        ++matched;
        break;
      }
  }
  EXPECT_GT(series, 1);
  EXPECT_EQ(matched, series);
}

}  // namespace
}  // namespace battswarm::analysis
