#include "openmp_wait_policy.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <unistd.h>

namespace wetdem::cli {
namespace {

// GCC's OpenMP runtime: the variable is read at load time, so it must be in the environment of a new image.
constexpr bool runtime_reads_environment_at_load() {
#if defined(__GNUC__) &&                                                                                     \
    !defined(__clang__) // GCC builds link libgomp (model/CMakeLists.txt: OpenMP::OpenMP_CXX)
  return true;
#else
  return false;
#endif
}

} // namespace

void use_passive_openmp_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return; // the user's choice (or our re-executed image)
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 0) != 0) return;
  if (!runtime_reads_environment_at_load()) return;
  execv("/proc/self/exe", argv); // returns only on failure
  std::cerr << "wetdem: warning: could not re-execute with OMP_WAIT_POLICY=PASSIVE (" << std::strerror(errno)
            << "); running with the OpenMP runtime's default wait policy. Set OMP_WAIT_POLICY yourself to "
               "silence this.\n";
}

} // namespace wetdem::cli
