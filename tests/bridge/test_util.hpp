#pragma once
// Shared by the bridge tests (and the capillary tests' table law).
#include "bridge/table.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <mutex>

namespace wetdem::bridge::test {
// |a - b| / |b| (b != 0 in every use: the references are physical, positive quantities).
inline double rel(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

// Volume, force, both filling angles and the rupture gap of `got` within `tolerance` (relative) of `want`
// (BridgeState or ScaledState; the neck radius, which the table does not store, is checked apart).
template <class State> void check_close(const State& got, const State& want, double tolerance) {
  CHECK(rel(got.volume, want.volume) <= tolerance);
  CHECK(rel(got.force, want.force) <= tolerance);
  CHECK(rel(got.filling_angle_1, want.filling_angle_1) <= tolerance);
  CHECK(rel(got.filling_angle_2, want.filling_angle_2) <= tolerance);
  CHECK(rel(got.rupture_gap, want.rupture_gap) <= tolerance);
}

// A small table over ratio 1-3, r Su / gamma suction_min-100, theta_c = 0.3: generated in well under a
// second, once per suction_min and test program (the bridge tests use 1, the capillary tests 0.1).
inline const BridgeTable& small_table(double suction_min = 1.0) {
  static std::mutex guard;
  static std::map<double, BridgeTable> tables; // std::map: references stay valid as tables are added
  const std::lock_guard<std::mutex> lock(guard);
  auto it = tables.find(suction_min);
  if (it == tables.end()) {
    const BridgeTableGrid g{.ratio_max = 3.0,
                            .ratio_nodes = 10,
                            .suction_min = suction_min,
                            .suction_max = 100.0,
                            .suction_nodes = 33,
                            .gap_nodes = 33,
                            .contact_angle = 0.3};
    it = tables.emplace(suction_min, generate_bridge_table(g)).first;
  }
  return it->second;
}
} // namespace wetdem::bridge::test
