// Batch expansion without running anything: grid order, zip, seeds, ids, videos, manifest,
// sharding, and malformed batch files.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "app/batch_files.h"
#include "app/batch_spec.h"
#include "app_test_util.h"
#include "sim/config_yaml.h"

namespace battswarm {
namespace {

using testing::TempDir;
using testing::write_file;

TEST(BatchSpec, GridIsFirstKeyOutermostSeedsInnermost) {
  TempDir dir;
  write_file(dir / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 30}\n");
  write_file(dir / "b.yaml",
             "base: base.yaml\nrun:\n  energy: {p: 0.01}\nsweep:\n  method: [null, well, labella+null]\n"
             "  swarm.size: [2, 16]\nseeds: 2\n");
  const BatchSpec s = load_batch((dir / "b.yaml").string());
  ASSERT_EQ(s.runs.size(), 12u);
  EXPECT_EQ(s.swept_keys, (std::vector<std::string>{"method", "swarm.size"}));
  EXPECT_EQ(s.name, "b");
  EXPECT_EQ(s.runs[0].id, "method=null,swarm.size=2,seed=0");
  EXPECT_EQ(s.runs[1].id, "method=null,swarm.size=2,seed=1");
  EXPECT_EQ(s.runs[2].id, "method=null,swarm.size=16,seed=0");
  EXPECT_EQ(s.runs[11].id, "method=labella+null,swarm.size=16,seed=1");
  for (size_t i = 0; i < s.runs.size(); ++i) {
    const BatchRun& r = s.runs[i];
    EXPECT_EQ(r.index, static_cast<int>(i));
    EXPECT_EQ(r.config.seed, r.seed);
    EXPECT_EQ(r.config.stop.time_limit_s, 30.0);  // from the base
    EXPECT_EQ(r.config.energy.p, 0.01);           // from the inline run config
    EXPECT_EQ(r.config.method, r.values[0]);
    EXPECT_EQ(std::to_string(r.config.swarm.size), r.values[1]);
  }
}

TEST(BatchSpec, ZipVariesPairedListsTogetherAndSeedListsAreKept) {
  TempDir dir;
  write_file(dir / "b.yaml",
             "run: {stop: {time_limit_s: 60}}\nsweep:\n  zip:\n    adaptive.EL_init: [0.2, 0.3, 0.4]\n"
             "    adaptive.C_init: [0.7, 0.6, 0.5]\n  method: [well]\nseeds: [5, 9]\n");
  const BatchSpec s = load_batch((dir / "b.yaml").string());
  ASSERT_EQ(s.runs.size(), 6u);
  EXPECT_EQ(s.swept_keys, (std::vector<std::string>{"adaptive.EL_init", "adaptive.C_init", "method"}));
  for (const BatchRun& r : s.runs) EXPECT_DOUBLE_EQ(r.config.adaptive.EL_init + r.config.adaptive.C_init, 0.9);
  EXPECT_EQ(s.runs[0].id, "adaptive.EL_init=0.2,adaptive.C_init=0.7,method=well,seed=5");
  EXPECT_EQ(s.runs[5].id, "adaptive.EL_init=0.4,adaptive.C_init=0.5,method=well,seed=9");
  EXPECT_EQ(s.runs[5].seed, 9u);
}

TEST(BatchSpec, VideoSelectorsTurnOnVideoForMatchingRunsOnly) {
  TempDir dir;
  write_file(dir / "b.yaml",
             "sweep:\n  method: [null, well]\n  swarm.size: [4, 16]\nseeds: 2\n"
             "videos:\n  - {method: null, swarm.size: 16, seed: 0}\n  - {method: well, seed: 1}\n");
  const BatchSpec s = load_batch((dir / "b.yaml").string());
  std::set<std::string> with_video;
  for (const BatchRun& r : s.runs)
    if (r.config.render.video) with_video.insert(r.id);
  EXPECT_EQ(with_video, (std::set<std::string>{"method=null,swarm.size=16,seed=0",
                                               "method=well,swarm.size=4,seed=1",
                                               "method=well,swarm.size=16,seed=1"}));
}

TEST(BatchSpec, IdsAreSafeUniqueAndTheManifestListsEveryRun) {
  EXPECT_EQ(make_run_id({"render.dir", "arena.nest_center"}, {"\"a b/c\"", "{x: 2, y: 3}"}, 4),
            "render.dir=_a_b_c_,arena.nest_center=_x__2,_y__3_,seed=4");
  const std::string long_id = make_run_id({std::string(300, 'k')}, {"1"}, 0);
  EXPECT_LE(long_id.size(), 200u);
  EXPECT_NE(long_id, make_run_id({std::string(300, 'k')}, {"2"}, 0));

  TempDir dir;
  write_file(dir / "b.yaml", "sweep:\n  robot.speed: [0.1, 0.10000000000000001, 0.2]\n");
  EXPECT_THROW(load_batch((dir / "b.yaml").string()), ConfigError);  // 0.1 twice
  write_file(dir / "b.yaml", "sweep:\n  robot.speed: [0.1, 0.2]\n  render.frames_at_s: [[1, 2], []]\nseeds: 1\n");
  const BatchSpec s = load_batch((dir / "b.yaml").string());
  const Manifest m = parse_manifest(manifest_csv(s));
  EXPECT_EQ(m.header, (std::vector<std::string>{"run_id", "robot.speed", "render.frames_at_s", "seed"}));
  ASSERT_EQ(m.rows.size(), 4u);
  EXPECT_EQ(m.rows[0], (std::vector<std::string>{"robot.speed=0.1,render.frames_at_s=_1,_2_,seed=0", "0.1", "[1, 2]", "0"}));
  EXPECT_EQ(m.rows[3][2], "[]");
}

TEST(BatchSpec, ShardsPartitionTheManifest) {
  const Shard a = parse_shard("0/3"), b = parse_shard("1/3"), c = parse_shard("2/3");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.contains(i) + b.contains(i) + c.contains(i), 1) << i;
  EXPECT_TRUE(b.contains(4));
  for (const char* bad : {"3/3", "1", "a/b", "-1/2", "0/0", "1/2/3", ""}) EXPECT_THROW(parse_shard(bad), ConfigError) << bad;
}

struct BadBatch {
  const char* name;
  const char* batch;
  const char* expected_prefix;
  const char* expected_part;
};

class BadBatchFile : public ::testing::TestWithParam<BadBatch> {};

TEST_P(BadBatchFile, NamesFileLineColumnAndKey) {
  TempDir dir;
  write_file(dir / "base.yaml", "swarm:\n  size: 4\n");
  write_file(dir / "b.yaml", GetParam().batch);
  std::string e = "(no error)";
  try {
    load_batch((dir / "b.yaml").string());
  } catch (const ConfigError& err) {
    e = err.what();
  }
  const std::string prefix = (dir / "b.yaml").string() + ":" + GetParam().expected_prefix;
  EXPECT_EQ(e.rfind(prefix, 0), 0u) << "got: " << e;
  EXPECT_NE(e.find(GetParam().expected_part), std::string::npos) << "got: " << e;
}

const BadBatch kBadBatches[] = {
    {"unknown_top", "base: base.yaml\nsweeps: {}\n", "2:1: sweeps: unknown batch key", "base, run, sweep"},
    {"missing_base", "base: nope.yaml\n", "1:7: base: no such run config file", "nope.yaml"},
    {"inline_unknown", "run:\n  swarm: {sise: 3}\n", "2:11: swarm.sise: unknown key", ""},
    {"sweep_unknown_key", "sweep:\n  swarm.sise: [1, 2]\n", "2:3: swarm.sise: unknown key", "under swarm"},
    {"sweep_not_list", "sweep:\n  swarm.size: 4\n", "2:15: sweep.swarm.size: expected a non-empty list", "got 4"},
    {"sweep_empty_list", "sweep:\n  swarm.size: []\n", "2:15: sweep.swarm.size: expected a non-empty list", "an empty list"},
    {"sweep_bad_value", "sweep:\n  swarm.size: [4, x]\n", "2:19: swarm.size: expected an integer (got \"x\")", ""},
    {"sweep_bad_method", "sweep:\n  method: [null, nul]\n", "2:18: method: unknown name", "[in run method=nul,seed=0]"},
    {"sweep_seed", "sweep:\n  seed: [1, 2]\n", "2:3: sweep.seed: seeds are swept by `seeds:`", ""},
    {"sweep_twice", "sweep:\n  method: [null]\n  zip: {method: [well]}\n", "3:9: sweep.method: key swept twice", ""},
    {"zip_length", "sweep:\n  zip:\n    adaptive.EL_init: [0.2, 0.3]\n    adaptive.C_init: [0.5]\n",
     "4:22: sweep.zip.adaptive.C_init: zipped lists differ in length (got 1, expected 2", ""},
    {"zip_not_map", "sweep:\n  zip: [1, 2]\n", "2:9: sweep.zip: expected a mapping", ""},
    {"seeds_zero", "seeds: 0\n", "1:8: seeds: expected at least one seed", ""},
    {"seeds_text", "seeds: many\n", "1:8: seeds: expected a count or a list", "\"many\""},
    {"seeds_negative", "seeds: [1, -2]\n", "1:12: seeds[1]: expected a count or a list", ""},
    {"seeds_duplicate", "seeds: [1, 1]\n", "1:12: seeds[1]: duplicate seed", ""},
    {"swept_contradiction", "run:\n  adaptive: {C_init: 0.6}\nsweep:\n  adaptive.EL_init: [0.3, 0.5]\n",
     "4:27: adaptive.EL_init: EL_init + C_init exceeds", "[in run adaptive.EL_init=0.5,seed=0]"},
    {"video_no_match", "sweep:\n  method: [null]\nvideos:\n  - {method: well}\n", "4:5: videos: selector matches no run", ""},
    {"video_bad_key", "videos:\n  - {methd: well}\n", "2:6: methd: unknown key", ""},
    {"not_a_mapping", "- base.yaml\n", "1:1: expected a batch mapping", ""},
};

INSTANTIATE_TEST_SUITE_P(Table, BadBatchFile, ::testing::ValuesIn(kBadBatches),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BatchSpec, ShippedConfigsLoad) {
  const std::string dir = std::string(BATTSWARM_SOURCE_DIR) + "/configs/";
  const RunConfig paper = load_run_config(dir + "paper.yaml");
  EXPECT_EQ(paper.stop.time_limit_s, 20000.0);
  const BatchSpec quick = load_batch(dir + "quick.yaml");
  EXPECT_EQ(quick.runs.size(), 8u * 2 * 3);
  EXPECT_EQ(std::count_if(quick.runs.begin(), quick.runs.end(), [](const BatchRun& r) { return r.config.render.video; }), 1);
  for (const char* fig : {"paper_fig1.yaml", "paper_fig2.yaml"}) {
    const BatchSpec s = load_batch(dir + fig);
    EXPECT_EQ(s.runs.size(), 4u * 8 * 20) << fig;
    EXPECT_EQ(s.runs.back().config.swarm.size, 256) << fig;
    EXPECT_EQ(s.runs.back().seed, 19u) << fig;
    // the base is the paper config, untouched apart from the swept keys and the seed
    RunConfig expected = paper;
    expected.method = s.runs.back().config.method;
    expected.swarm.size = 256;
    expected.seed = 19;
    EXPECT_EQ(dump_run_config(s.runs.back().config), dump_run_config(expected)) << fig;
  }
}

TEST(BatchSpec, SensitivityConfigsSweepOneFactorAroundThePaper) {
  const std::string dir = std::string(BATTSWARM_SOURCE_DIR) + "/configs/";
  RunConfig paper = load_run_config(dir + "paper.yaml");
  paper.output.timeseries = paper.output.rounds = false;
  const std::vector<std::string> methods = {"baseline", "well", "ill", "null", "labella", "liu", "labella+null", "liu+null"};
  const std::vector<int> sizes = {4, 16, 64, 256};
  int files = 0;
  std::set<std::string> distinct;
  size_t total = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "sensitivity")) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const BatchSpec s = load_batch(e.path().string());
    const std::string f = e.path().filename().string();
    // the factor first (a zip's keys together), then method, then swarm.size; 10 seeds
    ASSERT_GE(s.swept_keys.size(), 3u) << f;
    EXPECT_EQ(s.swept_keys[s.swept_keys.size() - 2], "method") << f;
    EXPECT_EQ(s.swept_keys.back(), "swarm.size") << f;
    std::set<std::string> levels;
    for (const BatchRun& r : s.runs) levels.insert(r.values[0]);
    EXPECT_GE(levels.size(), 4u) << f;
    EXPECT_EQ(s.runs.size(), levels.size() * methods.size() * sizes.size() * 10) << f;
    // one level is the paper's default: its runs are the paper's config with the study's outputs
    std::set<std::string> wanted, found;
    for (const std::string& m : methods)
      for (int n : sizes)
        for (uint64_t seed = 0; seed < 10; ++seed) {
          RunConfig c = paper;
          c.method = m, c.swarm.size = n, c.seed = seed;
          wanted.insert(dump_run_config(c));
        }
    for (const BatchRun& r : s.runs) {
      const std::string d = dump_run_config(r.config);
      if (wanted.count(d)) found.insert(d);
      distinct.insert(d);
    }
    EXPECT_EQ(found, wanted) << f << ": the default level is missing or differs from configs/paper.yaml";
    total += s.runs.size();
  }
  EXPECT_EQ(files, 13);
  // every factor repeats the same 320 default runs: reusable, so 12 x 320 fewer to simulate
  EXPECT_EQ(distinct.size(), total - 12 * 320);
}

TEST(BatchSpec, ErrorsInTheBaseFileNameTheBaseFile) {
  TempDir dir;
  write_file(dir / "base.yaml", "swarm:\n  size: 1.5\n");
  write_file(dir / "b.yaml", "base: base.yaml\n");
  try {
    load_batch((dir / "b.yaml").string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "base.yaml").string() + ":2:9: swarm.size: expected an integer", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace battswarm
