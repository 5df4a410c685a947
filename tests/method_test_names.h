// GoogleTest parameter names for method names: "labella+null" -> "labella_null".
#pragma once

#include <string>

namespace battswarm {

inline std::string method_test_name(std::string method) {
  for (char& c : method)
    if (c == '+') c = '_';
  return method;
}

}  // namespace battswarm
