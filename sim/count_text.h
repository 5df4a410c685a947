// Counts in messages and reports with their noun in the right number: "1 run", "2 runs".
#pragma once

#include <string>

namespace battswarm {

// `n` and its noun: `one` for 1, else `many` (default: `one` + "s"); "1 series", "2 series"
// need `many` given.
inline std::string count_text(long long n, const std::string& one, const std::string& many = "") {
  return std::to_string(n) + " " + (n == 1 || n == -1 ? one : many.empty() ? one + "s" : many);
}

// A plural noun ("comparisons") in the number `n` takes: its singular drops the last "s".
inline std::string count_of(long long n, const std::string& plural) {
  const bool one = (n == 1 || n == -1) && plural.size() > 1 && plural.back() == 's' && !plural.ends_with("series");
  return std::to_string(n) + " " + (one ? plural.substr(0, plural.size() - 1) : plural);
}

}  // namespace battswarm
