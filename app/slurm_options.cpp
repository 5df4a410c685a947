#include "app/slurm_options.h"

#include <algorithm>
#include <stdexcept>

#include "app/slurm_script.h"
#include "sim/message_text.h"

namespace battswarm {

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// digits only, 1..max
bool read_count(const std::string& s, int max, int& out) {
  if (s.empty() || s.size() > 7 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  const long v = std::stol(s);
  if (v < 1 || v > max) return false;
  out = static_cast<int>(v);
  return true;
}

// The checks a value gets before it can go into the script, with the key's name in the message;
// throws ScriptRefused (or std::invalid_argument) as the script writer would.
void check_value(const std::string& key, const std::string& v) {
  if (key == "mail_user") sbatch_value(v, "slurm." + key, Lit("@"));
  else if (key == "constraint") sbatch_value(v, "slurm." + key, Lit("&|[]*!"));
  else if (key == "setup") setup_line(v, "slurm.setup");
  else if (key == "extra") {
    // the writer's own check: "--name[=value]"
    if (v.rfind("--", 0) != 0)
      throw ScriptRefused("slurm.extra cannot go into an #SBATCH line (got \"" + message_text(v) +
                          "\", expected a directive such as --exclusive or --nodes=1)");
    const size_t eq = v.find('=');
    sbatch_option(v.substr(2, eq == std::string::npos ? std::string::npos : eq - 2), "slurm.extra");
    if (eq != std::string::npos) sbatch_value(std::string_view(v).substr(eq + 1), "slurm.extra", Lit("&|[]*!@"));
  } else if (key == "time") {
    if (!valid_slurm_time(v))
      throw std::invalid_argument("expected a Slurm time limit, e.g. 90, 2:00:00 or 1-12:00:00 (got \"" +
                                  message_text(v) + "\")");
  } else sbatch_value(v, "slurm." + key);
}

std::string* text_field(SlurmOptions& o, const std::string& key) {
  if (key == "partition") return &o.partition;
  if (key == "account") return &o.account;
  if (key == "qos") return &o.qos;
  if (key == "mem") return &o.mem;
  if (key == "constraint") return &o.constraint;
  if (key == "gres") return &o.gres;
  if (key == "mail_user") return &o.mail_user;
  if (key == "mail_type") return &o.mail_type;
  if (key == "time") return &o.time;
  return nullptr;
}

// what the script writer would refuse, as "WHAT cannot go ... (got ..., expected ...)" minus the
// "slurm.KEY " it starts with (the loader's message names the key itself)
std::string refusal_reason(const std::exception& e, const std::string& key) {
  std::string m = e.what();
  const std::string head = "slurm." + key + " ";
  if (m.rfind(head, 0) == 0) m = m.substr(head.size());
  return m;
}

}  // namespace

const std::vector<SlurmKey>& slurm_keys() {
  using K = SlurmKey;
  static const std::vector<SlurmKey> keys = {
      {"partition", K::Text, 0, 0, "#SBATCH --partition"},
      {"account", K::Text, 0, 0, "#SBATCH --account"},
      {"qos", K::Text, 0, 0, "#SBATCH --qos"},
      {"mem", K::Text, 0, 0, "#SBATCH --mem, e.g. 8G"},
      {"constraint", K::Text, 0, 0, "#SBATCH --constraint, e.g. skylake&ib"},
      {"gres", K::Text, 0, 0, "#SBATCH --gres, e.g. gpu:1"},
      {"mail_user", K::Text, 0, 0, "#SBATCH --mail-user"},
      {"mail_type", K::Text, 0, 0, "#SBATCH --mail-type, e.g. END,FAIL"},
      {"extra", K::List, 0, 0, "more #SBATCH directives, each --option=value or --flag"},
      {"setup", K::List, 0, 0, "shell lines run before battswarm in each task, e.g. module load ode"},
      {"cpus", K::Count, 1, 1024, "CPUs per task (--cpus-per-task), the task's batch -j"},
      {"array", K::Count, 1, 1000000, "array tasks (shards)"},
      {"time", K::Text, 0, 0, "the tasks' time limit, e.g. 90, 2:00:00 or 1-12:00:00 (default: estimated)"},
      {"max_running", K::Count, 1, 1000000, "at most this many tasks at once (--array=0-K%N)"},
      {"requeue", K::Flag, 0, 0, "#SBATCH --requeue: Slurm may requeue a task; its shard resumes"},
      {"signal_grace_s", K::Count, 0, 86400, "s, SIGUSR1 each task this long before its limit (0: none)"},
      {"merge_job", K::Flag, 0, 0, "write merge.sbatch, run after the array with --dependency=afterany"}};
  return keys;
}

const std::vector<std::string>& slurm_section_keys() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const SlurmKey& k : slurm_keys()) out.push_back(k.name);
    return out;
  }();
  return names;
}

