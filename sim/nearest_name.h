// "Did you mean": the candidate nearest to a misspelt name, for the one-line errors of the config
// loader and the command line. Header-only and dependency-free, like message_text.h.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace battswarm {

// Edits (insert, delete, replace, swap two neighbours) that turn a into b: "rnu" -> "run" is one.
inline size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The candidate nearest to `name`, or "" when none is close: at most a third of the name's
// letters differ (at least one edit allowed). Names of 200 bytes or more get no suggestion (the
// table would be large, and such a name is no typo). Ties go to the first candidate.
inline std::string nearest_name(const std::string& name, const std::vector<std::string>& candidates) {
  if (name.size() >= 200) return "";
  std::string best;
  size_t best_d = std::max<size_t>(1, name.size() / 3) + 1;
  for (const auto& c : candidates) {
    if (c == name || c.size() >= 200) continue;
    if (const size_t d = edit_distance(name, c); d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

// " (did you mean X?)", or "" when nothing is near.
inline std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const std::string n = nearest_name(name, candidates);
  return n.empty() ? "" : "; did you mean " + n + "?";
}

}  // namespace battswarm
