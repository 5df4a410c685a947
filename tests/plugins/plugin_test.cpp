// Method plugins through the real binary: loading and its refusals, declared parameters in the
// strict loader and in show, each fault failing only its run, determinism across -j, and a
// changed plugin refused by resume, --reuse, merge and a run of a resolved config.
#include <gtest/gtest.h>

#include <regex>

#include "tests/app/app_test_util.h"

namespace battswarm::testing {
namespace {

const fs::path kPlugins = TEST_PLUGIN_DIR;
const std::string kFaulty = (kPlugins / "libtest_faulty_policy.so").string();
const std::string kOtherAbi = (kPlugins / "libtest_other_abi.so").string();
const std::string kWander = (kPlugins / "libtest_wander_controller.so").string();
const std::string kNoEntry = (kPlugins / "libtest_no_entry.so").string();

// A short run: 4 robots, 600 s (every robot ends a round or two), small outputs.
const std::string kRun = "swarm: {size: 4}\nstop: {time_limit_s: 600}\n";

std::string faulty(const std::string& params = "{}") {
  return "{plugin: " + kFaulty + ", name: faulty, params: " + params + "}";
}

// The single line of an error (the output must be exactly one line).
std::string one_line(const Result& r) {
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  return r.output.substr(0, r.output.find('\n'));
}

TEST(Plugins, PolicyAsBaselineGivesBaselinesBytes) {
  // the faulty policy without a fault is baseline's thresholds: the interface is enough for it
  TempDir t;
  write_file(t / "b.yaml", kRun + "method: baseline\n");
  write_file(t / "p.yaml", kRun + "method: " + faulty("{EL: 0.3}") + "\n");
  ASSERT_EQ(run_battswarm({"run", "b.yaml", "-o", "b", "-q"}, t.path()).exit_code, 0);
  const Result r = run_battswarm({"run", "p.yaml", "-o", "p", "-q"}, t.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"rounds.csv", "robots.csv", "timeseries.csv"})
    EXPECT_EQ(read_file(t / "b" / f), read_file(t / "p" / f)) << f;
  const std::string summary = read_file(t / "p" / "summary.csv");
  EXPECT_NE(summary.find("\nfaulty,"), std::string::npos) << summary;  // the method column
  // provenance: path, SHA-256 and declared version
  const std::string prov = read_file(t / "p" / "provenance.json");
  EXPECT_TRUE(std::regex_search(prov, std::regex("\"plugin\": \\{\"method\": \"faulty\", \"path\": \"" + kFaulty +
                                                 "\", \"sha256\": \"[0-9a-f]{64}\", \"version\": \"0.1-test\"\\}")))
      << prov;
  // the resolved config pins the binary and loads back to the same run
  const std::string cfg = read_file(t / "p" / "config.yaml");
  EXPECT_TRUE(std::regex_search(cfg, std::regex("method: \\{plugin: " + kFaulty + ", sha256: [0-9a-f]{64}, name: faulty, "
                                                "params: \\{fault: 0, robot: 1, round: 0, EL: 0.3, verbose: false\\}\\}")))
      << cfg;
  ASSERT_EQ(run_battswarm({"run", "p/config.yaml", "-o", "p2", "-q"}, t.path()).exit_code, 0);
  EXPECT_EQ(read_file(t / "p" / "rounds.csv"), read_file(t / "p2" / "rounds.csv"));
}

TEST(Plugins, DeclaredParametersAreCheckedLikeBuiltInKeys) {
  TempDir t;
  const auto check = [&](const std::string& method, const std::vector<std::string>& extra = {}) {
    write_file(t / "c.yaml", "swarm: {size: 4}\nmethod: " + method + "\n");
    std::vector<std::string> args = {"check", "c.yaml"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run_battswarm(args, t.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    return one_line(r);
  };
  const int col = 9 + int(("{plugin: " + kFaulty + ", name: faulty, params: {").size());
  EXPECT_EQ(check(faulty("{fault: 1.5}")), "c.yaml:2:" + std::to_string(col + 7) +
                                                ": method.params.fault: expected an integer (got 1.5)");
  EXPECT_EQ(check(faulty("{EL: 2}")), "c.yaml:2:" + std::to_string(col + 4) +
                                          ": method.params.EL: out of range (got 2, expected a value in [0, 1])");
  EXPECT_EQ(check(faulty("{verbose: 3}")), "c.yaml:2:" + std::to_string(col + 9) +
                                               ": method.params.verbose: expected true or false (got 3)");
  EXPECT_EQ(check(faulty("{bogus: 1}")), "c.yaml:2:" + std::to_string(col) +
                                             ": method.params.bogus: unknown key (expected one of fault, robot, round, EL, verbose)");
  EXPECT_EQ(check(faulty(), {"method.params.EL=-1"}),
            "<override>:1:18: method.params.EL: out of range (got -1, expected a value in [0, 1])");
  EXPECT_EQ(check(faulty(), {"method.params.nope=1"}),
            "<override>:1:1: method.params.nope: unknown key (expected one of fault, robot, round, EL, verbose)");
  EXPECT_EQ(check("{plugin: " + kFaulty + ", name: nothing}"),
            "c.yaml:2:" + std::to_string(9 + int(("{plugin: " + kFaulty + ", name: ").size())) +
                ": method.name: no such method in the plugin (got \"nothing\", expected one of faulty)");
  EXPECT_EQ(check("{plugin: " + kFaulty + "}"), "c.yaml:2:9: method.name: missing (expected method: {plugin: lib.so, name: NAME, params: {...}})");
  EXPECT_EQ(check("{plugin: " + kFaulty + ", name: faulty, colour: red}"),
            "c.yaml:2:" + std::to_string(9 + int(("{plugin: " + kFaulty + ", name: faulty, ").size())) +
                ": method.colour: unknown key (expected one of plugin, name, params, sha256)");
  // the ABI check names both versions, in one line
  const std::string abi = check("{plugin: " + kOtherAbi + ", name: future}");
  EXPECT_EQ(abi, "c.yaml:2:18: method.plugin: " + kOtherAbi + ": plugin built for another interface (got ABI version 2, "
                 "expected 1, this battswarm's; rebuild it against this battswarm's headers)");
  EXPECT_EQ(check("{plugin: " + kNoEntry + ", name: x}"),
            "c.yaml:2:18: method.plugin: " + kNoEntry + ": not a battswarm plugin (no battswarm_plugin symbol; declare it extern \"C\")");
  const std::string missing = check("{plugin: no/such/lib.so, name: x}");
  EXPECT_EQ(missing, "c.yaml:2:18: method.plugin: no such file (got " + (t / "no/such/lib.so").string() +
                         ", expected a plugin library; a relative path starts at the file naming it)");
  write_file(t / "not.so", "text\n");
  const std::string not_elf = check("{plugin: not.so, name: x}");
  EXPECT_NE(not_elf.find("c.yaml:2:18: method.plugin: " + (t / "not.so").string() + ": cannot load the plugin ("), std::string::npos)
      << not_elf;
}

TEST(Plugins, ShowPrintsTheParametersAndTheirKeys) {
  TempDir t;
  write_file(t / "c.yaml", "method: " + faulty("{round: 3}") + "\n");
  const Result show = run_battswarm({"show", "c.yaml", "method.params.verbose=true"}, t.path());
  ASSERT_EQ(show.exit_code, 0) << show.output;
  EXPECT_NE(show.output.find("params: {fault: 0, robot: 1, round: 3, EL: 0.3, verbose: true}}"), std::string::npos)
      << show.output;
  const Result keys = run_battswarm({"show", "--keys", "c.yaml"}, t.path());
  ASSERT_EQ(keys.exit_code, 0) << keys.output;
  EXPECT_NE(keys.output.find("| `method` | name or plugin mapping |"), std::string::npos);
  EXPECT_NE(keys.output.find("| `method.params.fault` | integer | `0` | [0, 6] |"), std::string::npos) << keys.output;
  EXPECT_NE(keys.output.find("| `method.params.EL` | number | `0.3` | [0, 1] |"), std::string::npos);
  EXPECT_NE(keys.output.find("| `method.params.verbose` | bool | `false` |  |"), std::string::npos);
}

// A batch of one faulty plugin run per fault, robot 0 misbehaving after its first round.
std::string fault_batch(const std::string& extra_method = "") {
  return "name: faults\nrun:\n  swarm: {size: 4}\n  stop: {time_limit_s: 600}\n  method: " + faulty("{robot: 0}") +
         "\nsweep:\n  method.params.fault: [0, 1, 2, 3, 4, 5, 6]\nseeds: 1\n" + extra_method;
}

TEST(Plugins, EachFaultFailsItsRunOnlyWithOneLineNamingPluginRobotAndTick) {
  TempDir t;
  write_file(t / "faults.yaml", fault_batch());
  const Result r = run_battswarm({"batch", "faults.yaml", "-o", "out", "-j", "2"}, t.path());
  EXPECT_EQ(r.exit_code, 1) << r.output;  // some runs failed, the batch went on
  const std::string runs = read_file(t / "out" / "runs.csv");
  EXPECT_NE(runs.find("\"method.params.fault=0,seed=0\",ok,"), std::string::npos) << runs;
  const std::string who = "method faulty (plugin " + kFaulty + ", version 0.1-test): robot 0, tick ";
  const std::vector<std::pair<int, std::string>> expected = {
      {1, "round_end threw an exception: deliberate failure in round_end"},
      {2, "returned E^L out of bounds (got nan, expected a battery fraction in [0, 1])"},
      {3, "returned a charge target E^L + C above a full battery out of bounds (got 1.2, expected E^L + C <= 1)"},
      {5, "round_end failed (returned 1: the policy gave up on two lines)"},
      {6, "start threw an exception: no thresholds for you"},
  };
  for (const auto& [fault, what] : expected) {
    const std::string id = "method.params.fault=" + std::to_string(fault) + ",seed=0";
    EXPECT_NE(runs.find("\"" + id + "\",failed,"), std::string::npos) << runs;
    std::string failed = read_file(t / "out" / "runs" / (id + ".failed"));
    failed = failed.substr(0, failed.find('\n') + 1);  // the reason; the worker's last lines follow
    const auto esc = [](const std::string& x) { return std::regex_replace(x, std::regex(R"([()\[\]^+.])"), R"(\$&)"); };
    EXPECT_TRUE(std::regex_search(failed, std::regex("exit status 1: " + esc(who) + "[0-9]+: " + esc(what) + "\n$")))
        << fault << ": " << failed;
    if (fault == 6) {
      EXPECT_NE(failed.find("tick 0: "), std::string::npos) << failed;
    }
  }
  // a crash in the worker: killed by SIGSEGV, with the plugin's call site as the reason
  std::string segv = read_file(t / "out" / "runs" / "method.params.fault=4,seed=0.failed");
  segv = segv.substr(0, segv.find('\n') + 1);
  EXPECT_TRUE(std::regex_search(segv, std::regex("killed by signal 11 \\(Segmentation fault\\): method faulty \\(plugin " +
                                                 kFaulty + "\\) crashed with SIGSEGV in round_end for robot 0 at tick [0-9]+\n$")))
      << segv;
  // no other result touched: the good run is the run `battswarm run` makes of its config
  const fs::path good = t / "out" / "runs" / "method.params.fault=0,seed=0";
  fs::copy_file(good / "config.yaml", t / "good.yaml");  // a path with '=' would read as an override
  ASSERT_EQ(run_battswarm({"run", "good.yaml", "-o", "alone", "-q"}, t.path()).exit_code, 0);
  for (const char* f : {"summary.csv", "rounds.csv", "robots.csv"}) EXPECT_EQ(read_file(good / f), read_file(t / "alone" / f)) << f;
}

TEST(Plugins, ControllerPluginRunsAndItsChargeAboveFullFailsTheRun) {
  TempDir t;
  const std::string method = "{plugin: " + kWander + ", name: wander}";
  write_file(t / "c.yaml", kRun + "method: " + method + "\n");
  Result r = run_battswarm({"run", "c.yaml", "-o", "ok", "-q"}, t.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_file(t / "ok" / "summary.csv").find("\nwander,"), std::string::npos);
  r = run_battswarm({"run", "c.yaml", "-o", "bad", "-q", "method.params.charge_to=1.5"}, t.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(std::regex_search(one_line(r), std::regex("^battswarm run: method wander \\(plugin " + kWander +
                                                        ", version 0.1-test\\): robot [0-9]+, tick [0-9]+: step returned a "
                                                        "charge target above a full battery")))
      << r.output;
  EXPECT_FALSE(fs::exists(t / "bad"));
}

TEST(Plugins, ByteIdenticalForOneAndTwoWorkers) {
  TempDir t;
  write_file(t / "d.yaml", "name: d\nrun:\n  swarm: {size: 4}\n  stop: {time_limit_s: 400}\nsweep:\n  method:\n"
                           "    - baseline\n    - " + faulty() + "\n    - {plugin: " + kWander + ", name: wander}\nseeds: 2\n");
  ASSERT_EQ(run_battswarm({"batch", "d.yaml", "-o", "j1", "-j", "1"}, t.path()).exit_code, 0);
  ASSERT_EQ(run_battswarm({"batch", "d.yaml", "-o", "j2", "-j", "2"}, t.path()).exit_code, 0);
  const std::vector<std::string> skip = {"provenance.json", "jobs.log", ".lock"};
  const auto a = tree_files(t / "j1", skip), b = tree_files(t / "j2", skip);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);
  EXPECT_EQ(read_file(t / "j1" / "runs.csv"), read_file(t / "j2" / "runs.csv"));
}

TEST(Plugins, AChangedPluginBinaryIsRefusedByResumeReuseMergeAndRun) {
  TempDir t;
  fs::copy_file(kFaulty, t / "libmine.so");
  write_file(t / "b.yaml", "name: b\nrun:\n  swarm: {size: 4}\n  stop: {time_limit_s: 200}\n"
                           "  method: {plugin: libmine.so, name: faulty}\nsweep:\n  method.params.EL: [0.3, 0.4]\nseeds: 2\n");
  ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-o", "out", "-j", "2"}, t.path()).exit_code, 0);
  ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-o", "s0", "--shard", "0/2"}, t.path()).exit_code, 0);
  // the same bytes plus one: still a loadable library, but another binary
  { std::ofstream(t / "libmine.so", std::ios::app | std::ios::binary) << '\0'; }
  Result r = run_battswarm({"batch", "b.yaml", "-o", "out"}, t.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("resolved.sha256: the folder's runs were made from other resolved configs"), std::string::npos) << r.output;
  // --reuse copies nothing of the old binary's runs
  r = run_battswarm({"batch", "b.yaml", "-o", "again", "--reuse", "out"}, t.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_file(t / "again" / "jobs.log").find("reused"), std::string::npos) << read_file(t / "again" / "jobs.log");
  // merge refuses shards of two binaries
  ASSERT_EQ(run_battswarm({"batch", "b.yaml", "-o", "s1", "--shard", "1/2"}, t.path()).exit_code, 0);
  r = run_battswarm({"merge", "-o", "merged", "s0", "s1"}, t.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the batch resolved to other configs"), std::string::npos) << r.output;
  // and a resolved config names the binary it was made with
  fs::copy_file(t / "out/runs/method.params.EL=0.3,seed=0/config.yaml", t / "resolved.yaml");
  r = run_battswarm({"run", "resolved.yaml", "-o", "x", "-q"}, t.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(one_line(r).find("method.sha256: the plugin binary changed since this config was resolved (got "), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace battswarm::testing
