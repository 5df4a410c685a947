// Bad input through the real binary, case by case from the corpus in tests/bad_input/ (its
// README.md gives the format): each case writes its files, may run setup commands, runs one
// command and asserts the exit code, the message, that the message is one line, and that no
// result written before it was lost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <regex>

#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include "tests/app/app_test_util.h"
#include "battswarm_version.h"

namespace battswarm {
namespace {

using namespace battswarm::testing;

const fs::path kCorpus = fs::path(BATTSWARM_SOURCE_DIR) / "tests" / "bad_input";  // this folder

struct Case {
  std::string id;        // "<corpus file stem>_<case name>", the test's name
  YAML::Node node;       // the case
  YAML::Node defaults;   // its file's `defaults:`
  std::string error;     // set when the corpus itself could not be read
};

// gtest prints a case by its id, not its bytes
void PrintTo(const Case& c, std::ostream* os) { *os << c.id; }

std::vector<Case> load_corpus() {
  std::vector<Case> cases;
  try {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(kCorpus))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      const YAML::Node doc = YAML::LoadFile(f.string());
      for (const YAML::Node& c : doc["cases"])
        cases.push_back({f.stem().string() + "_" + c["name"].as<std::string>(), c, doc["defaults"], ""});
    }
  } catch (const std::exception& e) {
    cases = {{"corpus_unreadable", {}, {}, e.what()}};
  }
  return cases;
}

// @SRC@ is the source folder, @VERSION@ this build's battswarm version, @REPEAT:TEXT:N@ TEXT N
// times (for long arguments).
std::string expand(std::string s) {
  for (const auto& [name, value] : {std::pair{"@SRC@", BATTSWARM_SOURCE_DIR}, {"@VERSION@", BATTSWARM_VERSION}})
    for (size_t at; (at = s.find(name)) != std::string::npos;) s.replace(at, std::strlen(name), value);
  for (size_t at; (at = s.find("@REPEAT:")) != std::string::npos;) {
    const size_t colon = s.find(':', at + 8), end = s.find('@', colon);
    const std::string text = s.substr(at + 8, colon - at - 8);
    std::string repeated;
    for (long i = 0, n = std::stol(s.substr(colon + 1, end - colon - 1)); i < n; ++i) repeated += text;
    s.replace(at, end + 1 - at, repeated);
  }
  return s;
}

class BadInputCase : public ::testing::TestWithParam<Case> {
 protected:
  // The case's value for `key`, else its file's default (an undefined node when neither has it).
  YAML::Node field(const char* key) const {
    const Case& c = GetParam();
    if (c.node[key]) return c.node[key];
    return c.defaults ? c.defaults[key] : YAML::Node();
  }
  std::vector<std::string> strings(const YAML::Node& list) const {
    std::vector<std::string> out;
    for (const YAML::Node& n : list) out.push_back(expand(n.as<std::string>()));
    return out;
  }
  void write_files(const YAML::Node& files) {
    for (const auto& kv : files) write_file(dir / kv.first.as<std::string>(), expand(kv.second.as<std::string>()));
  }
  // Large inputs are written by the test, never committed: prefix, text x repeat, suffix;
  // `hex` gives the repeated text as raw bytes (YAML's "\xff" is a character, not a byte).
  void generate(const YAML::Node& specs) {
    for (const auto& kv : specs) {
      const fs::path file = dir / kv.first.as<std::string>();
      fs::create_directories(file.parent_path());
      std::ofstream out(file, std::ios::binary);
      const YAML::Node g = kv.second;
      out << g["prefix"].as<std::string>("");
      std::string text = g["text"].as<std::string>("");
      const std::string hex = g["hex"].as<std::string>("");
      for (size_t i = 0; i + 1 < hex.size(); i += 2) text += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
      for (long i = 0, n = g["repeat"].as<long>(1); i < n; ++i) out << text;
      out << g["suffix"].as<std::string>("");
      ASSERT_TRUE(out.good()) << "cannot write " << file;
    }
  }
  // A path's bytes, or every file under a folder, to prove a refused command lost nothing.
  std::vector<std::pair<std::string, std::string>> snapshot(const fs::path& p) const {
    if (fs::is_directory(p)) return tree_files(p, {});
    return {{p.string(), fs::exists(p) ? read_file(p) : "(absent)"}};
  }

