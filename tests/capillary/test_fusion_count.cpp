// Verification of the fusion count's kernels (fusion.cpp: the gathered lane blocks, each unordered pair once,
// AVX-512 or portable) against the literal criterion, pair by pair. Reference: for every ordered pair of ends
// of different bridges on a particle, the caps meet iff acos(u_a . u_c) <= da + dc, or da + dc >= pi (Wang &
// Li 2015, section 2.3; fusion_caps.hpp), u the branch vector seen from the particle (the j end reversed),
// u_a . u_c summed in the order x, y, z, the angles fusion_test_angle's. Tolerance: none -- the counts are
// integers and must be equal, also for caps exactly at the boundary (the count decides those by the same acos
// form; away from its 1e-12 band the cosine form's sign is the true one, error <= 1e-14).
#include "capillary/fusion.hpp"
#include "capillary/fusion_caps.hpp"
#include "dem/deterministic_sum.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <omp.h>
#include <random>

using namespace wetdem::capillary;
using std::numbers::pi;

namespace {
// u_a . u_c of two ends on a particle, as the count forms it.
double end_dot(const BridgeEnds& b, std::size_t ka, bool ja, std::size_t kc, bool jc) {
  const double sa = ja ? -1.0 : 1.0, sc = jc ? -1.0 : 1.0;
  return sa * b.normal[ka].x() * (sc * b.normal[kc].x()) + sa * b.normal[ka].y() * (sc * b.normal[kc].y()) +
         sa * b.normal[ka].z() * (sc * b.normal[kc].z());
}

bool caps_meet_literally(double dot, double da, double dc) {
  return da + dc >= pi || std::acos(std::clamp(dot, -1.0, 1.0)) <= da + dc;
}

// The reference: every pair of ends of different bridges on the same particle, one by one.
std::vector<int> literal_fusion_numbers(const BridgeEnds& b, FusionAngleRule rule) {
  std::vector<int> m(b.size(), 0);
  for (std::size_t ka = 0; ka < b.size(); ++ka)
    for (bool ja : {false, true})
      for (std::size_t kc = 0; kc < b.size(); ++kc)
        for (bool jc : {false, true}) {
          const int pa = ja ? b.j[ka] : b.i[ka], pc = jc ? b.j[kc] : b.i[kc];
          if (pa != pc || ka == kc) continue;
          m[ka] += caps_meet_literally(end_dot(b, ka, ja, kc, jc), fusion_test_angle(b, ka, ja, rule),
                                       fusion_test_angle(b, kc, jc, rule));
        }
  return m;
}

// Random bridges among particles [0, used) of `particles` (the rest hold none): directions random or along
// lattice axes and diagonals (exact dot products 0, +-1, +-1/2), filling angles random in [0, 1.7] (beyond
// pi/2 too) or exactly 0, pi/4 or pi/2, 1 in 20 a sphere's bridge to its own image, 1 in 10 a hub particle
// (more than 16 ends: several lane blocks); then pairs of caps set exactly touching in the acos form.
BridgeEnds random_ends(std::mt19937_64& rng, int used, std::size_t count) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), angle(0.0, 1.7);
  std::uniform_int_distribution<int> particle(0, used - 1), pick(0, 19);
  const Eigen::Vector3d axes[] = {{1, 0, 0},
                                  {0, -1, 0},
                                  {0, 0, 1},
                                  Eigen::Vector3d(1, 1, 0).normalized(),
                                  Eigen::Vector3d(-1, 0, 1).normalized()};
  BridgeEnds b;
  while (b.size() < count) {
    // Named draws (argument evaluation order is unspecified, issue #21).
    const int kind = pick(rng), i = particle(rng), j0 = particle(rng), hub = pick(rng) < 2 ? 0 : i;
    const int j = kind == 0 ? hub : j0;
    const double x = u(rng), y = u(rng), z = u(rng), a1 = angle(rng), a2 = angle(rng);
    const Eigen::Vector3d n = kind < 6 ? axes[kind % 5] : Eigen::Vector3d(x, y, z).normalized();
    const double special[] = {0.0, pi / 4, pi / 2, a1};
    b.push_back(hub, j, n, kind >= 16 ? special[kind - 16] : a1, a2);
  }
  // Exactly touching caps: for pairs of bridges whose i ends share a particle, both test angles (rule own)
  // set to half the acos of their dot (h / 2 + h / 2 = h exactly), one of them 1 ulp smaller every other
  // time.
  int touching = 0;
  for (std::size_t ka = 0; ka + 1 < b.size() && touching < 12; ++ka)
    for (std::size_t kc = ka + 1; kc < b.size(); ++kc)
      if (b.i[ka] == b.i[kc] && b.i[ka] != b.j[ka] && b.i[kc] != b.j[kc]) {
        const double h = std::acos(std::clamp(end_dot(b, ka, false, kc, false), -1.0, 1.0));
        b.angle_i[ka] = h / 2;
        b.angle_i[kc] = touching % 2 == 0 ? h / 2 : std::nextafter(h / 2, 0.0);
        ++touching;
        break;
      }
  return b;
}
// The count with each pair kernel on 1 and 2 threads, twice (the second with the incidence kept), against
// `expected`; the settings restored after.
void check_every_kernel(std::size_t particles, const BridgeEnds& b, FusionAngleRule rule,
                        const std::vector<int>& expected) {
  for (auto kernel : {detail::PairKernel::fastest, detail::PairKernel::portable})
    for (int threads : {1, 2}) {
      detail::fusion_pair_kernel() = kernel;
      wetdem::dem::parallel_min_items() = threads > 1 ? 0 : 4096;
      omp_set_num_threads(threads);
      FusionCounter counter;
      std::vector<int> m;
      counter.count(particles, b, m, rule);
      CHECK(m == expected);
      counter.count(particles, b, m, rule);
      CHECK(m == expected);
    }
  detail::fusion_pair_kernel() = detail::PairKernel::fastest;
  wetdem::dem::parallel_min_items() = 4096;
  omp_set_num_threads(omp_get_num_procs());
}
} // namespace

