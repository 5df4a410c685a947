// battswarm completion bash: a bash completion script generated from the tables the program
// itself uses: the verb table, each verb's options as its help lists them (the did-you-mean
// list), the config keys of the loader, their names, and render's bare keys.
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.h"
#include "sim/config_yaml.h"
#include "sim/message_text.h"

namespace battswarm {
namespace {

std::string words(const std::vector<std::string>& v, const std::string& suffix = "") {
  std::string out;
  for (const std::string& w : v) out += (out.empty() ? "" : " ") + w + suffix;
  return out;
}

// The script. Each verb's flags and each key's values are a `case`, so the script needs no
// battswarm at completion time and answers at once.
std::string bash_script() {
  std::vector<std::string> keys, bools;
  std::string values;  // case arms: "method=*) names ;;"
  for (const ConfigKey& k : config_keys()) {
    if (k.is_section) continue;
    keys.push_back(k.path);
    if (k.type == "bool") bools.push_back(k.path);
    if (!k.choices.empty()) values += "      " + k.path + "=*) vals=\"" + words(k.choices) + "\" ;;\n";
  }
  std::string bool_pattern;  // "output.rounds=*|render.video=*|..."
  for (const std::string& b : bools) bool_pattern += (bool_pattern.empty() ? "" : "|") + b + "=*";
  if (!bools.empty()) values += "      " + bool_pattern + ") vals=\"true false\" ;;\n";
  std::string flags;  // case arms: "run) flags=..."
  for (const std::string& verb : verb_list())
    flags += "      " + verb + ") flags=\"" + words(help_options(verb)) + " --help\" ;;\n";
  std::string s;
  s += "# bash completion for battswarm, written by `battswarm completion bash` (this build's verbs, flags and keys).\n";
  s += "# Install: battswarm completion bash > ~/.local/share/bash-completion/completions/battswarm\n";
  s += "_battswarm() {\n";
  s += "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" verb=\"${COMP_WORDS[1]}\" flags=\"\" vals=\"\" i have_file=0\n";
  s += "  COMPREPLY=()\n";
  s += "  if [ \"$COMP_CWORD\" -eq 1 ]; then\n";
  s += "    COMPREPLY=($(compgen -W \"" + words(verb_list()) + " help --help --version\" -- \"$cur\"))\n";
  s += "    return 0\n";
  s += "  fi\n";
  s += "  if [ \"$verb\" = help ]; then\n";
  s += "    [ \"$COMP_CWORD\" -eq 2 ] && COMPREPLY=($(compgen -W \"" + words(verb_list()) + "\" -- \"$cur\"))\n";
  s += "    return 0\n";
  s += "  fi\n";
  s += "  if [ \"$verb\" = completion ]; then\n";
  s += "    [ \"$COMP_CWORD\" -eq 2 ] && COMPREPLY=($(compgen -W \"bash\" -- \"$cur\"))\n";
  s += "    return 0\n";
  s += "  fi\n";
  s += "  if [[ \"$cur\" == -* ]]; then\n";
  s += "    case \"$verb\" in\n" + flags + "    esac\n";
  s += "    COMPREPLY=($(compgen -W \"$flags\" -- \"$cur\"))\n";
  s += "    return 0\n";
  s += "  fi\n";
  // key=value: a key's names, or true/false
  s += "  if [[ \"$cur\" == *=* ]]; then\n";
  s += "    case \"$cur\" in\n" + values + "    esac\n";
  s += "    [ -n \"$vals\" ] && COMPREPLY=($(compgen -P \"${cur%%=*}=\" -W \"$vals\" -- \"${cur#*=}\"))\n";
  s += "    return 0\n";
  s += "  fi\n";
  // config keys once a config file is on the line (run, check, show); render's bare keys always
  s += "  for ((i = 2; i < COMP_CWORD; i++)); do\n";
  s += "    case \"${COMP_WORDS[i]}\" in -*|*=*) ;; *) have_file=1 ;; esac\n";
  s += "  done\n";
  s += "  case \"$verb\" in\n";
  s += "    run|check|show)\n";
  s += "      if [ \"$have_file\" = 1 ]; then\n";
  s += "        COMPREPLY=($(compgen -S = -W \"" + words(keys) + "\" -- \"$cur\"))\n";
  s += "        compopt -o nospace 2>/dev/null\n";
  s += "        return 0\n";
  s += "      fi ;;\n";
  s += "    render)\n";
  s += "      if [ \"$have_file\" = 1 ]; then\n";
  s += "        COMPREPLY=($(compgen -S = -W \"" + words(render_bare_keys()) + "\" -- \"$cur\"))\n";
  s += "        compopt -o nospace 2>/dev/null\n";
  s += "      fi ;;\n";
  s += "  esac\n";
  // otherwise files and folders, as bash would
  s += "  COMPREPLY+=($(compgen -f -- \"$cur\"))\n";
  s += "  compopt -o filenames 2>/dev/null\n";
  s += "  return 0\n";
  s += "}\n";
  s += "complete -F _battswarm battswarm\n";
  return s;
}

}  // namespace

int cmd_completion(const Args& args) {
  if (args.size() != 1 || args[0] != "bash") {
    std::string got = "nothing";
    if (!args.empty()) got = std::string("'").append(message_text(args[0])).append("'");
    std::fprintf(stderr, "battswarm completion: expected the shell, bash (got %s%s)\n", got.c_str(),
                 args.size() > 1 ? " and more" : "");
    return 2;
  }
  std::fputs(bash_script().c_str(), stdout);
  return 0;
}

}  // namespace battswarm
