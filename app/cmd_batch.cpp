// Placeholder until the batch commands land (owned by the batch work).
#include <cstdio>
#include "app/commands.h"
namespace battswarm {
int cmd_batch(const Args&) { std::fprintf(stderr, "battswarm batch: not built yet\n"); return 1; }
int cmd_merge(const Args&) { std::fprintf(stderr, "battswarm merge: not built yet\n"); return 1; }
int cmd_slurm(const Args&) { std::fprintf(stderr, "battswarm slurm: not built yet\n"); return 1; }
int cmd_check(const Args&) { std::fprintf(stderr, "battswarm check: not built yet\n"); return 1; }
int cmd_show(const Args&) { std::fprintf(stderr, "battswarm show: not built yet\n"); return 1; }
}  // namespace battswarm
