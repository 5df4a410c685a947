// battswarm: the command line. Dispatches a verb to its command; `battswarm help [VERB]`,
// `battswarm VERB --help` and `battswarm --version` are answered here.
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <algorithm>
#include <cctype>
#include <cstring>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/lsan_suppressions.h"
#include "app/provenance.h"
#include "app/stop_signals.h"
#include "sim/input_stop.h"
#include "sim/message_text.h"
#include "sim/nearest_name.h"

namespace {

struct Verb {
  const char* name;
  int (*fn)(const battswarm::Args&);
  const char* usage;  // one line, for the list of verbs
  const char* help;   // what it does, its arguments and flags
  // its exit codes, "CODE meaning" one a line, printed by every help in one form (exit_text)
  const char* exits;
  std::string (*more_help)() = nullptr;  // help generated from the verb's own tables
};

// Every verb exits 1 when its standard output cannot be written (check_stdout).
#define STDOUT_FAILED "standard output could not be written (a full disk, /dev/full)"
#define STOPPED(what) "130 stopped by SIGINT (Ctrl-C)" what "\n143 stopped by SIGTERM" what "\n129 stopped by SIGHUP" what

const Verb kVerbs[] = {
    {"run", battswarm::cmd_run, "run CONFIG.yaml [-o DIR] [--force] [--quiet] [key=value ...] | run CONFIG.yaml -m key=a,b ... [-j N] [-o DIR]   one simulation, or a multirun batch",
     "One simulation of a run config, headless. Its files are written into DIR.tmp-PID and renamed\n"
     "to DIR once complete, so DIR never holds half a run; on any failure DIR is left as it was.\n"
     "  CONFIG.yaml    a run config (docs/config.md)\n"
     "  key=value      overrides, e.g. swarm.size=64 method=null seed=3\n"
     "  -o, --out DIR  the run's folder: new or empty (default: out/<config>_seed<N>_<time>)\n"
     "  --force        replace DIR if it holds an earlier run (the new run takes its place once\n"
     "                 complete; the old files are deleted then, none of them is kept)\n"
     "  -q, --quiet    no progress line and no closing summary\n"
     "  -m, --multirun  a batch without a file: each key=a,b sweeps its values (the cartesian product\n"
     "                 of all of them), plain key=value stays fixed; seeds=N or --seeds N runs N seeds\n"
     "                 from the config's seed (default: its seed only). Writes a batch folder as batch\n"
     "                 does (-o, -j N, --resume, --shard K/N, --reuse DIR...; default out/<config>-\n"
     "                 multirun-<hash>), whose batch.yaml records the generated batch (docs/config.md)\n"
     "A closed output pipe stops nothing.",
     "0 done\n1 the run or its output failed (a physics monitor, a full disk)\n2 bad input\n" STOPPED(" (nothing kept)")},
    {"check", battswarm::cmd_check, "check CONFIG.yaml [key=value ...]        validate only",
     "Validates a run or batch config (and overrides) without running anything.\n"
     "  key=value      overrides (of a batch: on its base)",
     "0 valid\n1 " STDOUT_FAILED "\n2 bad input, with FILE:LINE:COL: key: what is wrong"},
    {"show", battswarm::cmd_show, "show CONFIG.yaml [key=value ...] | show --keys [CONFIG.yaml] | show --schema   print the resolved config",
     "Prints the fully resolved config (defaults, base files and overrides applied) as YAML; for a\n"
     "batch file, its manifest (one line per run: run_id, the swept values, seed).\n"
     "  key=value      overrides\n"
     "  --keys         every key with its type, default and range, as a Markdown table; with\n"
     "                 CONFIG.yaml, also its plugin method's method.params.* (docs/extending.md)\n"
     "  --schema       a JSON Schema of run configs, batch files and analysis declarations, for\n"
     "                 editors (yaml-language-server: docs/config.md)",
     "0 shown\n1 " STDOUT_FAILED "\n2 bad input, with FILE:LINE:COL: key: what is wrong"},
    {"batch", battswarm::cmd_batch,
     "batch BATCH.yaml [key=value ...] [-j N] [-o DIR] [--resume] [--shard K/N] [--reuse DIR...]   a sweep of runs",
     "Every run of a batch (sweeps, zips, seeds), each in its own worker process. Finished runs\n"
     "are kept: running the same command again (or with --resume) does only what is missing or\n"
     "failed, and gives byte-identical results for any -j.\n"
     "  key=value       overrides on the batch's base, recorded in the folder's batch.yaml (a resume\n"
     "                  with other overrides is refused as a changed batch is)\n"
     "  -j, --jobs N    worker processes (default: the number of cores)\n"
     "  -o, --out DIR   the batch folder (default: out/<name of BATCH.yaml without .yaml>)\n"
     "  --resume        continue a stopped batch (the same as running it again)\n"
     "  --shard K/N     only the runs of shard K of N (stable slices, for Slurm arrays)\n"
     "  --reuse DIR...  copy, instead of simulating, runs whose resolved config and build equal a\n"
     "                  finished run's in those batch folders (docs/config.md)\n"
     "Ctrl-C or SIGTERM stops the workers, removes their temporary files and prints what was done\n"
     "and the command that resumes; a second Ctrl-C stops at once. A closed output pipe stops nothing.",
     "0 all ok\n1 some runs failed (runs/<id>.failed) or the batch could not go on (a full disk, a busy folder)\n"
     "2 bad input\n" STOPPED(" (finished runs kept; the command that resumes is printed)")
     "\n138 stopped by SIGUSR1, the Slurm script's warning before its time limit (finished runs kept)"},
    {"merge", battswarm::cmd_merge, "merge [-o OUT] DIR...                    combine shard folders",
     "Combines the shard folders of one batch into one batch folder, with the runs.csv an unsharded\n"
     "batch would have written.\n"
     "  DIR...          shard folders (e.g. out/fig1/shard-*)\n"
     "  -o, --out OUT   the merged folder (default: the folder that holds the shards)",
     "0 merged, every run done\n1 runs not done (each unfinished shard listed with its resubmit line), or an "
     "output failure\n2 bad input (folders that are no shards of one batch, of one build)"},
    {"slurm", battswarm::cmd_slurm, "slurm BATCH.yaml --array N [-o DIR] [-j C] [--time T]   write an sbatch array script",
     "Writes DIR/slurm.sbatch: a Slurm job array whose task K runs shard K/N into DIR/shard-K.\n"
     "  --array N         array tasks (shards)\n"
     "  -o, --out DIR     the folder (default: out/<name of BATCH.yaml without .yaml>); its path\n"
     "                    goes into #SBATCH lines: letters, digits and _ . / + , : = - only\n"
     "  -j, --cpus C      CPUs per task (--cpus-per-task), workers per shard (default: 4, or fewer\n"
     "                    when a shard has fewer runs or the cluster's largest node fewer CPUs)\n"
     "  --time T          the tasks' time limit (default: estimated from the batch's run cost at -j C)\n"
     "Cluster options (also a batch file's slurm: section; flags win), written into the script so that\n"
     "every resubmit keeps them:\n"
     "  --partition P  --account A  --qos Q  --mem M  --constraint C  --gres G\n"
     "  --mail-user U  --mail-type T\n"
     "  --sbatch \"--opt=value\"   an extra #SBATCH directive (repeatable)\n"
     "  --setup \"LINE\"           a shell line run before battswarm, e.g. \"module load ode\" (repeatable)\n"
     "  --max-running N   at most N tasks at once (--array=0-K%N)\n"
     "  --requeue         let Slurm requeue a task (its shard resumes; logs are appended)\n"
     "  --signal-grace S  SIGUSR1 each task S s before its limit, so it stops cleanly (default 120; 0: off)\n"
     "  --no-merge-job    do not write merge.sbatch (merge, plot and report after the array)\n"
     "  --inside-allocation  run now, inside salloc or an sbatch job: one srun step per task of the\n"
     "                    allocation (SLURM_NTASKS), each a shard, then the merge into DIR\n"
     "Prints the submit line (the array, then merge.sbatch with --dependency=afterany), and the one\n"
     "that resubmits a failed task K (docs/cluster.md).",
     "0 written (with --inside-allocation: every step done and merged)\n1 environment (a busy or unwritable "
     "folder, a full disk), or with --inside-allocation a step that failed\n"
     "2 bad input, or a request the cluster cannot take (an array above MaxArraySize, -j above every "
     "node's CPUs)"},
    {"plot", battswarm::cmd_plot, "plot DIR [--figure NAME|all] [--format png,svg,pdf]   figures",
     "Figures of a batch folder (fig1 fig2 eta collected; sensitivity when the batch sweeps one key\n"
     "besides method and size; fig1_fidelity when it sweeps swarm.fidelity) or a run folder\n"
     "(resources energy thresholds states), drawn from the recorded CSVs.\n"
     "  --figure NAME     one figure, or all (default); gain: one method's gain over another\n"
     "  --format LIST     png,svg,pdf (default: all three)\n"
     "  -o, --out OUTDIR  the figures' folder (default DIR/figures)\n"
     "Any measure against any swept key (docs/analysis.md):\n"
     "  --x KEY --y MEASURE   one line per value of --by KEY, one panel per value of --facet KEY\n"
     "  --by KEY  --facet KEY  --logx  --logy\n"
     "  --of METHOD --over METHOD   with --figure gain: the gain of one method over another, along --x",
     "0 drawn\n1 an output failure (a full disk, a busy folder)\n2 bad input (a folder without the "
     "CSVs, a bad CSV, an unknown figure or format)"},
    {"report", battswarm::cmd_report, "report DIR... [--analysis FILE] [-o FILE]   Markdown report",
     "Writes DIR/report.md: a batch's declared analyses first (its batch.yaml's analysis: section,\n"
     "or --analysis FILE), each verdict with its test, CI and seed-bootstrap stability; without a\n"
     "declaration, per-point statistics and each method against the baseline (docs/analysis.md).\n"
     "A run folder gets its summary. Several batch folders, or a folder of batch folders, make one\n"
     "study report.\n"
     "  --analysis FILE  the analyses to judge, instead of the batch's own (e.g. configs/analyses/\n"
     "                   paper_claims.yaml, or a question asked after the batch ran)\n"
     "  -o FILE          the file to write instead of DIR/report.md; for a study, instead of\n"
     "                   study.md in the folders' parent (each batch's report.md still goes into\n"
     "                   its folder). It replaces only a file whose first line is a battswarm\n"
     "                   report's title; any other file is refused (exit 2), left as it was",
     "0 written\n1 an output failure (a full disk, a busy folder)\n2 bad input (a folder that is no "
     "batch or run, a bad runs.csv or declaration, with FILE:LINE:COL; an -o FILE that is no report)"},
    {"render", battswarm::cmd_render, "render RUN_DIR... | BATCH_DIR --where K=V,... --by KEY [-o FILE.mp4] [--force] [key=value ...]   re-render 1-4 runs side by side",
     "Renders recorded runs (their trajectory.bin) again, without simulating: 1-4 panels on one\n"
     "clock with a chart strip under them (docs/render.md). Writes RUN_DIR/render_<camera>.mp4, or\n"
     "-o FILE.mp4; never replaces a video unless --force; files move into place only when whole.\n"
     "  -o FILE.mp4      the video (needed for 2-4 panels)\n"
     "  --force          replace an existing video\n"
     "  --where K=V,...  in a batch folder, the finished runs with these manifest values\n"
     "  --by KEY         one panel per value of KEY among them",
     "0 done\n1 an output failure (a full disk, an unwritable render folder)\n2 bad input (a trajectory "
     "cut short or damaged, or not the config's)\n" STOPPED(" (nothing replaced, no temporary file left)"),
     battswarm::render_keys_help},
    {"tune", battswarm::cmd_tune, "tune TUNE.yaml [-j N] [-o DIR] [--reuse DIR...]   derivative-free search for the best parameters",
     "Searches declared config keys (ranges, starts) for the best value of a declared objective (a\n"
     "measure's mean, or its ratio of means over a reference method, at one swarm size) with an NLopt\n"
     "derivative-free algorithm (default LN_BOBYQA). Every evaluation runs the same search seeds as a\n"
     "batch under DIR/evals/; the start and the best are then validated on fresh seeds with a 95% BCa\n"
     "interval. Writes DIR/tune.csv (every evaluation), DIR/tune.md and provenance.json (docs/tune.md).\n"
     "Running the same command again resumes: finished evaluations are read back, never run again.\n"
     "  -j, --jobs N    worker processes of each evaluation's batch (default: the number of cores)\n"
     "  -o, --out DIR   the tune folder (default: out/<name of TUNE.yaml without .yaml>)\n"
     "  --reuse DIR...  copy finished runs with the same resolved config from these tune or batch folders",
     "0 done\n1 a run or the output failed (DIR/tune.log says which)\n2 bad input (the tune file, with "
     "FILE:LINE:COL, or an option)\n" STOPPED(" (finished runs kept)")},
    {"view", battswarm::cmd_view, "view RUN_DIR | BATCH_DIR --where K=V,... [-o FILE] [--stride S] [--window A:B] [--robots LIST]   browser replay",
     "Writes one self-contained HTML page (default RUN_DIR/view.html) that replays a recorded run\n"
     "(its trajectory.bin, timeseries.csv, rounds.csv) in a browser, offline: 3D arena, timeline,\n"
     "chart, robot inspection (docs/view.md).\n"
     "  BATCH_DIR --where KEY=VALUE,...   the one finished run of a batch with these manifest values\n"
     "  -o, --out FILE    the page (an existing file is refused, except an earlier RUN_DIR/view.html)\n"
     "  --force           replace an existing FILE\n"
     "  --stride S        seconds between the page's samples (default: every recorded sample)\n"
     "  --window A:B      only the samples from A to B seconds\n"
     "  --robots LIST     only these robots, e.g. 0-15,40\n"
     "  --max-mb N        the page's size limit (default 20): over it, a coarser stride, said on stderr",
     "0 done\n1 an output failure or a build without three.js\n2 bad input (a trajectory cut short or "
     "damaged, a bad CSV, a bad option)"},
    {"completion", battswarm::cmd_completion, "completion bash                          the shell completion script",
     "Prints a bash completion script for battswarm: verbs, each verb's flags, config keys after a\n"
     "config file (swarm.s<TAB> gives swarm.size=, swarm.scatter_min=, ...) and their names\n"
     "(method=<TAB>). Install it for your user (bash-completion loads it in new shells):\n"
     "  mkdir -p ~/.local/share/bash-completion/completions\n"
     "  battswarm completion bash > ~/.local/share/bash-completion/completions/battswarm\n"
     "or for this shell only: source <(battswarm completion bash)",
     "0 printed\n1 " STDOUT_FAILED "\n2 bad input (a shell other than bash)"},
};

void usage(FILE* out) {
  std::fprintf(out, "usage: battswarm VERB ...   (battswarm help VERB, battswarm --version)\n");
  for (const Verb& v : kVerbs) std::fprintf(out, "  battswarm %s\n", v.usage);
}

std::vector<std::string> verb_list() {
  std::vector<std::string> names;
  for (const Verb& v : kVerbs) names.push_back(v.name);
  return names;
}

// "run, check, show, ...": the verbs, for a one-line error
std::string verb_names() {
  std::string s;
  for (const Verb& v : kVerbs) s += (s.empty() ? "" : ", ") + std::string(v.name);
  return s;
}

const Verb* find_verb(const std::string& name) {
  for (const Verb& v : kVerbs)
    if (name == v.name) return &v;
  return nullptr;
}

// "Exit codes:" and one "  CODE meaning" line per code, the meaning wrapped at 100 columns under itself.
std::string exit_text(const Verb& v) {
  std::string out = "Exit codes:\n";
  std::stringstream lines(v.exits);
  for (std::string line; std::getline(lines, line);) {
    const size_t sp = line.find(' ');
    std::string row = "  " + line.substr(0, sp) + std::string(sp < 5 ? 5 - sp : 1, ' ');
    std::stringstream words(line.substr(sp + 1));
    bool first = true;
    for (std::string word; words >> word; first = false) {
      if (!first && row.size() + 1 + word.size() > 100) out += row + "\n", row = std::string(7, ' '), first = true;
      row += (first ? "" : " ") + word;
    }
    out += row + "\n";
  }
  return out;
}

int help(const Verb& v) {
  std::printf("usage: battswarm %s\n%s\n%s%s", v.usage, v.help, v.more_help ? v.more_help().c_str() : "",
              exit_text(v).c_str());
  return 0;
}

bool is_help(const char* a) { return !std::strcmp(a, "--help") || !std::strcmp(a, "-h"); }

// A verb's usage line and help text, for option_hint.
std::string help_text_of(const std::string& verb) {
  const Verb* v = find_verb(verb);
  if (!v) return "";
  std::string text = std::string(v->usage) + "\n" + v->help;
  if (v->more_help) text.append("\n").append(v->more_help());
  return text;
}

}  // namespace

