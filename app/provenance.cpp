#include "app/provenance.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <utility>

#include "app/batch_files.h"
#include "battswarm_libs.h"
#include "battswarm_three.h"
#include "battswarm_version.h"

namespace battswarm {

const std::pair<const char*, const char*> kLibraries[] = {BATTSWARM_LIB_VERSIONS};
// the test and benchmark suites' libraries: not linked into battswarm, so in no provenance
const std::pair<const char*, const char*> kTestLibraries[] = {BATTSWARM_TEST_LIB_VERSIONS};

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string provenance_json(const Provenance& p) {
  std::string j = "{\n";
  j += "  \"kind\": \"" + json_escape(p.kind) + "\",\n";
  j += "  \"battswarm_version\": \"" BATTSWARM_VERSION "\",\n";
  j += "  \"git_commit\": \"" BATTSWARM_GIT_COMMIT "\",\n";
  j += std::string("  \"git_dirty\": ") + (BATTSWARM_GIT_DIRTY ? "true" : "false") + ",\n";
  if (p.has_seed) j += "  \"seed\": " + std::to_string(p.seed) + ",\n";
  j += "  \"libraries\": {";
  bool first = true;
  for (const auto& [name, version] : kLibraries) {
    j += std::string(first ? "" : ",") + "\n    \"" + name + "\": \"" + version + "\"";
    first = false;
  }
  j += "\n  },\n";
  j += "  \"compiler\": \"" BATTSWARM_COMPILER "\",\n";
  for (const Provenance::Plugin& pl : p.plugins)
    j += "  \"plugin\": {\"method\": \"" + json_escape(pl.method) + "\", \"path\": \"" + json_escape(pl.path) +
         "\", \"sha256\": \"" + pl.sha256 + "\", \"version\": \"" + json_escape(pl.version) + "\"},\n";
  if (!p.base_path.empty())
    j += "  \"base\": {\"path\": \"" + json_escape(p.base_path) + "\", \"sha256\": \"" + p.base_sha256 + "\"},\n";
  if (!p.shard.empty()) j += "  \"shard\": \"" + json_escape(p.shard) + "\",\n";
  j += "  \"host\": \"" + json_escape(host_name()) + "\",\n";
  // inside a Slurm job: which job and array task made it (a requeued task counts its restarts)
  if (const char* job = std::getenv("SLURM_JOB_ID"); job && *job) {
    j += "  \"slurm\": {";
    bool first_id = true;
    for (const auto& [key, var] : {std::pair{"job_id", "SLURM_JOB_ID"}, {"array_job_id", "SLURM_ARRAY_JOB_ID"},
                                   {"array_task_id", "SLURM_ARRAY_TASK_ID"}, {"restart_count", "SLURM_RESTART_COUNT"},
                                   {"cluster", "SLURM_CLUSTER_NAME"}, {"node", "SLURMD_NODENAME"}})
      if (const char* v = std::getenv(var); v && *v) {
        j += std::string(first_id ? "" : ",") + "\n    \"" + key + "\": \"" + json_escape(v) + "\"";
        first_id = false;
      }
    j += "\n  },\n";
  }
  j += "  \"command\": [";
  for (size_t i = 0; i < p.command.size(); ++i)
    j += (i ? ", \"" : "\"") + json_escape(p.command[i]) + "\"";
  j += "],\n";
  j += "  \"started_at\": \"" + p.started_at + "\",\n";
  j += "  \"ended_at\": \"" + p.ended_at + "\"\n}\n";
  return j;
}

void write_provenance(const Provenance& p, const std::filesystem::path& dir) {
  write_text_atomic(dir / "provenance.json", provenance_json(p), false);
}

namespace {
std::string& program_path_storage() {
  static std::string path = "battswarm";
  return path;
}
}  // namespace

void set_program_path(const std::string& argv0) {
  if (!argv0.empty()) program_path_storage() = argv0;
}
const std::string& program_path() { return program_path_storage(); }

std::string shell_command(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ' ';
    const bool plain = !w.empty() && w.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                         "0123456789_./=:,+-@%") == std::string::npos;
    if (plain) {
      out += w;
      continue;
    }
    out += '\'';
    for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

std::string version_text() {
  std::string t = "battswarm " BATTSWARM_VERSION "\n";
  // dirty: tracked files changed, or files the binary is built from not yet in git (version.cmake)
  t += std::string("git commit ") + BATTSWARM_GIT_COMMIT +
       (BATTSWARM_GIT_DIRTY ? " (dirty: built with uncommitted changes; its runs name this commit but not its code)"
                            : " (clean)") + "\n";
  t += "compiler " BATTSWARM_COMPILER "\n";
  t += "runtime libraries (recorded in every run's provenance.json):\n";
  for (const auto& [name, version] : kLibraries) t += std::string("  ") + name + " " + version + "\n";
  // not in kLibraries: the viewer's page changes no run output, so batches need not match on it
  t += "viewer library (inlined into battswarm view's pages; in no provenance.json):\n";
  t += std::string("  three.js ") + (*BATTSWARM_THREE_VERSION ? BATTSWARM_THREE_VERSION : "none (built without npm: battswarm view unavailable)") + "\n";
  t += "test-only libraries (the test and benchmark suites; not linked into battswarm):\n";
  for (const auto& [name, version] : kTestLibraries) t += std::string("  ") + name + " " + (*version ? version : "not found") + "\n";
  return t;
}

}  // namespace battswarm
