// The command line as a user meets it, through the real binary: the JSON Schema for editors
// (checked by a real validator), bash completion (run in a real bash), every verb's help with
// its exit codes (and those codes really returned), render's key list, --version, and one
// form for every error message.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

// Runs a shell command line, its stdout and stderr into `out`; returns its exit code.
int shell(const std::string& command, std::string& out, const fs::path& cwd = fs::current_path()) {
  const fs::path log = fs::temp_directory_path() / ("battswarm-sh-" + std::to_string(::getpid()));
  const std::string line = "cd '" + cwd.string() + "' && (" + command + ") >'" + log.string() + "' 2>&1";
  const int status = std::system(line.c_str());
  out = read_file(log);
  fs::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

const std::string kSrc = BATTSWARM_SOURCE_DIR;

// ---- show --schema, validated by jsonschema (python3-jsonschema) ----

TEST(Schema, EveryShippedConfigValidatesAndBadOnesDoNot) {
  TempDir tmp;
  const Result schema = run_battswarm({"show", "--schema"});
  ASSERT_EQ(schema.exit_code, 0) << schema.output;
  write_file(tmp / "battswarm.schema.json", schema.output);
  // every config the project ships, run configs, batches and analysis declarations
  std::vector<std::string> args;
  for (const char* dir : {"configs", "tests/app/sensitivity_ci"})
    for (const auto& e : fs::recursive_directory_iterator(kSrc + "/" + dir))
      // tune files (configs/tune, docs/tune.md) are a kind of their own, not in the schema
      if (e.path().extension() == ".yaml" && e.path().parent_path().filename() != "tune")
        args.push_back("good:" + e.path().string());
  ASSERT_GT(args.size(), 20u);
  // what the loader accepts that a strict schema could refuse by mistake
  const std::map<std::string, std::string> good = {
      {"null_method.yaml", "method: null\nrender: {dir: 2026, frames_at_s: [1, 2.5]}\n"},
      {"plugin.yaml", "method: {plugin: lib.so, name: mine, params: {EL: 0.3, on: true}}\n"},
      {"zip_list.yaml", "base: paper.yaml\nsweep:\n  zip: [{adaptive.EL_init: [0.2, 0.3], adaptive.C_init: [0.6, 0.5]}]\n"
                        "  arena.nest_center: [{x: 2, y: 3}]\nseeds: [0, 7]\nslurm: {cpus: 2, time: 90, requeue: true}\n"},
  };
  // each also refused by the loader (below): the schema says what the loader says
  const std::map<std::string, std::string> bad = {
      {"unknown_key.yaml", "swarm: {sise: 4}\n"},
      {"quoted_number.yaml", "swarm: {size: \"16\"}\n"},
      {"out_of_range.yaml", "energy: {alpha_s: 1.5}\n"},
      {"unknown_method.yaml", "method: foo\n"},
      {"unknown_camera.yaml", "render: {camera: side}\n"},
      {"empty_section.yaml", "swarm: {}\n"},
      {"xy_z.yaml", "arena: {nest_center: {x: 1, z: 2}}\n"},
      {"float_int.yaml", "swarm: {size: 1.5}\n"},
      {"empty_sweep_list.yaml", "base: paper.yaml\nsweep: {swarm.size: []}\n"},
      {"sweep_seed.yaml", "base: paper.yaml\nsweep: {seed: [1, 2]}\n"},
      {"sweep_unknown.yaml", "base: paper.yaml\nsweep: {swarm.sise: [1, 2]}\n"},
      {"zip_unknown.yaml", "base: paper.yaml\nsweep: {zip: {robot.sped: [0.1, 0.2]}}\n"},
      {"seeds_zero.yaml", "base: paper.yaml\nseeds: 0\n"},
      {"batch_unknown.yaml", "base: paper.yaml\nsweeps: {swarm.size: [4]}\n"},
      {"slurm_cpus.yaml", "base: paper.yaml\nslurm: {cpus: 0}\n"},
      {"slurm_unknown.yaml", "base: paper.yaml\nslurm: {partitoin: gpu}\n"},
      {"run_in_batch.yaml", "base: paper.yaml\nrun: {swarm: {size: -1}}\n"},
  };
  fs::copy_file(kSrc + "/configs/paper.yaml", tmp / "paper.yaml");
  for (const auto& [name, text] : good) write_file(tmp / name, text), args.push_back("good:" + (tmp / name).string());
  for (const auto& [name, text] : bad) {
    write_file(tmp / name, text);
    args.push_back("bad:" + (tmp / name).string());
    const Result check = run_battswarm({"check", (tmp / name).string()});
    EXPECT_EQ(check.exit_code, 2) << name << ": the loader accepts what the schema refuses: " << check.output;
  }
  std::string cmd = "/usr/bin/python3 '" + kSrc + "/tests/app/validate_config_schema.py' '" +
                    (tmp / "battswarm.schema.json").string() + "'";
  for (const std::string& a : args) cmd += " '" + a + "'";
  std::string out;
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3 (Debian's python3; scripts/install-deps.sh)";
  const int code = shell(cmd, out);
  if (code == 77) GTEST_SKIP() << "python3-jsonschema is not installed (scripts/install-deps.sh installs it): " << out;
  EXPECT_EQ(code, 0) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), static_cast<long>(args.size())) << out;
  EXPECT_EQ(out.find("WRONG"), std::string::npos) << out;
}

