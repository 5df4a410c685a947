// Batch loading and aggregation: hand-computed statistics, failed and missing runs counted but
// never filled, and schema mismatches refused.
#include "analysis/data.h"

#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "tests/analysis/synth.h"

namespace battswarm::analysis {
namespace {

using testing::error_of;
using testing::kSummaryHeader;
using testing::summary_row;
using testing::temp_dir;
using testing::write_file;

const std::string kHead = "run_id,status,method,swarm.size,seed," + kSummaryHeader + "\n";

std::string row(const std::string& id, const std::string& m, int size, int seed, double ep, double r) {
  return id + ",ok," + m + "," + std::to_string(size) + "," + std::to_string(seed) + "," +
         summary_row(m, size, seed, ep, r) + "\n";
}

const Group& group(const std::vector<Group>& gs, const std::string& m, long long size) {
  for (const auto& g : gs)
    if (g.key.method == m && g.key.swarm_size == size) return g;
  throw std::runtime_error("no group " + m);
}

TEST(Aggregate, HandComputedStatistics) {
  const std::string dir = temp_dir("b");
  // null at 4 robots: eta' 1, 2, 3, 4 and a failed run; baseline at 4: one run
  write_file(dir + "/runs.csv", kHead + row("a", "null", 4, 1, 1, 100) + row("b", "null", 4, 2, 2, 110) +
                                    row("c", "null", 4, 3, 3, 120) + row("d", "null", 4, 4, 4, 125) +
                                    "e,failed,null,4,5" + testing::empty_cells(20) + "\n" + row("f", "baseline", 4, 1, 0.5, 50) +
                                    "h,missing,baseline,4,3" + testing::empty_cells(20) + "\n");
  write_file(dir + "/manifest.csv", "run_id,method,swarm.size,seed\na,null,4,1\nb,null,4,2\nc,null,4,3\n"
                                    "d,null,4,4\ne,null,4,5\nf,baseline,4,1\ng,baseline,4,2\nh,baseline,4,3\n");
  const BatchData b = load_batch(dir);
  EXPECT_EQ(b.manifest_runs, 8);
  EXPECT_TRUE(b.extra_keys.empty());
  const auto gs = aggregate(b);
  ASSERT_EQ(gs.size(), 2u);
  EXPECT_EQ(gs[0].key.method, "baseline");  // paper order: baseline first
  const Group& n = group(gs, "null", 4);
  EXPECT_EQ(n.n_ok, 4);
  EXPECT_EQ(n.n_failed, 1);
  EXPECT_EQ(n.n_missing, 0);
  const Stats& e = n.stats.at("eta_prime");
  EXPECT_EQ(e.n, 4);
  EXPECT_NEAR(e.mean, 2.5, 1e-12);
  EXPECT_NEAR(e.std, std::sqrt(5.0 / 3.0), 1e-12);  // squares 2.25+0.25+0.25+2.25 = 5, over 3
  EXPECT_NEAR(e.median, 2.5, 1e-12);
  EXPECT_NEAR(e.q1, 1.75, 1e-12);
  EXPECT_NEAR(e.q3, 3.25, 1e-12);
  const double half = 3.18244631 * std::sqrt(5.0 / 3.0) / 2;  // t(0.975, 3) std / sqrt(4)
  EXPECT_NEAR(e.ci_low, 2.5 - half, 1e-7);
  EXPECT_NEAR(e.ci_high, 2.5 + half, 1e-7);
  EXPECT_NEAR(n.stats.at("resources_collected").mean, 113.75, 1e-12);
  const Group& base = group(gs, "baseline", 4);
  EXPECT_EQ(base.n_ok, 1);
  EXPECT_EQ(base.n_missing, 2);  // g is in the manifest only, h is listed as missing
  EXPECT_TRUE(std::isnan(base.stats.at("eta_prime").ci_low));
}

TEST(Aggregate, OtherSweptKeysGroupPoints) {
  const std::string dir = temp_dir("x");
  const std::string head = "run_id,status,method,swarm.size,energy.w3,seed," + kSummaryHeader + "\n";
  auto r = [](const std::string& id, const std::string& w3, double ep) {
    return id + ",ok,null,8," + w3 + ",1," + summary_row("null", 8, 1, ep, 90) + "\n";
  };
  write_file(dir + "/runs.csv", head + r("a", "0.005", 1) + r("b", "0.005", 3) + r("c", "0.01", 10));
  const BatchData b = load_batch(dir);
  ASSERT_EQ(b.extra_keys, std::vector<std::string>{"energy.w3"});
  const auto gs = aggregate(b);
  ASSERT_EQ(gs.size(), 2u);
  EXPECT_EQ(gs[0].key.extra, std::vector<std::string>{"0.005"});
  EXPECT_NEAR(gs[0].stats.at("eta_prime").mean, 2, 1e-12);
  EXPECT_NEAR(gs[1].stats.at("eta_prime").mean, 10, 1e-12);
  EXPECT_EQ(extras_label(b.extra_keys, gs[1].key.extra), "energy.w3=0.01");
}

TEST(LoadBatch, RefusesBadFiles) {
  const std::string dir = temp_dir("bad");
  EXPECT_NE(error_of([&] { load_batch(dir); }).find(dir + "/runs.csv: no such file"), std::string::npos);
  write_file(dir + "/runs.csv", "run_id,status,method\nx,ok,null\n");
  EXPECT_NE(error_of([&] { load_batch(dir); }).find(dir + "/runs.csv:1: header is not"), std::string::npos);
  // a header cell quoted across lines is shown escaped: the message stays one line (a fuzz finding,
  // tests/fuzz/corpus/csv/finding-header-quoted-newline.csv)
  write_file(dir + "/runs.csv", "a,failed,\"multi\nline\",-7\r\n");
  const std::string one = error_of([&] { load_batch(dir); });
  EXPECT_EQ(one.find('\n'), std::string::npos) << one;
  EXPECT_NE(one.find("(got a,failed,multi\\nline,-7)"), std::string::npos) << one;
  // a malformed number in an ok row names the file, its line and the column
  std::string bad = row("a", "null", 4, 1, 1, 100) + row("b", "null", 4, 2, 2, 110);
  bad.replace(bad.rfind(",0,1,12,"), 8, ",zz,1,12,");  // robots_lost of run b
  write_file(dir + "/runs.csv", kHead + bad);
  const std::string e = error_of([&] { load_batch(dir); });
  EXPECT_NE(e.find(dir + "/runs.csv:3: column 'robots_lost'"), std::string::npos) << e;
  // a truncated last row
  std::string trunc = kHead + row("a", "null", 4, 1, 1, 100) + row("b", "null", 4, 2, 2, 110);
  trunc.resize(trunc.size() - 12);
  write_file(dir + "/runs.csv", trunc);
  const std::string t = error_of([&] { load_batch(dir); });
  EXPECT_NE(t.find(dir + "/runs.csv:3:"), std::string::npos) << t;
  write_file(dir + "/runs.csv", kHead + row("a", "null", 4, 1, 1, 100) + "b,weird,null,4,2" + testing::empty_cells(20) + "\n");
  EXPECT_NE(error_of([&] { load_batch(dir); }).find("runs.csv:3: column 'status'"), std::string::npos);
  write_file(dir + "/runs.csv", kHead + row("a", "null", 4, 1, 1, 100) + row("a", "null", 4, 2, 2, 100));
  EXPECT_NE(error_of([&] { load_batch(dir); }).find("run_id 'a' appears twice"), std::string::npos);
  // an ok run with an empty summary cell is not filled in
  std::string hole = row("a", "null", 4, 1, 1, 100);
  hole.replace(hole.find(",100,"), 5, ",,");
  write_file(dir + "/runs.csv", kHead + hole);
  EXPECT_NE(error_of([&] { load_batch(dir); }).find("column 'resources_collected': empty cell"), std::string::npos);
}

TEST(LoadBatch, RefusesNonFiniteAndFractionalCounts) {
  const std::string dir = temp_dir("nonfinite");
  const std::string good = row("a", "null", 4, 1, 1, 100);
  // the summary cells after the swept ones, by name: ticks is the 4th, eta the 11th, eta_prime the 12th
  const auto with = [&](int cell, const std::string& text) {
    std::string r = good;
    size_t at = 0;
    for (int k = 0; k < 5 + cell - 1; ++k) at = r.find(',', at) + 1;
    r.replace(at, r.find(',', at) - at, text);
    return r;
  };
  const std::vector<std::tuple<int, std::string, std::string>> bad = {
      {4, "nan", "column 'ticks': expected a non-negative integer, got \"nan\""},
      {4, "12.5", "column 'ticks': expected a non-negative integer, got \"12.5\""},
      {3, "-7", "column 'seed': expected a non-negative integer, got \"-7\""},
      {11, "inf", "column 'eta': expected a finite number, got \"inf\""},
      {12, "nan", "column 'eta_prime': expected a finite number, got \"nan\""},
      {12, "-inf", "column 'eta_prime': expected a finite number, got \"-inf\""},
      {19, "nan", "column 'equal_work_energy_in': expected a finite number, got \"nan\""}};
  for (const auto& [cell, text, what] : bad) {
    write_file(dir + "/runs.csv", kHead + with(cell, text));
    EXPECT_EQ(error_of([&] { load_batch(dir); }), dir + "/runs.csv:2: " + what) << text;
  }
  // what the simulation can write loads: the largest seed (a uint64) and a huge but finite number
  write_file(dir + "/runs.csv", kHead + with(3, "18446744073709551615") + with(12, "1.7976931348623157e308").replace(0, 1, "b"));
  const BatchData b = load_batch(dir);
  ASSERT_EQ(b.runs.size(), 2u);
  EXPECT_EQ(uint64_t(b.runs[0].seed), 18446744073709551615ull);
  EXPECT_DOUBLE_EQ(b.runs[1].values.at("eta_prime"), 1.7976931348623157e308);
}

TEST(LoadBatch, ReadsTheAddedColumnsAndOlderBatchesWithout) {
  const std::string dir = temp_dir("new");
  // r = 110 reaches the equal-work count, r = 90 does not (its three cells are empty)
  write_file(dir + "/runs.csv", kHead + row("a", "null", 4, 3, 2, 110) + row("b", "null", 4, 4, 2, 90));
  const BatchData b = load_batch(dir);
  EXPECT_TRUE(b.has_added_columns);
  ASSERT_EQ(b.runs.size(), 2u);
  EXPECT_EQ(b.runs[0].seed, 3);
  const auto& v = b.runs[0].values;
  // summary_row: energy_in = r / eta' = 55, used 0.8 of it; start = 4 robots x 0.8
  EXPECT_NEAR(v.at("energy_in"), 55, 1e-12);
  EXPECT_NEAR(v.at("energy_start"), 3.2, 1e-12);
  EXPECT_NEAR(v.at("energy_charged"), 51.8, 1e-12);
  EXPECT_NEAR(v.at("energy_per_resource"), 0.8 * 55 / 110, 1e-12);
  EXPECT_NEAR(v.at("eta_prime_equal_work"), 100 / v.at("equal_work_energy_in"), 1e-12);
  EXPECT_FALSE(b.runs[1].values.count("eta_prime_equal_work"));
  const auto groups = aggregate(b);
  const Group& g = groups[0];
  EXPECT_EQ(g.stats.at("eta_prime").n, 2);
  EXPECT_EQ(g.stats.at("eta_prime_equal_work").n, 1);  // only the run that reached 100
  EXPECT_EQ(g.samples.at("eta_prime").seeds, (std::vector<long long>{3, 4}));
  // half-empty equal-work cells are refused
  std::string half = row("c", "null", 4, 1, 2, 90);
  half.replace(half.size() - 4, 4, ",1,,\n");  // equal_work_seconds filled, the other two empty
  write_file(dir + "/runs.csv", kHead + half);
  EXPECT_NE(error_of([&] { load_batch(dir); }).find("runs.csv:2: column 'equal_work_seconds': the equal-work cells"),
            std::string::npos)
      << error_of([&] { load_batch(dir); });
  // an older batch, without the five columns, loads and has no such measures
  const std::string old_dir = temp_dir("old");
  testing::BatchSpec spec;
  spec.methods = {"baseline", "null"};
  spec.sizes = {4};
  spec.eta_prime = testing::paper_like;
  spec.legacy = true;
  write_batch(old_dir, spec);
  const BatchData o = load_batch(old_dir);
  EXPECT_FALSE(o.has_added_columns);
  const auto old_groups = aggregate(o);
  const Group& og = old_groups[0];
  EXPECT_EQ(og.stats.at("eta_prime").n, 5);
  EXPECT_EQ(og.stats.at("energy_start").n, 0);
  EXPECT_TRUE(std::isnan(og.stats.at("energy_start").mean));
}

TEST(LoadBatch, ABatchThatSweepsMethodAloneReadsItsManifest) {
  // `method` is both the swept key and a summary column, so runs.csv names it once:
  // run_id,status,method,swarm_size,... is also the header of a batch that sweeps nothing
  const std::string dir = temp_dir("method_only");
  write_file(dir + "/runs.csv", "run_id,status," + kSummaryHeader + "\n" +
                                    "\"method=baseline,seed=0\",ok," + summary_row("baseline", 4, 0, 2, 20) + "\n" +
                                    "\"method=null,seed=0\",ok," + summary_row("null", 4, 0, 3, 30) + "\n");
  write_file(dir + "/manifest.csv", "run_id,method,seed\n\"method=baseline,seed=0\",baseline,0\n"
                                    "\"method=null,seed=0\",null,0\n");
  const BatchData b = load_batch(dir);
  EXPECT_EQ(b.swept_keys, std::vector<std::string>{"method"});
  ASSERT_EQ(b.runs.size(), 2u);
  EXPECT_EQ(b.runs[1].method, "null");
  EXPECT_NEAR(b.runs[1].values.at("eta_prime"), 3, 1e-12);
  EXPECT_EQ(b.manifest_runs, 2);
  // the same header beside a seeds-only manifest: nothing swept
  write_file(dir + "/runs.csv", "run_id,status," + kSummaryHeader + "\n" + "seed=0,ok," + summary_row("baseline", 4, 0, 2, 20) +
                                    "\n" + "seed=1,ok," + summary_row("baseline", 4, 1, 3, 30) + "\n");
  write_file(dir + "/manifest.csv", "run_id,seed\n\"seed=0\",0\n\"seed=1\",1\n");
  EXPECT_EQ(load_batch(dir).swept_keys, std::vector<std::string>{});
}

TEST(LoadBatch, RefusesDifferingSchemas) {
  const std::string a = temp_dir("a"), b = temp_dir("b");
  write_file(a + "/runs.csv", kHead + row("a1", "null", 4, 1, 1, 100));
  write_file(b + "/runs.csv", "run_id,status,method,swarm.size,energy.w3,seed," + kSummaryHeader + "\n" +
                                  "b1,ok,null,4,0.01,1," + summary_row("null", 4, 1, 2, 100) + "\n");
  const std::string e = error_of([&] { merge_batches({load_batch(a), load_batch(b)}); });
  EXPECT_NE(e.find("refusing to merge"), std::string::npos) << e;
  EXPECT_NE(e.find(b + "/runs.csv"), std::string::npos) << e;
  EXPECT_NE(e.find(a + "/runs.csv"), std::string::npos) << e;
  // same schema merges; a run in both is refused
  write_file(b + "/runs.csv", kHead + row("b1", "null", 4, 2, 3, 100));
  const BatchData m = merge_batches({load_batch(a), load_batch(b)});
  EXPECT_NEAR(aggregate(m)[0].stats.at("eta_prime").mean, 2, 1e-12);
  EXPECT_NE(error_of([&] { merge_batches({load_batch(a), load_batch(a)}); }).find("run_id 'a1' is in both"),
            std::string::npos);
  // a manifest that sweeps other keys than runs.csv
  write_file(a + "/manifest.csv", "run_id,method,seed\na1,null,1\n");
  EXPECT_NE(error_of([&] { load_batch(a); }).find("manifest.csv:1: swept keys"), std::string::npos);
}

}  // namespace
}  // namespace battswarm::analysis
