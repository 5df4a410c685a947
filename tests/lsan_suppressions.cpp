// LeakSanitizer: allocations that third-party libraries keep until exit by design (fontconfig's
// cache; OSMesa's per-context state after OSMesaMakeCurrent). Only read under BATTSWARM_SANITIZE.
#include "app/lsan_suppressions.h"