TEST(Schema, EveryKeyHasItsTypeRangeDefaultAndDocLine) {
  const Result schema = run_battswarm({"show", "--schema"});
  ASSERT_EQ(schema.exit_code, 0);
  const std::string& s = schema.output;
  // from the key table: a leaf's doc line (docs/config.md), default and range
  EXPECT_NE(s.find("\"size\": {\n"), std::string::npos);
  EXPECT_NE(s.find("\"description\": \"robots (default 16; range [1, 100000])\",\n"
                   "              \"default\": 16,\n"
                   "              \"type\": \"integer\",\n"
                   "              \"minimum\": 1,\n"
                   "              \"maximum\": 100000"),
            std::string::npos)
      << s.substr(0, 3000);
  EXPECT_NE(s.find("\"enum\": [\"top\", \"overview\", \"follow\"]"), std::string::npos);
  EXPECT_NE(s.find("\"enum\": [\"baseline\", \"well\", \"ill\", \"null\""), std::string::npos);
  EXPECT_NE(s.find("m, cube edge (default 0.1; range [0.01, 1])"), std::string::npos);
  EXPECT_NE(s.find("\"partition\": {\n"), std::string::npos);
  // no leaf without its doc line: every description has text before "(default"
  EXPECT_EQ(s.find("\"description\": \"(default"), std::string::npos);
  // the same bytes every time; --schema takes nothing else
  EXPECT_EQ(run_battswarm({"show", "--schema"}).output, s);
  const Result extra = run_battswarm({"show", "--schema", kSrc + "/configs/paper.yaml"});
  EXPECT_EQ(extra.exit_code, 2);
  EXPECT_EQ(extra.output.rfind("battswarm show: --schema takes no config", 0), 0u) << extra.output;
}

// ---- completion bash, run in bash ----

