#pragma once
// The toolchain this build was made with, as the bitwise goldens record it (`# toolchain:` and `# build:`
// lines). A random packing's golden run is exact only on the toolchain that recorded it: the radius
// expansion amplifies a last-bit difference (another compiler, libm or code generation) chaotically
// (issue #14), so a bitwise comparison runs only where both lines match and is skipped elsewhere.
#include <string>

namespace wetdem::verification {

std::string build_toolchain(); // "GCC 12.2.0", "Clang 14.0.6"
std::string build_type();      // CMAKE_BUILD_TYPE: "Release"

struct ToolchainMatch {
  bool matches = false;
  std::string reason; // when not: "recorded with GCC 12.2.0 (Release), this build is Clang 14.0.6 (Release)"
};
// Compares a reference's recorded toolchain and build with this build's.
ToolchainMatch match_toolchain(const std::string& recorded_toolchain, const std::string& recorded_build);

} // namespace wetdem::verification
