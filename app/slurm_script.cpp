// The job-array script, its time limit from the batch's worst-case run cost, and the two facts
// `merge` reads back from it.
#include "app/slurm_script.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <vector>

#include "app/run_cost.h"
#include "sim/message_text.h"

namespace battswarm {
namespace {

namespace fs = std::filesystem;

constexpr double kSafetyFactor = 2.0;   // for slower or shared cores; Slurm kills at the limit
constexpr double kTaskStartS = 60.0;    // s per task: the binary loading from a shared filesystem

// The text before N in the script's `battswarm batch` line; merge finds N after it.
constexpr char kShardArg[] = "--shard \"${SLURM_ARRAY_TASK_ID}/";

}  // namespace

double worst_case_task_seconds(const BatchSpec& spec, int tasks, int cpus) {
  std::vector<double> sum(tasks, 0.0), longest(tasks, 0.0);
  // task K runs shard K/tasks: the runs with index % tasks == K (Shard::contains)
  for (const BatchRun& r : spec.runs) {
    const double s = worst_case_run_seconds(r.config);
    sum[r.index % tasks] += s;
    longest[r.index % tasks] = std::max(longest[r.index % tasks], s);
  }
  double worst = 0.0;
  for (int k = 0; k < tasks; ++k) worst = std::max(worst, sum[k] / cpus + longest[k]);
  return worst;
}

std::string slurm_time_limit(double task_seconds) {
  return slurm_time_text(static_cast<long long>(std::ceil((kSafetyFactor * task_seconds + kTaskStartS) / 60.0)));
}

std::string slurm_time_text(long long minutes) {
  const long long days = minutes / 1440, hours = minutes % 1440 / 60, mins = minutes % 60;
  char buf[64];
  if (days > 0) std::snprintf(buf, sizeof buf, "%lld-%02lld:%02lld:00", days, hours, mins);
  else std::snprintf(buf, sizeof buf, "%lld:%02lld:00", hours, mins);
  return buf;
}

std::optional<long long> slurm_time_minutes(const std::string& text) {
  if (text == "UNLIMITED" || !valid_slurm_time(text) || text.size() > 30) return std::nullopt;
  long long days = 0;
  std::string clock = text;
  const size_t dash = text.find('-');
  if (dash != std::string::npos) {
    days = std::stoll(text.substr(0, dash));
    clock = text.substr(dash + 1);
  }
  std::vector<long long> parts;
  for (size_t start = 0;;) {
    const size_t colon = clock.find(':', start);
    parts.push_back(std::stoll(clock.substr(start, colon == std::string::npos ? std::string::npos : colon - start)));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  // sbatch: M, M:S, H:M:S; with days: D-H, D-H:M, D-H:M:S
  long long seconds = 0;
  if (dash == std::string::npos) {
    if (parts.size() == 1) seconds = parts[0] * 60;
    else if (parts.size() == 2) seconds = parts[0] * 60 + parts[1];
    else seconds = parts[0] * 3600 + parts[1] * 60 + parts[2];
  } else {
    seconds = parts[0] * 3600 + (parts.size() > 1 ? parts[1] * 60 : 0) + (parts.size() > 2 ? parts[2] : 0);
  }
  return days * 1440 + (seconds + 59) / 60;
}

std::string slurm_script_time(const std::string& script_text) {
  const std::string tag = "\n#SBATCH --time=";
  const size_t at = script_text.find(tag);
  if (at == std::string::npos) return "";
  const size_t from = at + tag.size();
  return script_text.substr(from, script_text.find('\n', from) - from);
}

// UNLIMITED | D(:D){0,2} | D-D(:D){0,2}, D = digits: by hand, since std::regex recurses once per
// character and a long argument overflowed the stack (a crash)
bool valid_slurm_time(const std::string& text) {
  if (text == "UNLIMITED") return true;
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  };
  const size_t dash = text.find('-');
  if (dash != std::string::npos && !digits(text.substr(0, dash))) return false;
  const std::string clock = dash == std::string::npos ? text : text.substr(dash + 1);
  int parts = 0;
  for (size_t start = 0;; ++parts) {
    const size_t colon = clock.find(':', start);
    if (!digits(clock.substr(start, colon == std::string::npos ? std::string::npos : colon - start))) return false;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return parts <= 2;
}

namespace {

// "WHAT cannot go into CONTEXT (got "TEXT", expected EXPECTED)", TEXT with its control bytes escaped
[[noreturn]] void refuse(std::string_view what, const char* context, std::string_view s, const char* expected) {
  throw ScriptRefused(std::string(what) + " cannot go into " + context + " (got \"" + message_text(std::string(s), 120) +
                      "\", expected " + expected + ")");
}

bool in_set(std::string_view s, std::string_view set) {
  for (char c : s)
    if (set.find(c) == std::string_view::npos) return false;
  return true;
}

constexpr std::string_view kAlnum = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";

// No C0 control byte, no DEL, valid UTF-8 without C1 controls (a terminal acts on U+009B).
bool printable_utf8(std::string_view s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) return false;
    if (c < 0x80) {
      ++i;
      continue;
    }
    const int len = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
    if (len == 0 || c > 0xf4 || i + len > s.size()) return false;
    uint32_t cp = c & (len == 2 ? 0x1f : len == 3 ? 0x0f : 0x07);
    for (int k = 1; k < len; ++k) {
      const unsigned char t = static_cast<unsigned char>(s[i + k]);
      if ((t & 0xc0) != 0x80) return false;
      cp = cp << 6 | (t & 0x3f);
    }
    // overlong forms, surrogates, past U+10FFFF, C1 controls
    if ((len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || (cp >= 0xd800 && cp <= 0xdfff) || cp > 0x10ffff ||
        (cp >= 0x80 && cp <= 0x9f))
      return false;
    i += len;
  }
  return true;
}

}  // namespace

SbatchValue sbatch_value(std::string_view s, std::string_view what) {
  // sbatch reads these lines itself: no quoting, % expanded in --output, # may start a comment
  if (s.empty() || s[0] == '-' || !in_set(s, std::string(kAlnum) + "_./+,:=-"))
    refuse(what, "an #SBATCH line", s, "only letters, digits and _ . / + , : = -, and no - first");
  return SbatchValue(std::string(s));
}

SbatchValue sbatch_value(long long n) { return SbatchValue(std::to_string(n)); }

SbatchValue sbatch_value(std::string_view s, std::string_view what, Lit more) {
  const std::string allowed = std::string(kAlnum) + "_./+,:=-" + std::string(more.text());
  if (s.empty() || s[0] == '-' || !in_set(s, allowed))
    refuse(what, "an #SBATCH line", s,
           ("only letters, digits and _ . / + , : = - " + std::string(more.text()) + ", and no - first").c_str());
  return SbatchValue(std::string(s));
}

SbatchOption sbatch_option(std::string_view s, std::string_view what) {
  if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z') || !in_set(s, "abcdefghijklmnopqrstuvwxyz0123456789-"))
    refuse(what, "an #SBATCH line", s, "an sbatch option name such as exclusive or nodelist");
  return SbatchOption(std::string(s));
}

SetupLine setup_line(std::string_view s, std::string_view what) {
  if (s.empty() || !printable_utf8(s)) refuse(what, "a set-up line", s, "one non-empty line of printable UTF-8");
  return SetupLine(std::string(s));
}

ShellWord shell_word(std::string_view s, std::string_view what) {
  if (!printable_utf8(s)) refuse(what, "a shell line", s, "no control characters and valid UTF-8");
  if (!s.empty() && in_set(s, std::string(kAlnum) + "_./=:,+@%-")) return ShellWord(std::string(s));
  // in single quotes nothing is special but the quote itself, which ends, escapes and reopens
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return ShellWord(out + "'");
}

ShellLine ShellLine::command(const std::vector<ShellWord>& words) {
  ShellLine line;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i) line.add(Lit(" "));
    line.add(words[i]);
  }
  return line;
}