TEST(Completion, BashCompletesVerbsFlagsKeysAndNames) {
  TempDir tmp;
  const Result script = run_battswarm({"completion", "bash"});
  ASSERT_EQ(script.exit_code, 0) << script.output;
  write_file(tmp / "battswarm.bash", script.output);
  write_file(tmp / "paper.yaml", "swarm: {size: 4}\n");
  // COMPREPLY for the words given, the last one being completed
  const auto complete = [&](const std::string& words) {
    std::string out;
    const int code = shell("bash --norc --noprofile -c 'source battswarm.bash; COMP_WORDS=(" + words +
                               "); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _battswarm; printf \"%s\\n\" \"${COMPREPLY[@]}\"'",
                           out, tmp.path());
    EXPECT_EQ(code, 0) << words << ": " << out;
    std::vector<std::string> got = lines_of(out);
    got.erase(std::remove(got.begin(), got.end(), ""), got.end());
    return got;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(complete("battswarm ru"), V{"run"});
  EXPECT_EQ(complete("battswarm re"), (V{"report", "render"}));
  EXPECT_EQ(complete("battswarm co"), V{"completion"});
  EXPECT_EQ(complete("battswarm help sl"), V{"slurm"});
  EXPECT_EQ(complete("battswarm batch BATCH.yaml --re"), (V{"--resume", "--reuse"}));
  EXPECT_EQ(complete("battswarm show --s"), V{"--schema"});
  EXPECT_EQ(complete("battswarm slurm b.yaml --part"), V{"--partition"});
  EXPECT_EQ(complete("battswarm slurm b.yaml --cpu"), V{"--cpus"});  // not the prose's (--cpus-per-task)
  EXPECT_EQ(complete("battswarm plot out/b --lo"), (V{"--logx", "--logy"}));
  // every flag completed is one its verb takes: none is refused as unknown (slurm says "unknown
  // option or missing value" for both, so it gets a value)
  for (const char* verb : {"run", "check", "show", "batch", "merge", "plot", "report", "render", "view"})
    for (const std::string& flag : complete(std::string("battswarm ") + verb + " -")) {
      const Result r = run_battswarm({verb, flag}, tmp.path());
      EXPECT_EQ(r.output.find("unknown option"), std::string::npos) << verb << " " << flag << ": " << r.output;
    }
  for (const std::string& flag : complete("battswarm slurm b.yaml --")) {
    if (flag == "--help") continue;
    const Result r = run_battswarm({"slurm", "nope.yaml", flag, "1"}, tmp.path());
    EXPECT_EQ(r.output.find("unknown option"), std::string::npos) << "slurm " << flag << ": " << r.output;
  }
  // config keys once a config file is on the line, each with its "="
  // an x/y mapping's x and y are keys of their own (swarm.scatter_min.x=2)
  EXPECT_EQ(complete("battswarm run paper.yaml swarm.s"),
            (V{"swarm.size=", "swarm.scatter_min=", "swarm.scatter_min.x=", "swarm.scatter_min.y=", "swarm.scatter_max=",
               "swarm.scatter_max.x=", "swarm.scatter_max.y="}));
  EXPECT_EQ(complete("battswarm check paper.yaml -q stop.t"), V{"stop.time_limit_s="});
  EXPECT_EQ(complete("battswarm run paper.yaml method=li"), (V{"method=liu", "method=liu+null"}));
  EXPECT_EQ(complete("battswarm run paper.yaml render.video=t"), V{"render.video=true"});
  EXPECT_EQ(complete("battswarm render out/r tr"), V{"trail_s="});
  // before the config file: files, not keys
  EXPECT_EQ(complete("battswarm run pap"), V{"paper.yaml"});
  EXPECT_EQ(complete("battswarm run swarm.s"), V{});
  // bash-completion's install line is in the help
  EXPECT_NE(run_battswarm({"completion", "--help"}).output.find(
                "battswarm completion bash > ~/.local/share/bash-completion/completions/battswarm"),
            std::string::npos);
  const Result zsh = run_battswarm({"completion", "zsh"});
  EXPECT_EQ(zsh.exit_code, 2);
  EXPECT_EQ(zsh.output, "battswarm completion: expected the shell, bash (got 'zsh')\n");
}

// ---- help: exit codes in one form, and the codes really returned ----

std::vector<std::string> verbs() {
  std::vector<std::string> out;
  for (const std::string& l : lines_of(run_battswarm({"--help"}).output))
    if (l.rfind("  battswarm ", 0) == 0) out.push_back(l.substr(12, l.find(' ', 12) - 12));
  return out;
}

// The codes a verb's help lists under "Exit codes:", "  CODE  meaning" (continuations indented more).
std::set<int> listed_codes(const std::string& verb, std::string* section = nullptr) {
  const std::string help = run_battswarm({verb, "--help"}).output;
  const size_t at = help.find("\nExit codes:\n");
  if (at == std::string::npos) return {};
  std::set<int> codes;
  const std::regex line("^  ([0-9]+) +\\S.*$|^       +\\S.*$");
  for (const std::string& l : lines_of(help.substr(at + 13))) {
    std::smatch m;
    EXPECT_TRUE(std::regex_match(l, m, line)) << verb << ": not in the exit code form: " << l;
    if (m[1].matched) codes.insert(std::stoi(m[1]));
  }
  if (section) *section = help.substr(at + 1);
  return codes;
}

// A small batch with trajectories, run once, and its shards, for the verbs that read folders.
class Folders : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    write_file(*dir_ / "base.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 10}\noutput: {trajectory: true}\n");
    write_file(*dir_ / "b.yaml", "base: base.yaml\nsweep: {method: [baseline, null]}\n");
    write_file(*dir_ / "tune.yaml",
               "base: base.yaml\nobjective: {measure: resources_collected, statistic: mean, method: baseline, swarm_size: 4}\n"
               "search:\n  baseline.retreat_below: {range: [0.1, 0.5], start: 0.3}\n"
               "search_seeds: 1\nvalidation_seeds: {first: 100, count: 2}\nmax_evaluations: 2\n");
    ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-o", "b", "-j", "2"}, dir_->path()).exit_code, 0);
    for (const char* k : {"0", "1"})
      ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-o", std::string("s/shard-") + k, "--shard", std::string(k) + "/2", "-j", "1"},
                              dir_->path()).exit_code, 0);
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
};
TempDir* Folders::dir_ = nullptr;

