// One-factor sensitivity: every method's gain over the baseline (ratio of mean eta', BCa 95% CI,
// Welch) at each level of the batch's one factor and each swarm size, for the sensitivity
// figure and the study report.
#pragma once

#include <string>
#include <vector>

#include "analysis/compare.h"
#include "analysis/factors.h"

namespace battswarm::analysis {

// The one factor a sensitivity figure is drawn over; throws InputError naming the folder when the
// batch sweeps no factor, or more than one, besides method and swarm size.
Factor sensitivity_factor(const BatchData& batch);

struct Gain {
  std::string method;
  long long size = 0;
  int level = 0;                         // index into Factor::levels
  const Group *point = nullptr, *baseline = nullptr;
  Comparison c;                          // point against the baseline at the same level and size
};

// Every method but the baseline, at every (level, size) where both ran, as one Holm family;
// in method order, then level, then size.
std::vector<Gain> gains_over_baseline(const std::vector<Group>& groups, const Factor& factor,
                                      const std::string& measure = "eta_prime");

}  // namespace battswarm::analysis
