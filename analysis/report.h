// The Markdown report: per-point statistics behind each figure, run counts, and the paper's
// claims (spec "What the figures are") judged on the measured numbers.
#pragma once

#include <string>
#include <vector>

#include "analysis/data.h"

namespace battswarm::analysis {

enum class Verdict { Holds, DoesNotHold, CannotJudge };
const char* verdict_name(Verdict v);  // "holds", "does not hold", "cannot be judged"

struct Claim {
  int id = 0;
  std::string statement;
  Verdict verdict = Verdict::CannotJudge;
  std::string reason;    // one line: why this verdict
  std::string evidence;  // Markdown table of the numbers compared
};

// The four claims, judged on mean eta' per point, over groups that share one extras combination:
// 1 every adaptive variant (well, ill, null) beats the baseline at each size;
// 2 null is the best adaptive variant at more than half of the sizes where all three ran;
// 3 the gain g(s) = max over variants of eta'(v, s) / eta'(baseline, s) shrinks with size
//   (least-squares slope of g against log2 s below 0), never falls below 2, and lies in [2, 3]
//   at the largest size;
// 4 labella+null beats labella and liu+null beats liu at each size where both ran.
// A claim whose methods are absent is "cannot be judged"; its numbers are still shown.
std::vector<Claim> evaluate_claims(const std::vector<Group>& groups);

std::string batch_report(const BatchData& batch, const std::vector<Group>& groups);
// Report of one run folder: its summary; the claims need a batch.
std::string run_report(const std::string& dir);
// Writes DIR/report.md for a batch or run folder; returns its path. Throws InputError on bad input.
std::string write_report(const std::string& dir);

}  // namespace battswarm::analysis