struct Call {
  std::vector<std::string> args;
  int code;                  // what the verb must return
  bool to_full = false;      // stdout to /dev/full
  std::vector<std::string> prefix = {};
};

// Every verb's calls: success, bad input, an environment failure.
std::map<std::string, std::vector<Call>> calls() {
  const std::string run_id = "method=baseline,seed=0";
  return {
      {"run", {{{"run", "base.yaml", "-o", "t/r", "--quiet"}, 0}, {{"run", "nope.yaml"}, 2},
               {{"run", "base.yaml", "-o", "t/r2"}, 1, true}}},
      {"check", {{{"check", "base.yaml"}, 0}, {{"check", "base.yaml", "swarm.size=0"}, 2}, {{"check", "base.yaml"}, 1, true}}},
      {"show", {{{"show", "base.yaml"}, 0}, {{"show", "b"}, 2}, {{"show", "--keys"}, 1, true}}},
      {"batch", {{{"batch", "b.yaml", "-o", "t/b", "-j", "1"}, 0}, {{"batch", "b.yaml", "-j", "0"}, 2},
                 {{"batch", "b.yaml", "-o", "t/bf", "-j", "1"}, 1, false, {"/usr/bin/env", "BATTSWARM_WORKER=/bin/false"}}}},
      {"merge", {{{"merge", "-o", "t/m", "s/shard-0", "s/shard-1"}, 0}, {{"merge", "t"}, 2},
                 {{"merge", "-o", "t/m1", "s/shard-0"}, 1}}},
      {"slurm", {{{"slurm", "b.yaml", "--array", "2", "-o", "t/sl", "--time", "10"}, 0}, {{"slurm", "b.yaml", "--array", "0"}, 2},
                 {{"slurm", "b.yaml", "--array", "2", "-o", "t/sl2", "--time", "10"}, 1, true}}},
      {"plot", {{{"plot", "b/runs/" + run_id, "--format", "png"}, 0}, {{"plot", "nope"}, 2},
                {{"plot", "b/runs/" + run_id, "--format", "png"}, 1, true}}},
      {"report", {{{"report", "b"}, 0}, {{"report", "nope"}, 2}, {{"report", "b"}, 1, true}}},
      {"render", {{{"render", "b/runs/" + run_id, "-o", "t/v.mp4", "width=64", "height=64", "to=2"}, 0},
                  {{"render", "b/runs/" + run_id, "crf=99"}, 2},
                  {{"render", "b/runs/" + run_id, "-o", "t/v2.mp4", "width=64", "height=64", "to=2"}, 1, true}}},
      {"view", {{{"view", "b/runs/" + run_id, "-o", "t/v.html"}, 0}, {{"view", "nope"}, 2},
                {{"view", "b/runs/" + run_id, "-o", "t/v2.html"}, 1, true}}},
      {"tune", {{{"tune", "tune.yaml", "-o", "t/tu", "-j", "1"}, 0}, {{"tune", "nope.yaml"}, 2},
                {{"tune", "tune.yaml", "-o", "t/tu2", "-j", "1"}, 1, false, {"/usr/bin/env", "BATTSWARM_WORKER=/bin/false"}}}},
      {"completion", {{{"completion", "bash"}, 0}, {{"completion"}, 2}, {{"completion", "bash"}, 1, true}}},
  };
}

