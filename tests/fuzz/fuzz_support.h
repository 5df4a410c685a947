// What the fuzz targets share: the check every one makes besides "no crash, no hang, no
// sanitizer report" (bad input is an error whose message is one line starting with a place),
// and a scratch folder for the readers that take paths.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/message_text.h"

namespace battswarm::fuzz {

// Aborts (a libFuzzer finding) unless `message` is one line of valid UTF-8 starting with one
// of `places`.
inline void expect_located(const std::string& message, std::initializer_list<const char*> places) {
  bool placed = false;
  for (const char* p : places) placed = placed || message.rfind(p, 0) == 0;
  bool utf8 = true;
  for (size_t i = 0; utf8 && i < message.size();) {
    uint32_t cp = 0;
    const size_t n = utf8_sequence(message, i, &cp);
    utf8 = n > 0 && cp != 0x85 && cp != 0x2028 && cp != 0x2029;
    i += n;
  }
  if (placed && utf8 && message.find('\n') == std::string::npos && message.find('\r') == std::string::npos) return;
  std::fprintf(stderr, "fuzz: an error message that is not one located line: %s\n", message.c_str());
  std::abort();
}

// A fresh folder for this fuzzer process, removed when it exits.
inline const std::filesystem::path& scratch_dir(const std::string& tag) {
  static const std::filesystem::path dir = [&] {
    const auto d = std::filesystem::temp_directory_path() / ("battswarm-fuzz-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_dir(""), ec);
    });
    return d;
  }();
  return dir;
}

}  // namespace battswarm::fuzz
