// Picking runs of a batch folder by their manifest values (render/view --where).
#include <gtest/gtest.h>

#include "app/batch_files.h"
#include "app/batch_select.h"
#include "sim/nearest_name.h"
#include "tests/app/app_test_util.h"

namespace battswarm::testing {
namespace {

// A batch folder of 2 methods x 2 sizes x 1 seed; every run finished but `damaged`.
void make_batch(const TempDir& dir, const std::string& damaged = "") {
  write_file(dir / "version.yaml", version_record());
  std::string manifest = "run_id,method,swarm.size,seed\n";
  for (const char* m : {"baseline", "null"})
    for (const char* n : {"16", "64"}) {
      const std::string id = std::string("method=") + m + ",swarm.size=" + n + ",seed=0";
      manifest += csv_row({id, m, n, "0"});
      if (id != damaged) write_file(dir / "runs" / id / "summary.csv", "method,swarm_size\n" + std::string(m) + "," + n + "\n");
    }
  write_file(dir / "manifest.csv", manifest);
}

std::vector<std::string> ids(const std::vector<SelectedRun>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs) out.push_back(r.run_id);
  return out;
}

TEST(BatchSelect, WhereTermsPickRunsInManifestOrder) {
  TempDir dir;
  make_batch(dir);
  const std::vector<SelectedRun> all = select_runs(dir.path(), "", "render");
  EXPECT_EQ(all.size(), 4u);
  const std::vector<SelectedRun> at64 = select_runs(dir.path(), "swarm.size=64,seed=0", "render");
  EXPECT_EQ(ids(at64), (std::vector<std::string>{"method=baseline,swarm.size=64,seed=0", "method=null,swarm.size=64,seed=0"}));
  EXPECT_EQ(at64[1].values.at("method"), "null");
  EXPECT_EQ(at64[1].dir, dir.path() / "runs" / "method=null,swarm.size=64,seed=0");
  // numbers compare as numbers
  EXPECT_EQ(select_runs(dir.path(), "swarm.size=64.0,method=null", "view").size(), 1u);
  EXPECT_TRUE(select_runs(dir.path(), "swarm.size=32", "view").empty());
}

TEST(BatchSelect, UnfinishedRunsAreLeftOutAndCounted) {
  TempDir dir;
  make_batch(dir, "method=null,swarm.size=16,seed=0");
  int skipped = -1;
  const std::vector<SelectedRun> runs = select_runs(dir.path(), "method=null", "view", &skipped);
  EXPECT_EQ(ids(runs), (std::vector<std::string>{"method=null,swarm.size=64,seed=0"}));
  EXPECT_EQ(skipped, 1);
}

TEST(BatchSelect, BadTermsAndKeysAreOneLineErrors) {
  TempDir dir;
  make_batch(dir);
  try {
    select_runs(dir.path(), "swarm.sise=64", "render");
    FAIL() << "unknown key accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "battswarm render: --where: unknown key 'swarm.sise' (did you mean swarm.size?); this batch's keys are "
                 "method, swarm.size, seed");
  }
  EXPECT_THROW(select_runs(dir.path(), "method", "render"), std::invalid_argument);
  EXPECT_THROW(select_runs(dir.path(), "seed=0,seed=1", "render"), std::invalid_argument);
  TempDir other;
  write_file(other / "manifest.csv", "run_id,seed\nx,0\n");
  EXPECT_THROW(select_runs(other.path(), "", "render"), std::runtime_error);  // no battswarm marker
}

TEST(BatchSelect, WhereValuesMayHoldCommas) {
  const auto t = parse_where("arena.obstacles=[1,2],seed=3", "render");
  EXPECT_EQ(t.at("arena.obstacles"), "[1,2]");
  EXPECT_EQ(t.at("seed"), "3");
  EXPECT_EQ(nearest_name("rnu", {"run", "render", "report"}), "run");
  EXPECT_EQ(nearest_name("zzzzzz", {"run", "render"}), "");
}

}  // namespace
}  // namespace battswarm
