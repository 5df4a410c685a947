// What a run costs, worst case, in seconds of one core: the model behind a Slurm task's --time
// (app/slurm_script.h) and the order in which a batch starts its runs (longest first).
#pragma once

#include <vector>

#include "app/batch_spec.h"
#include "sim/config.h"

namespace battswarm {

// s of one core, worst case: the run goes to its time limit (ticks x robots at its fidelity's
// robot-ticks/s), plus its video frames and a fixed per-run overhead.
double worst_case_run_seconds(const RunConfig& config);

// Sorts runs by worst-case cost, the longest first, equal costs in their given (manifest) order:
// on N workers a long run started last keeps one busy while the others idle (the LPT rule).
// What a batch writes does not depend on the order its runs ran in.
void order_longest_first(std::vector<const BatchRun*>& runs);

}  // namespace battswarm
