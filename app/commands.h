// The battswarm verbs. Each takes the arguments after the verb and returns the exit code:
// 0 success, 1 a run or output failure, 2 bad input (config, arguments, files).
#pragma once

#include <string>
#include <vector>

#include "sim/message_text.h"

namespace battswarm {

using Args = std::vector<std::string>;

int cmd_run(const Args& args);     // run CONFIG.yaml [-o DIR] [key=value ...]
int cmd_check(const Args& args);   // check CONFIG.yaml [key=value ...]
int cmd_show(const Args& args);    // show CONFIG.yaml [key=value ...]
int cmd_batch(const Args& args);   // batch BATCH.yaml [-j N] [-o DIR] [--resume] [--shard K/N] [--reuse DIR...]
int cmd_merge(const Args& args);   // merge [-o OUT] DIR...
int cmd_slurm(const Args& args);   // slurm BATCH.yaml --array N [-o DIR] [-j C] [--time T]
int cmd_plot(const Args& args);    // plot DIR [--figure NAME|all] [--format png,svg,pdf]
int cmd_report(const Args& args);  // report DIR | report DIR... [-o FILE] (a study)
int cmd_render(const Args& args);  // render RUN_DIR [camera=...] [key=value ...]
int cmd_view(const Args& args);    // view RUN_DIR | BATCH_DIR --where K=V,... [-o FILE] [--force] [--stride S] [--window A:B] [--robots LIST] [--max-mb N]
int cmd_tune(const Args& args);    // tune TUNE.yaml [-j N] [-o DIR] [--reuse DIR...]
int cmd_completion(const Args& args);  // completion bash: the bash completion script

// `run CONFIG -m ...`: the batch `text` (multirun_batch_text) run into `out` as `batch` runs a file;
// batch_options holds a name and the batch flags (-j, --resume, --shard, --reuse), args the whole
// command line (printed back as the resume command).
int run_multirun(const Args& args, const Args& batch_options, const std::string& text, const std::string& out);

// "; did you mean --resume?" for an option `option` that verb `verb` does not take, from the
// options its help lists (battswarm help VERB); "" when none is near, or no help is registered.
std::string option_hint(const std::string& verb, const std::string& option);
// The verbs' usage and help text, which main registers (the verb table lives with main()).
void set_help_text_source(std::string (*help_of)(const std::string& verb));
// Every "-x" and "--name" a verb's usage line and help text list, in their order.
std::vector<std::string> help_options(const std::string& verb);
// The verbs in main's table, which main registers too.
void set_verb_list_source(std::vector<std::string> (*verbs)());
std::vector<std::string> verb_list();

// render's own keys (from=, to=, ...) and its shorthand for render.* keys (camera=top), as the
// lines of its help, from the tables cmd_render parses with.
std::string render_keys_help();
// The bare keys render takes: its own, then the render.* shorthand.
std::vector<std::string> render_bare_keys();

// Why the value after `flag` (-o) is refused ("" when taken): one that starts with '-' is the next
// option, the folder forgotten (`run c.yaml -o --force` would write a folder named --force and
// force nothing); a name that really starts with '-' is given as ./NAME.
inline std::string dash_value_refusal(const std::string& flag, const std::string& value, const std::string& what) {
  if (value.empty() || value[0] != '-') return "";
  return flag + " needs " + what + ", and got the option '" + message_line(value) + "' (a name that starts with '-' is given as ./" +
         message_line(value) + ")";
}

}  // namespace battswarm
