// LeakSanitizer suppressions for third-party libraries that keep allocations until exit by design
// (fontconfig's cache; OSMesa's per-context state). Include once per executable; the hook is
// read only when the program runs under LeakSanitizer (BATTSWARM_SANITIZE=ON).
#pragma once

extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\nleak:libOSMesa.so\n";
}

// No "Suppressions used" table at exit: those leaks are expected, and the table would add lines
// to a command's output (a failed run's one-line error).
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
