#include "toolchain.hpp"

namespace wetdem::verification {

#define WETDEM_STR2(x) #x
#define WETDEM_STR(x) WETDEM_STR2(x)

std::string build_toolchain() {
#if defined(__clang__)
  return "Clang " WETDEM_STR(__clang_major__) "." WETDEM_STR(__clang_minor__) "." WETDEM_STR(__clang_patchlevel__);
#elif defined(__GNUC__)
  return "GCC " WETDEM_STR(__GNUC__) "." WETDEM_STR(__GNUC_MINOR__) "." WETDEM_STR(__GNUC_PATCHLEVEL__);
#else
  return "unknown compiler";
#endif
}

std::string build_type() {
#ifdef WETDEM_BUILD_TYPE
  return WETDEM_BUILD_TYPE;
#else
  return "";
#endif
}

ToolchainMatch match_toolchain(const std::string& recorded_toolchain, const std::string& recorded_build) {
  ToolchainMatch m;
  m.matches = recorded_toolchain == build_toolchain() && recorded_build == build_type();
  if (!m.matches)
    m.reason = "recorded with " + (recorded_toolchain.empty() ? std::string("an unstated toolchain") : recorded_toolchain) +
               " (" + (recorded_build.empty() ? std::string("unstated build") : recorded_build) + "), this build is " +
               build_toolchain() + " (" + build_type() + ")";
  return m;
}

} // namespace wetdem::verification
