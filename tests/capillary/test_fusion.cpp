// Fusion detection (Wang & Li 2015, section 2.3) on hand-built configurations whose answers follow from
// geometry.
#include "capillary/fusion.hpp"
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"
#include "fusion_configurations.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <omp.h>
#include <random>

using namespace wetdem::capillary;
using std::numbers::pi;
using testing::cubic_star;
using testing::deg;

TEST_CASE("simple cubic star: caps meet at 45 deg, the opposite bridge at 90 deg", "[capillary][fusion]") {
  for (int m : fusion_numbers(7, cubic_star(44.9 * deg)))
    CHECK(m == 0);
  for (int m : fusion_numbers(7, cubic_star(45.1 * deg)))
    CHECK(m == 4); // 4 perpendicular bridges on particle 0
  for (int m : fusion_numbers(7, cubic_star(90.1 * deg)))
    CHECK(m == 5);
  // Caps that exactly touch count ("contacting or overlapped"): acos(0) = pi/2 = 2 * (pi/4) in floating
  // point.
  for (int m : fusion_numbers(7, cubic_star(pi / 4.0)))
    CHECK(m == 4);
}

TEST_CASE("unequal radii: each particle's own filling angle decides", "[capillary][fusion]") {
  // Large particle P = 0 carries two bridges to small particles Q1 = 1, Q2 = 2, 60 deg apart as seen from P.
  // On P the caps are small (delta_P), on the small spheres large (delta_Q = 50 deg). Bridge b is stored with
  // P as its j end, so the end bookkeeping is exercised too.
  const Eigen::Vector3d u1(1, 0, 0), u2(std::cos(60 * deg), std::sin(60 * deg), 0);
  const auto triplet = [&](double delta_p) {
    BridgeEnds b;
    b.push_back(0, 1, u1, delta_p, 50 * deg);  // a: i = P, j = Q1
    b.push_back(2, 0, -u2, 50 * deg, delta_p); // b: i = Q2, j = P, normal from Q2 towards P
    return fusion_numbers(3, b);
  };
  // 2 x 20 = 40 < 60: no fusion, although the angles on the small spheres (50 + 50 or 20 + 50) exceed 60 deg,
  // which is what an implementation choosing the angle by interaction order rather than by particle would
  // use.
  CHECK(triplet(20 * deg) == std::vector<int>{0, 0});
  CHECK(triplet(31 * deg) == std::vector<int>{1, 1}); // 62 > 60
}

TEST_CASE("fusion numbers count both ends", "[capillary][fusion]") {
  // A chain 1 - 0 - 2 - 3: bridge 0-2 along +x; at particle 0 the bridge to 1 leaves 30 deg from +x, at
  // particle 2 the bridge to 3 leaves 30 deg from -x. With 20 deg caps (40 > 30) the middle bridge fuses at
  // both of its ends: m = 1 + 1; the outer ones once each.
  BridgeEnds b;
  b.push_back(0, 2, Eigen::Vector3d(1, 0, 0), 20 * deg, 20 * deg);
  b.push_back(0, 1, Eigen::Vector3d(std::cos(30 * deg), std::sin(30 * deg), 0), 20 * deg, 20 * deg);
  b.push_back(2, 3, Eigen::Vector3d(std::cos(150 * deg), std::sin(150 * deg), 0), 20 * deg, 20 * deg);
  const std::vector<int> m = fusion_numbers(4, b);
  CHECK(m == std::vector<int>{2, 1, 1});
  CHECK(mean_fusion_number(m) == Approx(4.0 / 3.0));
  // Caps of 14 deg (28 < 30) do not meet.
  for (std::size_t k = 0; k < b.size(); ++k)
    b.angle_i[k] = b.angle_j[k] = 14 * deg;
  CHECK(fusion_numbers(4, b) == std::vector<int>{0, 0, 0});
}

