// Strict config loading: round trips, overrides, and a table of malformed inputs whose
// messages must name FILE:LINE:COL and the key path.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <set>
#include <thread>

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
  // a path is escaped but never cut: a path cut short names no file
  const std::string deep = "/" + std::string(300, 'd') + "/lib\n.so";
  EXPECT_EQ(path_text(deep), "/" + std::string(300, 'd') + "/lib\\n.so");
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
  std::string yaml;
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
    // explicit tags, anywhere: they would decide a value's type instead of its key
    {"tag_str_size", "swarm: {size: !!str 4}\n", {}, "x.yaml:1:15: swarm.size: a YAML tag (got !!str", ""},
    {"tag_custom", "method: !custom null\n", {}, "x.yaml:1:9: method: a YAML tag (got !custom", ""},
    {"tag_binary", "render: {dir: !!binary aGk=}\n", {}, "x.yaml:1:15: render.dir: a YAML tag (got !!binary", ""},
    {"tag_non_specific", "render: {dir: ! x}\n", {}, "x.yaml:1:15: render.dir: a YAML tag (got !,", ""},
    {"tag_anchored", "render: {dir: &d\n  !!str x}\n", {}, "x.yaml:1:15: render.dir: a YAML tag (got !!str", ""},
    {"tag_verbatim", "seed: !<tag:yaml.org,2002:int> 3\n", {}, "x.yaml:1:7: seed: a YAML tag (got !!int", ""},
    {"tag_on_key", "swarm:\n  !!str size: 4\n", {}, "x.yaml:2:3: swarm: a YAML tag (got !!str", ""},
    {"tag_on_section", "swarm: !!map {size: 4}\n", {}, "x.yaml:1:8: swarm: a YAML tag (got !!map", ""},
    {"tag_on_list", "render: {frames_at_s: !!seq [1]}\n", {}, "x.yaml:1:23: render.frames_at_s: a YAML tag (got !!seq", ""},
    {"tag_in_list", "render: {frames_at_s: [1, !!float 2]}\n", {}, "x.yaml:1:27: render.frames_at_s[1]: a YAML tag (got !!float", ""},
    {"tag_on_root", "!!map\nseed: 1\n", {}, "x.yaml:1:1: a YAML tag (got !!map", ""},
    {"tag_unknown_key", "!!null x: 1\n", {}, "x.yaml:1:1: a YAML tag (got !!null", ""},
    {"tag_override", "", {"swarm.size=!!str 4"}, "<override>:1:12: swarm.size: a YAML tag (got !!str", ""},
    // bytes YAML text may not hold, located before yaml-cpp misreads them
    {"nul_byte", std::string("\0", 1), {}, "x.yaml:1:1: a control character in the text (got \\x00", ""},
    {"control_in_value", "seed: 1\nmethod: a\x01" "b\n", {}, "x.yaml:2:10: a control character in the text (got \\x01", ""},
    {"delete_byte", "method: a\x7f\n", {}, "x.yaml:1:10: a control character in the text (got \\x7f", ""},
    {"c1_control", "method: a\xc2\x9b\n", {}, "x.yaml:1:10: a control character in the text (got \\u009b", ""},
    {"invalid_utf8", "seed: 1\nmethod: \"\xff\xfe\"\n", {}, "x.yaml:2:10: not UTF-8 text (got byte \\xff", ""},
    {"truncated_utf8", "method: \xc3", {}, "x.yaml:1:9: not UTF-8 text (got byte \\xc3", ""},
    {"overlong_utf8", "method: \xc0\xaf\n", {}, "x.yaml:1:9: not UTF-8 text (got byte \\xc0", ""},
    {"surrogate_utf8", "method: \xed\xa0\x80\n", {}, "x.yaml:1:9: not UTF-8 text (got byte \\xed", ""},
    {"lone_cr", "seed: 1\rmethod: null\n", {}, "x.yaml:1:8: a carriage return without a newline", ""},
    {"line_separator", "seed: 1\xe2\x80\xa8method: null\n", {}, "x.yaml:1:8: a Unicode line break (got \\u2028", ""},
    {"next_line", "seed: 1\xc2\x85method: null\n", {}, "x.yaml:1:8: a Unicode line break (got \\u0085", ""},
    {"override_control", "", {"method=a\x02"}, "<override>:1:9: method: a control character in the text (got \\x02", ""},
    {"override_invalid_utf8", "", {"seed=1", "render.dir=\xff"}, "<override>:2:12: render.dir: not UTF-8 text (got byte \\xff", ""},
    // a section with nothing in it, or a scalar where a mapping goes
    {"section_null", "swarm:\nseed: 1\n", {}, "x.yaml:1:1: swarm: expected a mapping (got an empty value)", ""},
    {"section_null_word", "swarm: ~\n", {}, "x.yaml:1:8: swarm: expected a mapping (got ~)", ""},
    {"section_empty", "swarm: {}\n", {}, "x.yaml:1:8: swarm: expected a mapping of keys (got an empty mapping)", ""},
    {"section_string", "render: \"\"\n", {}, "x.yaml:1:9: render: expected a mapping (got \"\")", ""},
    {"vec2_empty", "arena: {nest_center: {}}\n", {}, "x.yaml:1:22: arena.nest_center: expected a mapping of keys (got an empty mapping)", ""},
    {"vec2_null", "arena:\n  nest_center:\n", {}, "x.yaml:2:3: arena.nest_center: expected a mapping {x: .., y: ..} (got an empty value)", ""},
    {"override_section_empty", "", {"swarm="}, "<override>:1:7: swarm: expected a mapping (got an empty value)", ""},
    {"override_section_braces", "", {"adaptive={}"}, "<override>:1:10: adaptive: expected a mapping of keys (got an empty mapping)", ""},
    {"override_section_scalar", "", {"render=3"}, "<override>:1:8: render: expected a mapping (got 3)", ""},
    {"root_empty", "{}\n", {}, "x.yaml:1:1: expected a mapping of config keys (got an empty mapping)", ""},
    // yaml-cpp reads these two escapes as lone bytes, not UTF-8 (a fuzz finding: the dump did not load back)
    {"escape_nbsp", "render: {dir: \"a\\_b\"}\n", {}, "x.yaml:1:15: render.dir: not UTF-8 text (got \"a\\xa0b\"", ""},
    {"escape_nel", "method: \"\\N\"\n", {}, "x.yaml:1:9: method: not UTF-8 text (got \"\\x85\"", ""},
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

