// The starting charge end to end through the binary: energy.initial_rule own at 1 is the spec byte
// for byte, own and same start each method where they say, and the measures that leave the
// starting charge out (eta_charged, eta_used, eta_charged_equal_work) are each run's own columns' ratios.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "analysis/data.h"
#include "app/batch_files.h"
#include "tests/app/app_test_util.h"

namespace battswarm::testing {
namespace {

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const fs::path& file) {
  std::stringstream ss(read_file(file));
  std::vector<Row> rows;
  std::string line;
  if (!std::getline(ss, line)) return rows;
  const std::vector<std::string> header = csv_split(line);
  while (std::getline(ss, line)) {
    const std::vector<std::string> cells = csv_split(line);
    Row r;
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) r[header[c]] = cells[c];
    rows.push_back(r);
  }
  return rows;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }
long long nano(const std::string& s) { return std::llround(num(s) * 1e9); }  // energy units

// One short run of the paper's setup at 8 robots; its folder.
fs::path run_paper(const TempDir& tmp, const std::string& name, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"run", std::string(BATTSWARM_SOURCE_DIR) + "/configs/paper.yaml", "-o",
                                   (tmp / name).string(), "--quiet", "swarm.size=8", "seed=3", "stop.time_limit_s=1200"};
  args.insert(args.end(), extra.begin(), extra.end());
  const Result r = run_battswarm(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return tmp / name;
}

TEST(StartingCharge, OwnAtOneIsTheSpecByteForByte) {
  TempDir tmp;
  for (const char* method : {"null", "baseline"}) {
    const std::string m = std::string("method=") + method;
    const fs::path spec = run_paper(tmp, std::string(method) + "_spec", {m});
    const fs::path own = run_paper(tmp, std::string(method) + "_own1",
                                   {m, "energy.initial_rule=own", "energy.initial_battery=1"});
    for (const char* f : {"summary.csv", "timeseries.csv", "rounds.csv"}) {
      const std::string a = read_file(spec / f);
      ASSERT_FALSE(a.empty()) << method << " " << f;
      EXPECT_EQ(a, read_file(own / f)) << method << " " << f;
    }
  }
}

TEST(StartingCharge, OwnScalesEachMethodsStartAndSameReplacesIt) {
  TempDir tmp;
  const auto start = [&](const std::string& name, const std::vector<std::string>& extra) {
    const std::vector<Row> rows = read_csv(run_paper(tmp, name, extra) / "summary.csv");
    EXPECT_EQ(rows.size(), 1u) << name;
    return rows.empty() ? -1 : nano(rows[0].at("energy_start"));
  };
  // 8 robots: null's own E^U is 0.8, the baseline's 1
  EXPECT_EQ(start("null_own05", {"method=null", "energy.initial_rule=own", "energy.initial_battery=0.5"}), 8 * 400'000'000ll);
  EXPECT_EQ(start("null_same05", {"method=null", "energy.initial_rule=same", "energy.initial_battery=0.5"}), 8 * 500'000'000ll);
  EXPECT_EQ(start("base_own05", {"method=baseline", "energy.initial_rule=own", "energy.initial_battery=0.5"}), 8 * 500'000'000ll);
  EXPECT_EQ(start("base_same05", {"method=baseline", "energy.initial_rule=same", "energy.initial_battery=0.5"}), 8 * 500'000'000ll);
  // same with a level is what a level alone always meant (auto)
  run_paper(tmp, "null_auto05", {"method=null", "energy.initial_battery=0.5"});
  EXPECT_EQ(read_file(tmp / "null_auto05" / "summary.csv"), read_file(tmp / "null_same05" / "summary.csv"));
  // the baseline has E^U = 1: own and same start it alike, so its runs are the same
  EXPECT_EQ(read_file(tmp / "base_own05" / "timeseries.csv"), read_file(tmp / "base_same05" / "timeseries.csv"));
}

