// `battswarm merge` through the real binary: a folder given twice (by any path), shards of
// different layouts, the same shard twice and shards sharing runs refused; a shard whose
// manifest.csv or configs/ no longer match its resolved.sha256 refused, naming the file.
#include <gtest/gtest.h>

#include <algorithm>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

class MergeInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir / "base.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 2}\n");
    write_file(dir / "b.yaml", "base: base.yaml\nsweep:\n  method: [baseline]\nseeds: 4\n");
  }
  void batch(const std::vector<std::string>& extra, const std::string& out) {
    std::vector<std::string> args = {"batch", "b.yaml", "-j", "2", "-o", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run_battswarm(args, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  Result merge(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"merge"};
    all.insert(all.end(), args.begin(), args.end());
    return run_battswarm(all, dir.path());
  }
  // merge refuses with one line holding `says`, and writes no OUT
  void refused(const std::vector<std::string>& args, const std::string& says) {
    const Result r = merge(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_EQ(r.output.rfind("battswarm merge: ", 0), 0u) << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << r.output;
    for (size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "-o") {
        EXPECT_FALSE(fs::exists(dir / args[i + 1])) << args[i + 1];
      }
    }
  }
  TempDir dir;
};

TEST_F(MergeInputs, AFolderGivenTwiceByAnyPathIsRefused) {
  batch({"--shard", "0/2"}, "s0");
  batch({"--shard", "1/2"}, "s1");
  fs::create_directory_symlink("s1", dir / "link1");
  for (const std::string& again : {std::string("s1"), std::string("./s1"), std::string("s1/"), std::string("link1"),
                                   (dir / "s1").string()})
    refused({"-o", "md", "s0", "s1", again}, "s1 and " + again + " are the same folder (expected each shard once)");
  const Result ok = merge({"-o", "m", "s1", "s0"});
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("merged 2 folders into m: 4 runs copied; 4 ok, 0 failed, 0 missing"), std::string::npos)
      << ok.output;
}

TEST_F(MergeInputs, ShardsOfDisagreeingLayoutsAreRefused) {
  batch({"--shard", "0/2"}, "s0");
  batch({"--shard", "1/2"}, "s1");
  batch({"--shard", "1/3"}, "t1");
  batch({}, "all");
  refused({"-o", "mo", "s0", "s1", "t1"},
          "s0 (shard 0/2) and t1 (shard 1/3) are shards of different --shard layouts (expected shards K/N of one N)");
  refused({"-o", "mo", "all", "s1"}, "all (shard 0/1) and s1 (shard 1/2) are shards of different --shard layouts");
  // a copy of a shard folder: the same K twice
  fs::copy(dir / "s1", dir / "s1copy", fs::copy_options::recursive);
  refused({"-o", "mo", "s0", "s1", "s1copy"}, "s1 (shard 1/2) and s1copy (shard 1/2) are the same shard");
  // a folder that ran shard 1/2 after 0/2 holds both, whatever its last record says
  batch({"--shard", "0/2"}, "both");
  batch({"--shard", "1/2"}, "both");
  refused({"-o", "mo", "s0", "both"}, "s0 (shard 0/2) and both (shard 1/2) both hold run method=baseline,seed=0");
  // a merged folder records no shard: it is known by the runs it holds
  ASSERT_EQ(merge({"-o", "m", "s0", "s1"}).exit_code, 0);
  refused({"-o", "mo", "m", "s1"}, "m (a merged folder) and s1 (shard 1/2) both hold run method=baseline,seed=1");
}

TEST_F(MergeInputs, AShardWhoseFilesDoNotMatchItsResolvedRecordIsRefused) {
  batch({"--shard", "0/2"}, "s0");
  const std::string manifest = read_file(dir / "s0/manifest.csv");
  // the manifest cut to its header and one row
  fs::copy(dir / "s0", dir / "c2", fs::copy_options::recursive);
  write_file(dir / "c2/manifest.csv", manifest.substr(0, manifest.find('\n', manifest.find('\n') + 1) + 1));
  refused({"-o", "mt2", "c2"},
          "c2/manifest.csv: 1 run, but c2/resolved.sha256 records 4 resolved run configs (the manifest was cut short");
  // the record itself cut short
  fs::copy(dir / "s0", dir / "c3", fs::copy_options::recursive);
  const std::string record = read_file(dir / "c3/resolved.sha256");
  write_file(dir / "c3/resolved.sha256", record.substr(0, 40));
  refused({"-o", "mt3", "c3"}, "c3/resolved.sha256: not a record battswarm batch wrote");
  // every run's config at hand (a whole batch): two manifest rows swapped, or a config edited
  batch({}, "all");
  fs::copy(dir / "all", dir / "sw", fs::copy_options::recursive);
  std::vector<std::string> rows;
  for (size_t at = 0, next; at < manifest.size(); at = next + 1) {
    next = manifest.find('\n', at);
    rows.push_back(manifest.substr(at, next - at + 1));
  }
  ASSERT_EQ(rows.size(), 5u);
  write_file(dir / "sw/manifest.csv", rows[0] + rows[2] + rows[1] + rows[3] + rows[4]);
  refused({"-o", "mt4", "sw"}, "sw/manifest.csv does not hash to the manifest.csv line of sw/resolved.sha256");
  fs::copy(dir / "all", dir / "ed", fs::copy_options::recursive);
  fs::remove_all(dir / "ed/runs");
  write_file(dir / "ed/configs/000003.yaml", read_file(dir / "ed/configs/000003.yaml") + "# edited\n");
  refused({"-o", "mt5", "ed"}, "ed/manifest.csv and ed/configs do not hash to ed/resolved.sha256");
  // shards together hold every config: checked across them
  batch({"--shard", "1/2"}, "s1");
  write_file(dir / "s1/configs/000001.yaml", read_file(dir / "s1/configs/000001.yaml") + "# edited\n");
  fs::remove_all(dir / "s1/runs");
  refused({"-o", "mt6", "s0", "s1"}, "the manifest.csv and configs/ of the merged folders do not hash to s0/resolved.sha256");
  const Result whole = merge({"-o", "m", "all"});
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
}

}  // namespace
}  // namespace battswarm