namespace battswarm {
namespace {

TEST(ConfigYaml, MessagesAreValidUtf8WhateverTheInputHeld) {
  // bytes that are not UTF-8 become \xNN; line breaks other tools know become \uNNNN
  EXPECT_EQ(message_text("a\xff" "b"), "a\\xffb");
  EXPECT_EQ(message_text("\xc3"), "\\xc3");                  // cut short
  EXPECT_EQ(message_text("\xc0\xaf"), "\\xc0\\xaf");         // overlong '/'
  EXPECT_EQ(message_text("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(message_text("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(message_text("x\xc2\x85y\xe2\x80\xa8z\xe2\x80\xa9"), "x\\u0085y\\u2028z\\u2029");
  EXPECT_EQ(message_text("\xc3\xa9\xe2\x82\xac\xf0\x9f\x99\x82"), "\xc3\xa9\xe2\x82\xac\xf0\x9f\x99\x82");  // kept
  const std::string once = message_text(std::string("\0\xff\n\xe2\x80\xa8", 6), std::string::npos);
  EXPECT_EQ(once, "\\x00\\xff\\n\\u2028");
  EXPECT_EQ(message_text(once, std::string::npos), once);  // idempotent: config_fail applies it again
  // a whole message: an override's key (not YAML text, so not refused as such) escaped
  const std::string e = error_of("", {"swarm.s\xff" "ze=1"});
  EXPECT_EQ(e, "<override>:1:1: swarm.s\\xffze: unknown key (expected one of size, placement, scatter_min, "
               "scatter_max, fidelity under swarm); did you mean swarm.size?");
}

TEST(ConfigYaml, ListsAreBoundedAtLoad) {
  std::string items;
  for (size_t i = 0; i < kMaxListItems; ++i) items += (i ? ", " : "") + std::string("1");
  EXPECT_EQ(parse_run_config("render:\n  frames_at_s: [" + items + "]\n", "x.yaml").render.frames_at_s.size(),
            kMaxListItems);
  EXPECT_EQ(error_of("render:\n  frames_at_s: [" + items + ", 1]\n"),
            "x.yaml:2:16: render.frames_at_s: too many items (got 10001, expected at most 10000)");
  EXPECT_EQ(error_of("", {"render.frames_at_s=[" + items + ", 1]"}),
            "<override>:1:20: render.frames_at_s: too many items (got 10001, expected at most 10000)");
  RunConfig c;
  c.render.frames_at_s.assign(kMaxListItems + 1, 1.0);
  try {
    validate_run_config(c, "code");
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "code:1:1: render.frames_at_s: too many items (got 10001, expected at most 10000)");
  }
}

TEST(ConfigYaml, DumpEscapesWhatTheLoaderRefusesAsText) {
  // a C1 control and U+2028 from escapes are kept in the value, and dumped as escapes again
  const RunConfig c = parse_run_config("render: {dir: \"a\\x85b\\Lc\\u00e9\"}\n", "x.yaml");
  EXPECT_EQ(c.render.dir, "a\xc2\x85" "b\xe2\x80\xa8" "c\xc3\xa9");
  const std::string text = dump_run_config(c);
  EXPECT_NE(text.find("  dir: \"a\\u0085b\\u2028c\xc3\xa9\"\n"), std::string::npos) << text;
  EXPECT_EQ(parse_run_config(text, "dump.yaml").render.dir, c.render.dir);
}

TEST(ConfigYaml, QuotedAndBlockScalarsAreNotTags) {
  // yaml-cpp gives these the tag "!" as it gives `! x`: the text tells them apart
  const RunConfig c = parse_run_config("method: \"null\"\nrender:\n  dir: &d 'a!b'\n", "x.yaml");
  EXPECT_EQ(c.method, "null");
  EXPECT_EQ(c.render.dir, "a!b");
  EXPECT_EQ(parse_run_config("render:\n  dir: |-\n    !x\n", "x.yaml").render.dir, "!x");
  EXPECT_EQ(parse_run_config("render:\n  dir: &d  # a comment\n    \"x\"\n", "x.yaml").render.dir, "x");
  EXPECT_EQ(error_of("swarm: {size: \"4\"}\n"), "x.yaml:1:15: swarm.size: expected an integer (got \"4\")");
  // CRLF line ends and a BOM are plain text
  EXPECT_EQ(parse_run_config("\xef\xbb\xbfseed: 3\r\nmethod: null\r\n", "x.yaml").seed, 3u);
}

}  // namespace
}  // namespace battswarm

namespace battswarm {
namespace {

// A named FIFO in a fresh folder, removed at the end.
struct Fifo {
  std::string dir, path;
  Fifo() {
    std::string tmpl = "/tmp/battswarm-fifo-XXXXXX";
    dir = ::mkdtemp(tmpl.data()) ? tmpl : "";
    path = dir + "/in.yaml";
    if (dir.empty() || ::mkfifo(path.c_str(), 0600) != 0) path.clear();
  }
  ~Fifo() {
    ::unlink(path.c_str());
    ::rmdir(dir.c_str());
  }
};

TEST(ConfigYaml, ReadsAFifoOnceEvenWhenItsWriterComesLate) {
  Fifo f;
  ASSERT_FALSE(f.path.empty());
  // the reader opens first and must wait: a FIFO's read() says end of file before a writer came
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::ofstream(f.path) << "swarm: {size: 7}\n";
  });
  const YamlDoc doc = YamlDoc::from_file(f.path);
  writer.join();
  EXPECT_EQ(doc.text(), "swarm: {size: 7}\n");
  EXPECT_EQ(load_run_config(doc).swarm.size, 7);
}

TEST(ConfigYaml, AStopRequestEndsTheWaitForAFifo) {
  Fifo f;
  ASSERT_FALSE(f.path.empty());
  // a writer that holds the FIFO open and never writes
  std::thread writer([&] {
    const int fd = ::open(f.path.c_str(), O_WRONLY);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ::close(fd);
  });
  static std::atomic<int> stop{0};
  input_stop_check = [] { return stop.load(); };
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = 2;  // SIGINT
  });
  const auto start = std::chrono::steady_clock::now();
  try {
    YamlDoc::from_file(f.path);
    ADD_FAILURE() << "expected InputInterrupted";
  } catch (const InputInterrupted& e) {
    EXPECT_EQ(e.signal, 2);
    EXPECT_EQ(e.path, f.path);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(1200)) << "ended by the stop";
  input_stop_check = nullptr;
  stopper.join();
  writer.join();
}

TEST(ConfigYaml, InputsWithoutSizeAreBoundedAndEmptyOnesSaySo) {
  EXPECT_THROW(
      {
        try {
          read_input_file("/dev/zero");
        } catch (const ConfigError& e) {
          EXPECT_STREQ(e.what(), "/dev/zero:1:1: file too large (got more than 1048576 bytes, expected at most "
                                 "1048576 bytes = 1 MiB; a config is a few kB)");
          throw;
        }
      },
      ConfigError);
  try {
    YamlDoc::from_file("/dev/null");
    ADD_FAILURE() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/dev/null:1:1: the file is empty (expected a mapping of config keys)");
  }
}

}  // namespace
}  // namespace battswarm
