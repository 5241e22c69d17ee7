#pragma once
// Bitwise comparison of two runs' particles, for the thread-count tests (1 and 2 threads must agree to the
// bit, not to round-off).
#include "dem/particles.hpp"

namespace wetdem::dem::testing {

// Every position, velocity and radius identical (==, not approximately).
inline bool same_particles(const Particles& a, const Particles& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a.position[i] == b.position[i] && a.velocity[i] == b.velocity[i] && a.radius[i] == b.radius[i]))
      return false;
  return true;
}

} // namespace wetdem::dem::testing
