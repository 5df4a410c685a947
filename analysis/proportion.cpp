// Proportions' intervals: the project's BCa bootstrap (analysis/bootstrap.h) of the mean over runs.
#include "analysis/proportion.h"

#include <numeric>

namespace battswarm::analysis {

bool is_proportion(const std::string& measure) { return measure == "completion"; }

Interval proportion_ci(const std::vector<double>& values) {
  const auto mean = [](const Samples& s) {
    return std::accumulate(s[0].begin(), s[0].end(), 0.0) / double(s[0].size());
  };
  return bootstrap_bca({values}, mean);
}

}  // namespace battswarm::analysis