CommentText comment_text(std::string_view s, std::string_view what) {
  if (!printable_utf8(s)) refuse(what, "a comment line", s, "no control characters and valid UTF-8");
  return CommentText(std::string(s));
}

namespace {

// The directives every job of the batch carries (the array and the merge job alike).
void account_directives(ScriptText& t, const SlurmOptions& o) {
  if (!o.partition.empty()) t.sbatch(Lit("--partition"), sbatch_value(o.partition, "slurm.partition"));
  if (!o.account.empty()) t.sbatch(Lit("--account"), sbatch_value(o.account, "slurm.account"));
  if (!o.qos.empty()) t.sbatch(Lit("--qos"), sbatch_value(o.qos, "slurm.qos"));
  if (!o.mail_user.empty()) t.sbatch(Lit("--mail-user"), sbatch_value(o.mail_user, "slurm.mail_user", Lit("@")));
  if (!o.mail_type.empty()) t.sbatch(Lit("--mail-type"), sbatch_value(o.mail_type, "slurm.mail_type"));
}

// "--name=value" or "--name": split and encoded.
void extra_directive(ScriptText& t, const std::string& d) {
  const std::string what = "slurm.extra";
  if (d.rfind("--", 0) != 0) refuse(what, "an #SBATCH line", d, "a directive such as --exclusive or --nodes=1");
  const size_t eq = d.find('=');
  const SbatchOption name = sbatch_option(d.substr(2, eq == std::string::npos ? std::string::npos : eq - 2), what);
  if (eq == std::string::npos) {
    t.sbatch_extra(name, nullptr);
  } else {
    const SbatchValue v = sbatch_value(std::string_view(d).substr(eq + 1), what, Lit("&|[]*!@"));
    t.sbatch_extra(name, &v);
  }
}

void cluster_directives(ScriptText& t, const SlurmOptions& o) {
  account_directives(t, o);
  if (!o.mem.empty()) t.sbatch(Lit("--mem"), sbatch_value(o.mem, "slurm.mem"));
  if (!o.constraint.empty()) t.sbatch(Lit("--constraint"), sbatch_value(o.constraint, "slurm.constraint", Lit("&|[]*!")));
  if (!o.gres.empty()) t.sbatch(Lit("--gres"), sbatch_value(o.gres, "slurm.gres"));
  if (o.requeue) t.sbatch_extra(sbatch_option("requeue", "--requeue"), nullptr);
  // SIGUSR1 to the batch (B:) this long before the limit: `battswarm batch` stops its workers,
  // keeps every finished run and leaves the shard to resume; USR1, not TERM, so that merge can
  // tell a task stopped for time (it advises a longer --time) from one cancelled by hand
  if (o.signal_grace_s > 0) t.sbatch(Lit("--signal"), Lit("B:USR1@"), sbatch_value(o.signal_grace_s));
  for (const std::string& d : o.extra) extra_directive(t, d);
}

void setup_lines(ScriptText& t, const SlurmOptions& o) {
  if (o.setup.empty()) return;
  // module and conda scripts often read unset variables: -u would end the task in them
  t.comment(Lit("set-up lines (slurm.setup), as written"));
  t.shell(ShellLine(Lit("set +u")));
  for (const std::string& line : o.setup) t.setup(setup_line(line, "slurm.setup"));
  t.shell(ShellLine(Lit("set -u")));
}

}  // namespace

