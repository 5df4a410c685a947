// The study report over batch folders: gains per level and size, claims per level, where the
// gain reaches 2x, and the cost (runs, robot-ticks, wall time) read from the folders' own files.
#include "analysis/study.h"

#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "analysis/data.h"
#include "analysis/sensitivity.h"
#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

namespace fs = std::filesystem;

// one factor's folder: Null's gain over the baseline grows with the level, to 2.4x at the top
testing::BatchSpec factor_spec(const std::string& key, const std::vector<std::string>& levels) {
  testing::BatchSpec spec;
  spec.methods = {"baseline", "well", "null"};
  spec.sizes = {4, 16};
  spec.seeds = 5;
  for (const auto& l : levels) {
    if (spec.dims.empty()) spec.dims.push_back({{key}, {}});
    spec.dims[0].levels.push_back({l});
  }
  spec.eta_prime_at = [levels](const std::string& m, int, const std::vector<std::string>& x) {
    const double rank = double(std::find(levels.begin(), levels.end(), x[0]) - levels.begin());
    return m == "baseline" ? 1.0 : (m == "null" ? 1.3 + 0.37 * rank : 1.1);
  };
  return spec;
}

void provenance(const std::string& dir, const std::string& start, const std::string& end) {
  testing::write_file(dir + "/provenance.json", "{\n  \"kind\": \"batch\",\n  \"command\": [\"battswarm\", \"batch\"],\n"
                                                "  \"started_at\": \"" + start + "\",\n  \"ended_at\": \"" + end + "\"\n}\n");
}

TEST(Study, GainsClaimsReachAndCost) {
  const std::string parent = testing::temp_dir("study");
  const std::string p = parent + "/energy_p", d = parent + "/nest_delay";
  fs::create_directories(p);
  fs::create_directories(d);
  fs::create_directories(parent + "/notes");  // not a batch folder: left out
  write_batch(p, factor_spec("energy.p", {"0.0025", "0.005", "0.01", "0.02"}));
  write_batch(d, factor_spec("energy.nest_delay_s", {"0", "10", "20", "40"}));
  provenance(p, "2026-12-15T10:00:00Z", "2026-12-15T10:20:00Z");    // 1200 s
  provenance(d, "2026-12-15T11:00:00Z", "2026-12-15T11:05:30Z");    // 330 s, the last of two invocations
  testing::write_file(d + "/jobs.log", "2026-12-15T10:30:00Z batch start: 120 runs to do\n"
                                       "2026-12-15T10:30:05Z start x pid=1\n"
                                       "2026-12-15T10:40:00Z batch end: 60 ok, 0 failed\n"
                                       "2026-12-15T11:00:00Z batch start: 60 runs to do\n"
                                       "2026-12-15T11:05:30Z batch end: 120 ok, 0 failed\n");
  // one run of p was copied in by --reuse: it counts as a run, not as simulated work
  const std::string copied = load_batch(p).runs.front().run_id;
  fs::create_directories(p + "/runs/" + copied);
  testing::write_file(p + "/runs/" + copied + "/provenance.json", "{\n  \"reused_from\": \"elsewhere\",\n  \"seed\": 0\n}\n");
  EXPECT_EQ(study_folders(parent), (std::vector<std::string>{p, d}));  // sorted by name
  int steps = 0, last_total = 0;
  const std::string out = write_study_report(study_folders(parent), parent + "/study.md", [&](int done, int total) {
    steps = done;
    last_total = total;
  });
  EXPECT_EQ(steps, 4);
  EXPECT_EQ(last_total, 4);
  EXPECT_TRUE(fs::exists(p + "/report.md"));  // each factor's full report too
  const std::string md = testing::read_file(out);
  // cost: the runs and robot-ticks the folders record, computed here
  double ticks = 0;
  int runs = 0;
  for (const auto& dir : {p, d})
    for (const auto& r : load_batch(dir).runs) {
      ++runs;
      if (r.run_id != copied || dir != p) ticks += r.values.at("ticks") * double(r.swarm_size);
    }
  EXPECT_NE(md.find("- runs: " + std::to_string(runs) + " (" + std::to_string(runs) + " ok"), std::string::npos) << md;
  EXPECT_NE(md.find("; 1 of the ok runs were copied from earlier folders (--reuse), not simulated\n"), std::string::npos) << md;
  char want[64];
  std::snprintf(want, sizeof want, "%.3g", ticks);
  EXPECT_NE(md.find(std::string("robot-ticks (ticks x swarm size, over the ok runs simulated here): ") + want), std::string::npos) << md;
  // wall time: 1200 s, plus the resumed folder's two invocations from jobs.log (600 + 330 s)
  EXPECT_NE(md.find("summed over the folders; jobs.log's invocations for a resumed one): 2130 s"), std::string::npos) << md;
  EXPECT_NE(md.find("resumed: 2 invocations, jobs.log totals 930 s"), std::string::npos);
  // where the gain reaches 2x: Null at the top two levels of each factor and both sizes, as the
  // gains computed here say
  int reach = 0;
  for (const auto& dir : {p, d}) {
    const BatchData b = load_batch(dir);
    for (const auto& g : gains_over_baseline(aggregate(b), sensitivity_factor(b))) reach += g.c.ratio >= 2;
  }
  EXPECT_GE(reach, 4);
  const size_t at = md.find("## Where the gain reaches 2x"), cost = md.find("## Cost");
  ASSERT_LT(at, cost);
  EXPECT_EQ(testing::count_of(md.substr(at, cost - at), "| null |"), reach);
  // per factor: the gain table with a column per level, and the claims at each level
  EXPECT_NE(md.find("## energy_p"), std::string::npos);
  EXPECT_NE(md.find("| method | size | energy.p=0.0025 | energy.p=0.005 | energy.p=0.01 | energy.p=0.02 |"), std::string::npos);
  EXPECT_NE(md.find("| null | 16 |"), std::string::npos);
  EXPECT_NE(md.find(" ▲ |"), std::string::npos);  // significant gains are marked
  EXPECT_NE(md.find("| 1 | "), std::string::npos);
  EXPECT_NE(md.find("[energy_p/report.md](energy_p/report.md)"), std::string::npos);
  // every claim cell carries its verdict's stability under the seed bootstrap, as the factor's own
  // report gives it: 2 factors x 4 claims x 4 levels
  static const std::regex cell(R"((holds|does not hold|cannot be judged) \(\d+/\d+/\d+\), (stability ([01]\.\d\d)|fragile \(0\.[0-7]\d\)) \|)");
  int cells = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), cell); it != std::sregex_iterator(); ++it) {
    ++cells;
    if ((*it)[3].matched) {
      EXPECT_GE(std::stod((*it)[3]), 0.8) << (*it)[0];  // "stability" only from 0.8 on
    }
  }
  EXPECT_EQ(cells, 32) << md;
  // noiseless gains, and no Ill runs: every resample gives claim 1 "cannot be judged" again
  EXPECT_NE(md.find("| 1 | cannot be judged (4/0/0), stability 1.00 |"), std::string::npos) << md;
}

