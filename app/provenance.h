// How an output folder was made: version, git commit (and whether the tree was dirty), seed,
// library versions, host, command line and times. Written as provenance.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace battswarm {

struct Provenance {
  std::string kind;                  // "run" | "batch"
  std::vector<std::string> command;  // argv as given
  bool has_seed = false;
  uint64_t seed = 0;
  std::string started_at;            // UTC, ISO 8601
  std::string ended_at;              // empty while running
  // a run whose method came from a plugin: what was loaded (written as "plugin": {...})
  struct Plugin {
    std::string method, path, sha256, version;
  };
  std::vector<Plugin> plugins;
  // a batch's `base:` file as found on the search path, and its bytes' hash ("base": {...})
  std::string base_path, base_sha256;
  // a batch's --shard K/N as "K/N" ("0/1" unsharded; written as "shard"), which merge checks its
  // inputs' layout by; empty for a run's or a merge's
  std::string shard;
};

std::string utc_now();  // "2026-12-14T04:05:06Z"
std::string json_escape(const std::string& s);  // the inside of a JSON string
std::string host_name();
std::string provenance_json(const Provenance& p);
// Writes provenance.json in dir, atomically (a full disk leaves the earlier one intact); throws
// std::runtime_error naming the file on failure.
void write_provenance(const Provenance& p, const std::filesystem::path& dir);

// The program as the user invoked it (main's argv[0]), for commands printed back to them;
// "battswarm" until set.
void set_program_path(const std::string& argv0);
const std::string& program_path();
// argv as one shell command line, each word quoted only when it needs to be.
std::string shell_command(const std::vector<std::string>& words);

// `battswarm --version`: the version, the git commit and every library's version, one a line.
std::string version_text();

}  // namespace battswarm
