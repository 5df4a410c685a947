// The paper's claims: the shipped declaration paper_claims.yaml judged by analysis/declared.h,
// read back as the four Claim records the study and fidelity sections tabulate.
#include "analysis/claims.h"

namespace battswarm::analysis {

Claim claim_of(const Judgement& j) {
  Claim c;
  c.id = j.claim;
  c.statement = j.statement;
  c.verdict = j.claim_verdict;
  c.reason = j.reason;
  c.evidence = j.evidence;
  c.comparisons = j.comparisons;
  c.counts = j.counts;
  c.untestable = j.untestable;
  c.stability = j.stability;
  c.stability_resamples = j.stability_resamples;
  return c;
}

std::vector<Claim> evaluate_claims(const std::vector<Group>& groups, const std::string& measure,
                                   int stability_resamples) {
  // the other swept keys split the claims; here the groups share one combination of them
  BatchData keys;
  if (!groups.empty())
    for (size_t i = 0; i < groups[0].key.extra.size(); ++i) keys.extra_keys.push_back("key" + std::to_string(i));
  EvalOptions o;
  o.measure = measure;
  o.stability_resamples = stability_resamples;
  std::vector<Claim> out;
  for (const Judgement& j : evaluate(paper_claims_declaration(), keys, groups, o))
    if (j.claim > 0 && out.size() < 4) out.push_back(claim_of(j));
  return out;
}

}  // namespace battswarm::analysis
