#pragma once
// An inline natural logarithm for the table law's lookups (the position on its ln k and ln s axes): no call,
// no table, no branch. Bound (tests/bridge/test_fast_math.cpp, against std::log): absolute error <= 2e-14
// plus one ulp of ln x for normal x > 0 (atanh series to z^15 on |z| <= 0.1716: remainder 2 z^17/17
// <= 1.1e-14, plus rounding; measured 1.4e-14 for x in [1e-10, 1e10]), relative 1e-13 near x = 1, exactly 0
// at x = 1. An error e in ln x moves a lookup by e / h nodes (h = 0.13 in ln s, 0.096 in ln k): a relative
// change of the result of order e, nine orders below the interpolation error (1e-5). Zero, negative,
// subnormal and non-finite x are not handled (the callers check their inputs first).
#include <bit>
#include <cmath>
#include <cstdint>

namespace wetdem::bridge {

inline double fast_log(double x) {
  // x = 2^e m with m in [sqrt(1/2), sqrt(2)): e from the bits of x / sqrt(1/2).
  constexpr std::uint64_t sqrt_half_bits = 0x3fe6a09e667f3bcdULL;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const auto e = static_cast<std::int64_t>(bits - sqrt_half_bits) >> 52;
  const double m = std::bit_cast<double>(bits - (static_cast<std::uint64_t>(e) << 52));
  // ln m = 2 atanh(z), z = (m - 1) / (m + 1), |z| <= 0.1716: 2 (z + z^3/3 + ... + z^15/15).
  const double z = (m - 1.0) / (m + 1.0), z2 = z * z;
  // 1 + z2/3 + ... + z2^7/15 by Estrin's scheme.
  const double z4 = z2 * z2, z8 = z4 * z4;
  const double p = ((1.0 + z2 * (1.0 / 3.0)) + z4 * (1.0 / 5.0 + z2 * (1.0 / 7.0))) +
                   z8 * ((1.0 / 9.0 + z2 * (1.0 / 11.0)) + z4 * (1.0 / 13.0 + z2 * (1.0 / 15.0)));
  // e ln 2 in two parts (Cody-Waite): e * ln2_hi is exact for |e| < 2^11, so ln 2's rounding is not scaled by
  // e.
  constexpr double ln2_hi = 0.6931471803691238, ln2_lo = 1.9082149292705877e-10;
  const auto ed = static_cast<double>(e);
  return ed * ln2_hi + (ed * ln2_lo + 2.0 * z * p);
}

// cos x and sin x for the fusion test's filling angles x in [0, pi/2] (outside it: std::cos, std::sin),
// inline and without a call. x = pi/4 + t, |t| <= pi/4: Taylor series of sin t to t^17 and cos t to t^16
// (remainders |t|^19/19! = 8e-20, |t|^18/18! = 2e-18), then cos x = (cos t - sin t) / sqrt 2, sin x = (cos t
// + sin t) / sqrt 2. Bound (tests/bridge/test_fast_math.cpp, against std::cos / std::sin): absolute error <=
// 1e-15, three orders below the 1e-12 band inside which the fusion test falls back to its exact acos form, so
// no fusion decision moves.
struct CosSin {
  double cos, sin;
};
// The series of fast_cos_sin() for x in [0, pi/2], without its range branch (a loop over it vectorises; the
// same operations, so the same bits).
inline CosSin fast_cos_sin_in_range(double x) {
  // pi/4 in two parts (pi/4 = hi + lo to 2^-107): t = (x - hi) - lo, exact to an ulp of t.
  constexpr double quarter_pi_hi = 0.78539816339744828, quarter_pi_lo = 3.0616169978683830e-17;
  const double t = (x - quarter_pi_hi) - quarter_pi_lo, t2 = t * t;
  // sin t = t (1 - t2/3! + t2^2/5! - ... + t2^8/17!), cos t = 1 - t2/2! + ... + t2^8/16!, by Horner.
  const double s =
      t * (1.0 + t2 * (-1.0 / 6 +
                       t2 * (1.0 / 120 +
                             t2 * (-1.0 / 5040 + t2 * (1.0 / 362880 +
                                                       t2 * (-1.0 / 39916800 +
                                                             t2 * (1.0 / 6227020800 +
                                                                   t2 * (-1.0 / 1307674368000 +
                                                                         t2 * (1.0 / 355687428096000)))))))));
  const double c =
      1.0 +
      t2 * (-1.0 / 2 +
            t2 * (1.0 / 24 +
                  t2 * (-1.0 / 720 + t2 * (1.0 / 40320 + t2 * (-1.0 / 3628800 +
                                                               t2 * (1.0 / 479001600 +
                                                                     t2 * (-1.0 / 87178291200 +
                                                                           t2 * (1.0 / 20922789888000))))))));
  constexpr double inv_sqrt2 = 0.70710678118654752440;
  return {(c - s) * inv_sqrt2, (c + s) * inv_sqrt2};
}
inline bool in_fast_cos_sin_range(double x) {
  return x >= 0.0 && x <= 1.57079632679489661923; // [0, pi/2]
}
inline CosSin fast_cos_sin(double x) {
  if (!in_fast_cos_sin_range(x)) return {std::cos(x), std::sin(x)};
  return fast_cos_sin_in_range(x);
}

// c ? a : b by a bit mask, never a branch (GCC turns a conditional expression on doubles into one): for
// choices that are random along a loop (a pair in contact or not, which sphere is the smaller), where a
// branch is mispredicted half the time. Bitwise a or b.
inline double select_bits(bool c, double a, double b) {
  const std::uint64_t m = 0 - static_cast<std::uint64_t>(c);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & m) |
                               (std::bit_cast<std::uint64_t>(b) & ~m));
}

} // namespace wetdem::bridge
