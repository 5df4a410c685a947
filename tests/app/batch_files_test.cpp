// runs.csv assembly and CSV helpers, on a hand-made batch folder (no simulation needed).
#include <gtest/gtest.h>

#include "app/batch_files.h"
#include "app/progress.h"
#include "app_test_util.h"

namespace battswarm {
namespace {

using testing::TempDir;
using testing::write_file;

TEST(BatchFiles, CsvCellsRoundTrip) {
  const std::vector<std::string> cells = {"a", "b,c", "say \"hi\"", "", "[1, 2]"};
  const std::string row = csv_row(cells);
  EXPECT_EQ(row, "a,\"b,c\",\"say \"\"hi\"\"\",,\"[1, 2]\"\n");
  EXPECT_EQ(csv_split(row.substr(0, row.size() - 1)), cells);
}

TEST(BatchFiles, RunsCsvJoinsManifestAndSummariesInManifestOrder) {
  TempDir dir;
  const std::string manifest =
      "run_id,method,seed\n\"method=null,seed=0\",null,0\n\"method=well,seed=0\",well,0\n\"method=ill,seed=0\",ill,0\n";
  // summary columns in another order than documented: joined by name
  write_file(dir / "runs/method=well,seed=0/summary.csv", "seed,method,eta_prime\n0,well,12.5\n");
  write_file(dir / "runs/method=null,seed=0.failed", "run failed: exit status 1\n");
  const RunsTable t = runs_csv(dir.path(), parse_manifest(manifest), [](int) { return true; });
  EXPECT_EQ(t.ok, 1);
  EXPECT_EQ(t.failed, 1);
  EXPECT_EQ(t.missing, 1);
  const std::string empty20 = std::string(19, ',');  // the summary columns less method
  EXPECT_EQ(t.csv,
            "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,"
            "energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds,"
            "energy_start,energy_charged,equal_work_seconds,equal_work_energy_in,eta_prime_equal_work,"
            "resources_existed\n"
            "\"method=null,seed=0\",failed,null," + empty20 + "\n"
            "\"method=well,seed=0\",ok,well,,0,,,,,,,,,12.5,,,,,,,,,\n"
            "\"method=ill,seed=0\",missing,ill," + empty20 + "\n");
  const RunsTable only_second = runs_csv(dir.path(), parse_manifest(manifest), [](int i) { return i == 1; });
  EXPECT_EQ(only_second.ok, 1);
  EXPECT_EQ(only_second.failed + only_second.missing, 0);
}

TEST(BatchFiles, ManifestMustHaveRunIdAndSeed) {
  EXPECT_THROW(parse_manifest("id,seed\nx,0\n"), std::runtime_error);
  EXPECT_THROW(parse_manifest("run_id,seed\nx\n"), std::runtime_error);
}

TEST(BatchFiles, AtomicWriteReplacesAndReportsUnwritableFolders) {
  TempDir dir;
  write_text_atomic(dir / "f.txt", "one");
  write_text_atomic(dir / "f.txt", "two");
  EXPECT_EQ(read_text(dir / "f.txt"), "two");
  EXPECT_THROW(write_text_atomic(dir / "no/such/folder/f.txt", "x"), std::runtime_error);
}

TEST(BatchFiles, VersionRecordNamesTheFirstLineThatDiffers) {
  const std::string mine = version_record();
  EXPECT_EQ(mine.rfind("# ", 0), 0u);
  EXPECT_NE(mine.find("\nbattswarm_version: "), std::string::npos);
  EXPECT_NE(mine.find("\ngit_commit: "), std::string::npos);
  EXPECT_NE(mine.find("\node: "), std::string::npos);
  EXPECT_EQ(mine.find("gtest"), std::string::npos) << "test tools shape no output";
  const auto error = [&](const std::string& found) {
    try {
      check_same_version("f/version.yaml", found, "# note\na: 1\nb: 2\n", "ADVICE");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(error("# another note\na: 1\nb: 2\n"), "(accepted)");  // comments do not count
  EXPECT_EQ(error("# note\na: 1\nb: 3\n"),
            "f/version.yaml:3:1: b: the folder holds runs of another build (got 3, expected 2, ADVICE)");
  EXPECT_EQ(error("a: 1\n"), "f/version.yaml:2:1: b: the folder holds runs of another build (got nothing, expected 2, ADVICE)");
  EXPECT_EQ(error("# note\na: 1\nb: 2\nc: 4\n"),
            "f/version.yaml:4:1: c: the folder holds runs of another build (got 4, expected nothing, ADVICE)");
}

TEST(BatchFiles, VersionRecordIsWrittenOnceAndThenRequired) {
  TempDir dir;
  ensure_version_record(dir.path());
  EXPECT_EQ(read_text(dir / "version.yaml"), version_record());
  EXPECT_NO_THROW(ensure_version_record(dir.path()));
  write_file(dir / "version.yaml", "battswarm_version: 0.0.1\n");
  EXPECT_THROW(ensure_version_record(dir.path()), std::runtime_error);
  // a folder with a batch but no record predates version records
  TempDir old;
  write_file(old / "batch.yaml", "base: x.yaml\n");
  EXPECT_THROW(ensure_version_record(old.path()), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(old / "version.yaml"));
}

TEST(Progress, LineShowsCountRateAndEta) {
  EXPECT_EQ(Progress::format("batch q", 12, 48, "runs", 1, 120.0),
            "batch q: 12/48 runs, 1 failed, 6.0 runs/min, ETA 6m00s");
  EXPECT_EQ(Progress::format("batch q", 0, 48, "runs", 0, 3.0), "batch q: 0/48 runs, ETA --");
  EXPECT_EQ(Progress::format("run", 48, 48, "s", 0, 7200.0), "run: 48/48 s, 0.4 s/min, took 2h00m");
}

TEST(Progress, PlainLinesEveryTenSecondsOrTenPercent) {
  EXPECT_FALSE(Progress::plain_due(5.0, 0.0, 5, 4, 100));
  EXPECT_TRUE(Progress::plain_due(10.0, 0.0, 5, 4, 100));
  EXPECT_TRUE(Progress::plain_due(1.0, 0.0, 10, 9, 100));
  EXPECT_FALSE(Progress::plain_due(1.0, 0.0, 19, 10, 100));
}

}  // namespace
}  // namespace battswarm