namespace {

// The verb (or --version, help) and its exit code, before stdout is checked.
int dispatch(int argc, char** argv, std::string& verb) {
  if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
    verb = "--version";
    std::fputs(battswarm::version_text().c_str(), stdout);
    return 0;
  }
  if (argc < 2 || !std::strcmp(argv[1], "help") || is_help(argv[1])) {
    verb = "help";
    if (argc >= 3 && !std::strcmp(argv[1], "help")) {
      if (const Verb* v = find_verb(argv[2])) return help(*v);
      std::fprintf(stderr, "battswarm help: unknown verb '%s' (expected one of %s)%s\n",
                   battswarm::message_text(argv[2]).c_str(), verb_names().c_str(),
                   battswarm::did_you_mean(argv[2], verb_list()).c_str());
      return 2;
    }
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const Verb* v = find_verb(argv[1]);
  if (!v) {
    // the word given stands where a verb's name would: "battswarm fly: unknown verb ..."
    std::fprintf(stderr, "battswarm %s: unknown verb (expected one of %s; battswarm --help)%s\n",
                 battswarm::message_text(argv[1]).c_str(), verb_names().c_str(),
                 battswarm::did_you_mean(argv[1], verb_list()).c_str());
    return 2;
  }
  verb = v->name;
  for (int i = 2; i < argc; ++i)
    if (is_help(argv[i])) return help(*v);
  try {
    return v->fn(battswarm::Args(argv + 2, argv + argc));
  } catch (const battswarm::InputInterrupted& e) {
    // a stop signal while waiting on a pipe or FIFO: nothing was done yet
    std::fprintf(stderr, "battswarm %s: stopped by %s while reading %s (nothing done)\n", v->name,
                 battswarm::signal_name(e.signal), battswarm::path_text(e.path).c_str());
    return battswarm::stopped_exit_code(e.signal);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "battswarm %s: %s\n", v->name, battswarm::message_text(e.what(), std::string::npos).c_str());
    return 1;
  }
}