Result call(const Call& c, const fs::path& cwd) {
  if (!c.to_full) return run_battswarm(c.args, cwd, c.prefix);
  const fs::path err = cwd / "stderr.txt";
  const pid_t pid = fork_battswarm(c.args, cwd, "/dev/full", err, c.prefix);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(err)};
}

TEST_F(Folders, EveryVerbListsItsExitCodesAndReturnsThem) {
  const bool three = run_battswarm({"--version"}).output.find("three.js none") == std::string::npos;
  const auto all = calls();
  const std::vector<std::string> vs = verbs();
  ASSERT_EQ(vs.size(), all.size()) << "a verb without calls here, or calls of a verb that is gone";
  for (const std::string& verb : vs) {
    std::string section;
    const std::set<int> listed = listed_codes(verb, &section);
    ASSERT_FALSE(listed.empty()) << verb << " --help has no Exit codes: section";
    for (int code : {0, 1, 2}) EXPECT_TRUE(listed.count(code)) << verb << " lists no exit code " << code << ":\n" << section;
    ASSERT_TRUE(all.count(verb)) << verb;
    for (const Call& c : all.at(verb)) {
      if (verb == "view" && !three) continue;  // a build without npm has no viewer: exit 1 for all
      const Result r = call(c, dir_->path());
      std::string line;
      for (const std::string& a : c.args) line += a + " ";
      EXPECT_EQ(r.exit_code, c.code) << line << (c.to_full ? "> /dev/full" : "") << ": " << r.output;
      EXPECT_TRUE(listed.count(r.exit_code)) << verb << " returned " << r.exit_code << ", which its help does not list";
    }
  }
}

// ---- one form for every error message ----

// FILE:LINE:COL: ... where a file position exists, else "battswarm VERB: " and a lowercase start
// (a quoted name, a path, an option or a key may start it too)
const std::regex kErrorForm(
    "^([^ :]+|<override>):[0-9]+:[0-9]+: (\\S+: )?[^A-Z ].*$|^battswarm [a-z]+: ([a-z0-9'\"<(/.-]|[A-Z_]+=|SIG|H\\.264|ODE|Slurm).*$");

