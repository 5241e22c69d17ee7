#pragma once
// Hand-built bridge configurations for the fusion tests, whose answers follow from geometry.
#include "capillary/fusion.hpp"

#include <Eigen/Core>
#include <numbers>

namespace wetdem::capillary::testing {

inline constexpr double deg = std::numbers::pi / 180.0;

// Particle 0 at the centre with the six simple cubic neighbours 1..6; every filling angle delta.
inline BridgeEnds cubic_star(double delta) {
  BridgeEnds b;
  const Eigen::Vector3d dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int k = 0; k < 6; ++k)
    b.push_back(0, k + 1, dirs[k], delta, delta);
  return b;
}

} // namespace wetdem::capillary::testing