TEST_CASE("the fusion count equals the literal acos criterion pair by pair", "[capillary][fusion]") {
  // The count's fast path drops caps_meet's clamp of dot, which relies on these two values (fusion.cpp).
  REQUIRE(std::acos(1.0) == 0.0);
  REQUIRE(std::acos(-1.0) == pi);
  std::mt19937_64 rng(20261224);
  int touching = 0, fused = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const BridgeEnds b = random_ends(rng, 30, 120 + 10 * static_cast<std::size_t>(trial % 5));
    for (std::size_t k = 0; k < b.size(); ++k)
      for (std::size_t c = k + 1; c < b.size(); ++c)
        if (b.i[k] == b.i[c] &&
            std::acos(std::clamp(end_dot(b, k, false, c, false), -1.0, 1.0)) == b.angle_i[k] + b.angle_i[c])
          ++touching;
    for (FusionAngleRule rule : {FusionAngleRule::own, FusionAngleRule::yade_id_order}) {
      const std::vector<int> expected = literal_fusion_numbers(b, rule);
      check_every_kernel(40, b, rule, expected); // particles 30..39 hold no bridge
      for (int v : expected)
        fused += v;
    }
  }
  CHECK(touching >= 100); // caps exactly at the boundary were among the pairs
  CHECK(fused > 0);
}

TEST_CASE("fusion count of particles without bridges, one bridge, and only self-image bridges",
          "[capillary][fusion]") {
  FusionCounter counter;
  std::vector<int> m{7};
  counter.count(5, BridgeEnds{}, m);
  CHECK(m.empty());
  BridgeEnds one;
  one.push_back(3, 1, Eigen::Vector3d(0, 0, 1), 1.0, 1.2);
  counter.count(5, one, m);
  CHECK(m == std::vector<int>{0});
  // Two self-image bridges of particle 2 along x and y at 46 deg: each end meets the two ends of the other.
  BridgeEnds self;
  self.push_back(2, 2, Eigen::Vector3d(1, 0, 0), 46 * pi / 180, 46 * pi / 180);
  self.push_back(2, 2, Eigen::Vector3d(0, 1, 0), 46 * pi / 180, 46 * pi / 180);
  // The two ends of one bridge are never counted, whatever its geometry: with a normal of length 0.5
  // (outside BridgeEnds' contract) and 80 deg caps, the ends of bridge 2 would meet (-0.25 > cos 160 deg).
  BridgeEnds short_normal = self;
  short_normal.push_back(4, 4, Eigen::Vector3d(0.5, 0, 0), 80 * pi / 180, 80 * pi / 180);
  for (auto kernel : {detail::PairKernel::fastest, detail::PairKernel::portable}) {
    detail::fusion_pair_kernel() = kernel;
    counter.count(5, self, m);
    CHECK(m == std::vector<int>{4, 4});
    counter.count(5, short_normal, m);
    CHECK(m == std::vector<int>{4, 4, 0});
  }
  detail::fusion_pair_kernel() = detail::PairKernel::fastest;
}

