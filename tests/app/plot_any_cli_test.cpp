// `battswarm plot --x/--y/--by/--facet`, `--figure gain` and `-o` on a real batch run by the real
// binary: the nest question of issue 17 in miniature (a zip of nest sizes, baseline and Null).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <utility>
#include <vector>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

size_t col(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return size_t(it - header.begin());
}

int count_of(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

class PlotAnyCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    // three resources and no respawn: completion is 1/3, 2/3 or 1, and a t interval would pass 1
    write_file(*dir_ / "base.yaml",
               "swarm: {size: 4}\nstop: {time_limit_s: 300}\nresources: {on_field: 3, respawn_until: 0}\n"
               "output: {timeseries: false, rounds: false}\n");
    write_file(*dir_ / "nest.yaml",
               "base: base.yaml\nseeds: 3\nsweep:\n  method: [baseline, null]\n"
               "  zip: {arena.nest_size.x: [0.5, 1, 2], arena.nest_size.y: [0.5, 1, 2]}\n");
    const Result r = run_battswarm({"batch", "nest.yaml", "-o", "nest", "-j", "2"}, dir_->path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  Result plot(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"plot", "nest"};
    all.insert(all.end(), args.begin(), args.end());
    return run_battswarm(all, dir_->path());
  }
  fs::path at(const std::string& rel) { return *dir_ / rel; }
  static TempDir* dir_;
};
TempDir* PlotAnyCli::dir_ = nullptr;

TEST_F(PlotAnyCli, CompletionAgainstAZippedKeyByMethod) {
  const Result r = plot({"--x", "arena.nest_size.x", "--y", "completion", "--by", "method"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string base = "nest/figures/completion_vs_arena.nest_size.x_by_method";
  for (const char* ext : {".png", ".svg", ".pdf", ".csv"}) {
    EXPECT_TRUE(fs::exists(at(base + ext))) << ext;
    EXPECT_NE(r.output.find("wrote " + base + ext), std::string::npos) << r.output;
  }
  const auto rows = csv_rows(read_file(at(base + ".csv")));
  ASSERT_EQ(rows.size(), 1u + 2 * 3);  // header, 2 methods x 3 nest sizes
  const auto& h = rows[0];
  EXPECT_EQ(h[0], "method");
  EXPECT_EQ(h[1], "arena.nest_size.x");
  bool t_would_pass_one = false;
  for (size_t i = 1; i < rows.size(); ++i) {
    // Student t at n = 3: t(0.975, 2) = 4.302653
    t_would_pass_one |= std::stod(rows[i][col(h, "mean")]) + 4.302653 * std::stod(rows[i][col(h, "std")]) / std::sqrt(3.0) > 1;
    EXPECT_EQ(rows[i][col(h, "n")], "3");
    EXPECT_EQ(rows[i][col(h, "ci")], "bca_bootstrap");
    const double lo = std::stod(rows[i][col(h, "ci95_low")]), hi = std::stod(rows[i][col(h, "ci95_high")]);
    const double mean = std::stod(rows[i][col(h, "mean")]);
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 1.0);  // a proportion's interval never leaves [0, 1]
    EXPECT_LE(lo, mean);
    EXPECT_GE(hi, mean);
  }
  EXPECT_TRUE(t_would_pass_one);  // so the batch does test the bound
  // the SVG keeps its labels as text, the axis's zip partner named, and a series per method
  const std::string svg = read_file(at(base + ".svg"));
  // in the drawing: Null's error bars (its green, 0.6 pt) reach no higher than the tick at 1
  // where 1 is on the y axis: from its tick labels (right-aligned, 7 pt), whether or not 1 has one
  const std::regex tick("translate\\([0-9.]+,([0-9.]+)\\)\" font-size=\"7\" text-anchor=\"end\"><tspan>([0-9.]+)</tspan>");
  std::vector<std::pair<double, double>> ticks;  // (value, y of the tick)
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tick); it != std::sregex_iterator(); ++it)
    ticks.emplace_back(std::stod((*it)[2].str()), std::stod((*it)[1].str()) - 7 * 0.35);  // baseline 0.35 em below
  ASSERT_GE(ticks.size(), 2u);
  const auto [v0, y0] = ticks.front();
  const auto [v1, y1] = ticks.back();
  ASSERT_NE(v0, v1);
  const double y_of_one = y0 + (1.0 - v0) * (y1 - y0) / (v1 - v0);
  const std::regex bar("<path style=\"fill:none;stroke-width:0.6;[^\"]*stroke:rgb\\(0%,61.960784%,45.098039%\\);[^\"]*\" d=\"([^\"]*)\"");
  int bars = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), bar); it != std::sregex_iterator(); ++it, ++bars) {
    std::stringstream d((*it)[1].str());
    for (std::string tok; d >> tok;) {
      if (std::isalpha(static_cast<unsigned char>(tok[0]))) continue;
      double y = 0;
      d >> y;
      EXPECT_GE(y, y_of_one - 0.01) << "an error bar end above 1";
    }
  }
  EXPECT_EQ(bars, 1);
  EXPECT_NE(svg.find(">arena.nest_size.x (with arena.nest_size.y)</tspan>"), std::string::npos);
  EXPECT_NE(svg.find(">Null-informed</tspan>"), std::string::npos);
  EXPECT_EQ(count_of(svg, "stroke-miterlimit:7;"), 2);
}

