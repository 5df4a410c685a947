// Confidence intervals of a share: the mean over runs of a per-run proportion (completion = r /
// resources that existed), which must stay inside [0, 1].
#pragma once

#include <string>
#include <vector>

#include "analysis/bootstrap.h"

namespace battswarm::analysis {

// The summary measures that are proportions of a run (values in [0, 1]): completion.
bool is_proportion(const std::string& measure);

// The 95 % BCa bootstrap interval of the mean of `values` (each in [0, 1]), resampling runs:
// every replicate is a mean of values in [0, 1], so the interval is inside [0, 1]. A Wilson
// interval would need independent trials, and the resources of one run are not independent.
// NaN ends with fewer than 2 values; [v, v] when all values are equal.
Interval proportion_ci(const std::vector<double>& values);

}  // namespace battswarm::analysis
