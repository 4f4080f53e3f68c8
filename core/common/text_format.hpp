#pragma once
// printf-style formatting of up to two numbers into a std::string (messages and reasons).

#include <cstdio>
#include <string>

namespace gv2r::core {

/// `pattern` with two double conversions (e.g. "%.2f px >= %.2f"); at most 255 characters.
inline std::string format_numbers(const char* pattern, double a, double b) {
  char text[256];
  std::snprintf(text, sizeof(text), pattern, a, b);
  return text;
}

}  // namespace gv2r::core
