#include "app/provenance.h"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <utility>

#include "battswarm_libs.h"
#include "battswarm_version.h"

namespace battswarm {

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
  static const std::pair<const char*, const char*> libs[] = {BATTSWARM_LIB_VERSIONS};
  std::string j = "{\n";
  j += "  \"kind\": \"" + json_escape(p.kind) + "\",\n";
  j += "  \"battswarm_version\": \"" BATTSWARM_VERSION "\",\n";
  j += "  \"git_commit\": \"" BATTSWARM_GIT_COMMIT "\",\n";
  j += std::string("  \"git_dirty\": ") + (BATTSWARM_GIT_DIRTY ? "true" : "false") + ",\n";
  if (p.has_seed) j += "  \"seed\": " + std::to_string(p.seed) + ",\n";
  j += "  \"libraries\": {";
  bool first = true;
  for (const auto& [name, version] : libs) {
    j += std::string(first ? "" : ",") + "\n    \"" + name + "\": \"" + version + "\"";
    first = false;
  }
  j += "\n  },\n";
  j += "  \"compiler\": \"" BATTSWARM_COMPILER "\",\n";
  j += "  \"host\": \"" + json_escape(host_name()) + "\",\n";
  j += "  \"command\": [";
  for (size_t i = 0; i < p.command.size(); ++i)
    j += (i ? ", \"" : "\"") + json_escape(p.command[i]) + "\"";
  j += "],\n";
  j += "  \"started_at\": \"" + p.started_at + "\",\n";
  j += "  \"ended_at\": \"" + p.ended_at + "\"\n}\n";
  return j;
}

void write_provenance(const Provenance& p, const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "provenance.json";
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) throw std::runtime_error(file.string() + ": cannot open for writing");
  const std::string text = provenance_json(p);
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(file.string() + ": write failed (disk full?)");
}

}  // namespace battswarm
