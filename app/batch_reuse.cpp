#include "app/batch_reuse.h"

#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "app/batch_files.h"
#include "app/provenance.h"
#include "sim/config_yaml.h"
#include "sim/count_text.h"
#include "sim/message_text.h"

namespace battswarm {

namespace fs = std::filesystem;

namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The line of a provenance.json that holds "key": (empty if absent).
std::string line_of(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return "";
  return json.substr(at, json.find('\n', at) - at);
}

const std::string& this_build() {
  static const std::string id = build_record_of(provenance_json(Provenance{}));
  return id;
}

}  // namespace

std::string build_record_of(const std::string& json) {
  const auto value = [&](const char* key) -> std::optional<std::string> {
    const std::string line = line_of(json, key);
    if (line.empty()) return std::nullopt;
    std::string v = line.substr(line.find(": ") + 2);
    if (v.ends_with(",")) v.pop_back();
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
    return v;
  };
  std::string record;
  for (const char* key : {"battswarm_version", "git_commit", "git_dirty", "compiler"}) {
    const auto v = value(key);
    if (!v) return "";
    record += std::string(key) + ": " + *v + "\n";
  }
  const size_t libs = json.find("\"libraries\": {");
  if (libs == std::string::npos) return "";
  std::stringstream block(json.substr(libs, json.find('}', libs) - libs));
  std::string line;
  std::getline(block, line);  // the "libraries" line itself
  // "    \"ode\": \"0.16.2\"," -> "ode: 0.16.2", as version.yaml writes it
  while (std::getline(block, line)) {
    if (line.find_first_not_of(' ') == std::string::npos) continue;  // the indent before the closing brace
    const size_t q0 = line.find('"'), q1 = line.find("\": \"", q0 + 1), q2 = line.rfind('"');
    if (q0 == std::string::npos || q1 == std::string::npos || q2 <= q1 + 3) return "";
    record += line.substr(q0 + 1, q1 - q0 - 1) + ": " + line.substr(q1 + 4, q2 - q1 - 4) + "\n";
  }
  return record;
}

std::string run_build_problem(const fs::path& run_dir, const std::string& version_yaml) {
  std::string prov, want;
  const fs::path file = run_dir / "provenance.json";
  std::stringstream lines(version_yaml);
  for (std::string l; std::getline(lines, l);)
    if (!l.starts_with("#")) want += l + "\n";
  if (!read_text_if_exists(file, prov)) return file.string() + ": missing (expected the record of the build that made the run)";
  const std::string got = build_record_of(prov);
  if (got.empty()) return file.string() + ": names no build (expected the record battswarm run writes)";
  if (got == want) return "";
  // the first field that differs, so that the user sees which build made the run
  std::stringstream g(got), w(want);
  for (std::string gl, wl;;) {
    const bool more_g = bool(std::getline(g, gl)), more_w = bool(std::getline(w, wl));
    if (!more_g && !more_w) break;
    if (!more_g) gl.clear();
    if (!more_w) wl.clear();
    if (gl != wl)
      return file.string() + ": made by another build (" + message_text(gl.empty() ? "nothing" : gl) + ", expected " +
             message_text(wl.empty() ? "nothing" : wl) + " as in the folder's version.yaml)";
  }
  return file.string() + ": made by another build";
}

RunReuse::RunReuse(const std::vector<fs::path>& dirs, const fs::path& own, const std::function<bool()>& stop) try {
  std::error_code ec;
  for (const fs::path& dir : dirs) {
    // a batch folder by its own marker only: a folder that merely holds runs/ is not one
    if (folder_kind(dir) != FolderKind::Batch)
      throw std::invalid_argument("--reuse " + dir.string() + ": not a batch folder (no version.yaml written by battswarm in it)");
    if (const std::string problem = batch_parts_problem(dir); !problem.empty())
      throw std::invalid_argument("--reuse " + problem);
    if (fs::exists(own, ec) && fs::equivalent(dir, own, ec)) continue;  // its own runs are done already
    // the folder's own runs only, by their manifest ids: never a temporary or anything else in runs/
    std::string manifest;
    if (!read_text_if_exists(dir / "manifest.csv", manifest)) continue;  // a batch stopped while it was set up
    const std::vector<std::vector<std::string>> rows = parse_manifest(manifest).rows;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (stop && stop()) return;
      const fs::path run = dir / "runs" / rows[i][0];
      std::string config, planned;
      if (fs::is_symlink(run, ec)) {  // a link is no run this folder made: its target may be anything's
        ++damaged_;
        continue;
      }
      if (!fs::is_directory(run, ec) || !read_text_if_exists(run / "config.yaml", config)) continue;
      // never copied: a run whose summary is cut short, or that ran another config than its
      // folder planned for it, is no result
      const bool replanned = read_text_if_exists(dir / "configs" / config_file_name(int(i)), planned) && planned != config;
      if (replanned || !finished_run_problem(run).empty()) {
        ++damaged_;
        continue;
      }
      by_hash_.emplace(fnv1a(config), run);
      ++indexed_;
    }
  }
} catch (const std::runtime_error& e) {  // an unreadable folder or file among those given
  throw std::invalid_argument(std::string("--reuse: ") + e.what());
}