std::string slurm_script_text(const SlurmScript& s) {
  const fs::path script = s.out_dir / "slurm.sbatch";
  const std::string out_what = "the output folder (-o)";
  const SbatchValue out = sbatch_value(s.out_dir.string(), out_what);
  ScriptText t;
  t.comment(Lit("battswarm batch "), comment_text(s.batch_name, "the batch name"), Lit(": "),
            sbatch_value(static_cast<long long>(s.runs)), Lit(" runs in "), sbatch_value(s.tasks),
            Lit(" shards. Task K runs shard K/"), sbatch_value(s.tasks), Lit(" into shard-K; merge the shards afterwards."));
  t.comment(Lit("Each task runs the resolved configs that `battswarm slurm` wrote into shard-K/configs, and refuses"));
  t.comment(Lit("to start if the batch file or its base no longer resolve to them."));
  t.comment(Lit("Time limit: "), comment_text(s.time_note, "the time note"));
  t.comment(Lit("A failed or timed-out task K again, alone: "), slurm_resubmit_command(script, "K"));
  t.sbatch(Lit("--job-name"), Lit("battswarm-"), sbatch_value(s.batch_name, "the batch name"));
  if (s.options.max_running > 0)  // a throttle: at most N tasks at once
    t.sbatch(Lit("--array"), Lit("0-"), sbatch_value(s.tasks - 1), Lit("%"), sbatch_value(s.options.max_running));
  else
    t.sbatch(Lit("--array"), Lit("0-"), sbatch_value(s.tasks - 1));
  t.sbatch(Lit("--cpus-per-task"), sbatch_value(s.cpus));
  t.sbatch(Lit("--time"), sbatch_value(s.time_limit, "--time"));
  // the shared filesystem, not the submitting folder, which a compute node may not have
  t.sbatch(Lit("--chdir"), out);
  t.sbatch(Lit("--output"), out, Lit("/slurm-%A_%a.out"));
  // a requeued or resubmitted task adds to its log instead of replacing its first attempt's
  t.sbatch(Lit("--open-mode"), Lit("append"));
  cluster_directives(t, s.options);
  t.shell(ShellLine(Lit("set -euo pipefail")));
  t.shell(ShellLine(Lit(": \"${SLURM_ARRAY_TASK_ID:?run this script with sbatch (or set SLURM_ARRAY_TASK_ID)}\"")));
  // the task id becomes a folder name and a shard: a plain number below the array size, or nothing runs
  t.shell(ShellLine(Lit("if [[ ! \"$SLURM_ARRAY_TASK_ID\" =~ ^(0|[1-9][0-9]{0,8})$ ]] || [ \"$SLURM_ARRAY_TASK_ID\" -ge "),
                    shell_word(s.tasks), Lit(" ]; then")));
  t.shell(ShellLine(Lit("  printf 'slurm.sbatch: SLURM_ARRAY_TASK_ID: expected a task of 0-%d (got %q)\\n' "),
                    shell_word(s.tasks - 1), Lit(" \"$SLURM_ARRAY_TASK_ID\" >&2")));
  t.shell(ShellLine(Lit("  exit 2")));
  t.shell(ShellLine(Lit("fi")));
  setup_lines(t, s.options);
  t.shell(ShellLine(Lit("exec "), shell_word(s.binary.string(), "the battswarm binary"),
                    Lit(" batch "), shell_word(s.batch_file.string(), "the batch file"),
                    Lit(" -o "), shell_word((s.out_dir / "shard-").string(), out_what),
                    Lit("\"${SLURM_ARRAY_TASK_ID}\" --shard \"${SLURM_ARRAY_TASK_ID}/"), shell_word(s.tasks),
                    Lit("\" -j \"${SLURM_CPUS_PER_TASK:-"), shell_word(s.cpus), Lit("}\"")));
  return t.text();
}

