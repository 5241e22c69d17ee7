#pragma once
// The compiler that built the including translation unit, as `wetdem --version` and the Python module say it.
#include <string>

namespace wetdem {

inline std::string compiler_text() {
#if defined(__clang__)
  std::string v = "clang " __clang_version__; // ends in a blank
  while (!v.empty() && v.back() == ' ')
    v.pop_back();
  return v;
#elif defined(__GNUC__)
  return "gcc " __VERSION__;
#else
  return "unknown compiler";
#endif
}

} // namespace wetdem
