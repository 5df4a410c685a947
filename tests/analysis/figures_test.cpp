// Figures from synthetic recorded files: right size, not blank, and the expected number of
// series and legend entries, counted in the SVG by the miter-limit signature of analysis/plot.h.
#include "analysis/figures.h"

#include <cairo.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "analysis/csv.h"
#include "analysis/data.h"
#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

namespace fs = std::filesystem;
using testing::read_file;

int svg_series(const std::string& svg) { return testing::count_of(svg, "stroke-miterlimit:7;"); }
int svg_legend(const std::string& svg) { return testing::count_of(svg, "stroke-miterlimit:6;"); }

struct PngInfo {
  int width = 0, height = 0;
  double inked = 0;  // fraction of pixels that are not white
  int colored = 0;   // pixels close to a given colour
};

PngInfo png_info(const std::string& path, Rgb probe = {-1, -1, -1}) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << path;
  PngInfo info;
  info.width = cairo_image_surface_get_width(s);
  info.height = cairo_image_surface_get_height(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  long inked = 0;
  for (int y = 0; y < info.height; ++y)
    for (int x = 0; x < info.width; ++x) {
      const uint32_t px = *reinterpret_cast<const uint32_t*>(d + y * stride + 4 * x);
      const int r = (px >> 16) & 0xFF, g = (px >> 8) & 0xFF, b = px & 0xFF;
      if (r < 250 || g < 250 || b < 250) ++inked;
      if (probe.r >= 0 && std::abs(r - int(probe.r * 255)) < 12 && std::abs(g - int(probe.g * 255)) < 12 &&
          std::abs(b - int(probe.b * 255)) < 12)
        ++info.colored;
    }
  info.inked = double(inked) / (double(info.width) * info.height);
  cairo_surface_destroy(s);
  return info;
}

// the 300 dpi promise: a pHYs chunk of 11811 pixels per metre
bool png_says_300dpi(const std::string& path) {
  const std::string bytes = read_file(path);
  const size_t p = bytes.find("pHYs");
  if (p == std::string::npos) return false;
  auto be = [&](size_t at) {
    return (uint32_t(uint8_t(bytes[at])) << 24) | (uint32_t(uint8_t(bytes[at + 1])) << 16) |
           (uint32_t(uint8_t(bytes[at + 2])) << 8) | uint32_t(uint8_t(bytes[at + 3]));
  };
  return be(p + 4) == 11811 && be(p + 8) == 11811 && bytes[p + 12] == 1;
}

TEST(BatchFigures, AllFiguresWithExpectedSeries) {
  const std::string dir = testing::temp_dir("batch");
  testing::BatchSpec spec;
  spec.methods = testing::kAllMethods;
  spec.sizes = testing::kPaperSizes;
  spec.eta_prime = testing::paper_like;
  spec.failed = {3, 17};
  write_batch(dir, spec);
  const PlotResult res = plot_dir(dir, "all", figure_formats());
  EXPECT_EQ(res.written.size(), 4u * 4u);  // 4 figures x (png, svg, pdf, csv)
  const std::map<std::string, int> series = {{"fig1", 4}, {"fig2", 4}, {"eta", 8}, {"collected", 8}};
  for (const auto& [name, n] : series) {
    const std::string base = dir + "/figures/" + name;
    const PngInfo png = png_info(base + ".png");
    EXPECT_EQ(png.width, 1050) << name;  // 3.5 in at 300 dpi
    EXPECT_EQ(png.height, 780) << name;  // 2.6 in at 300 dpi
    EXPECT_GT(png.inked, 0.01) << name;
    EXPECT_LT(png.inked, 0.5) << name;
    EXPECT_TRUE(png_says_300dpi(base + ".png")) << name;
    const std::string svg = read_file(base + ".svg");
    EXPECT_EQ(svg_series(svg), n) << name;
    EXPECT_EQ(svg_legend(svg), n) << name;
    EXPECT_NE(svg.find("width=\"252pt\""), std::string::npos) << name;
    EXPECT_EQ(read_file(base + ".pdf").rfind("%PDF", 0), 0u) << name;
    // the data behind the figure: one row per (method, size)
    const CsvTable csv = CsvTable::read(base + ".csv");
    EXPECT_EQ(csv.rows(), size_t(n) * spec.sizes.size()) << name;
  }
  // fig2 draws Labella and Liu dashed, their +null variants solid: two dashed series paths
  const std::string fig2 = read_file(dir + "/figures/fig2.svg");
  int dashed = 0;
  for (size_t p = fig2.find("<path"); p != std::string::npos; p = fig2.find("<path", p + 1)) {
    const std::string element = fig2.substr(p, fig2.find('>', p) - p);
    dashed += element.find("stroke-miterlimit:7;") != std::string::npos &&
              element.find("stroke-dasharray") != std::string::npos;
  }
  EXPECT_EQ(dashed, 2);
  // fig1's n column excludes the two failed runs (indexes 3 and 17: baseline at 2 and 8 robots)
  const CsvTable fig1 = CsvTable::read(dir + "/figures/fig1.csv");
  int failed = 0, n_total = 0;
  for (size_t r = 0; r < fig1.rows(); ++r) {
    failed += int(fig1.integer(r, fig1.col("n_failed")));
    n_total += int(fig1.integer(r, fig1.col("n")));
  }
  EXPECT_EQ(failed, 2);
  EXPECT_EQ(n_total, 4 * 8 * 5 - 2);
  // the Null-informed green is on the PNG (markers, line, bars)
  EXPECT_GT(png_info(dir + "/figures/fig1.png", okabe_ito::kGreen).colored, 500);
}

