#pragma once
// What `wetdem --version` prints: the version, the git commit the binary was built from (with "-dirty" when
// the tree had uncommitted changes) and the compiler that built it.
#include "build_info.hpp" // generated at build time (cmake/wetdemBuildInfo.cmake)
#include "core/version.hpp"

#include <string>

namespace wetdem::cli {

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

inline std::string version_text() {
  return std::string("wetdem ") + version_string + " (commit " + build_commit + ", " + compiler_text() + ")";
}

} // namespace wetdem::cli
