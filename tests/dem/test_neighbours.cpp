// Neighbour search: the cell list against the brute-force image search, determinism, periodic shifts.
#include "core/errors.hpp"
#include "dem/neighbours.hpp"
#include "dem/packing_lattice.hpp"

#include <catch2/catch.hpp>
#include <omp.h>
#include <random>

using namespace wetdem::dem;

namespace {
// Random polydisperse (radii in [r, 3r]) non-overlap not required: the search is purely geometric.
Packing random_cloud(std::size_t n, double L, unsigned seed, double rmin, double rmax) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing pk{Particles{}, PeriodicCell(Vec3(L, 0.8 * L, 1.1 * L))};
  for (std::size_t i = 0; i < n; ++i) {
    // Some positions outside [0, L): stored positions need not be folded.
    // Named draws in GCC's order (last argument first): argument evaluation order is unspecified (issue #21).
    const double z = 1.1 * L * (u(rng) - 1.0), y = 0.8 * L * u(rng), xc = L * (1.4 * u(rng) - 0.2);
    const Vec3 x(xc, y, z);
    pk.particles.add(x, rmin + (rmax - rmin) * u(rng));
  }
  return pk;
}
} // namespace

TEST_CASE("cell list equals the brute-force image search", "[dem][neighbours]") {
  // Reference: find_pairs_brute_force (every image within the range, O(N^2)); exact equality of the sets.
  for (unsigned seed : {1u, 2u, 3u}) {
    const Packing pk = random_cloud(300, 1e-2, seed, 2e-4, 6e-4);
    for (double extra : {0.0, 1e-4, 3e-4}) {
      const auto fast = find_pairs(pk.particles, pk.cell, extra);
      const auto ref = find_pairs_brute_force(pk.particles, pk.cell, extra);
      REQUIRE(fast.size() == ref.size());
      CHECK(fast == ref);
      CHECK(!fast.empty());
    }
  }
}

TEST_CASE("small cells: several images of the same pair and self images", "[dem][neighbours]") {
  // A few spheres in a cell barely larger than the range: images beyond the nearest must be found.
  const Packing pk = random_cloud(5, 1e-3, 7, 2e-4, 4e-4);
  const double extra = 5e-4;
  const auto fast = find_pairs(pk.particles, pk.cell, extra);
  CHECK(fast == find_pairs_brute_force(pk.particles, pk.cell, extra));
  bool self = false;
  for (const auto& p : fast)
    self = self || p.i == p.j;
  CHECK(self);
}

TEST_CASE("2x2x2 simple cubic touches each neighbour on both sides", "[dem][neighbours]") {
  const Packing pk = simple_cubic_lattice(2, 1.0);
  const auto pairs = find_pairs(pk.particles, pk.cell, 1e-9);
  REQUIRE(pairs.size() == 24); // 8 spheres x 6 contacts / 2
  // Sphere 0 at (1,1,1) and sphere 4 at (3,1,1): shift 0 and shift (-1,0,0).
  int n04 = 0;
  for (const auto& p : pairs)
    n04 += (p.i == 0 && p.j == 4);
  CHECK(n04 == 2);
}

TEST_CASE("pair order is deterministic and independent of the thread count", "[dem][neighbours]") {
  const Packing pk = random_cloud(2000, 2e-2, 11, 2e-4, 6e-4);
  omp_set_num_threads(1);
  const auto one = find_pairs(pk.particles, pk.cell, 2e-4);
  omp_set_num_threads(2);
  const auto two = find_pairs(pk.particles, pk.cell, 2e-4);
  CHECK(one == two);
  CHECK(std::is_sorted(one.begin(), one.end()));
  for (const auto& p : one)
    CHECK((p.i < p.j || (p.i == p.j && p.shift != Shift::Zero())));
}

TEST_CASE("minimum image and folding", "[dem][cell]") {
  const PeriodicCell cell(Vec3(1.0, 2.0, 3.0));
  const Vec3 xi(0.05, 0.1, 2.9), xj(0.95, 1.9, 0.1);
  CHECK((cell.minimum_image_branch(xi, xj) - Vec3(-0.1, -0.2, 0.2)).norm() < 1e-15);
  Shift moved;
  const Vec3 w = cell.wrap(Vec3(-0.25, 4.5, 3.0), &moved);
  CHECK((w - Vec3(0.75, 0.5, 0.0)).norm() < 1e-15);
  CHECK(moved == Shift(-1, 2, 1));
  CHECK_THROWS_AS(PeriodicCell(Vec3(1.0, 0.0, 1.0)), wetdem::InputError);
  CHECK_THROWS_AS(find_pairs(Particles{}, cell, -1.0), wetdem::InputError);
}

TEST_CASE("affine cell deformation keeps the image shifts valid", "[dem][cell]") {
  Packing pk = simple_cubic_lattice(3, 1.0);
  const auto before = find_pairs(pk.particles, pk.cell, 1e-9);
  pk.cell.set_strain_rate(Vec3(-0.01, 0.0, 0.0));
  pk.cell.deform(1.0, pk.particles); // 1 % compression along x: the x contacts overlap by 0.02
  CHECK(pk.cell.lengths().x() == Approx(6.0 * 0.99).epsilon(1e-15));
  const auto after = find_pairs(pk.particles, pk.cell, 1e-9);
  CHECK(after == before);
  for (const auto& p : after) {
    const Vec3 l = pk.cell.branch(pk.particles.position[p.i], pk.particles.position[p.j], p.shift);
    if (std::abs(l.x()) > 1.0) CHECK(pair_gap(pk.particles, pk.cell, p) == Approx(-0.02).epsilon(1e-12));
  }
}

TEST_CASE("a pair's image shift is kept in 3 bytes, exactly, and refused beyond 127 cells",
          "[dem][neighbours]") {
  const Shift s(-127, 0, 127);
  const Pair pr{1, 2, s};
  CHECK(Shift(pr.shift) == s);
  CHECK(pr.shift == s);
  CHECK(pr.shift.x() == -127);
  CHECK(pr.shift[2] == 127);
  CHECK(Shift(-pr.shift) == Shift(127, 0, -127));
  PairShift moved = s;
  moved += Shift(1, -1, 0);
  CHECK(moved == Shift(-126, -1, 127));
  CHECK(sizeof(Pair) == 12);
  CHECK_THROWS_WITH(PairShift(Shift(0, 128, 0)),
                    Catch::Contains("shift component 128") && Catch::Contains("allowed is -127 .. 127"));
  CHECK_THROWS_AS(PairShift(Shift(-128, 0, 0)), wetdem::InputError);
}