TEST(BatchFigures, AbsentMethodsSkipWithNote) {
  const std::string dir = testing::temp_dir("some");
  testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {4, 16, 64};
  spec.eta_prime = testing::paper_like;
  write_batch(dir, spec);
  const PlotResult res = plot_dir(dir, "all", {"svg"});
  EXPECT_FALSE(fs::exists(dir + "/figures/fig2.svg"));
  bool noted = false, absent = false;
  for (const auto& n : res.notes) {
    noted |= n.rfind("fig2: skipped", 0) == 0;
    absent |= n.find("fig1: methods absent from the data: well, ill") == 0;
  }
  EXPECT_TRUE(noted);
  EXPECT_TRUE(absent);
  EXPECT_EQ(svg_series(read_file(dir + "/figures/fig1.svg")), 2);
  EXPECT_EQ(svg_legend(read_file(dir + "/figures/eta.svg")), 2);
  // asking for the skipped figure alone is not an error either
  EXPECT_NO_THROW(plot_dir(dir, "fig2", {"png"}));
  EXPECT_FALSE(fs::exists(dir + "/figures/fig2.png"));
}

TEST(Figures, BadRequestsAreInputErrors) {
  const std::string dir = testing::temp_dir("req");
  testing::BatchSpec spec;
  spec.methods = {"null"};
  spec.sizes = {4};
  spec.eta_prime = testing::paper_like;
  write_batch(dir, spec);
  EXPECT_THROW(plot_dir(dir, "states", {"png"}), InputError);  // a run figure asked of a batch
  EXPECT_THROW(plot_dir(dir, "fig9", {"png"}), InputError);
  EXPECT_THROW(plot_dir(dir, "all", {"jpg"}), InputError);
  EXPECT_THROW(plot_dir(dir + "/nowhere", "all", {"png"}), InputError);
  const std::string empty = testing::temp_dir("empty");
  try {
    plot_dir(empty, "all", {"png"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("neither a batch folder"), std::string::npos);
  }
}

TEST(RunFigures, AllFiguresWithExpectedSeries) {
  const std::string dir = testing::temp_dir("run");
  testing::write_run(dir, 20, 4);
  const PlotResult res = plot_dir(dir, "all", figure_formats());
  // resources 1, energy 3, thresholds of 20 robots: the medians of E^L and E^U and 3 robots' two
  // lines (one legend entry for them), states: 4 of 7 ever occupied
  const std::map<std::string, std::pair<int, int>> expect = {
      {"resources", {1, 1}}, {"energy", {3, 3}}, {"thresholds", {8, 3}}, {"states", {4, 4}}};
  for (const auto& [name, n] : expect) {
    const std::string base = dir + "/figures/" + name;
    const PngInfo png = png_info(base + ".png");
    EXPECT_EQ(png.width, 1050) << name;
    EXPECT_GT(png.inked, 0.01) << name;
    const std::string svg = read_file(base + ".svg");
    EXPECT_EQ(svg_series(svg), n.first) << name;
    EXPECT_EQ(svg_legend(svg), n.second) << name;
    EXPECT_TRUE(fs::exists(base + ".pdf")) << name;
  }
  EXPECT_EQ(CsvTable::read(dir + "/figures/resources.csv").rows(), 601u);
  const CsvTable th = CsvTable::read(dir + "/figures/thresholds.csv");
  EXPECT_EQ(th.header(), (std::vector<std::string>{"time_s", "EL_median", "EL_q1", "EL_q3", "EU_median", "EU_q1", "EU_q3"}));
  for (size_t r = 0; r < th.rows(); ++r) {
    EXPECT_LE(th.num(r, th.col("EL_q1")), th.num(r, th.col("EL_median")));
    EXPECT_LE(th.num(r, th.col("EL_median")), th.num(r, th.col("EL_q3")));
  }
  EXPECT_GT(th.rows(), 4u);
  // the two interquartile bands, filled faintly under the medians
  EXPECT_EQ(testing::count_of(read_file(dir + "/figures/thresholds.svg"), "fill-opacity:0.22;"), 2);
  // stacked states fill most of the plot area
  EXPECT_GT(png_info(dir + "/figures/states.png").inked, 0.3);
  bool capped = false;
  for (const auto& n : res.notes)
    capped |= n.find("thresholds: 20 robots as the median and quartiles, robots 0, 10, 19 drawn thin") != std::string::npos;
  EXPECT_TRUE(capped);
}

TEST(RunFigures, MalformedTimeseriesNamesFileAndLine) {
  const std::string dir = testing::temp_dir("badrun");
  testing::write_run(dir, 4, 2, 10);
  std::string ts = read_file(dir + "/timeseries.csv");
  ts.resize(ts.size() - 9);  // cut the last row short, as a killed run would
  testing::write_file(dir + "/timeseries.csv", ts);
  try {
    plot_dir(dir, "energy", {"png"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/timeseries.csv:12:"), std::string::npos) << e.what();
  }
  // the rounds figure does not need timeseries.csv
  EXPECT_NO_THROW(plot_dir(dir, "thresholds", {"png"}));
}

TEST(RunFigures, GarbledTimesAndIdsAreLocated) {
  const std::string dir = testing::temp_dir("garbled");
  testing::write_run(dir, 4, 2, 10);
  const std::string ts = read_file(dir + "/timeseries.csv"), rd = read_file(dir + "/rounds.csv");
  // text with cell `c` (0-based) of line `n` (1-based) replaced by `cell`
  const auto with_cell = [](std::string text, int n, int c, const std::string& cell) {
    size_t at = 0;
    for (int k = 1; k < n; ++k) at = text.find('\n', at) + 1;
    for (int k = 0; k < c; ++k) at = text.find_first_of(",\n", at) + 1;
    text.replace(at, text.find_first_of(",\n", at) - at, cell);
    return text;
  };
  const auto error = [&](const std::string& figure) {
    try {
      plot_dir(dir, figure, {"png"});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // lines 4 and 5 of timeseries.csv start "10,2," and "15,3,"
  testing::write_file(dir + "/timeseries.csv", with_cell(ts, 5, 1, "1.5"));
  EXPECT_EQ(error("resources"), dir + "/timeseries.csv:5: column 'time_s': 1.5 is before the previous row's 2 "
                                      "(the column must not go backwards)");
  testing::write_file(dir + "/timeseries.csv", with_cell(ts, 5, 0, "9"));
  EXPECT_EQ(error("energy"), dir + "/timeseries.csv:5: column 'tick': 9 is before the previous row's 10 "
                                   "(the column must not go backwards)");
  testing::write_file(dir + "/timeseries.csv", with_cell(ts, 5, 0, "-15"));
  EXPECT_EQ(error("energy"), dir + "/timeseries.csv:5: column 'tick': expected a non-negative integer, got \"-15\"");
  testing::write_file(dir + "/timeseries.csv", with_cell(ts, 5, 1, "nan"));
  EXPECT_EQ(error("states"), dir + "/timeseries.csv:5: column 'time_s': expected a finite number, got \"nan\"");
  testing::write_file(dir + "/timeseries.csv", with_cell(ts, 5, 11, "inf"));
  EXPECT_EQ(error("energy"), dir + "/timeseries.csv:5: column 'energy_used': expected a finite number, got \"inf\"");
  // a huge but finite energy is a number: it plots
  testing::write_file(dir + "/timeseries.csv", with_cell(ts, 12, 12, "1e308"));
  EXPECT_EQ(error("energy"), "no error");
  testing::write_file(dir + "/timeseries.csv", ts);
  // line 2 of rounds.csv is robot 0's first round, "0,1,5,95,"
  testing::write_file(dir + "/rounds.csv", with_cell(rd, 2, 1, "-7"));
  EXPECT_EQ(error("thresholds"), dir + "/rounds.csv:2: column 'round': expected a non-negative integer, got \"-7\"");
  testing::write_file(dir + "/rounds.csv", with_cell(rd, 2, 0, "99999999999999999999"));
  EXPECT_NE(error("thresholds").find(dir + "/rounds.csv:2: column 'robot': integer out of range"), std::string::npos);
  testing::write_file(dir + "/rounds.csv", with_cell(rd, 2, 0, "1.5"));
  EXPECT_EQ(error("thresholds"), dir + "/rounds.csv:2: column 'robot': expected a non-negative integer, got \"1.5\"");
  testing::write_file(dir + "/rounds.csv", with_cell(rd, 2, 2, "96"));
  EXPECT_EQ(error("thresholds"), dir + "/rounds.csv:2: column 't_return_s': 95 is before t_leave_s 96 "
                                       "(time must not go backwards)");
  testing::write_file(dir + "/rounds.csv", with_cell(rd, 2, 7, "nan"));
  EXPECT_EQ(error("thresholds"), dir + "/rounds.csv:2: column 'EL_before': expected a finite number, got \"nan\"");
  testing::write_file(dir + "/rounds.csv", rd);
  EXPECT_EQ(error("all"), "no error");
}

TEST(RunFigures, EmptyFilesSkipWithNotes) {
  const std::string dir = testing::temp_dir("emptyrun");
  testing::write_run(dir, 4, 0, 10);  // no rounds
  std::string ts = read_file(dir + "/timeseries.csv");
  testing::write_file(dir + "/timeseries.csv", ts.substr(0, ts.find('\n') + 1));  // header only
  const PlotResult res = plot_dir(dir, "all", {"svg"});
  EXPECT_EQ(res.written.size(), 0u);
  ASSERT_EQ(res.notes.size(), 4u);
  for (const auto& n : res.notes) EXPECT_NE(n.find("skipped"), std::string::npos) << n;
}

TEST(Legend, AvoidsData) {
  const std::string dir = testing::temp_dir("legend");
  // a zigzag spanning the full y range over one half of x leaves only the other half empty
  auto zigzag = [](double x0, double x1) {
    Series s;
    s.label = "zigzag";
    for (int i = 0; i <= 40; ++i) {
      s.x.push_back(x0 + (x1 - x0) * i / 40.0);
      s.y.push_back(i % 2 ? 11.9 : 0);  // y axis ends at 12.5: little headroom
    }
    return s;
  };
  Chart c;
  c.xlabel = "x (s)";
  c.ylabel = "y (1)";
  c.y_from_zero = false;
  Series right_end;  // no visible points: only widens the x axis to [0, 10]
  right_end.x = {0, 10};
  right_end.y = {NAN, NAN};
  c.series = {zigzag(0, 5), right_end};
  EXPECT_EQ(render_chart(c, dir + "/left", {"png"}), LegendPlace::TopRight);
  c.series = {zigzag(5, 10), right_end};
  EXPECT_EQ(render_chart(c, dir + "/right", {"png"}), LegendPlace::TopLeft);
  c.series = {zigzag(0, 10)};
  EXPECT_EQ(render_chart(c, dir + "/full", {"png"}), LegendPlace::Above);
  // the legend's entries are still all drawn when it moves above
  render_chart(c, dir + "/full", {"svg"});
  EXPECT_EQ(svg_legend(read_file(dir + "/full.svg")), 1);
}

}  // namespace
}  // namespace battswarm::analysis

namespace battswarm::analysis {
namespace {

// a one-factor batch: the zip of alpha_s and alpha_r at four levels, the gain of Null growing with it
testing::BatchSpec sensitivity_spec() {
  testing::BatchSpec spec;
  spec.methods = {"baseline", "well", "null"};
  spec.sizes = {4, 16};
  spec.seeds = 6;
  spec.dims = {{{"energy.alpha_s", "energy.alpha_r"},
                {{"0.002", "0.001"}, {"0.0005", "0.00025"}, {"0.001", "0.0005"}, {"0.004", "0.002"}}}};
  spec.eta_prime_at = [](const std::string& m, int, const std::vector<std::string>& x) {
    const double level = std::stod(x[0]) / 0.001;  // 0.5, 1, 2, 4
    return m == "baseline" ? 1.0 : (m == "null" ? 1 + 0.5 * level : 1.2);
  };
  return spec;
}

TEST(SensitivityFigure, GainPerLevelOnePanelPerSize) {
  const std::string dir = testing::temp_dir("sens");
  write_batch(dir, sensitivity_spec());
  const PlotResult res = plot_dir(dir, "sensitivity", {"png", "svg"});
  const std::string svg = read_file(dir + "/figures/sensitivity.svg");
  EXPECT_EQ(svg_series(svg), 2 * 2);  // Well and Null in each of two panels
  EXPECT_EQ(svg_legend(svg), 2);      // one shared legend
  const PngInfo png = png_info(dir + "/figures/sensitivity.png");
  EXPECT_EQ(png.width, 2 * 1050);     // two panels side by side, each one standard figure
  EXPECT_GT(png.height, 780);         // and the legend strip above them
  EXPECT_GT(png_info(dir + "/figures/sensitivity.png", okabe_ito::kGreen).colored, 500);
  // rows by method, level, size; the levels ascend (the sweep had them out of order) and carry
  // both keys of the zip
  const CsvTable csv = CsvTable::read(dir + "/figures/sensitivity.csv");
  ASSERT_EQ(csv.rows(), 2u * 4 * 2);
  const auto row = [](int method, int level, int size) { return size_t(method * 8 + level * 2 + size); };
  EXPECT_EQ(csv.str(row(0, 0, 0), csv.col("energy.alpha_s")), "0.0005");
  EXPECT_EQ(csv.str(row(0, 3, 1), csv.col("energy.alpha_s")), "0.004");
  EXPECT_EQ(csv.str(row(0, 3, 1), csv.col("energy.alpha_r")), "0.002");
  EXPECT_EQ(csv.str(row(1, 0, 0), csv.col("method")), "null");
  // each gain is the ratio of the two points' mean eta', computed here from the runs
  const auto groups = aggregate(load_batch(dir));
  for (size_t r = 0; r < csv.rows(); ++r) {
    double num = 0, den = 0;
    for (const auto& g : groups)
      if (g.key.swarm_size == csv.integer(r, csv.col("swarm_size")) && g.key.extra[0] == csv.str(r, 1)) {
        if (g.key.method == csv.str(r, 0)) num = g.stats.at("eta_prime").mean;
        if (g.key.method == "baseline") den = g.stats.at("eta_prime").mean;
      }
    EXPECT_NEAR(csv.num(r, csv.col("gain")), num / den, 1e-5 * num / den) << r;
    EXPECT_LE(csv.num(r, csv.col("ci95_low")), csv.num(r, csv.col("gain")));
    EXPECT_GE(csv.num(r, csv.col("ci95_high")), csv.num(r, csv.col("gain")));
  }
  // Null at 4 robots and the highest level: gain 3 (1 + 0.5 x 4), clearly above 1
  EXPECT_NEAR(csv.num(row(1, 3, 0), csv.col("gain")), 3.0, 0.3);  // 10% noise per run, 6 seeds
  EXPECT_LT(csv.num(row(1, 3, 0), csv.col("p_holm")), 0.05);
  bool noted = false;
  for (const auto& n : res.notes) noted |= n == "sensitivity: 4 series in 2 panels, legend above the panels";
  EXPECT_TRUE(noted);
}

TEST(SensitivityFigure, NeedsExactlyOneFactor) {
  const std::string plain = testing::temp_dir("plain");
  testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {4};
  spec.eta_prime = testing::paper_like;
  write_batch(plain, spec);
  const std::string e = testing::error_of([&] { plot_dir(plain, "sensitivity", {"png"}); });
  EXPECT_NE(e.find("sweeps no key besides method and swarm.size (swept: method, swarm.size)"), std::string::npos) << e;
  // `all` draws what applies and says why the sensitivity figure does not
  const PlotResult res = plot_dir(plain, "all", {"svg"});
  bool noted = false;
  for (const auto& n : res.notes) noted |= n.find("sensitivity: ") == 0 && n.find("(not drawn)") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_FALSE(fs::exists(plain + "/figures/sensitivity.svg"));
  const std::string two = testing::temp_dir("two");
  spec.dims = {{{"energy.p"}, {{"0.01"}, {"0.02"}}}, {{"robot.heading_noise"}, {{"0.1"}, {"0.2"}}}};
  spec.eta_prime_at = [](const std::string&, int, const std::vector<std::string>&) { return 1.0; };
  write_batch(two, spec);
  EXPECT_NE(testing::error_of([&] { plot_dir(two, "sensitivity", {"png"}); })
                .find("sweeps 2 factors besides method and swarm.size (energy.p; robot.heading_noise)"),
            std::string::npos);
  // text levels stay in sweep order; without the baseline there is no gain to draw
  const std::string text = testing::temp_dir("text");
  spec.dims = {{{"resources.distribution"}, {{"uniform"}, {"clusters"}}}};
  write_batch(text, spec);
  plot_dir(text, "sensitivity", {"svg"});
  const CsvTable csv = CsvTable::read(text + "/figures/sensitivity.csv");
  EXPECT_EQ(csv.str(0, 1), "uniform");
  EXPECT_EQ(csv.str(1, 1), "clusters");
  spec.methods = {"null", "well"};
  write_batch(text, spec);
  const PlotResult none = plot_dir(text, "sensitivity", {"svg"});
  ASSERT_FALSE(none.notes.empty());
  EXPECT_EQ(none.notes[0].rfind("sensitivity: skipped", 0), 0u) << none.notes[0];
}

TEST(FidelityFigure, Fig1WithBothFidelitiesOverlaid) {
  const std::string dir = testing::temp_dir("fid");
  testing::BatchSpec spec;
  spec.methods = {"well", "ill", "null", "baseline"};
  spec.sizes = {2, 8, 32};
  spec.seeds = 3;
  spec.eta_prime = testing::paper_like;
  spec.dims = {{{"swarm.fidelity"}, {{"planar"}, {"full"}}}};
  write_batch(dir, spec);
  plot_dir(dir, "all", {"svg"});
  const std::string svg = read_file(dir + "/figures/fig1_fidelity.svg");
  EXPECT_EQ(svg_series(svg), 8);
  EXPECT_EQ(svg_legend(svg), 8);
  int dashed = 0;
  for (size_t p = svg.find("<path"); p != std::string::npos; p = svg.find("<path", p + 1)) {
    const std::string element = svg.substr(p, svg.find('>', p) - p);
    dashed += element.find("stroke-miterlimit:7;") != std::string::npos && element.find("stroke-dasharray") != std::string::npos;
  }
  EXPECT_EQ(dashed, 4);  // the planar series
  EXPECT_NE(svg.find("stroke-miterlimit:7;"), std::string::npos);
  EXPECT_EQ(CsvTable::read(dir + "/figures/fig1_fidelity.csv").rows(), 8u * 3);
  // the fidelity is this batch's one factor, so its sensitivity figure is drawn too
  EXPECT_TRUE(fs::exists(dir + "/figures/sensitivity.svg"));
  // asked of a batch that does not sweep the fidelity: an error that says so
  const std::string plain = testing::temp_dir("nofid");
  spec.dims.clear();
  write_batch(plain, spec);
  EXPECT_NE(testing::error_of([&] { plot_dir(plain, "fig1_fidelity", {"svg"}); }).find("does not sweep swarm.fidelity"),
            std::string::npos);
}

}  // namespace
}  // namespace battswarm::analysis
