// The study report: one section per batch folder (factor), then where the gain reaches 2x and
// what the study cost. Gains are those of the sensitivity figure (analysis/sensitivity.h).
#include "analysis/study.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "analysis/claims.h"
#include "analysis/csv.h"
#include "analysis/markdown.h"
#include "analysis/report.h"
#include "analysis/sensitivity.h"
#include "sim/count_text.h"

namespace battswarm::analysis {

namespace fs = std::filesystem;

namespace {

// Calls f(line) for each line of a file of at most max_bytes; a line longer than 4 kB (jobs.log
// writes none) is skipped, so that memory stays one chunk and one line whatever the file holds.
template <class F> void for_each_short_line(const std::string& path, size_t max_bytes, F&& f) {
  check_file_size(path, max_bytes);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  bool too_long = false;
  size_t total = 0;
  std::vector<char> buf(1 << 16);
  while (in.read(buf.data(), std::streamsize(buf.size())) || in.gcount() > 0) {
    const size_t n = size_t(in.gcount());
    if ((total += n) > max_bytes)  // grew while read
      throw InputError(path + ": file too large (got more than " + std::to_string(max_bytes) +
                       " bytes, expected at most " + std::to_string(max_bytes) + ")");
    for (size_t i = 0; i < n; ++i) {
      if (buf[i] == '\n') {
        if (!too_long) f(line);
        line.clear();
        too_long = false;
      } else if (!too_long) {
        if (line.size() >= 4096) too_long = true, line.clear();
        else line += buf[i];
      }
    }
  }
  if (!line.empty() && !too_long) f(line);
}

// the string value of "key": "..." in a flat JSON file, or ""
std::string json_string(const std::string& json, const std::string& key) {
  const std::string pat = "\"" + key + "\": \"";
  const size_t at = json.find(pat);
  if (at == std::string::npos) return "";
  const size_t end = json.find('"', at + pat.size());
  return end == std::string::npos ? "" : json.substr(at + pat.size(), end - at - pat.size());
}

std::string duration(double s) {
  if (s < 0) return "not recorded";
  char buf[64];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%.0f s (%.2f h)", s, s / 3600);
  else std::snprintf(buf, sizeof buf, "%.0f s", s);
  return buf;
}

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

const char* mark(Direction d) { return d == Direction::For ? " ▲" : (d == Direction::Against ? " ▼" : ""); }

// "holds (9/3/0), stability 0.97" or "holds (2/2/0), fragile (0.64)"
std::string verdict_cell(const Claim& c) {
  const Tally& t = c.counts;
  return std::string(verdict_name(c.verdict)) + " (" + std::to_string(t.n_for) + "/" + std::to_string(t.n_none) + "/" +
         std::to_string(t.n_against) + ")" + stability_clause(c.stability);
}

struct Reach {
  std::string factor, level, method;
  long long size;
  const Comparison* c;
};

}  // namespace

double parse_utc(const std::string& iso) {
  std::tm tm{};
  int y, mo, d, h, mi, s;
  char z = 0;
  if (std::sscanf(iso.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &y, &mo, &d, &h, &mi, &s, &z) != 7 || z != 'Z') return -1;
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  return double(timegm(&tm));
}

std::vector<std::string> study_folders(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && fs::exists(e.path() / "runs.csv")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

BatchCost batch_cost(const std::string& dir) {
  BatchCost c;
  const BatchData b = load_batch(dir);
  for (const auto& r : b.runs) {
    ++c.runs;
    c.ok += r.status == "ok";
    c.failed += r.status == "failed";
    c.missing += r.status == "missing";
    if (r.status != "ok") continue;
    // a run copied from another folder (batch --reuse) cost nothing here: its provenance says so
    const fs::path run_prov = fs::path(dir) / "runs" / r.run_id / "provenance.json";
    std::error_code ec;
    if (fs::is_regular_file(run_prov, ec) &&
        read_text_bounded(run_prov.string(), kMaxProvenanceBytes).find("\"reused_from\"") != std::string::npos)
      ++c.copied;
    else
      c.robot_ticks += r.values.at("ticks") * double(r.swarm_size);
  }
  const fs::path prov = fs::path(dir) / "provenance.json";
  if (fs::exists(prov)) {
    const std::string j = read_text_bounded(prov.string(), kMaxProvenanceBytes);
    const double a = parse_utc(json_string(j, "started_at")), e = parse_utc(json_string(j, "ended_at"));
    if (a >= 0 && e >= a) c.wall_s = e - a;
    c.merged = j.find("\"battswarm\", \"merge\"") != std::string::npos;
  }
  // jobs.log: "<utc> batch start: ..." and "<utc> batch end: ..." per invocation
  double start = -1, total = 0;
  bool any = false;
  for_each_short_line((fs::path(dir) / "jobs.log").string(), kMaxJobsLogBytes, [&](const std::string& line) {
    const size_t sp = line.find(' ');
    if (sp == std::string::npos) return;
    const std::string what = line.substr(sp + 1);
    if (what.rfind("batch start:", 0) == 0) {
      start = parse_utc(line.substr(0, sp));
      ++c.invocations;
    } else if (what.rfind("batch end:", 0) == 0 && start >= 0) {
      const double end = parse_utc(line.substr(0, sp));
      if (end >= start) total += end - start, any = true;
      start = -1;
    }
  });
  if (any) c.logged_s = total;
  return c;
}

namespace {

// f(i) for i in [0, n) on up to one thread per core; each i's exception is kept and the first in
// index order is rethrown once all are done, so the error named does not depend on the timing.
template <class F> void parallel_for(size_t n, F&& f) {
  std::vector<std::exception_ptr> failed(n);
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t i; (i = next++) < n;) {
      try {
        f(i);
      } catch (...) {
        failed[i] = std::current_exception();
      }
    }
  };
  const size_t threads = std::min<size_t>(n, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
}

// A step callback that may be called from several threads: one at a time, counting in order.
struct SharedSteps {
  SharedSteps(const StepDone& s, int n) : step(s), steps(n) {}
  const StepDone& step;
  int steps, done = 0;
  std::mutex mutex;
  void operator()() {
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if (step) step(done, steps);
  }
};

// What a study says of one batch folder, computed before any of it is written.
struct FolderResult {
  std::vector<Group> groups;
  BatchCost cost;
  std::string not_one_factor;  // why the folder is not a one-factor batch ("" when it is)
  Factor factor;
  std::vector<Gain> gains;
  std::vector<std::vector<Claim>> per_level;  // the claims at each level
};

FolderResult study_folder(const std::string& dir) {
  FolderResult r;
  const BatchData batch = load_batch(dir);
  r.groups = aggregate(batch);
  r.cost = batch_cost(dir);
  try {
    r.factor = sensitivity_factor(batch);
  } catch (const InputError& e) {
    r.not_one_factor = e.what();
    return r;
  }
  r.gains = gains_over_baseline(r.groups, r.factor);
  for (size_t l = 0; l < r.factor.levels.size(); ++l) {
    std::vector<Group> sub;
    for (const auto& g : r.groups)
      if (r.factor.level_index(g.key.extra) == int(l)) sub.push_back(g);
    r.per_level.push_back(evaluate_claims(sub, "eta_prime", paper_claims_declaration().stability_resamples));
  }
  return r;
}

}  // namespace

std::string study_report(const std::vector<std::string>& dirs, const std::string& out_dir, const StepDone& step) {
  if (dirs.empty()) throw InputError("study: no batch folders given");
  std::ostringstream md, factors_md;
  md << "# battswarm study: " << md_text(out_dir) << "\n\n";
  const int steps = int(dirs.size());
  md << "One batch folder per factor. For each, every method's gain over the baseline (ratio of mean η′, 95% "
        "BCa bootstrap CI) at each level and swarm size, Welch's t-test Holm-corrected across the folder's "
        "gains: ▲ significantly above 1, ▼ significantly below, no mark not detectably different. The claims "
        "are judged at each level as in a batch report (counts: for / no difference / against), with the "
        "verdict's stability: the share of "
     << paper_claims_declaration().stability_resamples
     << " seed resamples (the seeds drawn with replacement) that give the same verdict; under 0.8 it is "
        "fragile.\n\n";
  // the folders' statistics (the costly part) in parallel, then the text in the order given
  std::vector<FolderResult> results(dirs.size());
  SharedSteps shared{step, steps};
  parallel_for(dirs.size(), [&](size_t i) {
    results[i] = study_folder(dirs[i]);
    shared();
  });
  std::vector<Reach> reaches;  // points into results' gains, which no longer move
  double best = -1;
  std::string best_where;
  BatchCost total;
  double wall = 0;
  bool wall_known = true;
  std::ostringstream cost;
  cost << "| folder | runs | ok | failed | missing | robot-ticks | wall time | note |\n|---|---|---|---|---|---|---|---|\n";
  for (size_t di = 0; di < dirs.size(); ++di) {
    const std::string& dir = dirs[di];
    const FolderResult& res = results[di];
    const std::string folder = md_text(fs::path(dir).filename().string());
    // links from the study file to the folder's files
    const std::string link = md_link(fs::relative(fs::absolute(dir), fs::absolute(out_dir)).string());
    const BatchCost& c = res.cost;
    total.runs += c.runs, total.ok += c.ok, total.failed += c.failed, total.missing += c.missing, total.copied += c.copied;
    total.robot_ticks += c.robot_ticks;
    std::string note;
    if (c.merged) note = "merged from shards: provenance.json times the merge only";
    if (c.invocations > 1)
      note = "resumed: " + count_text(c.invocations, "invocation") + ", jobs.log totals " + duration(c.logged_s) +
             "; provenance.json covers the last";
    if (c.wall_s < 0 || c.merged) wall_known = false;
    else wall += c.invocations > 1 && c.logged_s >= 0 ? c.logged_s : c.wall_s;
    cost << "| " << folder << " | " << c.runs << " | " << c.ok << " | " << c.failed << " | " << c.missing << " | "
         << sci(c.robot_ticks) << " | " << duration(c.wall_s) << " | " << note << " |\n";

    factors_md << "## " << folder << "\n\n";
    if (!res.not_one_factor.empty()) {
      factors_md << "Not a one-factor batch: " << md_text(res.not_one_factor) << ".\n\n";
      continue;
    }
    const Factor& f = res.factor;
    const std::vector<Gain>& gains = res.gains;
    factors_md << "Factor: " << md_text(f.name()) << "; levels " ;
    for (size_t i = 0; i < f.levels.size(); ++i) factors_md << (i ? ", " : "") << md_text(f.levels[i]);
    factors_md << ". ";
    if (fs::exists(fs::path(dir) / "figures" / "sensitivity.png"))
      factors_md << "\n\n![" << folder << ": gain over the baseline](" << link << "/figures/sensitivity.png)\n\n";
    factors_md << "Details: [" << md_text(fs::relative(fs::absolute(dir), fs::absolute(out_dir)).string()) << "/report.md](" << link << "/report.md).\n\n";
    // gains: one row per (method, size), one column per level
    factors_md << "| method | size |";
    for (const auto& l : f.levels) factors_md << " " << md_text(f.keys[0]) << "=" << md_text(l) << " |";
    factors_md << "\n|---|---|";
    for (size_t i = 0; i < f.levels.size(); ++i) factors_md << "---|";
    factors_md << "\n";
    std::map<std::pair<std::string, long long>, std::vector<const Gain*>> rows;
    std::vector<std::pair<std::string, long long>> order;
    for (const auto& g : gains) {
      const auto key = std::make_pair(g.method, g.size);
      if (!rows.count(key)) order.push_back(key);
      rows[key].push_back(&g);
      if (g.c.ratio >= 2) reaches.push_back({f.name(), f.levels[size_t(g.level)], g.method, g.size, &g.c});
      if (std::isfinite(g.c.ratio) && g.c.ratio > best) {
        best = g.c.ratio;
        best_where = g.method + " at " + count_text(g.size, "robot") + ", " + f.keys[0] + "=" + f.levels[size_t(g.level)] +
                     " (" + folder + ")";
      }
    }
    for (const auto& key : order) {
      factors_md << "| " << md_text(key.first) << " | " << key.second << " |";
      for (size_t l = 0; l < f.levels.size(); ++l) {
        const auto it = std::find_if(rows[key].begin(), rows[key].end(), [&](const Gain* g) { return g->level == int(l); });
        factors_md << " " << (it == rows[key].end() ? std::string("–") : ratio_ci_text((*it)->c) + mark((*it)->c.direction))
                   << " |";
      }
      factors_md << "\n";
    }
    // the claims at each level
    factors_md << "\n| claim |";
    for (const auto& l : f.levels) factors_md << " " << md_text(f.keys[0]) << "=" << md_text(l) << " |";
    factors_md << "\n|---|";
    for (size_t i = 0; i < f.levels.size(); ++i) factors_md << "---|";
    factors_md << "\n";
    for (size_t k = 0; k < 4; ++k) {
      factors_md << "| " << k + 1 << " |";
      for (const auto& cl : res.per_level) factors_md << " " << verdict_cell(cl[k]) << " |";
      factors_md << "\n";
    }
    factors_md << "\n";
  }
  md << "## Where the gain reaches 2x\n\n";
  if (reaches.empty()) {
    md << "Nowhere: no method's mean η′ reaches twice the baseline's at any level and size";
    if (best > 0) md << "; the largest gain is " << f4(best) << " (" << best_where << ")";
    md << ".\n\n";
  } else {
    md << "| factor | level | size | method | gain [95% BCa CI] | CI above 2 |\n|---|---|---|---|---|---|\n";
    for (const auto& r : reaches)
      md << "| " << md_text(r.factor) << " | " << md_text(r.level) << " | " << r.size << " | " << md_text(r.method) << " | " << ratio_ci_text(*r.c)
         << " | " << (r.c->ratio_ci.low >= 2 ? "yes" : "no") << " |\n";
    md << "\n";
  }
  md << "## Cost\n\n";
  md << "- runs: " << total.runs << " (" << total.ok << " ok, " << total.failed << " failed, " << total.missing
     << " missing)" << (total.copied > 0 ? "; " + std::to_string(total.copied) + " of the ok runs were copied from "
                                            "earlier folders (--reuse), not simulated"
                                          : std::string()) << "\n";
  md << "- robot-ticks (ticks x swarm size, over the ok runs simulated here): " << sci(total.robot_ticks) << "\n";
  if (wall_known) {
    md << "- wall time (provenance.json start to end, summed over the folders; jobs.log's invocations for a "
          "resumed one): "
       << duration(wall) << (wall > 0 ? ", " + sci(total.robot_ticks / wall) + " robot-ticks/s" : std::string()) << "\n\n";
  } else {
    md << "- wall time: not recorded for every folder (see the table)\n\n";
  }
  md << cost.str() << "\n";
  md << factors_md.str();
  return md.str();
}

std::string write_study_report(const std::vector<std::string>& dirs, const std::string& out, const StepDone& step) {
  for (const auto& d : dirs)
    if (!fs::exists(fs::path(d) / "runs.csv"))
      throw InputError(d + ": not a batch folder (no runs.csv); a study is made of batch folders");
  SharedSteps shared{step, 2 * int(dirs.size())};
  // each folder's report.md is its own file: written in parallel, one folder per core
  parallel_for(dirs.size(), [&](size_t i) {
    write_report(dirs[i]);
    shared();
  });
  const std::string parent = fs::path(out).parent_path().string();
  const std::string text = study_report(dirs, parent.empty() ? "." : parent, [&](int, int) { shared(); });
  write_text_guarded(out, text, is_report_file);
  return out;
}

}  // namespace battswarm::analysis
