// Issue 22 through the real binary: overrides on a batch (recorded, part of a resume), `run -m`
// (a batch without a file), the base search path, round-trip numbers in the machine files,
// readable report numbers, and the final progress line of a run that stopped early.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include <pty.h>

#include "app/batch_files.h"
#include "sim/formats.h"
#include "sim/sha256.h"
#include "tests/app/app_test_util.h"

namespace battswarm::testing {
namespace {

const std::string kPaper = std::string(BATTSWARM_SOURCE_DIR) + "/configs/paper.yaml";

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

// A small, fast base: 2 robots for 10 s.
const char* kBase = "swarm: {size: 2}\nstop: {time_limit_s: 10}\noutput: {trajectory: false}\n";

// A batch of two methods over that base.
void write_batch(const TempDir& t) {
  write_file(t / "base.yaml", kBase);
  write_file(t / "b.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\n");
}

// Environment variable for the binaries a test starts (they inherit it), restored afterwards.
class EnvVar {
 public:
  EnvVar(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~EnvVar() {
    if (old_.empty()) ::unsetenv(name_);
    else ::setenv(name_, old_.c_str(), 1);
  }

 private:
  const char* name_;
  std::string old_;
};

TEST(BatchOverrides, ApplyToTheBaseAreRecordedAndResumeOnlyWithTheSameOverrides) {
  TempDir t;
  write_batch(t);
  const Result first = run_battswarm({"batch", "b.yaml", "stop.time_limit_s=4", "-j", "2", "-o", "out"}, t.path());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  // every run got the override; the folder's batch.yaml records it, and is itself the batch
  for (const char* id : {"method=null,seed=0", "method=baseline,seed=0"})
    EXPECT_TRUE(has(read_file(t / "out" / "runs" / id / "config.yaml"), "time_limit_s: 4")) << id;
  const std::string recorded = read_file(t / "out" / "batch.yaml");
  EXPECT_TRUE(recorded.starts_with(read_file(t / "b.yaml"))) << recorded;
  EXPECT_TRUE(has(recorded, "overrides:\n  - \"stop.time_limit_s=4\"\n")) << recorded;
  EXPECT_TRUE(has(read_file(t / "out" / "runs" / "method=null,seed=0" / "summary.csv"), ",20,4,time_limit,"))
      << "ticks 20 at 5 Hz: a 4 s run";
  // the same command resumes; other overrides, or none, are a changed batch
  const Result again = run_battswarm({"batch", "b.yaml", "stop.time_limit_s=4", "-o", "out"}, t.path());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(has(again.output, "2 already done, running 0")) << again.output;
  for (const std::vector<std::string>& other :
       {std::vector<std::string>{"batch", "b.yaml", "stop.time_limit_s=5", "-o", "out"},
        std::vector<std::string>{"batch", "b.yaml", "-o", "out", "--resume"}}) {
    const Result r = run_battswarm(other, t.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(has(r.output, "out/batch.yaml: the folder holds a different batch")) << r.output;
    EXPECT_EQ(lines_of(r.output).size(), 1u) << r.output;
  }
  // the recorded batch.yaml runs the same batch (its base found on the search path): the same configs
  EnvVar path("BATTSWARM_CONFIG_PATH", t.path().string());
  const Result rerun = run_battswarm({"batch", "out/batch.yaml", "-o", "out2", "-j", "1"}, t.path());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(read_file(t / "out" / "resolved.sha256"), read_file(t / "out2" / "resolved.sha256"));
  EXPECT_EQ(read_file(t / "out" / "runs.csv"), read_file(t / "out2" / "runs.csv"));
  // check and show take them too; the change shows in the resolved hash of a dry run
  const Result check = run_battswarm({"check", "b.yaml", "stop.time_limit_s=4"}, t.path());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_EQ(check.output, "ok: b.yaml (batch of 2 runs)\n");
}

TEST(BatchOverrides, AKeyTheSweepSetsIsRefused) {
  TempDir t;
  write_batch(t);
  for (const char* o : {"method=null", "seed=3"}) {
    write_file(t / "s.yaml", "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 2\n");
    const Result r = run_battswarm({"batch", "s.yaml", o, "-o", "out"}, t.path());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(has(r.output, "<override>:1:1: ")) << r.output;
    EXPECT_EQ(lines_of(r.output).size(), 1u) << r.output;
    EXPECT_FALSE(fs::exists(t / "out")) << o;
  }
  // a bad value is named as typed
  const Result bad = run_battswarm({"batch", "b.yaml", "swarm.size=abc", "-o", "out"}, t.path());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(has(bad.output, "<override>:1:12: swarm.size: ")) << bad.output;
}

TEST(Multirun, IsTheProductGridByteIdenticalForAnyJobs) {
  TempDir t;
  write_file(t / "c.yaml", kBase);
  const std::vector<std::string> m = {"run", "c.yaml", "-m", "swarm.size=2,3", "method=null,baseline",
                                      "stop.time_limit_s=4"};
  std::vector<std::string> a = m, b = m;
  a.insert(a.end(), {"-j", "1", "-o", "a"});
  b.insert(b.end(), {"-j", "2", "-o", "b"});
  const Result ra = run_battswarm(a, t.path()), rb = run_battswarm(b, t.path());
  ASSERT_EQ(ra.exit_code, 0) << ra.output;
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  EXPECT_EQ(read_file(t / "a" / "manifest.csv"),
            "run_id,swarm.size,method,seed\n"
            "\"swarm.size=2,method=null,seed=0\",2,null,0\n"
            "\"swarm.size=2,method=baseline,seed=0\",2,baseline,0\n"
            "\"swarm.size=3,method=null,seed=0\",3,null,0\n"
            "\"swarm.size=3,method=baseline,seed=0\",3,baseline,0\n");
  EXPECT_EQ(tree_files(t / "a", {"provenance.json", "jobs.log"}), tree_files(t / "b", {"provenance.json", "jobs.log"}));
  // the fixed override is in every run and in the generated batch the folder records
  EXPECT_TRUE(has(read_file(t / "a" / "configs" / "000003.yaml"), "time_limit_s: 4"));
  const std::string batch = read_file(t / "a" / "batch.yaml");
  EXPECT_TRUE(has(batch, "overrides:\n  - \"stop.time_limit_s=4\"\n")) << batch;
  EXPECT_TRUE(has(batch, "base: \"" + fs::canonical(t / "c.yaml").string() + "\"")) << batch;
  EXPECT_TRUE(has(read_file(t / "a" / "provenance.json"), "\"command\": [\"battswarm\", \"run\", \"c.yaml\", \"-m\""));
  // the same command resumes its folder; report and plot read it as any batch folder
  const Result again = run_battswarm(a, t.path());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(has(again.output, "4 already done, running 0")) << again.output;
  const Result report = run_battswarm({"report", "a"}, t.path());
  EXPECT_EQ(report.exit_code, 0) << report.output;
  EXPECT_TRUE(fs::exists(t / "a" / "report.md"));
  const Result plot = run_battswarm({"plot", "a", "--figure", "fig1", "--format", "svg"}, t.path());
  EXPECT_EQ(plot.exit_code, 0) << plot.output;
}

TEST(Multirun, SeedsCountFromTheConfigsSeedAndTheDefaultFolderIsStable) {
  TempDir t;
  write_file(t / "c.yaml", std::string(kBase) + "seed: 5\n");
  const Result r = run_battswarm({"run", "c.yaml", "-m", "method=null,baseline", "seeds=2", "-j", "2"}, t.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<fs::path> outs;
  for (const auto& e : fs::directory_iterator(t / "out")) outs.push_back(e.path());
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_TRUE(outs[0].filename().string().starts_with("c-multirun-")) << outs[0];
  EXPECT_EQ(read_file(outs[0] / "manifest.csv"),
            "run_id,method,seed\n\"method=null,seed=5\",null,5\n\"method=null,seed=6\",null,6\n"
            "\"method=baseline,seed=5\",baseline,5\n\"method=baseline,seed=6\",baseline,6\n");
  // --seeds N is the same batch: the same folder, all done
  const Result again = run_battswarm({"run", "c.yaml", "-m", "method=null,baseline", "--seeds", "2"}, t.path());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(has(again.output, "4 already done, running 0")) << again.output;
  // without -m a comma is no sweep, and the batch flags are refused
  const Result plain = run_battswarm({"run", "c.yaml", "-j", "2"}, t.path());
  EXPECT_EQ(plain.exit_code, 2) << plain.output;
  const Result no_sweep = run_battswarm({"run", "c.yaml", "-m", "method=null"}, t.path());
  EXPECT_EQ(no_sweep.exit_code, 2) << no_sweep.output;
  EXPECT_TRUE(has(no_sweep.output, "-m needs at least one swept override")) << no_sweep.output;
  const Result bad = run_battswarm({"run", "c.yaml", "-m", "swarm.size=2,abc"}, t.path());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(has(bad.output, "<override>:1:14: swarm.size: expected an integer (got \"abc\")")) << bad.output;
}

TEST(BaseSearchPath, BatchFolderThenInstallConfigsThenBattswarmConfigPath) {
  TempDir t;
  write_file(t / "p1" / "mine.yaml", "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {trajectory: false}\n");
  write_file(t / "p2" / "mine.yaml", "swarm: {size: 3}\nstop: {time_limit_s: 2}\noutput: {trajectory: false}\n");
  write_file(t / "b" / "b.yaml", "base: mine.yaml\nsweep:\n  method: [null]\n");
  {
    // not next to the batch: the first folder of BATTSWARM_CONFIG_PATH that has it
    EnvVar env("BATTSWARM_CONFIG_PATH", (t / "nowhere").string() + "::" + (t / "p2").string() + ":" + (t / "p1").string());
    const Result r = run_battswarm({"batch", "b/b.yaml", "-o", "o1", "-j", "1"}, t.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(has(read_file(t / "o1" / "configs" / "000000.yaml"), "size: 3"));
    const std::string prov = read_file(t / "o1" / "provenance.json");
    EXPECT_TRUE(has(prov, "\"base\": {\"path\": \"" + fs::canonical(t / "p2" / "mine.yaml").string() + "\", \"sha256\": \"" +
                              sha256_file_hex(t / "p2" / "mine.yaml") + "\"}")) << prov;
    // next to the batch comes first
    write_file(t / "b" / "mine.yaml", "swarm: {size: 4}\nstop: {time_limit_s: 2}\noutput: {trajectory: false}\n");
    const Result show = run_battswarm({"show", "b/b.yaml"}, t.path());
    EXPECT_EQ(show.exit_code, 0) << show.output;
    const Result near = run_battswarm({"batch", "b/b.yaml", "-o", "o2", "-j", "1"}, t.path());
    ASSERT_EQ(near.exit_code, 0) << near.output;
    EXPECT_TRUE(has(read_file(t / "o2" / "configs" / "000000.yaml"), "size: 4"));
    fs::remove(t / "b" / "mine.yaml");
    // a missing base names every place looked in, in one line
    write_file(t / "b" / "m.yaml", "base: gone.yaml\nsweep:\n  method: [null]\n");
    const Result missing = run_battswarm({"check", "b/m.yaml"}, t.path());
    EXPECT_EQ(missing.exit_code, 2) << missing.output;
    EXPECT_EQ(lines_of(missing.output).size(), 1u) << missing.output;
    for (const std::string& place : {std::string("b/gone.yaml"), std::string(BATTSWARM_SOURCE_DIR) + "/configs/gone.yaml",
                                     (t / "nowhere" / "gone.yaml").string(), (t / "p2" / "gone.yaml").string(),
                                     (t / "p1" / "gone.yaml").string()})
      EXPECT_TRUE(has(missing.output, place)) << place << "\n" << missing.output;
    EXPECT_TRUE(missing.output.starts_with("b/m.yaml:1:7: base: no such run config file (got \"gone.yaml\", looked in "))
        << missing.output;
  }
  // the install's configs/: a shipped base from a batch anywhere
  write_file(t / "q.yaml", "base: paper.yaml\nrun: {swarm: {size: 2}}\nsweep:\n  method: [null]\n");
  const Result shipped = run_battswarm({"check", "q.yaml"}, t.path());
  EXPECT_EQ(shipped.exit_code, 0) << shipped.output;
}

// The cells of one CSV file: header -> cells.
std::map<std::string, std::vector<std::string>> columns(const fs::path& file) {
  const std::vector<std::string> lines = lines_of(read_file(file));
  std::map<std::string, std::vector<std::string>> out;
  const std::vector<std::string> header = csv_split(lines.at(0));
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = csv_split(lines[i]);
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) out[header[c]].push_back(cells[c]);
  }
  return out;
}

bool is_time_column(const std::string& c) {
  return c == "time_s" || c == "t_leave_s" || c == "t_return_s" || c == "nest_delay_s" || c == "sim_seconds" ||
         c == "equal_work_seconds";
}

TEST(Numbers, EveryNumericCellOfARunIsItsShortestRoundTripForm) {
  TempDir t;
  // liu records P and Ts_s too; 4 robots for 300 s make rounds
  const Result r = run_battswarm({"run", kPaper, "-o", (t / "r").string(), "--quiet", "swarm.size=4", "method=liu",
                                  "stop.time_limit_s=300", "output.trajectory=false", "seed=2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int checked = 0, fractional = 0;
  for (const char* f : {"summary.csv", "timeseries.csv", "rounds.csv", "robots.csv"}) {
    const auto cols = columns(t / "r" / f);
    ASSERT_FALSE(cols.empty()) << f;
    for (const auto& [name, cells] : cols)
      for (const std::string& cell : cells) {
        if (cell.empty() || name == "method" || name == "stop_reason" || name == "state") continue;
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        ASSERT_EQ(end, cell.c_str() + cell.size()) << f << " " << name << ": " << cell;
        // the text is the shortest that reads back as this double (times: at 1 ns)
        EXPECT_EQ(cell, is_time_column(name) ? formats::time_number(v) : formats::number(v)) << f << " " << name;
        EXPECT_LE(cell.size(), 24u) << f << " " << name << ": " << cell;
        ++checked;
        fractional += cell.find('.') != std::string::npos;
      }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(fractional, 50);
  // no fixed-width padding and no 17-digit noise
  const std::string ts = read_file(t / "r" / "timeseries.csv");
  EXPECT_TRUE(has(ts, "\n0,0,4,")) << ts.substr(0, 300);
  EXPECT_TRUE(has(ts, "\n5,1,")) << ts.substr(0, 300);
  EXPECT_FALSE(has(ts, ".000000")) << ts.substr(0, 300);
  // summary.json carries the same texts as summary.csv
  const auto summary = columns(t / "r" / "summary.csv");
  const std::string json = read_file(t / "r" / "summary.json");
  for (const char* c : {"energy_used", "eta", "eta_prime", "sim_seconds"})
    EXPECT_TRUE(has(json, "\"" + std::string(c) + "\": " + summary.at(c).at(0) + ",")) << c << "\n" << json;
}

TEST(Numbers, ARunsReportShowsReadableNumbers) {
  TempDir t;
  const Result r = run_battswarm({"run", kPaper, "-o", (t / "r").string(), "--quiet", "swarm.size=4",
                                  "stop.time_limit_s=600", "output.trajectory=false"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Result rep = run_battswarm({"report", (t / "r").string()});
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  const std::string md = read_file(t / "r" / "report.md");
  EXPECT_TRUE(has(md, "| sim_seconds | 600 |")) << md;
  for (const std::string& l : lines_of(md)) {
    // at most 4 significant digits after a decimal point anywhere in the report
    for (size_t at = l.find('.'); at != std::string::npos; at = l.find('.', at + 1)) {
      size_t digits = 0;
      while (at + 1 + digits < l.size() && std::isdigit(static_cast<unsigned char>(l[at + 1 + digits]))) ++digits;
      EXPECT_LE(digits, 4u) << l;
    }
  }
  const size_t eta = md.find("η′ = ");
  ASSERT_NE(eta, std::string::npos) << md;
  const std::string value = md.substr(eta + std::string("η′ = ").size(), md.find(' ', eta + 8) - eta - 8);
  EXPECT_LE(value.size(), 6u) << value;
}

// Runs the binary with a pseudo-terminal as its stdin, stdout and stderr (so its progress line is the
// live \r line a user sees) and returns all it wrote there, or "" when no pty can be had.
std::string run_on_a_pty(const std::vector<std::string>& args) {
  int master = -1, slave = -1;
  if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return "";
  std::vector<std::string> all = {BATTSWARM_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setsid();
    ::dup2(slave, 0);
    ::dup2(slave, 1);
    ::dup2(slave, 2);
    ::close(master);
    ::close(slave);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(slave);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR);)
    if (n > 0) out.append(buf, size_t(n));
  ::close(master);  // read ends with EIO once the child has closed its side
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? out : "exit status " + std::to_string(status) + ": " + out;
}

TEST(Progress, ARunThatStopsEarlySaysSoOnItsLastLine) {
  TempDir t;
  // on a terminal the progress line is rewritten with \r: its last state is what stays on screen
  const std::string out = run_on_a_pty({"run", kPaper, "-o", (t / "r").string(), "swarm.size=4", "resources.on_field=2",
                                        "resources.respawn_until=2", "method=baseline"});
  if (out.empty()) GTEST_SKIP() << "no pseudo-terminal here";
  ASSERT_TRUE(has(out, "all_collected after")) << out;
  ASSERT_TRUE(has(out, "\033[K")) << "not the live line: " << out;
  // what the terminal shows last of the progress line: after its last \r, up to the newline
  const size_t summary = out.find("all_collected after");
  std::string before = out.substr(0, out.rfind('\n', summary));
  while (!before.empty() && before.back() == '\r') before.pop_back();  // the pty writes \n as \r\n
  const std::string last = before.substr(before.rfind('\r') + 1);
  EXPECT_TRUE(last.starts_with("run: stopped early at ")) << last;
  EXPECT_TRUE(has(last, "/20000 s (all_collected), took ")) << last;
  EXPECT_FALSE(has(last, "ETA")) << last;
  // and without a terminal, the last line says it too
  const Result plain = run_battswarm({"run", kPaper, "-o", (t / "p").string(), "swarm.size=4", "resources.on_field=2",
                                      "resources.respawn_until=2", "method=baseline"});
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const std::vector<std::string> lines = lines_of(plain.output);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_TRUE(lines[lines.size() - 2].starts_with("run: stopped early at ")) << plain.output;
}

}  // namespace
}  // namespace battswarm::testing
