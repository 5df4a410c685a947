// Factor detection: keys whose values pair one to one are a zip; a full grid never pairs keys
// with two or more values each, since it holds every combination.
#include "analysis/factors.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

namespace battswarm::analysis {

namespace {

bool is_number(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

std::string Factor::name() const {
  if (keys.size() == 1) return keys[0];
  std::string s = keys[0] + " (zip: ";
  for (size_t i = 0; i < keys.size(); ++i) s += (i ? ", " : "") + keys[i];
  return s + ")";
}

int Factor::level_index(const std::vector<std::string>& extra) const {
  const auto it = std::find(levels.begin(), levels.end(), level_of(extra));
  return it == levels.end() ? -1 : int(it - levels.begin());
}

std::vector<Factor> batch_factors(const BatchData& batch) {
  const size_t k = batch.extra_keys.size();
  // every planned run's values of the extra keys
  std::vector<std::vector<std::string>> rows;
  if (!batch.manifest.empty()) {
    for (const auto& m : batch.manifest) {
      std::vector<std::string> row;
      for (const auto& key : batch.extra_keys) row.push_back(m.count(key) ? m.at(key) : "");
      rows.push_back(std::move(row));
    }
  } else {
    for (const auto& r : batch.runs) rows.push_back(r.extra);
  }
  auto distinct = [&](const std::vector<size_t>& cols) {
    std::set<std::vector<std::string>> seen;
    for (const auto& row : rows) {
      std::vector<std::string> v;
      for (size_t c : cols) v.push_back(row[c]);
      seen.insert(v);
    }
    return seen.size();
  };
  std::vector<Factor> out;
  std::vector<bool> used(k, false);
  for (size_t i = 0; i < k; ++i) {
    if (used[i] || distinct({i}) < 2) continue;  // a key with one value is a constant
    Factor f;
    f.keys.push_back(batch.extra_keys[i]);
    f.columns.push_back(i);
    used[i] = true;
    for (size_t j = i + 1; j < k; ++j)
      if (!used[j] && distinct({j}) == distinct({i}) && distinct({i, j}) == distinct({i})) {
        f.keys.push_back(batch.extra_keys[j]);
        f.columns.push_back(j);
        used[j] = true;
      }
    for (const auto& row : rows)
      if (std::find(f.levels.begin(), f.levels.end(), row[i]) == f.levels.end()) f.levels.push_back(row[i]);
    f.numeric = std::all_of(f.levels.begin(), f.levels.end(), is_number);
    if (f.numeric)
      std::stable_sort(f.levels.begin(), f.levels.end(),
                       [](const std::string& a, const std::string& b) { return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr); });
    out.push_back(std::move(f));
  }
  return out;
}

std::string factor_names(const std::vector<Factor>& factors) {
  std::string s;
  for (const auto& f : factors) s += (s.empty() ? "" : "; ") + f.name();
  return s;
}

}  // namespace battswarm::analysis