TEST_CASE("the fusion count's single-precision cosines and sines are within the error its band's proof takes",
          "[capillary][fusion]") {
  // Reference: std::cos, std::sin in double (error ~1e-16, far below the bound). The proof above
  // fusion.cpp's lane groups takes |error| <= detail::lane_cos_sin_error (5e-7) for test angles in
  // [0, pi/2); here every 2^-22 rad of that range and the ends of its float pieces near 0, pi/4 and pi/2.
  std::vector<double> angle;
  for (double a = 0.0; a < pi / 2; a += 0x1p-22)
    angle.push_back(a);
  for (double a : {0.0, 1e-300, 1e-8, pi / 4, std::nextafter(pi / 4, 0.0), std::nextafter(pi / 2, 0.0)})
    angle.push_back(a);
  std::vector<float> c(angle.size()), s(angle.size());
  detail::lane_cos_sin_of(angle.data(), c.data(), s.data(), angle.size());
  double worst = 0.0;
  for (std::size_t q = 0; q < angle.size(); ++q)
    worst = std::max({worst, std::abs(c[q] - std::cos(angle[q])), std::abs(s[q] - std::sin(angle[q]))});
  INFO("largest error " << worst);
  CHECK(worst <= detail::lane_cos_sin_error);
  CHECK(worst > 0.0); // single precision: the bound is not vacuous
}

namespace {
// The literal criterion pair by pair again, through per-particle lists of ends (for bridge sets too large
// for literal_fusion_numbers' all-pairs loop).
std::vector<int> literal_by_particle(std::size_t particles, const BridgeEnds& b, FusionAngleRule rule) {
  std::vector<std::vector<std::pair<std::size_t, bool>>> on(particles);
  for (std::size_t k = 0; k < b.size(); ++k) {
    on[static_cast<std::size_t>(b.i[k])].push_back({k, false});
    on[static_cast<std::size_t>(b.j[k])].push_back({k, true});
  }
  std::vector<int> m(b.size(), 0);
  for (const auto& ends : on)
    for (const auto& [ka, ja] : ends)
      for (const auto& [kc, jc] : ends)
        if (ka != kc)
          m[ka] += caps_meet_literally(end_dot(b, ka, ja, kc, jc), fusion_test_angle(b, ka, ja, rule),
                                       fusion_test_angle(b, kc, jc, rule));
  return m;
}
} // namespace

TEST_CASE("the fusion count on many particles, with hubs beyond a lane group, equals the literal criterion",
          "[capillary][fusion]") {
  // Reference: the literal criterion pair by pair (literal_by_particle). 1,300 particles (several of the
  // count's windows of 512), 4 to 20 ends each, and hubs with 47, 48, 49 and 90 ends (a lane group takes
  // at most 48; more are counted alone), random directions and filling angles in [0.2, 0.9] (a few beyond
  // pi/2). Tolerance: none (integers).
  std::mt19937_64 rng(1224);
  std::uniform_real_distribution<double> u(-1.0, 1.0), angle(0.2, 0.9);
  std::uniform_int_distribution<int> particle(0, 1299), pick(0, 199);
  BridgeEnds b;
  const auto add = [&](int i, int j) {
    const double x = u(rng), y = u(rng), z = u(rng), a1 = angle(rng), a2 = angle(rng), beyond = pick(rng);
    b.push_back(i, j, Eigen::Vector3d(x, y, z).normalized(), beyond == 0 ? 1.6 : a1, a2);
  };
  for (int k = 0; k < 5000; ++k) {
    const int i = particle(rng), j = particle(rng);
    if (i != j) add(std::min(i, j), std::max(i, j));
  }
  for (const auto& [hub, ends] : {std::pair{7, 47}, {600, 48}, {601, 49}, {1200, 90}})
    for (int k = 0; k < ends; ++k) {
      const int other = particle(rng);
      if (other != hub) add(std::min(hub, other), std::max(hub, other));
    }
  for (FusionAngleRule rule : {FusionAngleRule::own, FusionAngleRule::yade_id_order}) {
    check_every_kernel(1300, b, rule, literal_by_particle(1300, b, rule));
  }
}