  TempDir dir;
};

TEST_P(BadInputCase, ExitCodeAndOneLineMessage) {
  const Case& c = GetParam();
  ASSERT_TRUE(c.error.empty()) << "tests/bad_input/: " << c.error;
  std::vector<std::string> prefix;
  if (field("as_user") && field("as_user").as<std::string>() == "nobody") {
    // root reads mode-000 files: run the binary as nobody, who cannot
    if (::geteuid() == 0) {
      prefix = {"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};
      if (!fs::exists(prefix[0]))
        GTEST_SKIP() << "running as root, and /usr/bin/setpriv (util-linux) is missing, so no other uid can "
                        "run the binary and a mode-000 file stays readable";
      const std::string probe = prefix[0] + " --reuid=65534 --regid=65534 --clear-groups /bin/true";
      if (std::system(probe.c_str()) != 0)
        GTEST_SKIP() << "running as root, and setpriv cannot switch to uid 65534 here (no CAP_SETUID?), so a "
                        "mode-000 file stays readable";
      fs::permissions(dir.path(), fs::perms::all & ~fs::perms::group_write & ~fs::perms::others_write);
    }
  }
  // a case's files come on top of its file's default files
  if (c.defaults) write_files(c.defaults["files"]);
  write_files(c.node["files"]);
  for (const YAML::Node& step : field("setup")) {
    const Result r = run_battswarm(strings(step), dir.path());
    ASSERT_EQ(r.exit_code, 0) << "setup step failed: " << r.output;
  }
  write_files(field("after_setup"));
  for (const auto& kv : field("truncate")) {
    const fs::path file = dir / kv.first.as<std::string>();
    fs::resize_file(file, fs::file_size(file) - kv.second.as<uintmax_t>());
  }
  for (const std::string& p : strings(field("remove"))) fs::remove_all(dir / p);
  for (const std::string& d : strings(field("dirs"))) fs::create_directories(dir / d);
  generate(field("generate"));
  for (const auto& kv : field("mode"))  // octal text, "000"
    ASSERT_EQ(::chmod((dir / kv.first.as<std::string>()).c_str(), std::stoul(kv.second.as<std::string>(), nullptr, 8)), 0);
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> before;
  for (const std::string& p : strings(field("unchanged"))) before.push_back({p, snapshot(dir / p)});

  const Result r = run_battswarm(strings(field("run")), dir.path(), prefix);

  const int exit_code = field("exit") ? field("exit").as<int>() : 2;
  EXPECT_EQ(r.exit_code, exit_code) << r.output;
  if (field("message")) {
    EXPECT_NE(r.output.find(expand(field("message").as<std::string>())), std::string::npos) << "got: " << r.output;
  }
  if (field("regex")) {
    EXPECT_TRUE(std::regex_search(r.output, std::regex(field("regex").as<std::string>()))) << "got: " << r.output;
  }
  const long lines = field("lines") ? field("lines").as<long>() : 1;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), lines) << "got: " << r.output;
  for (const auto& [p, files] : before) EXPECT_EQ(snapshot(dir / p), files) << p << " changed";
  for (const std::string& p : strings(field("absent"))) EXPECT_FALSE(fs::exists(dir / p)) << p << " was written";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputCase, ::testing::ValuesIn(load_corpus()),
                         [](const auto& info) { return info.param.id; });

TEST(GoodInput, CheckAndShowAcceptAndShowRoundTrips) {
  TempDir dir;
  write_file(dir / "base.yaml", "swarm: {size: 4}\n");
  const Result ok = run_battswarm({"check", "base.yaml", "method=null"}, dir.path());
  EXPECT_EQ(ok.exit_code, 0);
  EXPECT_EQ(ok.output, "ok: base.yaml\n");
  const Result shown = run_battswarm({"show", "base.yaml", "method=null", "swarm.size=64"}, dir.path());
  ASSERT_EQ(shown.exit_code, 0) << shown.output;
  EXPECT_NE(shown.output.find("method: \"null\"\n"), std::string::npos);
  EXPECT_NE(shown.output.find("  size: 64\n"), std::string::npos);
  write_file(dir / "shown.yaml", shown.output);
  const Result again = run_battswarm({"show", "shown.yaml"}, dir.path());
  EXPECT_EQ(again.output, shown.output);
}

}  // namespace
}  // namespace battswarm
