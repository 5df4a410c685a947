// Strict config loading: round trips, overrides, and a table of malformed inputs whose
// messages must name FILE:LINE:COL and the key path.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "sim/config_yaml.h"

namespace battswarm {
namespace {

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_run_config(yaml, "x.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ConfigYaml, EmptyTextGivesDefaults) {
  const RunConfig c = parse_run_config("", "x.yaml");
  EXPECT_EQ(dump_run_config(c), dump_run_config(RunConfig{}));
}

TEST(ConfigYaml, ReadsEveryKindOfField) {
  const RunConfig c = parse_run_config(
      "seed: 18446744073709551615\nmethod: null\narena:\n  nest_center: {x: 2.5, y: 3}\n"
      "swarm: {size: 64, placement: scatter}\nrender:\n  frames_at_s: [1, 2.5]\n  dir: \"a b\"\n"
      "output: {trajectory: true}\n",
      "x.yaml");
  EXPECT_EQ(c.seed, 18446744073709551615ull);
  EXPECT_EQ(c.method, "null");
  EXPECT_EQ(c.arena.nest_center, (Vec2{2.5, 3.0}));
  EXPECT_EQ(c.swarm.size, 64);
  EXPECT_EQ(c.swarm.placement, "scatter");
  EXPECT_EQ(c.render.frames_at_s, (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(c.render.dir, "a b");
  EXPECT_TRUE(c.output.trajectory);
  EXPECT_EQ(c.arena.size_x, 12.0);  // untouched keys keep their defaults
}

TEST(ConfigYaml, DumpLoadsBackToTheSameConfig) {
  RunConfig c;
  c.method = "null";
  c.seed = 7;
  c.energy.alpha_s = 0.1 + 0.2;  // a double whose shortest text needs 17 digits
  c.render.frames_at_s = {0.5, 1.0 / 3.0};
  c.render.dir = "out dir/\"x\"";
  c.arena.nest_center = {2.25, 3.125};
  const std::string text = dump_run_config(c);
  const RunConfig back = parse_run_config(text, "dump.yaml");
  EXPECT_EQ(dump_run_config(back), text);
  EXPECT_EQ(back.energy.alpha_s, c.energy.alpha_s);
  EXPECT_EQ(back.render.frames_at_s[1], 1.0 / 3.0);
  EXPECT_EQ(back.render.dir, c.render.dir);
  EXPECT_EQ(back.method, "null");
}

TEST(ConfigYaml, OverridesApplyInOrderAndParseAsYaml) {
  const RunConfig c = parse_run_config("swarm: {size: 4}\n", "x.yaml",
                                       {"swarm.size=64", "method=null", "seed=3",
                                        "render.frames_at_s=[1,2]", "arena.nest_center.x=2.5",
                                        "swarm.size=32"});
  EXPECT_EQ(c.swarm.size, 32);
  EXPECT_EQ(c.method, "null");
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.render.frames_at_s, (std::vector<double>{1, 2}));
  EXPECT_EQ(c.arena.nest_center.x, 2.5);
  RunConfig d;
  apply_override(d, "adaptive={EL_init: 0.2, C_init: 0.6}");
  EXPECT_EQ(d.adaptive.EL_init, 0.2);
  EXPECT_EQ(d.adaptive.C_init, 0.6);
}

TEST(ConfigYaml, KeysListEveryLeafOnce) {
  std::set<std::string> paths;
  for (const ConfigKey& k : config_keys()) EXPECT_TRUE(paths.insert(k.path).second) << k.path;
  EXPECT_TRUE(is_config_key("swarm.size"));
  EXPECT_TRUE(is_config_key("arena.nest_center.y"));
  EXPECT_TRUE(is_config_key("render"));
  EXPECT_FALSE(is_config_key("swarm.sise"));
  // every leaf can be set by an override of its own dumped default
  for (const ConfigKey& k : config_keys()) {
    if (k.is_section) continue;
    RunConfig c;
    apply_override(c, k.path + "=" + k.deflt);
    EXPECT_EQ(dump_run_config(c), dump_run_config(RunConfig{})) << k.path;
  }
}

TEST(ConfigYaml, EveryNumberHasAFiniteRange) {
  // no key may take a value a run cannot reach (1e300 s, a 1e300 m arena): a new key needs a range
  for (const ConfigKey& k : config_keys()) {
    if (k.type != "number" && k.type != "integer" && k.type != "list of numbers" && k.type != "x/y mapping") continue;
    EXPECT_EQ(k.range.rfind("[", 0), 0u) << k.path << " has range \"" << k.range << "\"";
  }
  EXPECT_EQ(config_keys().front().range, "[0, 18446744073709551615]");  // seed: its type's range
}

TEST(ConfigYaml, DocsListEveryKeyWithItsTypeDefaultAndRange) {
  // docs/config.md's table is what `battswarm show --keys` prints, plus a meaning column
  std::ifstream in(std::string(BATTSWARM_SOURCE_DIR) + "/docs/config.md");
  ASSERT_TRUE(in) << "docs/config.md";
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| `", 0) == 0 && std::count(line.begin(), line.end(), '|') >= 6) rows.push_back(line);
  std::vector<std::string> expected;
  for (const ConfigKey& k : config_keys())
    if (!k.is_section && !k.path.ends_with(".x") && !k.path.ends_with(".y"))
      expected.push_back("| `" + k.path + "` | " + k.type + " | `" + k.deflt + "` | " + k.range + " |");
  ASSERT_EQ(rows.size(), expected.size()) << "docs/config.md lists another number of keys";
  for (size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].rfind(expected[i], 0), 0u) << "docs has: " << rows[i];
}

TEST(ConfigYaml, MessagesShowInputTextOnOneShortLine) {
  EXPECT_EQ(message_text("a\nb\tc\x01"), "a\\nb\\tc\\x01");
  EXPECT_EQ(message_text(std::string(100, 'z'), 10), "zzzzzzzzzz... (100 bytes)");
  // never cut inside a UTF-8 character: "é" is two bytes
  EXPECT_EQ(message_text("abcdefghi\xc3\xa9xyz", 10), "abcdefghi\xc3\xa9... (14 bytes)");
  const std::string e = error_of("method: \"x\\ny\"\n");
  EXPECT_EQ(e, "x.yaml:1:9: method: unknown name (got \"x\\ny\", expected one of baseline, well, ill, null, "
               "labella, liu, labella+null, liu+null, random_walk)");
}

TEST(ConfigYaml, CrossFieldErrorNamesThePartOfAKeyThatChanged) {
  const std::string e = error_of("swarm: {size: 4}\n", {"method=null", "arena.nest_center.x=100"});
  EXPECT_EQ(e.rfind("<override>:2:21: arena.nest_center.x: the nest is not inside the arena", 0), 0u) << e;
  // a part set in the file, then the arena shrunk by an override: the override
  const std::string m = error_of("arena:\n  nest_center: {x: 9}\n", {"arena.size_x=9.2"});
  EXPECT_EQ(m.rfind("<override>:1:14: arena.size_x: the nest is not inside the arena", 0), 0u) << m;
  // both in the file: the mapping that holds the part, at its place
  const std::string p = error_of("arena:\n  size_x: 9.2\n  nest_center: {x: 9}\n");
  EXPECT_EQ(p.rfind("x.yaml:3:16: arena.nest_center:", 0), 0u) << p;
}

TEST(ConfigYaml, CrossFieldErrorPointsAtTheKeySetLast) {
  // EL_init set in the file, C_init by an override: the override is named
  const std::string e = error_of("adaptive:\n  EL_init: 0.6\n", {"adaptive.C_init=0.5"});
  EXPECT_EQ(e.rfind("<override>:1:17: adaptive.C_init: EL_init + C_init exceeds a full battery", 0), 0u) << e;
}

struct BadCase {
  const char* name;
  const char* yaml;
  std::vector<std::string> overrides;
  const char* expected_prefix;  // the message must start with this
  const char* expected_part;    // and contain this
};

class BadConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadConfig, NamesFileLineColumnAndKey) {
  const BadCase& c = GetParam();
  const std::string e = error_of(c.yaml, c.overrides);
  EXPECT_EQ(e.rfind(c.expected_prefix, 0), 0u) << "got: " << e;
  EXPECT_NE(e.find(c.expected_part), std::string::npos) << "got: " << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

const BadCase kBadCases[] = {
    {"syntax", "swarm:\n  size: [1, 2\n", {}, "x.yaml:", "YAML syntax error"},
    {"top_unknown", "swarn:\n  size: 4\n", {}, "x.yaml:1:1: swarn: unknown key", "expected one of seed, method"},
    {"nested_unknown", "swarm:\n  sise: 4\n", {}, "x.yaml:2:3: swarm.sise: unknown key", "size, placement"},
    {"deep_unknown", "arena:\n  nest_center: {x: 1, z: 2}\n", {}, "x.yaml:2:23: arena.nest_center.z: unknown key", "x, y"},
    {"int_text", "swarm:\n  size: abc\n", {}, "x.yaml:2:9: swarm.size: expected an integer (got \"abc\")", ""},
    {"int_float", "swarm:\n  size: 1.5\n", {}, "x.yaml:2:9: swarm.size: expected an integer (got 1.5)", ""},
    {"int_quoted", "swarm:\n  size: \"16\"\n", {}, "x.yaml:2:9: swarm.size: expected an integer (got \"16\")", ""},
    {"scalar_list", "robot:\n  speed: [1]\n", {}, "x.yaml:2:10: robot.speed: expected a number (got a list)", ""},
    {"scalar_map", "robot:\n  speed: {a: 1}\n", {}, "x.yaml:2:10: robot.speed: expected a number (got a mapping)", ""},
    {"bool_text", "output:\n  rounds: maybe\n", {}, "x.yaml:2:11: output.rounds: expected true or false", ""},
    {"section_scalar", "arena: 12\n", {}, "x.yaml:1:8: arena: expected a mapping (got 12)", ""},
    {"negative_size", "swarm:\n  size: -3\n", {}, "x.yaml:2:9: swarm.size: out of range (got -3", "[1, 100000]"},
    {"range_unit", "energy:\n  alpha_s: 1.5\n", {}, "x.yaml:2:12: energy.alpha_s: out of range (got 1.5", "[0, 1]"},
    {"range_positive", "arena:\n  size_x: 0\n", {}, "x.yaml:2:11: arena.size_x: out of range (got 0", "[0.1, 1000]"},
    {"not_finite", "robot:\n  speed: 1e999\n", {}, "x.yaml:2:10: robot.speed: expected a finite number", ""},
    {"list_element", "render:\n  frames_at_s: [1, x]\n", {}, "x.yaml:2:20: render.frames_at_s[1]: expected a number", ""},
    {"duplicate_key", "seed: 1\nseed: 2\n", {}, "x.yaml:2:1: seed: duplicate key", ""},
    {"seed_negative", "seed: -1\n", {}, "x.yaml:1:7: seed: expected a non-negative integer", ""},
    {"unknown_method", "method: nul\n", {}, "x.yaml:1:9: method: unknown name (got \"nul\"", "baseline, well"},
    {"unknown_distribution", "resources: {distribution: zipf}\n", {}, "x.yaml:1:27: resources.distribution: unknown name", "powerlaw"},
    {"unknown_placement", "swarm: {placement: grid}\n", {}, "x.yaml:1:20: swarm.placement: unknown name", "nest, scatter"},
    {"unknown_fidelity", "swarm: {fidelity: 2d}\n", {}, "x.yaml:1:19: swarm.fidelity: unknown name", "planar, full"},
    {"unknown_camera", "render: {camera: side}\n", {}, "x.yaml:1:18: render.camera: unknown name", "top, overview, follow"},
    {"el_plus_c", "adaptive:\n  EL_init: 0.6\n  C_init: 0.5\n", {}, "x.yaml:3:11: adaptive.C_init: EL_init + C_init exceeds", "expected <= 1"},
    {"el_plus_c_min", "adaptive:\n  EL_min: 0.6\n  C_min: 0.5\n  EL_init: 0.6\n  C_init: 0.4\n", {}, "x.yaml:3:10: adaptive.C_min: EL_min + C_min", ""},
    {"nest_outside", "arena:\n  nest_center: {x: 0.2, y: 3}\n", {}, "x.yaml:2:16: arena.nest_center: the nest is not inside the arena", "expected within [0, 12]"},
    {"arena_shrunk", "arena:\n  size_y: 3\n", {}, "x.yaml:2:11: arena.size_y: the nest is not inside", ""},
    {"band_outside", "resources:\n  band_x_max: 11.9\n", {}, "x.yaml:2:15: resources.band_x_max: resource band outside the arena", ""},
    {"band_inverted", "resources:\n  band_x_min: 10\n  band_x_max: 9\n", {}, "x.yaml:3:15: resources.band_x_max: empty resource band", ""},
    {"scatter_outside", "swarm:\n  placement: scatter\n  scatter_max: {x: 13, y: 5}\n", {}, "x.yaml:3:16: swarm.scatter_max: scatter box outside", ""},
    {"too_many_robots", "swarm:\n  size: 5000\n", {}, "x.yaml:2:9: swarm.size: more robots than fit in the arena (got 5000", "at most"},
    {"labella_order", "labella:\n  P_init: 0.06\n", {}, "x.yaml:2:11: labella.P_init: P_init outside [P_min, P_max]", ""},
    {"liu_order", "liu:\n  Ts_init_s: 50\n", {}, "x.yaml:2:14: liu.Ts_init_s: Ts_init_s outside", ""},
    {"follow_robot", "render:\n  camera: follow\n  follow_robot: 16\n", {}, "x.yaml:3:17: render.follow_robot: no such robot", "< swarm.size 16"},
    {"frame_late", "stop: {time_limit_s: 10}\nrender: {frames_at_s: [5, 20]}\n", {}, "x.yaml:2:23: render.frames_at_s: a still after the end", "frames_at_s[1] = 20"},
    {"odd_video", "render: {video: true, width: 641}\n", {}, "x.yaml:1:30: render.width: H.264 video needs an even", ""},
    {"speed_limit", "robot: {speed: 0.5}\n", {}, "x.yaml:1:16: robot.speed: cruise speed above", ""},
    {"battery_empty", "energy: {initial_battery: 0}\n", {}, "x.yaml:1:27: energy.initial_battery: a robot cannot start empty (got 0", "expected -1"},
    {"battery_negative", "energy: {initial_battery: -0.5}\n", {}, "x.yaml:1:27: energy.initial_battery: a robot cannot start empty", "(0, 1]"},
    {"battery_over", "energy: {initial_battery: 1.2}\n", {}, "x.yaml:1:27: energy.initial_battery: out of range (got 1.2", "[-1, 1]"},
    {"encounter_beyond_reset", "robot: {encounter_range: 0.3}\n", {}, "x.yaml:1:26: robot.encounter_range: encounters would never stay armed", "expected < encounter_reset 0.4"},
    {"equal_work_zero", "output: {equal_work_resources: 0}\n", {}, "x.yaml:1:32: output.equal_work_resources: out of range (got 0", ""},
    {"not_mapping", "- 1\n- 2\n", {}, "x.yaml:1:1: expected a mapping of config keys (got a list)", ""},
    {"override_unknown", "", {"swarm.sise=3"}, "<override>:1:1: swarm.sise: unknown key", "under swarm"},
    {"override_bad_value", "", {"method=null", "swarm.size=abc"}, "<override>:2:12: swarm.size: expected an integer (got \"abc\")", ""},
    {"override_no_equals", "", {"swarm.size"}, "<override>:1:1: expected key.path=value", ""},
    {"override_empty_value", "", {"swarm.size="}, "<override>:1:12: swarm.size: expected an integer (got an empty value)", ""},
    {"override_range", "", {"swarm.size=0"}, "<override>:1:12: swarm.size: out of range", ""},
    {"override_syntax", "", {"render.frames_at_s=[1,"}, "<override>:1:", "YAML syntax error"},
    {"override_name", "", {"method=nope"}, "<override>:1:8: method: unknown name", ""},
};

INSTANTIATE_TEST_SUITE_P(Table, BadConfig, ::testing::ValuesIn(kBadCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ConfigYaml, ValidateChecksConfigsBuiltInCode) {
  RunConfig c;
  c.swarm.size = 0;
  try {
    validate_run_config(c, "code");
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("code:1:1: swarm.size: out of range (got 0", 0), 0u) << e.what();
  }
  EXPECT_NO_THROW(validate_run_config(RunConfig{}, "code"));
}

}  // namespace
}  // namespace battswarm
