// `battswarm VERB --help`, `battswarm help VERB` and `battswarm --version` through the binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "app_test_util.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

const char* const kVerbs[] = {"run", "check", "show", "batch", "merge", "slurm", "plot", "report", "render", "view", "completion"};

TEST(Help, EveryVerbAnswersHelpWithItsUsageAndFlags) {
  std::map<std::string, std::string> help;
  for (const char* verb : kVerbs) {
    const Result a = run_battswarm({verb, "--help"});
    EXPECT_EQ(a.exit_code, 0) << verb << ": " << a.output;
    EXPECT_EQ(a.output.rfind(std::string("usage: battswarm ") + verb + " ", 0), 0u) << a.output;
    EXPECT_GT(std::count(a.output.begin(), a.output.end(), '\n'), 2) << verb << ": more than a usage line";
    help[verb] = a.output;
  }
  // the same text from `help VERB` and from -h, which wins over any other argument
  EXPECT_EQ(run_battswarm({"help", "run"}).output, help["run"]);
  EXPECT_EQ(run_battswarm({"help", "slurm"}).output, help["slurm"]);
  EXPECT_EQ(run_battswarm({"batch", "some.yaml", "-j", "2", "-h"}).output, help["batch"]);
  // each flag a verb parses is in its help
  const std::pair<const char*, std::vector<const char*>> flags[] = {
      {"run", {"-o, --out DIR", "--force", "-q, --quiet"}},
      {"batch", {"-j, --jobs N", "-o, --out DIR", "--resume", "--shard K/N", "--reuse DIR...", "130  stopped by SIGINT"}},
      {"slurm", {"--array N", "-j, --cpus C", "--time T"}},
      {"report", {"-o FILE"}},
      {"plot", {"--figure NAME", "--format LIST"}},
      {"show", {"--keys"}},
      {"merge", {"-o, --out OUT"}}};
  for (const auto& [verb, names] : flags)
    for (const char* f : names) EXPECT_NE(help[verb].find(f), std::string::npos) << verb << " " << f;
  const Result unknown = run_battswarm({"help", "fly"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.output.rfind("battswarm help: unknown verb 'fly' (expected one of run, check, show, batch,", 0), 0u)
      << unknown.output;
  EXPECT_EQ(std::count(unknown.output.begin(), unknown.output.end(), '\n'), 1) << unknown.output;
  const Result verb = run_battswarm({"fly"});
  EXPECT_EQ(verb.exit_code, 2);
  EXPECT_EQ(std::count(verb.output.begin(), verb.output.end(), '\n'), 1) << verb.output;
  EXPECT_NE(verb.output.find("battswarm fly: unknown verb (expected one of run, "), std::string::npos) << verb.output;
  const Result all = run_battswarm({"--help"});
  EXPECT_EQ(all.exit_code, 0);
  for (const char* verb : kVerbs) EXPECT_NE(all.output.find(std::string("  battswarm ") + verb + " "), std::string::npos);
}

TEST(Help, VersionNamesTheCommitAndTheLibrariesAsProvenanceDoes) {
  const Result v = run_battswarm({"--version"});
  ASSERT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.output.rfind("battswarm ", 0), 0u) << v.output;
  // the same commit and library versions a run records in its provenance.json
  TempDir tmp;
  ASSERT_EQ(run_battswarm({"run", std::string(BATTSWARM_SOURCE_DIR) + "/configs/paper.yaml", "-o",
                           (tmp / "r").string(), "--quiet", "stop.time_limit_s=5"})
                .exit_code,
            0);
  const std::string prov = read_file(tmp / "r/provenance.json");
  const auto json_value = [&](const std::string& key) {
    const size_t at = prov.find("\"" + key + "\": \"") + key.size() + 5;
    return prov.substr(at, prov.find('"', at) - at);
  };
  EXPECT_NE(v.output.find("battswarm " + json_value("battswarm_version") + "\n"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("git commit " + json_value("git_commit")), std::string::npos) << v.output;
  for (const char* lib : {"ode", "opencv4", "mesa", "yaml-cpp", "cairo", "eigen3", "osmesa"})
    EXPECT_NE(v.output.find(std::string("\n  ") + lib + " " + json_value(lib) + "\n"), std::string::npos) << lib;
}

}  // namespace
}  // namespace battswarm
