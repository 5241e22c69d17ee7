// dem/leapfrog.hpp's vectorised ranges against the one-particle reference: add_drifts gives add_drift's
// maxima exactly (AVX-512 lanes where the CPU has them, any range start and remainder).
#include "dem/leapfrog.hpp"
#include "dem/pair_list.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <vector>

using namespace wetdem::dem;

TEST_CASE("add_drifts gives add_drift's maxima exactly, for any range", "[dem][leapfrog]") {
  constexpr std::size_t n = 203;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3), r(5e-5, 1e-4);
  Particles p;
  std::vector<Vec3> ref_a(n), ref_b(n);
  std::vector<double> rad_a(n), rad_b(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.position.emplace_back(u(rng), u(rng), u(rng));
    p.radius.push_back(r(rng));
    ref_a[i] = p.position[i] + Vec3(u(rng), u(rng), u(rng)) * 1e-3;
    ref_b[i] = p.position[i] + Vec3(u(rng), u(rng), u(rng)) * 1e-2;
    rad_a[i] = p.radius[i] - (i % 3 == 0 ? 0.0 : 1e-7 * static_cast<double>(i % 5)); // some grew, most not
    rad_b[i] = p.radius[i];
  }
  const DriftReference a{ref_a.data(), rad_a.data(), Vec3(1.0 + 1e-9, 1.0, 1.0 - 3e-9)};
  const DriftReference b{ref_b.data(), rad_b.data(), Vec3::Ones()};
  for (const auto& [lo, hi] :
       {std::pair<std::size_t, std::size_t>{0, n}, {3, 3}, {5, 12}, {7, 200}, {1, 9}}) {
    CAPTURE(lo, hi);
    ListDrift da{1e-20, -1.0, 0.0}, db, ea{1e-20, -1.0, 0.0}, eb; // a start the ranges must merge into
    add_drifts(p, lo, hi, a, da, b, db);
    for (std::size_t i = lo; i < hi; ++i) {
      add_drift(p, a.position[i], a.radius[i], a.scale, i, ea);
      add_drift(p, b.position[i], b.radius[i], b.scale, i, eb);
    }
    CHECK(da.displacement2 == ea.displacement2);
    CHECK(da.growth == ea.growth);
    CHECK(da.max_radius == ea.max_radius);
    CHECK(db.displacement2 == eb.displacement2);
    CHECK(db.growth == eb.growth);
    CHECK(db.max_radius == eb.max_radius);
  }
}
