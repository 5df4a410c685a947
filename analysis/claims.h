// The paper's four claims (spec "What the figures are"), each judged by a family of pairwise
// comparisons: Holm-corrected Welch tests decide, Mann-Whitney U and paired Wilcoxon are
// reported beside them (docs/analysis.md, "The verdict rule").
#pragma once

#include <string>
#include <vector>

#include "analysis/compare.h"
#include "analysis/data.h"
#include "analysis/declared.h"

namespace battswarm::analysis {


struct Claim {
  int id = 0;
  std::string statement;
  Verdict verdict = Verdict::CannotJudge;
  std::string reason;    // one line: the counts behind the verdict
  std::string evidence;  // Markdown table of the comparisons
  std::vector<Comparison> comparisons;  // the claim's family, Holm-corrected together
  Tally counts;          // comparisons (claims 1, 4) or sizes (claims 2, 3) in the three groups
  // comparisons (claims 1, 4) or sizes (claims 2, 3) that could not be made: the methods ran at
  // that size, but a side has no value of the measure (at equal work: no run reached the count)
  std::vector<std::string> untestable;
  double stability = -1;  // share of seed resamples with the same verdict (-1: not computed)
  int stability_resamples = 0;
};

// The four claims on `measure` (eta_prime; eta_prime_equal_work for the equal-work view), over
// groups that share one combination of the other swept keys:
// 1 every adaptive variant (well, ill, null) beats the baseline at each size: holds when every
//   comparison is significantly for;
// 2 null is the best adaptive variant at most sizes: null significantly above both others at
//   more than half of the sizes where all three ran;
// 3 the gain g(s) of the best variant (by mean) over the baseline shrinks with size but stays
//   2-3x: at every size g is significantly above 2 (Welch of best against 2 x baseline) and not
//   significantly above 3, and the least-squares slope of g against log2 s has a BCa 95% CI
//   below 0;
// 4 labella+null beats labella and liu+null beats liu at each size where both ran: every
//   comparison significantly for.
// They are the entries of the shipped declaration configs/analyses/paper_claims.yaml, judged by
// analysis/declared.h. A claim missing a method it needs is "cannot be judged"; its comparisons are still made.
// A claim that would hold on the comparisons it could make but has untestable ones (listed in
// its reason) is "cannot be judged" too; one that fails on the tested ones does not hold.
// A claim record from a judgement of a paper_claims entry.
Claim claim_of(const Judgement& j);

// With `stability_resamples` > 0 each claim also gets its stability under the seed bootstrap
// (analysis/declared.h `evaluate`).
std::vector<Claim> evaluate_claims(const std::vector<Group>& groups, const std::string& measure = "eta_prime",
                                   int stability_resamples = 0);

}  // namespace battswarm::analysis
