// `battswarm tune` through the real binary: the search improves on a bad start, -j 1 and -j 2
// give byte-identical results, a second invocation simulates nothing, the validation seeds are
// fresh, and --help names the flags and exit codes.
#include <gtest/gtest.h>

#include <sstream>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

size_t count(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return size_t(it - header.begin());
}

class Tune : public ::testing::Test {
 protected:
  void SetUp() override {
    // a tiny world: 4 robots for 300 s, no time series
    write_file(dir / "base.yaml",
               "swarm: {size: 4}\nstop: {time_limit_s: 300}\noutput: {timeseries: false, rounds: false}\n");
  }
  TempDir dir;
};

// The baseline retreating below 95% of its battery spends its time driving home; the search
// must find a lower threshold that collects more.
TEST_F(Tune, TheSearchImprovesOnABadStart) {
  write_file(dir / "toy.yaml",
             "base: base.yaml\n"
             "objective: {measure: resources_collected, statistic: mean, method: baseline, swarm_size: 4}\n"
             "search:\n  baseline.retreat_below: {range: [0.05, 0.95], start: 0.95}\n"
             "search_seeds: 2\nvalidation_seeds: {first: 100, count: 3}\nmax_evaluations: 7\n");
  const Result r = run_battswarm({"tune", "toy.yaml", "-j", "2", "-o", "t"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = csv_rows(read_file(dir / "t/tune.csv"));
  ASSERT_GE(rows.size(), 4u);
  const auto& h = rows[0];
  const size_t key = column(h, "baseline.retreat_below"), obj = column(h, "objective"), phase = column(h, "phase");
  EXPECT_EQ(rows[1][phase], "search");
  // GN_DIRECT_L (the one-key default) starts at the middle of the range, not at the start
  double start_obj = -1, best_obj = -1, best_x = 1;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][phase] == "validation_start") start_obj = std::stod(rows[i][obj]);
    if (rows[i][phase] != "search") continue;
    if (std::stod(rows[i][obj]) > best_obj) best_obj = std::stod(rows[i][obj]), best_x = std::stod(rows[i][key]);
  }
  ASSERT_GE(start_obj, 0);
  const auto& vb = rows.back();
  EXPECT_EQ(vb[phase], "validation_best");
  EXPECT_LT(best_x, 0.9);
  EXPECT_GT(std::stod(vb[obj]), start_obj) << read_file(dir / "t/tune.csv");
  EXPECT_GT(best_obj, 0);
  // the report and the provenance name the algorithm and NLopt's version
  const std::string md = read_file(dir / "t/tune.md");
  EXPECT_NE(md.find("GN_DIRECT_L"), std::string::npos) << md;
  EXPECT_NE(md.find("## Cost"), std::string::npos) << md;
  EXPECT_NE(read_file(dir / "t/provenance.json").find("\"nlopt\": \"2."), std::string::npos);
}

TEST_F(Tune, DeterministicForAnyWorkerCountAndResumesWithoutSimulating) {
  write_file(dir / "ratio.yaml",
             "base: base.yaml\n"
             "objective: {measure: eta_prime, statistic: ratio, method: null, reference: baseline, swarm_size: 4}\n"
             "search:\n  adaptive.EL_init: [0.1, 0.5]\n  adaptive.C_init: [0.05, 0.5]\n"
             "search_seeds: [0, 1]\nvalidation_seeds: [7, 8, 9]\nmax_evaluations: 6\n");
  const Result a = run_battswarm({"tune", "ratio.yaml", "-j", "1", "-o", "j1"}, dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Result b = run_battswarm({"tune", "ratio.yaml", "-j", "2", "-o", "j2"}, dir.path());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string csv = read_file(dir / "j1/tune.csv");
  EXPECT_EQ(csv, read_file(dir / "j2/tune.csv"));
  const auto rows = csv_rows(csv);
  ASSERT_EQ(rows.size(), 1u + 6u + 2u) << csv;  // header, 6 evaluations, 2 validations
  EXPECT_EQ(rows[1][column(rows[0], "seeds")], "0-1");
  EXPECT_EQ(rows.back()[column(rows[0], "seeds")], "7-9");  // the validation seeds, fresh
  // BOBYQA's first point is the start: the base config's values
  EXPECT_EQ(rows[1][column(rows[0], "adaptive.EL_init")], "0.3");
  EXPECT_EQ(rows[1][column(rows[0], "adaptive.C_init")], "0.5");
  EXPECT_NE(a.output.find(" runs simulated"), std::string::npos) << a.output;
  EXPECT_EQ(a.output.find(" 0 runs simulated"), std::string::npos) << a.output;

  // the same command again: every evaluation's batch is found finished, nothing is simulated
  const std::string jobs_before = read_file(dir / "j1/evals/0001/out/jobs.log");
  const Result again = run_battswarm({"tune", "ratio.yaml", "-j", "2", "-o", "j1"}, dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find(" 0 runs simulated"), std::string::npos) << again.output;
  EXPECT_EQ(read_file(dir / "j1/tune.csv"), csv);
  EXPECT_GT(count(jobs_before, "Z start seed="), 0u) << jobs_before;
  EXPECT_EQ(count(read_file(dir / "j1/evals/0001/out/jobs.log"), "Z start seed="), count(jobs_before, "Z start seed="));

  // another tune file into the same folder is refused, the folder left as it was
  write_file(dir / "other.yaml", read_file(dir / "ratio.yaml") + "name: other\n");
  const Result other = run_battswarm({"tune", "other.yaml", "-o", "j1"}, dir.path());
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("the folder holds a different tune"), std::string::npos) << other.output;
  EXPECT_EQ(read_file(dir / "j1/tune.csv"), csv);

  // --reuse copies a finished tune's runs: a third folder simulates nothing either
  const Result reused = run_battswarm({"tune", "ratio.yaml", "-j", "2", "-o", "j3", "--reuse", "j1"}, dir.path());
  ASSERT_EQ(reused.exit_code, 0) << reused.output;
  EXPECT_NE(reused.output.find(" 0 runs simulated"), std::string::npos) << reused.output;
  EXPECT_EQ(read_file(dir / "j3/tune.csv"), csv);
}

TEST(TuneHelp, NamesItsFlagsAndExitCodes) {
  const Result h = run_battswarm({"tune", "--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_EQ(h.output.rfind("usage: battswarm tune ", 0), 0u) << h.output;
  for (const char* f : {"-j, --jobs N", "-o, --out DIR", "--reuse DIR...", "Exit codes:\n  0    done", "130  stopped by SIGINT"})
    EXPECT_NE(h.output.find(f), std::string::npos) << f;
  const Result none = run_battswarm({"tune"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(std::count(none.output.begin(), none.output.end(), '\n'), 1) << none.output;
}

}  // namespace
}  // namespace battswarm
