// "Did you mean" and shell completion for a verb's options, from the options its own help text lists.
#include <algorithm>
#include <cctype>
#include <cstring>

#include "app/commands.h"
#include "sim/nearest_name.h"

namespace battswarm {

namespace {
std::string (*g_help_of)(const std::string&) = nullptr;
std::vector<std::string> (*g_verbs)() = nullptr;
}  // namespace

void set_help_text_source(std::string (*help_of)(const std::string& verb)) { g_help_of = help_of; }
void set_verb_list_source(std::vector<std::string> (*verbs)()) { g_verbs = verbs; }
std::vector<std::string> verb_list() { return g_verbs ? g_verbs() : std::vector<std::string>{}; }

std::vector<std::string> help_options(const std::string& verb) {
  if (!g_help_of) return {};
  const std::string text = g_help_of(verb);
  // every "-x" or "--name" word of the verb's usage line, and of the help lines that begin with
  // an option (the flag lines): prose such as "(--cpus-per-task)" or "mkdir -p" names no flag
  std::vector<std::string> options;
  bool flag_line = true;  // the usage line
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') {
      const size_t first = text.find_first_not_of(' ', i + 1);
      flag_line = first != std::string::npos && text[first] == '-';
      continue;
    }
    if (!flag_line || text[i] != '-' || (i > 0 && !std::strchr(" [|,", text[i - 1]))) continue;
    size_t j = i + 1 + (i + 1 < text.size() && text[i + 1] == '-');
    const size_t start = j;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '-')) ++j;
    if (j > start && std::isalpha(static_cast<unsigned char>(text[start]))) {
      const std::string o = text.substr(i, j - i);
      if (std::find(options.begin(), options.end(), o) == options.end()) options.push_back(o);
    }
    i = j - 1;
  }
  return options;
}

std::string option_hint(const std::string& verb, const std::string& option) {
  return did_you_mean(option.substr(0, option.find('=')), help_options(verb));
}

}  // namespace battswarm