TEST_F(Folders, EveryErrorMessageHasOneForm) {
  std::vector<Call> failures;
  for (const auto& [verb, cs] : calls())
    for (const Call& c : cs)
      if (c.code != 0) failures.push_back(c);
  // the argument errors of every verb: unknown option, missing argument, bad value, unknown verb
  for (const std::string& verb : verbs()) {
    failures.push_back({{verb, "--bogus"}, 2});
    failures.push_back({{verb}, 2});
  }
  const std::vector<std::vector<std::string>> more = {
      {"fly"}, {"help", "fly"}, {"run", "base.yaml", "extra.yaml"}, {"run", "base.yaml", "-o"},
      {"check", "base.yaml", "swarm.sise=4"}, {"show", "base.yaml", "extra"}, {"batch", "b.yaml", "--shard", "3/2"},
      {"batch", "base.yaml"}, {"merge", "-o"}, {"slurm", "b.yaml"}, {"slurm", "b.yaml", "--array", "2", "--time", "soon"},
      {"plot", "b", "--figure", "nope"}, {"plot", "b", "--format", "gif"}, {"report", "b", "-o"},
      {"report", "b", "b"}, {"render", "b/runs/method=baseline,seed=0", "speed=0"},
      {"render", "b/runs/method=baseline,seed=0", "swarm.size=3"}, {"render", "b"}, {"view", "b", "--stride", "x"},
      {"view", "b", "--where", "method=nope"}, {"completion", "bash", "zsh"}};
  for (const auto& m : more) failures.push_back({m, 2});
  for (const Call& c : failures) {
    const Result r = call(c, dir_->path());
    std::string line;
    for (const std::string& a : c.args) line += a + " ";
    ASSERT_NE(r.exit_code, 0) << line;
    const std::vector<std::string> ls = lines_of(r.output);
    ASSERT_FALSE(ls.empty()) << line << ": no message";
    // bad input is one line; so is any other error (a batch's failed runs and an incomplete merge
    // are reports of several lines, with their progress lines: not error messages)
    if (r.exit_code == 2) {
      EXPECT_EQ(ls.size(), 1u) << line << ": " << r.output;
    }
    if (ls.size() == 1) {
      EXPECT_TRUE(std::regex_match(ls[0], kErrorForm)) << line << "(exit " << r.exit_code << "):\n" << ls[0];
    }
  }
}

// ---- render's help: its keys, from the table it parses ----