// Whatever a verb printed must reach stdout: stdio would drop a failed write silently at exit
// (a full disk, /dev/full, a closed pipe with SIGPIPE ignored) and the verb would exit 0.
int check_stdout(const std::string& verb, int code) {
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int err = errno;
  if (flushed && !std::ferror(stdout)) return code;
  // a write that failed earlier (the buffer filled mid-verb) left its error, not its errno
  std::fprintf(stderr, "battswarm %s: cannot write to standard output: %s\n", verb.c_str(),
               err ? std::strerror(err) : "a write failed");
  return code == 0 ? 1 : code;
}

// Every message on stderr is valid UTF-8, whichever verb printed it: a verb quoting an
// argument or a file's bytes (`unknown option '\xff'`) goes through this filter, which writes
// bytes that are not UTF-8 as \xNN and passes all other text as it is.
ssize_t write_stderr_utf8(void*, const char* buf, size_t size) {
  const std::string in(buf, size);
  std::string out;
  for (size_t i = 0; i < in.size();) {
    uint32_t cp = 0;
    const size_t n = battswarm::utf8_sequence(in, i, &cp);
    if (n == 0) out += battswarm::message_text(in.substr(i++, 1));
    else out.append(in, i, n), i += n;
  }
  for (size_t done = 0; done < out.size();) {
    const ssize_t w = ::write(STDERR_FILENO, out.data() + done, out.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return -1;
    done += static_cast<size_t>(w);
  }
  return static_cast<ssize_t>(size);
}

// glibc documents stderr as a variable a program may set; unbuffered, one write per message.
void filter_stderr() {
  cookie_io_functions_t io{nullptr, write_stderr_utf8, nullptr, nullptr};
  if (FILE* f = fopencookie(nullptr, "w", io)) {
    std::setvbuf(f, nullptr, _IONBF, 0);
    stderr = f;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // past a file size limit (ulimit -f) writes fail with EFBIG and are reported, instead of the
  // process dying of SIGXFSZ with half a file
  std::signal(SIGXFSZ, SIG_IGN);
  battswarm::set_program_path(argv[0]);
  battswarm::set_help_text_source(help_text_of);
  battswarm::set_verb_list_source(verb_list);
  filter_stderr();
  // readers waiting on a pipe or FIFO end when a stop signal arrives (sim/input_stop.h)
  battswarm::input_stop_check = battswarm::stop_signal;
  std::string verb = "battswarm";
  const int code = dispatch(argc, argv, verb);
  return check_stdout(verb, code);
}
