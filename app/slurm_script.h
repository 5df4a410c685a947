// The Slurm job-array script of a batch (`battswarm slurm`): its worst-case time limit, its
// text, and what `battswarm merge` reads back from it (the shard count, the resubmit command).
//
// The script is text that two parsers read: sbatch reads its `#SBATCH` lines (no shell quoting,
// `%` expanded in --output, a line break ends a directive and then all directives), bash reads
// the rest. So the text is built only from pieces that say where they may go: literals written
// in this program (`Lit`, no line break, checked at compile time) and strings that passed the
// encoder of one context (`SbatchValue`, `ShellWord`, `CommentText`). A std::string does not
// convert into any of them, so a raw string cannot be pasted into the script by construction;
// an encoder refuses (ScriptRefused) what it cannot make safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "app/batch_spec.h"
#include "app/run_cost.h"
#include "app/slurm_options.h"
#include "sim/config.h"

namespace battswarm {

// s: the longest array task when task K runs the runs with index % tasks == K on `cpus` workers
// (Graham's bound: a task's run seconds / cpus + its longest run).
double worst_case_task_seconds(const BatchSpec& spec, int tasks, int cpus);

// The `--time` a task gets: a safety factor over the worst case plus start-up, rounded up to
// whole minutes, as H:MM:SS (D-HH:MM:SS from one day on).
std::string slurm_time_limit(double task_seconds);

// True for Slurm's time forms: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, UNLIMITED.
bool valid_slurm_time(const std::string& text);

// A string that cannot go where it was asked to: bad input. what() is one line,
// "WHAT cannot go into CONTEXT (got \"...\", expected ...)", with the string's control bytes escaped.
struct ScriptRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Script text written in this program: a string literal without a line break or NUL.
class Lit {
 public:
  template <size_t N>
  consteval Lit(const char (&s)[N]) : text_(s, N - 1) {
    for (size_t i = 0; i + 1 < N; ++i)
      if (s[i] == '\n' || s[i] == '\r' || s[i] == '\0') throw "a script literal holds a line break";
  }
  std::string_view text() const { return text_; }

 private:
  std::string_view text_;
};

// A value for one `#SBATCH --option=VALUE` line: only [A-Za-z0-9_./+,:=-], nothing sbatch
// splits, expands (%) or ends a line at.
class SbatchValue {
 public:
  const std::string& text() const { return text_; }

 private:
  explicit SbatchValue(std::string t) : text_(std::move(t)) {}
  std::string text_;
  friend SbatchValue sbatch_value(std::string_view s, std::string_view what);
  friend SbatchValue sbatch_value(long long n);
  friend SbatchValue sbatch_value(std::string_view s, std::string_view what, Lit more);
};
// Throws ScriptRefused naming `what` ("the output folder -o ...") for any other character.
SbatchValue sbatch_value(std::string_view s, std::string_view what);
SbatchValue sbatch_value(long long n);
// The same, also allowing the characters of `more` (a literal: "@" for a mail address, "&|[]*!"
// for a --constraint expression), none of which sbatch reads specially in a directive.
SbatchValue sbatch_value(std::string_view s, std::string_view what, Lit more);

// The name of an extra `#SBATCH --NAME[=VALUE]` directive: [a-z][a-z0-9-]*, given without "--".
class SbatchOption {
 public:
  const std::string& text() const { return text_; }

 private:
  explicit SbatchOption(std::string t) : text_(std::move(t)) {}
  std::string text_;
  friend SbatchOption sbatch_option(std::string_view s, std::string_view what);
};
SbatchOption sbatch_option(std::string_view s, std::string_view what);

// A set-up line the user wrote to run before battswarm (`module load ode`, `source env/bin/activate`):
// shell code by intent, so it is written as given, but as one printable line (no line break,
// control byte or invalid UTF-8 can smuggle a second line in).
class SetupLine {
 public:
  const std::string& text() const { return text_; }

 private:
  explicit SetupLine(std::string t) : text_(std::move(t)) {}
  std::string text_;
  friend SetupLine setup_line(std::string_view s, std::string_view what);
};
SetupLine setup_line(std::string_view s, std::string_view what);

// One word of a bash line, also the lines printed for a user to paste: as it is when it holds
// only [A-Za-z0-9_./=:,+@%-], otherwise in single quotes. Control bytes (line breaks among them),
// invalid UTF-8 and C1 controls are refused: no quoting carries them safely onto a pasted line.
class ShellWord {
 public:
  const std::string& text() const { return text_; }

