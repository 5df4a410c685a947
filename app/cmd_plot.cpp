// Placeholder until the analysis commands land (owned by the analysis work).
#include <cstdio>
#include "app/commands.h"
namespace battswarm {
int cmd_plot(const Args&) { std::fprintf(stderr, "battswarm plot: not built yet\n"); return 1; }
}  // namespace battswarm
