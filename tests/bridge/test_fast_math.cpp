// The table law's inline logarithm (bridge/fast_math.hpp) against std::log (glibc, correctly rounded to
// within 1 ulp): the stated bound, exactness at 1, and monotonicity.
#include "bridge/fast_math.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using wetdem::bridge::fast_cos_sin;
using wetdem::bridge::fast_log;

TEST_CASE("fast_log: absolute error <= 2e-14 over 1e-300 to 1e300", "[bridge][fast_math]") {
  // 2e5 points, 300 per decade, plus each power of two and its neighbours (the exponent split); reference
  // std::log, itself within 1 ulp (<= 3.6e-14 absolute at |ln x| = 690, so the bound is checked on the
  // difference plus that ulp). Tolerance 2e-14 + 1 ulp of ln x: the series remainder 1.1e-14 plus the
  // rounding of ~20 operations (measured max below).
  double worst = 0;
  for (int i = -90000; i <= 90000; ++i) {
    const double x = std::pow(10.0, i / 300.0);
    const double ref = std::log(x);
    const double err = std::abs(fast_log(x) - ref) - std::abs(std::nextafter(ref, 2 * ref + 1) - ref);
    worst = std::max(worst, err);
  }
  for (int e = -1000; e <= 1000; ++e) {
    const double x = std::ldexp(1.0, e);
    for (const double y :
         {std::nextafter(x, 0.0), x, std::nextafter(x, 2 * x), x * std::sqrt(0.5), x * std::sqrt(2.0)}) {
      const double ref = std::log(y);
      worst = std::max(worst, std::abs(fast_log(y) - ref) - std::abs(std::nextafter(ref, 2 * ref + 1) - ref));
    }
  }
  INFO("worst excess over 1 ulp: " << worst);
  CHECK(worst <= 2e-14);
}

TEST_CASE("fast_log: exact at 1, relative error <= 1e-13 near 1, monotone", "[bridge][fast_math]") {
  // ln 1 = 0 exactly (equal spheres: ln k = 0 puts the lookup on the first ratio node). Near 1 ln x is small,
  // so the error is relative there: x - 1 is exact (Sterbenz), z = (x - 1) / (x + 1) good to 1 ulp.
  CHECK(fast_log(1.0) == 0.0);
  for (double d = 1e-15; d < 0.3; d *= 1.7)
    for (const double x : {1.0 + d, 1.0 - d})
      CHECK(std::abs(fast_log(x) / std::log(x) - 1.0) <= 1e-13);
  // Monotone on a fine grid across the split at sqrt(2) (a decreasing step would reorder stencil positions).
  double previous = fast_log(1.3);
  for (double x = 1.3; x < 1.6; x += 1e-6) {
    const double v = fast_log(x);
    CHECK(v >= previous);
    previous = v;
  }
}

TEST_CASE("fast_cos_sin: absolute error <= 1e-15 on [0, pi/2], std outside", "[bridge][fast_math]") {
  // 1e6 + 1 points over [0, pi/2] and both ends; reference std::cos / std::sin (glibc, within 1 ulp
  // <= 1.1e-16). Tolerance 1e-15: series remainders <= 2e-18 plus the rounding of ~25 operations on values <=
  // 1 (measured max below). Outside [0, pi/2] (and NaN) the std functions are used: bitwise equal there.
  const double half_pi = std::acos(-1.0) / 2;
  double worst = 0;
  for (int i = 0; i <= 1000000; ++i) {
    const double x = half_pi * i / 1e6;
    const auto [c, s] = fast_cos_sin(x);
    worst = std::max({worst, std::abs(c - std::cos(x)), std::abs(s - std::sin(x))});
  }
  INFO("worst " << worst);
  CHECK(worst <= 1e-15);
  for (const double x : {-1e-3, 1.6, 3.0, -2.0}) {
    CHECK(fast_cos_sin(x).cos == std::cos(x));
    CHECK(fast_cos_sin(x).sin == std::sin(x));
  }
  CHECK(std::isnan(fast_cos_sin(std::nan("")).cos));
}