SlurmOptions read_slurm_section(const YamlDoc& doc, const YAML::Node& section) {
  SlurmOptions o;
  if (!section.IsMap())
    config_fail(doc.pos(section), "slurm", "expected a mapping of cluster options (got " + describe_node(doc, section) + ")");
  if (section.size() == 0) config_fail(doc.pos(section), "slurm", "expected a mapping of keys (got an empty mapping)");
  for (const YamlEntry& e : mapping_entries(doc, section, "slurm")) {
    const std::string path = "slurm." + e.key;
    const YAML::Node& n = e.value;
    const auto& keys = slurm_section_keys();
    if (std::find(keys.begin(), keys.end(), e.key) == keys.end())
      config_fail(doc.pos(e.key_node), path, "unknown key (expected one of " + joined(keys) + ")");
    const auto scalar = [&](const YAML::Node& v, const std::string& where) {
      if (!v.IsScalar() || v.Scalar().empty())
        config_fail(doc.pos(v), where, "expected a non-empty string (got " + describe_node(doc, v) + ")");
      return v.Scalar();
    };
    const auto checked = [&](const YAML::Node& v, const std::string& where, const std::string& key) {
      const std::string s = scalar(v, where);
      try {
        check_value(key, s);
      } catch (const std::exception& ex) {
        config_fail(doc.pos(v), where, refusal_reason(ex, key));
      }
      return s;
    };
    const SlurmKey& info = *std::find_if(slurm_keys().begin(), slurm_keys().end(),
                                         [&](const SlurmKey& k) { return e.key == k.name; });
    if (std::string* f = text_field(o, e.key)) {
      *f = checked(n, path, e.key);
    } else if (info.kind == SlurmKey::List) {
      if (!n.IsSequence() || n.size() == 0)
        config_fail(doc.pos(n), path, "expected a non-empty list of strings (got " + describe_node(doc, n) + ")");
      for (size_t i = 0; i < n.size(); ++i)
        (e.key == "extra" ? o.extra : o.setup).push_back(checked(n[i], path + "[" + std::to_string(i) + "]", e.key));
    } else if (info.kind == SlurmKey::Flag) {
      const std::string s = scalar(n, path);
      if (s != "true" && s != "false")
        config_fail(doc.pos(n), path, "expected true or false (got " + describe_node(doc, n) + ")");
      (e.key == "requeue" ? o.requeue : o.merge_job) = s == "true";
    } else {  // counts
      const std::string s = scalar(n, path);
      int v = 0;
      if (!(info.min == 0 && s == "0") && !read_count(s, info.max, v))
        config_fail(doc.pos(n), path,
                    "expected an integer from " + std::to_string(info.min) + " to " + std::to_string(info.max) +
                        " (got " + describe_node(doc, n) + ")");
      if (e.key == "cpus") o.cpus = v;
      else if (e.key == "array") o.array = v;
      else if (e.key == "max_running") o.max_running = v;
      else o.signal_grace_s = v;
    }
  }
  return o;
}

bool read_slurm_flag(const std::vector<std::string>& args, size_t& i, SlurmOptions& o) {
  const std::string& a = args[i];
  const auto value = [&]() -> const std::string& {
    if (i + 1 >= args.size() || args[i + 1].empty()) throw std::invalid_argument(a + ": expected a value after it");
    return args[++i];
  };
  const auto checked = [&](const std::string& key) {
    const std::string& v = value();
    try {
      check_value(key, v);
    } catch (const std::exception& e) {
      throw std::invalid_argument(a + ": " + refusal_reason(e, key));
    }
    return v;
  };
  const auto count = [&](int min, int max) {
    const std::string& v = value();
    int n = 0;
    if (min == 0 && v == "0") return 0;
    if (read_count(v, max, n)) return n;
    const bool digits = !v.empty() && v.size() <= 7 && v.find_first_not_of("0123456789") == std::string::npos;
    if (!digits || std::stol(v) < min)
      throw std::invalid_argument(a + ": expected an integer >= " + std::to_string(min) + " (got \"" + message_text(v) + "\")");
    // -j as `battswarm batch` says it: the task runs `batch -j C`
    if (max == 1024)
      throw std::invalid_argument(a + ": expected a number of workers from 1 to 1024 (got " + v + ")");
    throw std::invalid_argument(a + ": expected at most " + std::to_string(max) + " (got " + v + ")");
  };
  if (a.rfind("--", 0) == 0) {
    std::string key = a.substr(2);
    std::replace(key.begin(), key.end(), '-', '_');
    if (std::string* f = text_field(o, key); f && key != "time") {
      *f = checked(key);
      return true;
    }
  }
  if (a == "--time") o.time = checked("time");
  else if (a == "--sbatch") o.extra.push_back(checked("extra"));
  else if (a == "--setup") o.setup.push_back(checked("setup"));
  else if (a == "-j" || a == "--jobs" || a == "--cpus") o.cpus = count(1, 1024);
  else if (a == "--array") o.array = count(1, 1000000);
  else if (a == "--max-running") o.max_running = count(1, 1000000);
  else if (a == "--signal-grace") o.signal_grace_s = count(0, 86400);
  else if (a == "--requeue") o.requeue = true;
  else if (a == "--no-requeue") o.requeue = false;
  else if (a == "--no-merge-job") o.merge_job = false;
  else if (a == "--inside-allocation") o.inside_allocation = true;
  else return false;
  return true;
}

}  // namespace battswarm
