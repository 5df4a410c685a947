// "Did you mean" and "wrong verb" hints through the real binary: the nearest verb, option, config
// key or batch key by edit distance, and the verb that takes a file given to the wrong one.
#include <gtest/gtest.h>

#include "sim/nearest_name.h"
#include "tests/app/app_test_util.h"

namespace battswarm::testing {
namespace {

struct Hint {
  std::vector<std::string> args;
  std::string message;  // the whole one-line output must hold this
};

TEST(CliHints, NearestNameIsOneEditOrAThirdOfTheName) {
  EXPECT_EQ(nearest_name("rnu", {"run", "render", "report"}), "run");  // a swap is one edit
  EXPECT_EQ(nearest_name("widht", {"width", "height"}), "width");
  EXPECT_EQ(nearest_name("swarm.sise", {"swarm.size", "swarm.fidelity"}), "swarm.size");
  EXPECT_EQ(nearest_name("zzzzzz", {"run", "render"}), "");
  EXPECT_EQ(nearest_name("x", {"y", "xy"}), "y");  // a one-letter name still gets one edit
  EXPECT_EQ(nearest_name("run", {"run"}), "");     // a name is not its own suggestion
  EXPECT_EQ(did_you_mean("sweeep", {"sweep", "seeds"}), "; did you mean sweep?");
}

TEST(CliHints, EachMisspellingGetsTheNearestName) {
  TempDir dir;
  write_file(dir / "typo.yaml", "swarm:\n  sise: 3\n");
  write_file(dir / "batch.yaml", "base: run.yaml\nsweeep: {method: [null]}\n");
  write_file(dir / "run.yaml", "swarm: {size: 2}\n");
  const std::string demo = std::string(BATTSWARM_SOURCE_DIR) + "/configs/demo.yaml";
  const std::vector<Hint> hints = {
      {{"rnu", "x.yaml"}, "battswarm rnu: unknown verb (expected one of run, check,"},
      {{"rnu", "x.yaml"}, "; did you mean run?"},
      {{"help", "reprot"}, "; did you mean report?"},
      {{"run", demo, "--qiuet"}, "battswarm run: unknown option '--qiuet' (see battswarm run --help); did you mean --quiet?"},
      {{"batch", "batch.yaml", "--resme"}, "battswarm batch: unknown option '--resme'; did you mean --resume?"},
      {{"merge", "--outt", "x"}, "; did you mean --out?"},
      {{"plot", ".", "--figre", "fig1"}, "; did you mean --figure?"},
      {{"view", ".", "--strid", "2"}, "; did you mean --stride?"},
      {{"show", demo, "--kyes"}, "; did you mean --keys?"},
      {{"check", demo, "swarm.sise=3"}, "<override>:1:1: swarm.sise: unknown key (expected one of size,"},
      {{"check", demo, "swarm.sise=3"}, "under swarm); did you mean swarm.size?"},
      {{"check", demo, "swram.size=3"}, "; did you mean swarm.size?"},
      {{"check", "typo.yaml"}, "typo.yaml:2:3: swarm.sise: unknown key (expected one of size, placement"},
      {{"check", "typo.yaml"}, "fidelity); did you mean swarm.size?"},
      {{"check", "batch.yaml"}, "batch.yaml:2:1: sweeep: unknown batch key (expected one of name, base, run,"},
      {{"check", "batch.yaml"}, "); did you mean sweep?"},
  };
  for (const Hint& h : hints) {
    const Result r = run_battswarm(h.args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << h.args[0] << " " << r.output;
    EXPECT_NE(r.output.find(h.message), std::string::npos) << "expected '" << h.message << "' in: " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  // far from every name: no suggestion
  const Result far = run_battswarm({"check", demo, "zzzzzzzz=3"}, dir.path());
  EXPECT_EQ(far.output.find("did you mean"), std::string::npos) << far.output;
}

TEST(CliHints, RenderTakesOnlyRenderKeys) {
  TempDir dir;
  ASSERT_EQ(run_battswarm({"run", std::string(BATTSWARM_SOURCE_DIR) + "/configs/paper.yaml", "-o", "run", "--quiet",
                           "swarm.size=2", "stop.time_limit_s=5", "output.trajectory=true"},
                          dir.path())
                .exit_code,
            0);
  // a key of the run's config would draw a world the robots never saw: refused, nothing written
  const Result arena = run_battswarm({"render", "run", "arena.size_x=20", "arena.nest_center.x=15"}, dir.path());
  EXPECT_EQ(arena.exit_code, 2) << arena.output;
  EXPECT_NE(arena.output.find("battswarm render: arena.size_x: only render keys may change at render time"),
            std::string::npos)
      << arena.output;
  const Result typo = run_battswarm({"render", "run", "widht=640"}, dir.path());
  EXPECT_EQ(typo.exit_code, 2) << typo.output;
  EXPECT_NE(typo.output.find("; did you mean width?"), std::string::npos) << typo.output;
  EXPECT_EQ(std::count(typo.output.begin(), typo.output.end(), '\n'), 1) << typo.output;
  EXPECT_FALSE(fs::exists(dir / "run" / "render_overview.mp4"));
}

TEST(CliHints, AFileGivenToTheWrongVerbNamesTheRightOne) {
  TempDir dir;
  const std::string quick = std::string(BATTSWARM_SOURCE_DIR) + "/configs/quick.yaml";
  const std::string demo = std::string(BATTSWARM_SOURCE_DIR) + "/configs/demo.yaml";
  const Result run = run_battswarm({"run", quick, "-o", "out"}, dir.path());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("quick.yaml:6:1: base: a batch key: this is a batch file, not a run config; run it with "
                            "battswarm batch " + quick),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const Result batch = run_battswarm({"batch", demo, "-o", "out"}, dir.path());
  EXPECT_EQ(batch.exit_code, 2) << batch.output;
  EXPECT_NE(batch.output.find("demo.yaml:2:1: a run config, not a batch (it has none of base, run, sweep, seeds); run it "
                              "with battswarm run " + demo),
            std::string::npos)
      << batch.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace battswarm
