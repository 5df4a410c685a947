// Batch loading: runs.csv is read by position, since a swept key may share a summary column's name.
#include "analysis/data.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>

#include "sim/formats.h"
#include "sim/message_text.h"

namespace battswarm::analysis {

namespace fs = std::filesystem;

const std::vector<std::string>& summary_columns() { return formats::summary_columns(); }

const std::vector<std::string>& added_summary_columns() {
  static const std::vector<std::string> c = {"energy_start", "energy_charged", "equal_work_seconds",
                                             "equal_work_energy_in", "eta_prime_equal_work"};
  return c;
}

const std::vector<std::vector<std::string>>& summary_column_readings() {
  static const std::vector<std::vector<std::string>> readings = [] {
    const std::vector<std::string>& now = summary_columns();
    std::vector<std::string> before_existed, before_added;
    for (const auto& c : now) {
      if (c == "resources_existed") continue;
      before_existed.push_back(c);
      if (std::find(added_summary_columns().begin(), added_summary_columns().end(), c) == added_summary_columns().end())
        before_added.push_back(c);
    }
    return std::vector<std::vector<std::string>>{now, before_existed, before_added};
  }();
  return readings;
}

const std::vector<std::string>& equal_work_columns() {
  static const std::vector<std::string> c = {"equal_work_seconds", "equal_work_energy_in", "eta_prime_equal_work"};
  return c;
}

const std::vector<std::string>& measure_names() {
  static const std::vector<std::string> m = {
      "eta_prime",      "eta",         "resources_collected", "energy_in",          "energy_start",
      "energy_charged", "energy_used", "energy_left",         "energy_per_resource", "equal_work_seconds",
      "equal_work_energy_in", "eta_prime_equal_work", "ticks", "sim_seconds", "resources_existed",
      "completion", "robots_lost", "robots_retired", "rounds", "eta_charged", "eta_used", "eta_charged_equal_work"};
  return m;
}

int method_rank(const std::string& method) {
  static const std::vector<std::string> order = {"baseline", "well",         "ill",
                                                 "null",     "labella",      "liu",
                                                 "labella+null", "liu+null", "random_walk"};
  const auto it = std::find(order.begin(), order.end(), method);
  return it == order.end() ? int(order.size()) : int(it - order.begin());
}

bool GroupKey::operator<(const GroupKey& o) const {
  const int a = method_rank(method), b = method_rank(o.method);
  if (a != b) return a < b;
  if (method != o.method) return method < o.method;
  if (swarm_size != o.swarm_size) return swarm_size < o.swarm_size;
  return extra < o.extra;
}

std::string extras_label(const std::vector<std::string>& keys, const std::vector<std::string>& values) {
  std::string s;
  for (size_t i = 0; i < keys.size() && i < values.size(); ++i)
    s += (i ? ", " : "") + keys[i] + "=" + values[i];
  return s;
}

namespace {

bool is_method_key(const std::string& k) { return k == "method"; }
bool is_size_key(const std::string& k) { return k == "swarm.size" || k == "swarm_size"; }
bool is_seed_key(const std::string& k) { return k == "seed"; }
// summary columns the simulation writes as whole counts (%d, %lld, %llu): digits only
bool is_count(const std::string& k) {
  return k == "seed" || k == "ticks" || k == "resources_collected" || k == "robots_lost" || k == "robots_retired" ||
         k == "rounds" || k == "resources_existed";
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s;
}

// size from a swept cell of a failed or missing run: "" or not an integer gives 0 (unknown)
long long size_or_zero(const std::string& s) {
  if (s.empty()) return 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() ? v : 0;
}

}  // namespace

BatchData load_batch(const std::string& dir) {
  BatchData b;
  b.dir = dir;
  const std::string runs_path = (fs::path(dir) / "runs.csv").string();
  if (!fs::is_directory(dir)) throw InputError(dir + ": no such folder");
  if (!fs::exists(runs_path)) throw InputError(runs_path + ": no such file (not a batch folder)");
  const CsvTable t = CsvTable::read(runs_path, /*allow_duplicate_names=*/true);
  const auto& h = t.header();
  // the summary columns as written today, or as batches wrote them before columns were added
  // the manifest (if any) names the swept keys, which settles the one ambiguous header below
  const std::string man_path = (fs::path(dir) / "manifest.csv").string();
  std::optional<CsvTable> manifest;
  if (fs::exists(man_path)) manifest = CsvTable::read(man_path);
  std::set<std::string> manifest_keys;  // non-seed swept keys
  if (manifest)
    for (size_t i = 1; i < manifest->header().size(); ++i)
      if (!is_seed_key(manifest->header()[i])) manifest_keys.insert(manifest->header()[i]);
  // header: run_id,status,<swept keys>,<summary columns in formats.md order>, where a summary
  // column named like a swept key (method) may be left out, the swept column holding its value.
  // A batch that sweeps method alone writes run_id,status,method,swarm_size,...: the same header as
  // a batch that sweeps nothing, so the manifest's keys decide (without one, nothing was swept).
  std::optional<size_t> first_summary;
  bool chosen_matches = false;  // the chosen reading's swept keys are the manifest's
  std::vector<std::string> sc;
  for (const std::vector<std::string>* cols = summary_column_readings().data();
       cols != summary_column_readings().data() + summary_column_readings().size(); ++cols)
    for (size_t k = 2; h.size() >= 2 && h[0] == "run_id" && h[1] == "status" && k <= h.size(); ++k) {
      const std::vector<std::string> swept(h.begin() + 2, h.begin() + long(k));
      // a swept swarm.size stands for swarm_size too (older batches wrote both: `both`)
      const bool size_swept = std::find(swept.begin(), swept.end(), "swarm.size") != swept.end();
      std::vector<std::string> rest, both;
      for (const auto& c : *cols)
        if (std::find(swept.begin(), swept.end(), c) == swept.end()) {
          both.push_back(c);
          if (!(c == "swarm_size" && size_swept)) rest.push_back(c);
        }
      const std::vector<std::string> tail(h.begin() + long(k), h.end());
      if (tail == rest || tail == both || tail == *cols) {
        std::set<std::string> keys;
        for (const auto& key : swept)
          if (!is_seed_key(key)) keys.insert(key);
        // the first reading that fits, unless a later one matches the manifest
        const bool matches = manifest && keys == manifest_keys;
        if (!first_summary || (matches && !chosen_matches)) {
          first_summary = k;
          sc = *cols;
          chosen_matches = matches;
        }
      }
    }
  if (!first_summary)
    throw InputError(runs_path + ":1: header is not run_id,status,<swept keys>," + join(summary_columns()) +
                     " (or without resources_existed, or without its last " +
                     std::to_string(added_summary_columns().size() + 1) +
                     " columns, as older batches wrote it) (got " + message_text(join(h), 400) + ")");
  b.has_added_columns = std::find(sc.begin(), sc.end(), "energy_start") != sc.end();
  b.has_resources_existed = std::find(sc.begin(), sc.end(), "resources_existed") != sc.end();
  b.header = h;
  b.swept_keys.assign(h.begin() + 2, h.begin() + long(*first_summary));
  std::set<std::string> swept_set;
  for (const auto& k : b.swept_keys)
    if (!swept_set.insert(k).second) throw InputError(runs_path + ":1: swept key '" + message_text(k) + "' appears twice");
  // each summary column's index: its own column, or the swept column that stands for it
  std::map<std::string, size_t> summary_index;
  for (size_t c = *first_summary; c < h.size(); ++c) summary_index[h[c]] = c;
  for (size_t c = 2; c < *first_summary; ++c) {
    if (std::find(sc.begin(), sc.end(), h[c]) != sc.end()) summary_index.emplace(h[c], c);
    if (h[c] == "swarm.size") summary_index.emplace("swarm_size", c);
  }
  std::vector<size_t> extra_cols;
  long method_col = -1, size_col = -1;
  for (size_t i = 0; i < b.swept_keys.size(); ++i) {
    const std::string& k = b.swept_keys[i];
    if (is_method_key(k)) method_col = long(2 + i);
    else if (is_size_key(k)) size_col = long(2 + i);
    else if (!is_seed_key(k)) {
      b.extra_keys.push_back(k);
      extra_cols.push_back(2 + i);
    }
  }
  auto summary_col = [&](const std::string& name) { return summary_index.at(name); };
  std::set<std::string> ids;
  for (size_t r = 0; r < t.rows(); ++r) {
    RunRow row;
    row.run_id = t.str(r, 0);
    row.status = t.str(r, 1);
    if (row.run_id.empty()) throw InputError(t.where(r, 0) + ": empty run_id");
    if (!ids.insert(row.run_id).second)
      throw InputError(t.where(r, 0) + ": run_id '" + message_text(row.run_id) + "' appears twice");
    for (size_t c : extra_cols) row.extra.push_back(t.str(r, c));
    if (row.status == "ok") {
      row.method = t.str(r, summary_col("method"));
      if (row.method.empty()) throw InputError(t.where(r, summary_col("method")) + ": empty method");
      row.swarm_size = t.integer(r, summary_col("swarm_size"));
      if (row.swarm_size <= 0)
        throw InputError(t.where(r, summary_col("swarm_size")) + ": swarm size must be positive");
      // every numeric summary cell of an ok run must parse, so corrupt rows are caught here;
      // only the equal-work cells may be empty, and then all three
      const auto& ew = equal_work_columns();
      int ew_empty = 0;
      for (const auto& name : sc) {
        if (name == "method" || name == "stop_reason") continue;
        const bool is_ew = std::find(ew.begin(), ew.end(), name) != ew.end();
        std::optional<double> v;
        if (is_ew) {
          v = t.num_opt(r, summary_col(name));
          ew_empty += !v;
        } else if (is_count(name)) {
          v = double(t.id(r, summary_col(name)));
        } else {
          v = t.num(r, summary_col(name));
        }
        if (v && std::find(measure_names().begin(), measure_names().end(), name) != measure_names().end())
          row.values[name] = *v;
      }
      if (b.has_added_columns && ew_empty != 0 && ew_empty != int(ew.size()))
        throw InputError(t.where(r, summary_col(ew.front())) + ": the equal-work cells (" + join(ew) +
                         ") must be all empty (the count was never reached) or all filled");
      // a seed is a uint64 (config.seed); kept as its bit pattern, which only pairs runs by equality
      row.seed = static_cast<long long>(t.id(r, summary_col("seed")));
      if (row.values.at("resources_collected") > 0)
        row.values["energy_per_resource"] = row.values.at("energy_used") / row.values.at("resources_collected");
      // efficiency with the starting charge left out of the energy: over what was charged at the
      // nest after the start, and over what was used (E_d); absent where the denominator is 0
      if (const double u = row.values.at("energy_used"); u > 0)
        row.values["eta_used"] = row.values.at("resources_collected") / u;
      if (const auto c = row.values.find("energy_charged"); c != row.values.end() && c->second > 0)
        row.values["eta_charged"] = row.values.at("resources_collected") / c->second;
      // at equal work: the count (eta' x energy in, both up to then) over what was charged up to then
      if (const auto ew = row.values.find("equal_work_energy_in"); ew != row.values.end()) {
        const double charged = ew->second - row.values.at("energy_start");
        if (charged > 0) row.values["eta_charged_equal_work"] = row.values.at("eta_prime_equal_work") * ew->second / charged;
      }
      // the share of the task done: r over the resources that existed in this run
      if (const auto e = row.values.find("resources_existed"); e != row.values.end()) {
        if (e->second < row.values.at("resources_collected"))
          throw InputError(t.where(r, summary_col("resources_existed")) +
                           ": resources_existed is below resources_collected");
        if (e->second > 0) row.values["completion"] = row.values.at("resources_collected") / e->second;
      }
      // written before resources_existed: completion is not recorded for any run. (Filling it in
      // for the runs that collected everything would make a point's mean completion 1.)
    } else if (row.status == "failed" || row.status == "missing") {
      // `battswarm batch` lists runs that never finished as missing; neither has a summary
      row.method = method_col >= 0 ? t.str(r, size_t(method_col)) : t.str(r, summary_col("method"));
      row.swarm_size = size_or_zero(size_col >= 0 ? t.str(r, size_t(size_col))
                                                  : t.str(r, summary_col("swarm_size")));
    } else {
      throw InputError(t.where(r, 1) + ": status must be ok, failed or missing, got \"" + message_text(row.status) + "\"");
    }
    b.runs.push_back(std::move(row));
  }

  // runs in the manifest but absent from runs.csv are missing: counted, never filled
  if (manifest) {
    const CsvTable& m = *manifest;
    if (m.header().empty() || m.header()[0] != "run_id")
      throw InputError(man_path + ":1: header must start with run_id");
    std::set<std::string> a, c;
    for (const auto& k : b.swept_keys)
      if (!is_seed_key(k)) a.insert(k);
    for (size_t i = 1; i < m.header().size(); ++i)
      if (!is_seed_key(m.header()[i])) c.insert(m.header()[i]);
    if (a != c)
      throw InputError(man_path + ":1: swept keys (" + message_text(join({c.begin(), c.end()}), 200) + ") differ from " +
                       runs_path + "'s (" + message_text(join({a.begin(), a.end()}), 200) + ")");
    // every runs.csv row is a run of this manifest, with the manifest's swept values and seed:
    // a row of another batch (a stray file, a bad merge) is refused, never counted
    std::map<std::string, size_t> planned_row;
    for (size_t r = 0; r < m.rows(); ++r)
      if (!planned_row.emplace(m.str(r, 0), r).second)
        throw InputError(m.where(r, 0) + ": run_id '" + message_text(m.str(r, 0)) + "' appears twice");
    for (size_t r = 0; r < t.rows(); ++r) {
      const auto it = planned_row.find(t.str(r, 0));
      if (it == planned_row.end())
        throw InputError(t.where(r, 0) + ": run_id '" + message_text(t.str(r, 0)) + "' is not in " + man_path +
                         " (a row of another batch?)");
      const auto differs = [&](size_t c, const std::string& key, const std::string& got, const std::string& want) {
        if (got != want)
          throw InputError(t.where(r, c) + ": not what " + m.where(it->second, m.col(key)) + " plans for run '" +
                           message_text(t.str(r, 0)) + "' (got \"" + message_text(got) + "\", expected \"" +
                           message_text(want) + "\")");
      };
      for (size_t i = 0; i < b.swept_keys.size(); ++i)
        if (m.has(b.swept_keys[i])) differs(2 + i, b.swept_keys[i], t.str(r, 2 + i), m.str(it->second, m.col(b.swept_keys[i])));
      if (b.runs[r].status == "ok" && m.has("seed"))
        differs(summary_col("seed"), "seed", t.str(r, summary_col("seed")), m.str(it->second, m.col("seed")));
    }
    b.manifest_runs = int(m.rows());
    for (size_t r = 0; r < m.rows(); ++r) {
      std::map<std::string, std::string> planned;
      for (size_t c = 1; c < m.header().size(); ++c) planned[m.header()[c]] = m.str(r, c);
      b.manifest.push_back(std::move(planned));
    }
    for (size_t r = 0; r < m.rows(); ++r) {
      const std::string& id = m.str(r, 0);
      if (ids.count(id)) continue;
      RunRow row;
      row.run_id = id;
      row.status = "missing";
      if (m.has("method")) row.method = m.str(r, m.col("method"));
      if (m.has("swarm.size")) row.swarm_size = size_or_zero(m.str(r, m.col("swarm.size")));
      if (m.has("swarm_size")) row.swarm_size = size_or_zero(m.str(r, m.col("swarm_size")));
      for (const auto& k : b.extra_keys) row.extra.push_back(m.str(r, m.col(k)));
      b.runs.push_back(std::move(row));
    }
  }
  return b;
}

BatchData merge_batches(const std::vector<BatchData>& parts) {
  if (parts.empty()) throw InputError("merge: no batches given");
  BatchData out = parts[0];
  std::set<std::string> ids;
  for (const auto& r : out.runs) ids.insert(r.run_id);
  for (size_t i = 1; i < parts.size(); ++i) {
    const BatchData& p = parts[i];
    if (p.header != out.header)
      throw InputError("refusing to merge: " + (fs::path(p.dir) / "runs.csv").string() + " has columns " +
                       message_text(join(p.header), 400) + " but " + (fs::path(out.dir) / "runs.csv").string() +
                       " has " + message_text(join(out.header), 400));
    for (const auto& r : p.runs) {
      if (!ids.insert(r.run_id).second)
        throw InputError("refusing to merge: run_id '" + message_text(r.run_id) + "' is in both " + out.dir + " and " + p.dir);
      out.runs.push_back(r);
    }
    out.manifest.insert(out.manifest.end(), p.manifest.begin(), p.manifest.end());
    out.manifest_runs = (out.manifest_runs < 0 || p.manifest_runs < 0) ? -1 : out.manifest_runs + p.manifest_runs;
  }
  return out;
}

std::vector<Group> aggregate(const BatchData& batch) {
  std::map<GroupKey, Group> groups;
  for (const RunRow& r : batch.runs) {
    const GroupKey key{r.method, r.swarm_size, r.extra};
    Group& g = groups[key];
    g.key = key;
    if (r.status == "ok") {
      ++g.n_ok;
      for (const auto& [name, v] : r.values) {
        g.samples[name].values.push_back(v);
        g.samples[name].seeds.push_back(r.seed);
      }
    } else if (r.status == "failed") {
      ++g.n_failed;
    } else {
      ++g.n_missing;
    }
  }
  std::vector<Group> out;
  for (auto& [key, g] : groups) {
    for (const auto& m : measure_names()) {
      g.samples[m];  // every measure has a (possibly empty) sample
      g.stats[m] = describe(g.samples[m].values);
    }
    out.push_back(std::move(g));
  }
  return out;  // std::map already orders by GroupKey::operator<
}

}  // namespace battswarm::analysis
