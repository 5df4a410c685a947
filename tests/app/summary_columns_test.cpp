// The summary's energy split and equal-work columns, end to end through the binary: summary.csv
// and summary.json agree, and both agree with the run's own timeseries.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "app/batch_files.h"
#include "tests/app/app_test_util.h"

namespace battswarm::testing {
namespace {

using Row = std::map<std::string, std::string>;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

// Every data row of a CSV file as column -> cell.
std::vector<Row> read_csv(const fs::path& file) {
  const std::vector<std::string> lines = lines_of(read_file(file));
  std::vector<Row> rows;
  if (lines.empty()) return rows;
  const std::vector<std::string> header = csv_split(lines[0]);
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = csv_split(lines[i]);
    Row r;
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) r[header[c]] = cells[c];
    rows.push_back(r);
  }
  return rows;
}

// The scalar after "key": in summary.json, as written.
std::string json_value(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const size_t at = json.find(tag);
  if (at == std::string::npos) return "<absent>";
  const size_t from = at + tag.size();
  return json.substr(from, json.find_first_of(",\n", from) - from);
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }
long long nano(const std::string& s) { return std::llround(num(s) * 1e9); }  // energy units

Row run_and_summarize(const fs::path& out, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"run", std::string(BATTSWARM_SOURCE_DIR) + "/configs/paper.yaml",
                                   "-o", out.string(), "--quiet", "swarm.size=16", "seed=2"};
  args.insert(args.end(), extra.begin(), extra.end());
  const Result r = run_battswarm(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::vector<Row> rows = read_csv(out / "summary.csv");
  EXPECT_EQ(rows.size(), 1u);
  return rows.empty() ? Row{} : rows[0];
}

TEST(SummaryColumns, EnergySplitAndEqualWorkAgreeWithTheTimeseries) {
  TempDir tmp;
  const Row s = run_and_summarize(tmp / "run", {"method=null", "stop.time_limit_s=3000",
                                                "output.equal_work_resources=30"});
  const std::vector<Row> ts = read_csv(tmp / "run" / "timeseries.csv");
  ASSERT_GT(ts.size(), 2u);
  // starting charges: 16 robots at the adaptive E^U of 0.8, the timeseries' energy_in at tick 0
  EXPECT_EQ(s.at("energy_start"), ts.front().at("energy_in"));
  EXPECT_EQ(nano(s.at("energy_start")), 16 * 800'000'000ll);
  EXPECT_EQ(s.at("energy_in"), ts.back().at("energy_in"));
  EXPECT_EQ(nano(s.at("energy_start")) + nano(s.at("energy_charged")), nano(s.at("energy_in")));
  EXPECT_GT(num(s.at("energy_charged")), 0);
  // the equal-work tick lies between the last row short of 30 resources and the first at 30
  ASSERT_FALSE(s.at("equal_work_seconds").empty());
  const double t = num(s.at("equal_work_seconds")), e = num(s.at("equal_work_energy_in"));
  size_t k = 0;
  while (k < ts.size() && num(ts[k].at("resources_collected")) < 30) ++k;
  ASSERT_LT(k, ts.size());
  ASSERT_GT(k, 0u);
  EXPECT_GT(t, num(ts[k - 1].at("time_s")));
  EXPECT_LE(t, num(ts[k].at("time_s")));
  EXPECT_GT(t, num(ts[k].at("time_s")) - 1.0);  // rows are one second apart
  EXPECT_GE(e, num(ts[k - 1].at("energy_in")));
  EXPECT_LE(e, num(ts[k].at("energy_in")));
  EXPECT_DOUBLE_EQ(num(s.at("eta_prime_equal_work")), 30 / e);
  // summary.json carries the same text for every column
  const std::string json = read_file(tmp / "run" / "summary.json");
  for (const char* col : {"energy_start", "energy_charged", "equal_work_seconds", "equal_work_energy_in",
                          "eta_prime_equal_work", "energy_in", "rounds"})
    EXPECT_EQ(json_value(json, col), s.at(col)) << col;
}

TEST(SummaryColumns, NeverReachedIsEmptyInCsvAndNullInJson) {
  TempDir tmp;
  const Row s = run_and_summarize(tmp / "run", {"method=baseline", "stop.time_limit_s=200",
                                                "energy.initial_battery=0.6"});
  ASSERT_LT(num(s.at("resources_collected")), 100);
  EXPECT_EQ(nano(s.at("energy_start")), 16 * 600'000'000ll);
  EXPECT_EQ(nano(s.at("energy_start")) + nano(s.at("energy_charged")), nano(s.at("energy_in")));
  const std::string json = read_file(tmp / "run" / "summary.json");
  for (const char* col : {"equal_work_seconds", "equal_work_energy_in", "eta_prime_equal_work"}) {
    EXPECT_EQ(s.at(col), "") << col;
    EXPECT_EQ(json_value(json, col), "null") << col;
  }
}

// resources_existed counts what was put in the arena: all of on_field + respawn_until when the
// run collected everything, else the 25 on the field plus one respawn per collection so far.
TEST(SummaryColumns, ResourcesExistedCountsWhatWasPutInTheArena) {
  TempDir tmp;
  const Row all = run_and_summarize(tmp / "all", {"method=baseline", "resources.respawn_until=25"});
  EXPECT_EQ(all.at("stop_reason"), "all_collected");
  EXPECT_EQ(all.at("resources_existed"), "50");
  EXPECT_EQ(all.at("resources_collected"), "50");
  EXPECT_EQ(json_value(read_file(tmp / "all" / "summary.json"), "resources_existed"), "50");
  const Row cut = run_and_summarize(tmp / "cut", {"method=baseline", "stop.time_limit_s=200"});
  EXPECT_EQ(cut.at("stop_reason"), "time_limit");
  const long long r = std::stoll(cut.at("resources_collected"));
  ASSERT_LT(r, 100);
  EXPECT_EQ(std::stoll(cut.at("resources_existed")), 25 + r);
}

}  // namespace
}  // namespace battswarm
