// LeakSanitizer suppressions for third-party libraries that keep allocations until exit by design
// (fontconfig's cache; OSMesa's per-context state). Include once per executable; the hook is
// read only when the program runs under LeakSanitizer (BATTSWARM_SANITIZE=ON).
#pragma once

extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\nleak:libOSMesa.so\n";
}
