#include "app/slurm_query.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace battswarm {

namespace {

// The standard output of a fixed command line (no user text in it), or nullopt when it fails.
std::optional<std::string> output_of(const std::string& command) {
  std::FILE* p = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (!p) return std::nullopt;
  std::string out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0 && out.size() < (size_t(1) << 24);) out.append(buf, n);
  const int status = ::pclose(p);
  if (status != 0) return std::nullopt;
  return out;
}

bool all_digits(const std::string& s) { return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos; }

}  // namespace

std::optional<int> slurm_max_node_cpus() {
  const auto out = output_of("sinfo -h -o %c");
  if (!out) return std::nullopt;
  std::istringstream in(*out);
  int best = 0;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '+' || line.back() == ' ')) line.pop_back();  // "2+": mixed nodes
    if (all_digits(line)) best = std::max(best, std::atoi(line.c_str()));
  }
  return best > 0 ? std::optional<int>(best) : std::nullopt;
}

std::optional<int> slurm_max_array_size() {
  const auto out = output_of("scontrol show config");
  if (!out) return std::nullopt;
  std::istringstream in(*out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("MaxArraySize", 0) != 0) continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) return std::nullopt;
    std::string v = line.substr(eq + 1);
    v.erase(0, v.find_first_not_of(' '));
    return all_digits(v) ? std::optional<int>(std::atoi(v.c_str())) : std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::map<int, std::string>> slurm_queued_tasks(const std::string& job_id) {
  if (!all_digits(job_id)) return std::nullopt;
  // all of the user's array tasks: a job that has left the queue is then simply not listed
  // (`squeue -j JOB` fails for it instead, which reads like squeue failing)
  const auto out = output_of("squeue -h -r --me -o '%F %K %T'");
  if (!out) return std::nullopt;
  std::map<int, std::string> tasks;
  std::istringstream in(*out);
  for (std::string job, task, state; in >> job >> task >> state;)
    if (job == job_id && all_digits(task)) tasks[std::atoi(task.c_str())] = state;
  return tasks;
}

}  // namespace battswarm
