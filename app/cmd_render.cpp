// Placeholder until the render command lands (owned by the render work).
#include <cstdio>
#include "app/commands.h"
namespace battswarm {
int cmd_render(const Args&) { std::fprintf(stderr, "battswarm render: not built yet\n"); return 1; }
}  // namespace battswarm
