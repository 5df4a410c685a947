// The Markdown reports: a batch's statistics behind each figure, what drives eta', the
// equal-work view, the paper's claims (analysis/claims.h) and, when the batch sweeps
// swarm.fidelity, the fidelity comparison; a run folder's summary; a study over batch folders.
#pragma once

#include <string>
#include <vector>

#include "analysis/claims.h"
#include "analysis/data.h"
#include "analysis/declared.h"

namespace battswarm::analysis {

// The batch's report: its declared analyses first (the paper's claims among them when declared),
// or, with none declared, every method against the baseline; then the statistics per point.
std::string batch_report(const BatchData& batch, const std::vector<Group>& groups, const Declaration& decl = {});
// Report of one run folder: its summary; the claims need a batch.
std::string run_report(const std::string& dir);
// Writes DIR/report.md for a batch or run folder; returns its path. Throws InputError on bad input.
// The declaration is `analysis_file` when given, else DIR/batch.yaml's `analysis:` section.
std::string write_report(const std::string& dir, const std::string& analysis_file = "");
// The same report written to `out` (a path of the caller's choice) instead of DIR/report.md.
std::string write_report_to(const std::string& dir, const std::string& analysis_file, const std::string& out);

// Whether `file` is a report or study battswarm wrote (its first line is one's title): the only
// file a report's write may replace.
bool is_report_file(const std::string& file);

// The fidelity section of a batch that sweeps swarm.fidelity ("" when it does not).
std::string fidelity_section(const BatchData& batch, const std::vector<Group>& groups);

}  // namespace battswarm::analysis