TEST_F(PlotAnyCli, GainOfNullOverBaselineAtEachNestSize) {
  const Result r = plot({"--figure", "gain", "--of", "null", "--over", "baseline", "--x", "arena.nest_size.x"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = csv_rows(read_file(at("nest/figures/gain_null_over_baseline_eta_prime_vs_arena.nest_size.x.csv")));
  ASSERT_EQ(rows.size(), 4u);
  const auto& h = rows[0];
  for (size_t i = 1; i < rows.size(); ++i) {
    const double g = std::stod(rows[i][col(h, "gain")]);
    EXPECT_NEAR(g, std::stod(rows[i][col(h, "mean_of")]) / std::stod(rows[i][col(h, "mean_over")]), 1e-5 * g);
    EXPECT_LE(std::stod(rows[i][col(h, "ci95_low")]), g);
    EXPECT_GE(std::stod(rows[i][col(h, "ci95_high")]), g);
  }
}

TEST_F(PlotAnyCli, FacetsAreSharedAxisPanels) {
  const Result r = plot({"--x", "arena.nest_size.y", "--y", "eta_prime", "--facet", "method", "--logx", "--logy"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string svg = read_file(at("nest/figures/eta_prime_vs_arena.nest_size.y_facet_method_logx_logy.svg"));
  EXPECT_NE(svg.find(">baseline</tspan>"), std::string::npos);  // the panels' titles
  EXPECT_NE(svg.find(">Null-informed</tspan>"), std::string::npos);
  for (const char* tick : {">0.2</tspan>", ">0.5</tspan>", ">1</tspan>"})  // log10 ticks, 1-2-5
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  EXPECT_NE(svg.find(">0.5</tspan>"), std::string::npos);  // a log2 tick below 1 keeps its decimals
}

TEST_F(PlotAnyCli, OneSwarmSizeIsADotPlotNamedByTheZipsFirstKey) {
  const Result r = plot({"--figure", "eta", "--format", "svg"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string svg = read_file(at("nest/figures/eta.svg"));
  EXPECT_NE(svg.find("<tspan>swarm size (robots): 4</tspan>"), std::string::npos);
  EXPECT_NE(svg.find(">Null-informed (arena.nest_size.x=2)</tspan>"), std::string::npos);
  EXPECT_EQ(svg.find("nest_size.y="), std::string::npos);  // the zip partner moves with x: not repeated
  EXPECT_EQ(count_of(svg, "stroke-miterlimit:7;"), 6);
}

TEST_F(PlotAnyCli, WrongNamesAreOneLineExitTwo) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--x", "arena.nest", "--y", "eta_prime"},
       "battswarm plot: --x: 'arena.nest' is not a key of nest/runs.csv (choose from method, swarm.size, "
       "arena.nest_size.x, arena.nest_size.y)"},
      {{"--x", "method", "--y", "eta_pime"}, "battswarm plot: --y: 'eta_pime' is not a measure (choose from eta_prime,"},
      {{"--x", "method", "--y", "eta", "--by", "sed"}, "battswarm plot: --by: 'sed' is not a key"},
      {{"--figure", "gain", "--of", "well", "--over", "baseline", "--x", "arena.nest_size.x"},
       "battswarm plot: --of: method 'well' has no ok runs in nest/runs.csv (choose from baseline, null)"},
      {{"--figure", "gain", "--of", "null", "--over", "baseline", "--x", "method"},
       "battswarm plot: --x: the gain figure compares two methods already"},
      {{"--x", "method", "--y", "eta", "--logx"}, "battswarm plot: --logx: method is not a number in every run"},
      {{"--y", "eta"}, "battswarm plot: --y needs --x KEY"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = plot(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(r.output.find(message), 0u) << r.output;
    EXPECT_EQ(count_of(r.output, "\n"), 1) << r.output;
  }
}

TEST_F(PlotAnyCli, OutputFolderTakesTheFiguresAndRefusesAUsersFiles) {
  const Result r = plot({"--figure", "collected", "-o", "figs"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(at("figs/collected.svg")));
  EXPECT_TRUE(fs::exists(at("figs/collected.csv")));
  EXPECT_FALSE(fs::exists(at("nest/figures/collected.svg")));
  // again into the same folder: it holds only battswarm figures, so it is replaced
  const Result again = plot({"--x", "method", "--y", "completion", "-o", "figs"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(fs::exists(at("figs/completion_vs_method.svg")));
  // a user's file in it: refused, and nothing there changes
  write_file(at("figs/notes.txt"), "mine\n");
  const std::string before = read_file(at("figs/collected.svg"));
  const Result refused = plot({"--figure", "collected", "-o", "figs"});
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_EQ(refused.output.find("battswarm plot: figs: holds figs/notes.txt, which no earlier battswarm plot wrote"), 0u)
      << refused.output;
  EXPECT_EQ(read_file(at("figs/collected.svg")), before);
  EXPECT_EQ(read_file(at("figs/notes.txt")), "mine\n");
  // a folder of a user's own (never written by plot -o) is refused too, even with only PNGs in it
  write_file(at("mine/photo.png"), "not a figure");
  const Result mine = plot({"-o", "mine"});
  EXPECT_EQ(mine.exit_code, 2) << mine.output;
  EXPECT_EQ(read_file(at("mine/photo.png")), "not a figure");
}

}  // namespace
}  // namespace battswarm
