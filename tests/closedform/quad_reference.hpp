#pragma once
// Independent reference for the closed forms: the paper's equations evaluated literally (sec, tan, the
// quadratic root of eq. (11) as printed) in IEEE quadruple precision (113-bit significand). The literal forms
// lose up to ~8 digits to cancellation at the extremes tested, which leaves > 25 correct digits: enough to
// judge double results at 1e-13.
//
// The type is Boost.Multiprecision's cpp_bin_float_quad (header-only, Debian libboost-dev): the same 113-bit
// significand as GCC's __float128, but portable to every compiler (Clang 14 has no <quadmath.h>; issue #14).
#include <boost/multiprecision/cpp_bin_float.hpp>

namespace wetdem::test {

using quad = boost::multiprecision::cpp_bin_float_quad;

// pi to quad precision: 4 atan(1).
inline quad pi_q() {
  return 4 * atan(quad(1));
}

// Eq. (11) as printed: tan(theta/2) = (-1 + sqrt(Delta)) / (2a), a = 2 (1 + s), Delta = 9 + 8 s.
inline quad filling_angle_q(quad s) {
  const quad a = 2 * (1 + s);
  return 2 * atan((-1 + sqrt(9 + 8 * s)) / (2 * a));
}

// Eqs. (12)/(14) as printed, with the coefficient C.
inline quad saturation_q(quad c, quad theta) {
  const quad sec = 1 / cos(theta);
  return c * (sec - 1) * (sec - 1) * (1 - (pi_q() / 2 - theta) * tan(theta));
}

// Eqs. (13)/(15) as printed divided by gamma / r: C (tan - sec + 1)^2 tan / (tan - 2 sec + 2) * s.
inline quad suction_stress_scaled_q(quad c, quad theta, quad s) {
  const quad sec = 1 / cos(theta), tn = tan(theta);
  return c * (tn - sec + 1) * (tn - sec + 1) * tn / (tn - 2 * sec + 2) * s;
}

inline double rel_err(double x, const quad& ref) {
  return static_cast<double>(abs((x - ref) / ref));
}

} // namespace wetdem::test
