#include "bridge/regression.hpp"

#include "bridge/dimensionless.hpp"
#include "core/errors.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace wetdem::bridge {

namespace {
using std::numbers::pi;
constexpr double max_fit_contact_angle = 50.0 * pi / 180.0;
constexpr double min_volume_ratio = 1e-5, max_volume_ratio = 0.1;

void check_volume_ratio(const char* law, double v_star) {
  if (v_star >= min_volume_ratio && v_star <= max_volume_ratio) return;
  require_input(false, std::string(law) + " bridge V / R^3", v_star,
                "must lie in [1e-5, 0.1], the range of the regression");
}

void check_fit_angle(const char* law, double theta) {
  if (theta <= max_fit_contact_angle) return;
  require_input(false, std::string(law) + " contact angle (rad)", theta,
                "must be <= 50 deg, the regression's range");
}

// Willett et al. (2000), appendix, closed-form approximation for equal spheres: ln F* = f1 - f2 exp(f3 ln S+
// + f4 ln^2 S+), F* = F / (2 pi R gamma), S+ = (S/2) sqrt(R / V), each f_i a polynomial in ln V* (V* = V /
// R^3) with coefficients quadratic in theta (rad). Unequal spheres: R = 2 R1 R2 / (R1 + R2) (Derjaguin
// radius), the equal-sphere approximation Willett et al. discuss for unequal spheres.
double willett_force(double r, double gap, double volume, double theta, double gamma) {
  const double v_star = volume / (r * r * r);
  check_volume_ratio("willett", v_star);
  check_fit_angle("willett", theta);
  const double t = theta, t2 = theta * theta;
  const double l = std::log(v_star), l2 = l * l, l3 = l2 * l;
  const double f1 = (-0.44507 + 0.050832 * t - 1.1466 * t2) + (-0.1119 - 0.000411 * t - 0.1490 * t2) * l +
                    (-0.012101 - 0.0036456 * t - 0.01255 * t2) * l2 +
                    (-0.0005 - 0.0003505 * t - 0.00029076 * t2) * l3;
  const double f2 = (1.9222 - 0.57473 * t - 1.2918 * t2) + (-0.0668 - 0.1201 * t - 0.22574 * t2) * l +
                    (-0.0013375 - 0.0068988 * t - 0.01137 * t2) * l2;
  const double f3 = (1.268 - 0.01396 * t - 0.23566 * t2) + (0.198 + 0.092 * t - 0.06418 * t2) * l +
                    (0.02232 + 0.02238 * t - 0.009853 * t2) * l2 +
                    (0.0008585 + 0.001318 * t - 0.00053 * t2) * l3;
  const double f4 = (-0.010703 + 0.073776 * t - 0.34742 * t2) + (0.03345 + 0.04543 * t - 0.09056 * t2) * l +
                    (0.0018574 + 0.004456 * t - 0.006257 * t2) * l2;
  double ln_f = f1; // S+ -> 0: exp(f3 ln S+ + f4 ln^2 S+) -> 0 where f4 < 0 (throughout the range above)
  if (gap > 0.0) {
    const double ls = std::log(0.5 * gap * std::sqrt(r / volume));
    ln_f = f1 - f2 * std::exp(f3 * ls + f4 * ls * ls);
  } else if (!(f4 < 0.0)) {
    require_input(false, "willett bridge V / R^3", v_star, "gives f4 >= 0: the contact limit is undefined");
  }
  return 2.0 * pi * r * gamma * std::exp(ln_f);
}

// Rabinovich et al. (2005) eq. (19) with eq. (20) for the immersion d_sp and eq. (A3) for the filling angle:
//   F = 2 pi R gamma cos(theta) / (1 + H / (2 d_sp)) + 2 pi R gamma sin(alpha) sin(theta + alpha),
//   d_sp = (H/2) (-1 + sqrt(1 + 2 V / (pi R H^2))) = V / (pi R (H + sqrt(H^2 + 2 V / (pi R)))),
//   alpha^2 = 2 d_sp / R (small-angle form of (A3)),
// R = 2 R1 R2 / (R1 + R2). The rationalised d_sp is finite at H = 0 (d_sp = sqrt(V / (2 pi R))).
double rabinovich_force(double r, double gap, double volume, double theta, double gamma) {
  check_volume_ratio("rabinovich", volume / (r * r * r));
  const double d_sp = volume / (pi * r * (gap + std::sqrt(gap * gap + 2.0 * volume / (pi * r))));
  const double alpha = std::sqrt(2.0 * d_sp / r);
  return 2.0 * pi * r * gamma *
         (std::cos(theta) / (1.0 + gap / (2.0 * d_sp)) + std::sin(alpha) * std::sin(theta + alpha));
}

// Mikami et al. (1998) regression as written by Soulie et al. (2006) eqs. (13)-(14) for unequal spheres:
//   F = pi gamma sqrt(R1 R2) [c + exp(a D / R2 + b)], R2 the larger radius, V* = V / R2^3,
//   a = -1.1 V*^-0.53, b = (-0.148 ln V* - 0.96) theta^2 - 0.0082 ln V* + 0.48, c = 0.0018 ln V* + 0.078.
double mikami_force(double r1, double r2, double gap, double volume, double theta, double gamma) {
  const double rl = std::max(r1, r2);
  const double v_star = volume / (rl * rl * rl);
  check_volume_ratio("mikami", v_star);
  check_fit_angle("mikami", theta);
  const double l = std::log(v_star);
  const double a = -1.1 * std::pow(v_star, -0.53);
  const double b = (-0.148 * l - 0.96) * theta * theta - 0.0082 * l + 0.48;
  const double c = 0.0018 * l + 0.078;
  return pi * gamma * std::sqrt(r1 * r2) * (c + std::exp(a * gap / rl + b));
}
} // namespace

double regression_force(Regression kind, double r1, double r2, double gap, double volume,
                        double contact_angle, double surface_tension) {
  check_rupture_inputs(r1, r2, 0.0, contact_angle, surface_tension);
  require_non_negative("bridge gap (m)", gap);
  require_positive("bridge volume (m^3)", volume);
  const double r = 2.0 * r1 * r2 / (r1 + r2);
  switch (kind) {
  case Regression::willett:
    return willett_force(r, gap, volume, contact_angle, surface_tension);
  case Regression::rabinovich:
    return rabinovich_force(r, gap, volume, contact_angle, surface_tension);
  case Regression::mikami:
    return mikami_force(r1, r2, gap, volume, contact_angle, surface_tension);
  }
  return 0.0;
}

RegressionLaw::RegressionLaw(Regression kind, std::unique_ptr<BridgeLaw> volume_law)
    : kind_(kind), volume_law_(std::move(volume_law)) {}

std::string_view RegressionLaw::name() const {
  return regression_names.name(kind_);
}

BridgeState RegressionLaw::evaluate(const BridgeQuery& q) const {
  BridgeState st = volume_law_->evaluate(q); // volume, angles, neck, existence, rupture gap
  if (!st.exists) return st;
  st.force = regression_force(kind_, q.r1, q.r2, q.gap, st.volume, q.contact_angle, q.surface_tension);
  return st;
}

double RegressionLaw::rupture_gap(double r1, double r2, double suction, double contact_angle,
                                  double surface_tension) const {
  return volume_law_->rupture_gap(r1, r2, suction, contact_angle, surface_tension);
}

} // namespace wetdem::bridge