TEST_CASE("fusion numbers do not depend on the thread count", "[capillary][fusion]") {
  std::mt19937_64 rng(20150201);
  std::uniform_real_distribution<double> u(-1.0, 1.0), a(0.0, 0.8);
  std::uniform_int_distribution<int> p(0, 199);
  BridgeEnds b;
  while (b.size() < 2000) {
    const int i = p(rng), j = p(rng);
    if (i == j) continue;
    // Named draws in GCC's order (last argument first): argument evaluation order is unspecified (issue #21).
    const double a2 = a(rng), a1 = a(rng), z = u(rng), y = u(rng), x = u(rng);
    b.push_back(i, j, Eigen::Vector3d(x, y, z).normalized(), a1, a2);
  }
  wetdem::dem::parallel_min_items() = 0; // every loop parallel, however small
  omp_set_num_threads(1);
  const auto one = fusion_numbers(200, b);
  omp_set_num_threads(2);
  const auto two = fusion_numbers(200, b);
  omp_set_num_threads(omp_get_num_procs());
  wetdem::dem::parallel_min_items() = 4096;
  CHECK(one == two);
  CHECK(mean_fusion_number(one) > 0.0);
}

TEST_CASE("fusion variants change the force as stated", "[capillary][fusion]") {
  CHECK(fused_force(FusionVariant::none, 2.0, 5) == 2.0);
  CHECK(fused_force(FusionVariant::binary, 2.0, 0) == 2.0);
  CHECK(fused_force(FusionVariant::binary, 2.0, 1) == 0.0);
  CHECK(fused_force(FusionVariant::reduce, 2.0, 3) == 0.5); // eq. (6): F / (1 + m)
  CHECK(fused_force(FusionVariant::paper, 9.0, 8) == 1.0);
  CHECK(parse_fusion_variant("paper") == FusionVariant::paper);
  CHECK_THROWS_WITH(parse_fusion_variant("jiang"), Catch::Contains("none, binary, reduce, paper"));
  BridgeEnds bad;
  bad.push_back(0, 3, Eigen::Vector3d(1, 0, 0), 0.1, 0.1);
  CHECK_THROWS_AS(fusion_numbers(2, bad), wetdem::InputError);
  // A sphere bridged to its own periodic image (1 x 1 x 1 simple cubic cell): three bridges, each with both
  // ends on particle 0; at 46 deg each end meets the 4 perpendicular ends of the other two bridges.
  BridgeEnds self;
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)})
    self.push_back(0, 0, d, 46 * deg, 46 * deg);
  CHECK(fusion_numbers(1, self) == std::vector<int>{8, 8, 8});
}

TEST_CASE("the cosine form of the cap test agrees with the exact acos form", "[capillary][fusion]") {
  // Reference: the literal criterion acos(u_a . u_c) <= delta_a + delta_c evaluated pair by pair, on random
  // stars of bridges around one particle; agreement is required for every pair whose margin exceeds 1e-12 rad
  // (closer to the boundary either form may round either way).
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0), a(0.0, 1.6);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    BridgeEnds b;
    for (int k = 0; k < 8; ++k) {
      // Named draws in GCC's order (last argument first): argument evaluation order is unspecified (issue
      // #21).
      const double a1 = a(rng), z = u(rng), y = u(rng), x = u(rng);
      b.push_back(0, k + 1, Eigen::Vector3d(x, y, z).normalized(), a1, 0.1);
    }
    std::vector<int> expected(b.size(), 0);
    bool ambiguous = false;
    for (std::size_t x = 0; x < b.size(); ++x)
      for (std::size_t y = x + 1; y < b.size(); ++y) {
        const double margin =
            b.angle_i[x] + b.angle_i[y] - std::acos(std::clamp(b.normal[x].dot(b.normal[y]), -1.0, 1.0));
        if (std::abs(margin) < 1e-12) ambiguous = true;
        if (margin >= 0.0) {
          ++expected[x];
          ++expected[y];
        }
      }
    if (ambiguous) continue;
    CHECK(fusion_numbers(9, b) == expected);
    ++checked;
  }
  CHECK(checked > 250);
}