fs::path RunReuse::find(const std::string& config_text) const {
  const auto [first, last] = by_hash_.equal_range(fnv1a(config_text));
  for (auto it = first; it != last; ++it) {
    std::string config, prov;
    if (!read_text_if_exists(it->second / "config.yaml", config) || config != config_text) continue;
    // the same config gives the same bytes only from the same code and libraries
    if (!read_text_if_exists(it->second / "provenance.json", prov) || build_record_of(prov) != this_build()) {
      ++other_build_;
      continue;
    }
    return it->second;
  }
  return {};
}

void RunReuse::copy_run(const fs::path& from, const fs::path& tmp) {
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw std::runtime_error("cannot create " + tmp.string() + ": " + ec.message());
  fs::copy(from, tmp, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error("cannot copy " + from.string() + " to " + tmp.string() + ": " + ec.message());
  // how the bytes were made (the original's provenance), and that they were copied here; a copy of
  // a copy names the run that was simulated
  std::string prov = read_text(from / "provenance.json");
  std::string source = json_escape(fs::absolute(from).string());
  if (const std::string line = line_of(prov, "reused_from"); !line.empty()) {
    source = line.substr(line.find(": \"") + 3);
    source.erase(source.rfind('"'));
    for (const char* key : {"reused_from", "reused_at"}) {
      const size_t at = prov.find("  \"" + std::string(key) + "\": ");
      if (at != std::string::npos) prov.erase(at, prov.find('\n', at) + 1 - at);
    }
  }
  const size_t open = prov.find("{\n");
  if (open == std::string::npos) throw std::runtime_error((from / "provenance.json").string() + ": not a provenance file");
  prov.insert(open + 2, "  \"reused_from\": \"" + source + "\",\n  \"reused_at\": \"" + utc_now() + "\",\n");
  write_text_atomic(tmp / "provenance.json", prov, false);
}

std::vector<const BatchRun*> reuse_runs(const RunReuse& reuse, const std::vector<const BatchRun*>& todo,
                                        const fs::path& out, const std::function<void(const std::string&)>& log,
                                        const std::function<bool()>& stop) {
  std::vector<const BatchRun*> left;
  size_t copied = 0, damaged = 0;
  for (size_t i = 0; i < todo.size(); ++i) {
    const BatchRun* r = todo[i];
    if (stop && stop()) {
      left.insert(left.end(), todo.begin() + long(i), todo.end());
      break;
    }
    const std::string config = dump_run_config(r->config);
    const fs::path from = reuse.find(config);
    if (from.empty()) {
      left.push_back(r);
      continue;
    }
    const fs::path tmp = out / "runs" / (r->id + ".tmp-" + std::to_string(::getpid()));
    const fs::path final_dir = out / "runs" / r->id;
    std::error_code ec;
    try {
      RunReuse::copy_run(from, tmp);
    } catch (const std::exception&) {
      fs::remove_all(tmp, ec);  // no half copy is left for the next resume to clear
      throw;
    }
    // the copy is what the batch will trust: checked as a resume checks a finished run
    if (const std::string problem = run_result_problem(tmp, config); !problem.empty()) {
      fs::remove_all(tmp, ec);
      log("not reused " + r->id + " from " + from.string() + ": it changed while it was copied");
      ++damaged;
      left.push_back(r);
      continue;
    }
    fs::remove(out / "runs" / (r->id + ".failed"), ec);
    fs::rename(tmp, final_dir, ec);
    if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + final_dir.string() + ": " + ec.message());
    log("reused " + r->id + " from " + from.string());
    ++copied;
  }
  damaged += reuse.damaged();
  std::string refused;
  if (reuse.other_build()) refused += ", " + std::to_string(reuse.other_build()) + " with the same config refused: another build made them";
  if (damaged) refused += ", " + count_text(damaged, "damaged run") + " skipped";
  std::fprintf(stderr, "reuse: %zu of %s to do copied from %zu finished in the --reuse folders%s\n", copied,
               count_text(long(todo.size()), "run").c_str(), reuse.indexed(), refused.c_str());
  return left;
}

}  // namespace battswarm