TEST(Study, NowhereTwoXAndUnrecordedTimes) {
  const std::string parent = testing::temp_dir("flat");
  const std::string p = parent + "/p";
  fs::create_directories(p);
  testing::BatchSpec spec = factor_spec("energy.p", {"0.01", "0.02"});
  spec.eta_prime_at = [](const std::string& m, int, const std::vector<std::string>&) { return m == "null" ? 1.4 : 1.0; };
  write_batch(p, spec);
  const std::string md = study_report({p}, parent);
  EXPECT_NE(md.find("Nowhere: no method's mean η′ reaches twice the baseline's"), std::string::npos) << md;
  EXPECT_NE(md.find("the largest gain is 1.4"), std::string::npos) << md;
  EXPECT_NE(md.find("- wall time: not recorded for every folder"), std::string::npos);
  EXPECT_DOUBLE_EQ(parse_utc("1970-01-02T00:00:10Z"), 86410.0);
  EXPECT_DOUBLE_EQ(parse_utc("yesterday"), -1.0);
  // a folder that is not a batch is refused by name
  EXPECT_NE(testing::error_of([&] { write_study_report({p, parent + "/none"}, parent + "/s.md"); }).find(parent + "/none: not a batch folder"),
            std::string::npos);
}

// Folders are worked on in parallel; the error named is still the first damaged folder in the
// order given, whichever finished first, and the text is the same as for the folders one by one.
TEST(Study, ParallelFoldersKeepTheirOrderAndTheFirstError) {
  const std::string parent = testing::temp_dir("order");
  std::vector<std::string> dirs;
  for (const std::string name : {"a", "b", "c"}) {
    dirs.push_back(parent + "/" + name);
    fs::create_directories(dirs.back());
    write_batch(dirs.back(), factor_spec("energy.p", {"0.01", "0.02"}));
  }
  std::string each;
  for (const auto& d : dirs) {
    const std::string one = study_report({d}, parent);
    const size_t at = one.find("## " + fs::path(d).filename().string() + "\n");
    ASSERT_NE(at, std::string::npos) << one;
    each += one.substr(at);
  }
  const std::string all = study_report(dirs, parent);
  EXPECT_EQ(all.substr(all.find("## a\n")), each);
  for (const std::string name : {"b", "c"}) testing::write_file(parent + "/" + name + "/runs.csv", "not,a,runs,table\n");
  const std::string why = testing::error_of([&] { study_report(dirs, parent); });
  EXPECT_NE(why.find(parent + "/b/runs.csv"), std::string::npos) << why;
  EXPECT_EQ(why.find(parent + "/c/"), std::string::npos) << why;
}

}  // namespace
}  // namespace battswarm::analysis