std::string slurm_merge_script_text(const SlurmScript& s) {
  const std::string out_what = "the output folder (-o)";
  const SbatchValue out = sbatch_value(s.out_dir.string(), out_what);
  const ShellWord bin = shell_word(s.binary.string(), "the battswarm binary");
  const ShellWord dir = shell_word(s.out_dir.string(), out_what);
  ScriptText t;
  t.comment(Lit("battswarm batch "), comment_text(s.batch_name, "the batch name"),
            Lit(": merges the shards of slurm.sbatch's array, then plots and reports the batch."));
  t.comment(Lit("Submit it after the array: "),
            slurm_submit_with_merge_command(s.out_dir / "slurm.sbatch", s.out_dir / "merge.sbatch"));
  t.comment(Lit("It ends with merge's status: 1 when tasks failed or did not finish; its log then names"));
  t.comment(Lit("their resubmit commands (and those still in the queue)."));
  t.sbatch(Lit("--job-name"), Lit("battswarm-"), sbatch_value(s.batch_name, "the batch name"), Lit("-merge"));
  t.sbatch(Lit("--cpus-per-task"), Lit("1"));
  t.sbatch(Lit("--time"), Lit("0:30:00"));
  t.sbatch(Lit("--chdir"), out);
  t.sbatch(Lit("--output"), out, Lit("/slurm-merge-%j.out"));
  t.sbatch(Lit("--open-mode"), Lit("append"));
  account_directives(t, s.options);
  t.shell(ShellLine(Lit("set -uo pipefail")));
  setup_lines(t, s.options);
  std::vector<ShellWord> merge = {bin, shell_word("merge", "the verb"), shell_word("-o", "-o"), dir};
  for (int k = 0; k < static_cast<int>(std::min<size_t>(s.runs, static_cast<size_t>(s.tasks))); ++k)
    merge.push_back(shell_word((s.out_dir / ("shard-" + std::to_string(k))).string(), out_what));
  t.shell(ShellLine(ShellLine::command(merge), Lit("; status=$?")));
  // a partial merge still gets its figures and report: they say which runs are missing
  t.shell(ShellLine(Lit("if [ -f "), dir, Lit("/runs.csv ]; then")));
  t.shell(ShellLine(Lit("  "), bin, Lit(" plot "), dir, Lit(" || status=1")));
  t.shell(ShellLine(Lit("  "), bin, Lit(" report "), dir, Lit(" || status=1")));
  t.shell(ShellLine(Lit("fi")));
  t.shell(ShellLine(Lit("exit \"$status\"")));
  return t.text();
}

ShellLine slurm_submit_with_merge_command(const fs::path& script, const fs::path& merge_script) {
  return ShellLine(Lit("jid=$(sbatch --parsable "), shell_word(script.string(), "the script path"),
                   Lit(") && sbatch --dependency=afterany:\"${jid%%;*}\" "),
                   shell_word(merge_script.string(), "the merge script path"));
}

int slurm_script_shards(const std::string& script_text) {
  const size_t at = script_text.find(kShardArg);
  if (at == std::string::npos) return 0;
  const size_t from = at + sizeof kShardArg - 1;
  const size_t end = script_text.find_first_not_of("0123456789", from);
  if (end == from || end == std::string::npos || script_text[end] != '"' || end - from > 6) return 0;
  return std::stoi(script_text.substr(from, end - from));
}

ShellLine slurm_submit_command(const fs::path& script) {
  return ShellLine(Lit("sbatch "), shell_word(script.string(), "the script path"));
}

ShellLine slurm_resubmit_command(const fs::path& script, const std::string& task, const std::string& time) {
  return ShellLine(Lit("sbatch --array="), shell_word(task, "the task"), Lit(" --time="), shell_word(time, "the time"),
                   Lit(" "), shell_word(script.string(), "the script path"));
}

ShellLine slurm_resubmit_command(const fs::path& script, const std::string& task) {
  return ShellLine(Lit("sbatch --array="), shell_word(task, "the task"), Lit(" "),
                   shell_word(script.string(), "the script path"));
}

}  // namespace battswarm