TEST(StartingCharge, MeasuresLeaveTheStartOutOfEachRunsOwnColumns) {
  TempDir tmp;
  write_file(tmp / "b.yaml", "base: " + std::string(BATTSWARM_SOURCE_DIR) +
                                 "/configs/paper.yaml\n"
                                 "run:\n  stop: {time_limit_s: 1500}\n  output: {timeseries: false, rounds: false, "
                                 "equal_work_resources: 10}\n"
                                 "sweep:\n  method: [null, baseline]\n  swarm.size: [4, 8]\nseeds: 2\n");
  const fs::path dir = tmp / "out";
  const Result r = run_battswarm({"batch", (tmp / "b.yaml").string(), "-o", dir.string(), "-j", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<Row> rows = read_csv(dir / "runs.csv");
  ASSERT_EQ(rows.size(), 8u);
  const analysis::BatchData b = analysis::load_batch(dir.string());
  ASSERT_EQ(b.runs.size(), rows.size());
  std::map<std::string, double> charged_sum;
  std::map<std::string, int> charged_n;
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& row = rows[i];
    const auto& v = b.runs[i].values;
    ASSERT_EQ(b.runs[i].run_id, row.at("run_id"));
    const double res = num(row.at("resources_collected")), charged = num(row.at("energy_charged"));
    ASSERT_GT(res, 0) << row.at("run_id");
    ASSERT_GT(charged, 0) << row.at("run_id");  // 1500 s is past every robot's first charge
    EXPECT_DOUBLE_EQ(v.at("eta_charged"), res / charged) << row.at("run_id");
    EXPECT_DOUBLE_EQ(v.at("eta_used"), res / num(row.at("energy_used"))) << row.at("run_id");
    // energy put in splits into the start and what was charged, so eta' is below both new measures
    EXPECT_NEAR(num(row.at("energy_start")) + charged, num(row.at("energy_in")), 1e-9);
    EXPECT_LT(v.at("eta_prime"), v.at("eta_charged"));
    EXPECT_LE(v.at("eta_prime"), v.at("eta_used"));
    if (!row.at("equal_work_energy_in").empty()) {
      const double ew_charged = num(row.at("equal_work_energy_in")) - num(row.at("energy_start"));
      if (ew_charged > 0) EXPECT_NEAR(v.at("eta_charged_equal_work"), 10 / ew_charged, 1e-9) << row.at("run_id");
      else EXPECT_EQ(v.count("eta_charged_equal_work"), 0u) << row.at("run_id");
    }
    const std::string point = row.at("method") + "," + row.at("swarm.size");
    charged_sum[point] += res / charged;
    ++charged_n[point];
  }
  // plot --y eta_charged draws each point's mean of those ratios
  const Result p = run_battswarm({"plot", dir.string(), "--x", "swarm.size", "--y", "eta_charged", "--format", "svg"});
  ASSERT_EQ(p.exit_code, 0) << p.output;
  const std::vector<Row> fig = read_csv(dir / "figures" / "eta_charged_vs_swarm.size_by_method.csv");
  ASSERT_EQ(fig.size(), 4u);
  for (const Row& f : fig) {
    const std::string point = f.at("method") + "," + f.at("swarm.size");
    ASSERT_EQ(charged_n.count(point), 1u) << point;
    EXPECT_NEAR(num(f.at("mean")), charged_sum[point] / charged_n[point], 1e-5 * num(f.at("mean"))) << point;
  }
  // the report puts both beside eta'
  const Result rep = run_battswarm({"report", dir.string()});
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  const std::string md = read_file(dir / "report.md");
  EXPECT_NE(md.find("| r / E_charged [95% CI] | r / E_used [95% CI] |"), std::string::npos);
  EXPECT_NE(md.find("r / E_charged equal work [95% CI]"), std::string::npos);
}

TEST(StartingCharge, AnOlderRunsCsvSaysTheMeasureIsNotRecorded) {
  TempDir tmp;
  // a batch's runs.csv as written before energy_start and energy_charged existed
  write_file(tmp / "old" / "runs.csv",
             "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,"
             "energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\n"
             "seed=0,ok,baseline,2,0,25,5,time_limit,4,1.5,0.5,2,0.8,2,0,0,3\n"
             "seed=1,ok,baseline,2,1,25,5,time_limit,6,1.5,0.5,2,1.2,3,0,0,3\n");
  const analysis::BatchData b = analysis::load_batch((tmp / "old").string());
  ASSERT_EQ(b.runs.size(), 2u);
  EXPECT_FALSE(b.has_added_columns);
  EXPECT_EQ(b.runs[0].values.count("eta_charged"), 0u);
  EXPECT_DOUBLE_EQ(b.runs[1].values.at("eta_used"), 6 / 1.5);  // energy_used is in every file
  const Result rep = run_battswarm({"report", (tmp / "old").string()});
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  const std::string md = read_file(tmp / "old" / "report.md");
  EXPECT_NE(md.find("they and r / E_charged read \"not recorded\""), std::string::npos) << md;
}

}  // namespace
}  // namespace battswarm::testing