TEST(RenderHelp, ListsEveryKeyRenderTakesAndOnlyThose) {
  const std::string help = run_battswarm({"render", "--help"}).output;
  const size_t own = help.find("render's own keys:\n"), shorthand = help.find("render.* keys, also bare");
  ASSERT_NE(own, std::string::npos) << help;
  ASSERT_NE(shorthand, std::string::npos) << help;
  std::vector<std::string> own_keys, bare;
  for (const std::string& l : lines_of(help.substr(own, shorthand - own)))
    if (l.rfind("  ", 0) == 0) own_keys.push_back(l.substr(2, l.find('=') - 2));
  std::stringstream ss(help.substr(help.find('\n', shorthand) + 1, help.find("Exit codes:") - help.find('\n', shorthand) - 1));
  for (std::string w; ss >> w;) bare.push_back(w.substr(0, w.size() - 1));
  EXPECT_EQ(own_keys, (std::vector<std::string>{"from", "to", "speed", "crf", "strip", "trail_s"}));
  // the render section's keys, as `show --keys` lists them
  std::vector<std::string> render_keys;
  for (const std::string& l : lines_of(run_battswarm({"show", "--keys"}).output))
    if (l.rfind("| `render.", 0) == 0) render_keys.push_back(l.substr(10, l.find('`', 10) - 10));
  EXPECT_EQ(bare, render_keys);
  // each listed key is one render parses: a bad value is refused by that key's own check
  TempDir tmp;
  for (const std::string& k : own_keys) {
    const Result r = run_battswarm({"render", (tmp / "r").string(), k + "=-x"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.output.rfind("battswarm render: " + k + ": not ", 0), 0u) << r.output;
  }
  // and a key that is not listed is refused as not a render key
  const Result other = run_battswarm({"render", (tmp / "r").string(), "fps_x=3"});
  EXPECT_NE(other.output.find("only render keys may change at render time"), std::string::npos) << other.output;
}

TEST(Help, ShowUsageNamesKeysAndSchemaAndReportExplainsO) {
  const std::string show = run_battswarm({"show", "--help"}).output;
  EXPECT_EQ(show.rfind("usage: battswarm show CONFIG.yaml [key=value ...] | show --keys [CONFIG.yaml] | show --schema", 0), 0u)
      << show;
  const std::string report = run_battswarm({"report", "--help"}).output;
  EXPECT_NE(report.find("  -o FILE          the file to write instead of DIR/report.md; for a study, instead of\n"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("is refused (exit 2)"), std::string::npos) << report;
}

// ---- --version: dirty tree, runtime and test-only libraries ----

TEST(Version, SeparatesRuntimeFromTestOnlyLibrariesAndSaysIfDirty) {
  const std::string v = run_battswarm({"--version"}).output;
  const size_t runtime = v.find("\nruntime libraries (recorded in every run's provenance.json):\n");
  const size_t viewer = v.find("\nviewer library (inlined into battswarm view's pages; in no provenance.json):\n  three.js ");
  EXPECT_NE(viewer, std::string::npos) << v;
  const size_t test_only = v.find("\ntest-only libraries (the test and benchmark suites; not linked into battswarm):\n");
  ASSERT_NE(runtime, std::string::npos) << v;
  ASSERT_NE(test_only, std::string::npos) << v;
  ASSERT_LT(runtime, test_only);
  ASSERT_LT(viewer, test_only);
  const std::string rt = v.substr(runtime, viewer - runtime), to = v.substr(test_only);
  for (const char* lib : {"ode", "osmesa", "opencv4", "eigen3", "yaml-cpp", "cairo", "mesa"})
    EXPECT_NE(rt.find(std::string("\n  ") + lib + " "), std::string::npos) << lib << " in\n" << rt;
  for (const char* lib : {"gtest", "benchmark"}) {
    EXPECT_NE(to.find(std::string("\n  ") + lib + " "), std::string::npos) << lib;
    EXPECT_EQ(rt.find(std::string("\n  ") + lib + " "), std::string::npos) << lib << " is no runtime library";
  }
  // the dirty flag as the build recorded it (build/generated/battswarm_version.h)
  const std::string header = read_file(fs::path(BATTSWARM_BINARY).parent_path().parent_path() / "generated/battswarm_version.h");
  ASSERT_NE(header.find("BATTSWARM_GIT_DIRTY"), std::string::npos);
  const bool dirty = header.find("BATTSWARM_GIT_DIRTY true") != std::string::npos;
  EXPECT_EQ(v.find("(dirty: built with uncommitted changes") != std::string::npos, dirty) << v;
  EXPECT_EQ(v.find(" (clean)\n") != std::string::npos, !dirty) << v;
}

TEST(Version, DirtyMeansChangedTrackedFilesOrNewSourceFiles) {
  TempDir tmp;
  std::string out;
  if (shell("git -C '" + kSrc + "' rev-parse HEAD", out) != 0) GTEST_SKIP() << "the source folder is no git checkout";
  ASSERT_EQ(shell("git clone -q '" + kSrc + "' clone", out, tmp.path()), 0) << out;
  const fs::path clone = tmp / "clone";
  const auto dirty = [&] {
    std::string o;
    EXPECT_EQ(shell("cmake -DSRC='" + clone.string() + "' -DOUT=v.h -DVERSION=0 -P '" + kSrc + "/scripts/version.cmake'", o,
                    tmp.path()),
              0)
        << o;
    const std::string h = read_file(tmp / "v.h");
    fs::remove(tmp / "v.h");
    EXPECT_NE(h.find("BATTSWARM_GIT_DIRTY"), std::string::npos) << h;
    return h.find("BATTSWARM_GIT_DIRTY true") != std::string::npos;
  };
  EXPECT_FALSE(dirty()) << "a fresh clone";
  write_file(clone / "notes.txt", "a user's file\n");  // untracked, outside the sources: still clean
  EXPECT_FALSE(dirty());
  write_file(clone / "README.md", read_file(clone / "README.md") + "edited\n");
  EXPECT_TRUE(dirty()) << "a tracked file changed";
  ASSERT_EQ(shell("git checkout -q README.md", out, clone), 0) << out;
  EXPECT_FALSE(dirty());
  write_file(clone / "sim/extra.cpp", "// compiled in by the glob\n");
  EXPECT_TRUE(dirty()) << "a new source file is built into the binary";
}

}  // namespace
}  // namespace battswarm