 private:
  explicit ShellWord(std::string t) : text_(std::move(t)) {}
  std::string text_;
  friend ShellWord shell_word(std::string_view s, std::string_view what);
};
ShellWord shell_word(std::string_view s, std::string_view what);
inline ShellWord shell_word(long long n) { return shell_word(std::to_string(n), "a number"); }

// A whole shell line: literals and shell words, in order.
class ShellLine {
 public:
  template <class... P>
  explicit ShellLine(const P&... pieces) {
    (add(pieces), ...);
  }
  // `words` joined by single spaces (a command and its arguments)
  static ShellLine command(const std::vector<ShellWord>& words);
  const std::string& text() const { return text_; }

 private:
  void add(Lit l) { text_ += l.text(); }
  void add(const ShellWord& w) { text_ += w.text(); }
  void add(const ShellLine& l) { text_ += l.text(); }
  std::string text_;
};

// Text for a `# ...` comment line: printable characters only (no line break ends it early).
class CommentText {
 public:
  const std::string& text() const { return text_; }

 private:
  explicit CommentText(std::string t) : text_(std::move(t)) {}
  std::string text_;
  friend CommentText comment_text(std::string_view s, std::string_view what);
};
CommentText comment_text(std::string_view s, std::string_view what);

// The script, one line at a time, each line from the pieces its context accepts.
class ScriptText {
 public:
  template <class... P>
  void comment(const P&... pieces) {
    text_ += "# ";
    (add_comment(pieces), ...);
    text_ += '\n';
  }
  // "#SBATCH --option=" then the value's pieces
  template <class... P>
  void sbatch(Lit option, const P&... value) {
    text_ += "#SBATCH ";
    text_ += option.text();
    text_ += '=';
    (add_sbatch(value), ...);
    text_ += '\n';
  }
  // "#SBATCH --NAME" or "#SBATCH --NAME=VALUE": a user's extra directive
  void sbatch_extra(const SbatchOption& option, const SbatchValue* value) {
    text_ += "#SBATCH --" + option.text();
    if (value) text_ += "=" + value->text();
    text_ += '\n';
  }
  void shell(const ShellLine& line) { text_ += line.text() + '\n'; }
  void setup(const SetupLine& line) { text_ += line.text() + '\n'; }
  const std::string& text() const { return text_; }

 private:
  void add_comment(Lit l) { text_ += l.text(); }
  void add_comment(const CommentText& c) { text_ += c.text(); }
  void add_comment(const ShellLine& l) { text_ += l.text(); }  // shell words hold no control bytes
  void add_comment(const SbatchValue& v) { text_ += v.text(); }
  void add_sbatch(Lit l) { text_ += l.text(); }
  void add_sbatch(const SbatchValue& v) { text_ += v.text(); }
  std::string text_ = "#!/bin/bash\n";
};

struct SlurmScript {
  std::filesystem::path binary, batch_file, out_dir;  // absolute
  std::string batch_name;
  size_t runs = 0;
  int tasks = 1;  // array size = shard count
  int cpus = 1;   // --cpus-per-task and the batch's -j
  std::string time_limit;
  std::string time_note;  // one line on how the limit was chosen
  SlurmOptions options;   // the cluster's directives and set-up lines (cpus/array/time above win)
};
// Throws ScriptRefused when a path or name cannot go where it must (the output folder into
// #SBATCH lines, the binary and batch file into the shell line, an option into its directive).
std::string slurm_script_text(const SlurmScript& s);

// merge.sbatch: one small job, meant to start after the array ends (--dependency=afterany), that
// merges the shards into the output folder, then plots and reports it. It ends non-zero when
// tasks failed, and its log then names their resubmit commands (merge prints them).
std::string slurm_merge_script_text(const SlurmScript& s);

// What to paste to submit both: the array, then merge.sbatch after it (`--parsable` gives the
// array's job id).
ShellLine slurm_submit_with_merge_command(const std::filesystem::path& script,
                                          const std::filesystem::path& merge_script);

// The shard count of a script slurm_script_text wrote, or 0 when the text is not one.
int slurm_script_shards(const std::string& script_text);

// `sbatch SCRIPT`, and `sbatch --array=TASK SCRIPT`: runs array task TASK alone (a failed or
// timed-out task again). Throw ScriptRefused for a path a shell line cannot carry.
ShellLine slurm_submit_command(const std::filesystem::path& script);
ShellLine slurm_resubmit_command(const std::filesystem::path& script, const std::string& task);
// The same with a longer limit, for a task that Slurm stopped at its time limit.
ShellLine slurm_resubmit_command(const std::filesystem::path& script, const std::string& task, const std::string& time);

// A Slurm time limit in minutes (90, 2:00:00, 1-12:00:00; seconds round up), nullopt for
// UNLIMITED or text that is not a limit; and minutes written back as Slurm writes them.
std::optional<long long> slurm_time_minutes(const std::string& text);
std::string slurm_time_text(long long minutes);
// The --time of a script slurm_script_text wrote, or "" when the text holds none.
std::string slurm_script_time(const std::string& script_text);

}  // namespace battswarm
