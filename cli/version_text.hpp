#pragma once
// What `wetdem --version` prints: the version, the git commit the binary was built from (with "-dirty" when
// the tree had uncommitted changes) and the compiler that built it.
#include "build_info.hpp" // generated at build time (cmake/wetdemBuildInfo.cmake)
#include "core/compiler.hpp"
#include "core/version.hpp"

#include <string>

namespace wetdem::cli {

inline std::string version_text() {
  return std::string("wetdem ") + version_string + " (commit " + build_commit + ", " + compiler_text() + ")";
}

} // namespace wetdem::cli
