#include "bridge/young_laplace.hpp"

#include "bridge/quadrature.hpp"
#include "bridge/roots.hpp"
#include "bridge/toroidal.hpp"
#include "core/errors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace wetdem::bridge {

namespace {
using std::numbers::pi;

// The contact-point force relation on a sphere of radius R (units of r1, gamma):
//   H(delta) = A sin^2(delta) + B sin(delta) cos(delta),  A = R cos(theta_c) + s R^2 / 2,  B = R
//   sin(theta_c),
// i.e. H = R sin(delta) sin(delta + theta_c) + s R^2 sin^2(delta) / 2. It rises on [0, delta_max],
// delta_max = (pi - atan2(B, A)) / 2, to H_max = (A + sqrt(A^2 + B^2)) / 2.
struct ContactRelation {
  double A, B;
  ContactRelation(double r, double s, double contact)
      : A(r * std::cos(contact) + 0.5 * s * r * r), B(r * std::sin(contact)) {}
  double force(double delta) const {
    const double sn = std::sin(delta);
    return sn * (A * sn + B * std::cos(delta));
  }
  double slope(double delta) const { return A * std::sin(2.0 * delta) + B * std::cos(2.0 * delta); }
  double max_angle() const { return 0.5 * (pi - std::atan2(B, A)); }
  double max_force() const { return 0.5 * (A + std::hypot(A, B)); }
  // Inverse on the rising part: (A - H) z^2 + B z - H = 0 with z = tan(delta), the smaller positive root in
  // the cancellation-free form. H <= max_force() (the discriminant is clamped at the limit).
  double angle(double h) const {
    const double disc = std::max(B * B + 4.0 * h * (A - h), 0.0);
    return std::atan(2.0 * h / (B + std::sqrt(disc)));
  }
};

struct Setup {
  double k, s, contact;
  ContactRelation c1, c2;
  Setup(double ratio, double suction, double theta)
      : k(ratio), s(suction), contact(theta), c1(1.0, suction, theta), c2(ratio, suction, theta) {}

  // Sphere 2 at least as large as sphere 1 (c2's force range covers c1's): the meniscus from sphere 1 reaches
  // sphere 2 on its rising branch for every delta_1 < pi - theta_c - 1e-3 (past 90 deg the small sphere is
  // engulfed; the meniscus still leaves it, curving away). Otherwise delta_1 is limited to sphere 2's range.
  double max_filling_angle() const {
    if (c2.max_force() >= c1.max_force()) return pi - contact - 1e-3;
    return c1.angle(c2.max_force());
  }
};

// 2 sin^2(x/2) = 1 - cos x without cancellation.
double versine(double x) {
  const double h = std::sin(0.5 * x);
  return 2.0 * h * h;
}

double cap_volume(double r, double delta) { // spherical cap of height h = r (1 - cos delta)
  const double h = r * versine(delta);
  return pi * h * h * (r - h / 3.0);
}

Meniscus meniscus(const Setup& st, double delta1, const YoungLaplaceSettings& set) {
  Meniscus m;
  const double s = st.s, theta = st.contact;
  const double H = st.c1.force(delta1);
  if (!(H <= st.c2.max_force() * (1.0 + 1e-14)))
    require_input(false, "young-laplace filling angle on sphere 1", delta1,
                  "the meniscus cannot reach sphere 2 with the contact angle (outside the law's range)");
  const double delta2 = st.c2.angle(std::min(H, st.c2.max_force()));
  m.delta1 = delta1;
  m.delta2 = delta2;
  m.force = 2.0 * pi * H;
  const double a1 = delta1 + theta, a2 = delta2 + theta; // psi_0 = a1 - pi/2, psi_e = pi/2 - a2
  const double width = pi - a1 - a2;                     // psi_e - psi_0
  const double two_sh = 2.0 * s * H;
  // Integrand in u = psi - psi_0 in [0, width]: cos(psi) = sin(a1 + u) = sin(a2 + width - u), taken from the
  // nearer end so that small cosines keep their relative accuracy.
  const auto f = [&](double u) -> std::array<double, 3> {
    const double c = u < 0.5 * width ? std::sin(a1 + u) : std::sin(a2 + (width - u));
    const double q = std::sqrt(c * c + two_sh);
    const double y = 2.0 * H / (c + q);
    const double dx = y * c / q;
    return {dx, c * c / (q * q * q), pi * y * y * dx};
  };
  const auto quad = integrate_gk15<3>(f, 0.0, width, set.quadrature_tolerance);
  m.evaluations = quad.evaluations;
  if (!(quad.converged))
    require_input(false, "young-laplace filling angle on sphere 1", delta1,
                  "the meniscus quadrature did not converge (outside the law's range)");
  const double extent = quad.value[0], extent_dh = quad.value[1];
  m.gap = extent - versine(delta1) - st.k * versine(delta2);
  m.gap_noise =
      4.0 * std::numeric_limits<double>::epsilon() * (extent + versine(delta1) + st.k * versine(delta2));
  m.volume = quad.value[2] - cap_volume(1.0, delta1) - cap_volume(st.k, delta2);
  // dD/ddelta_1: end-point terms of the psi integral, the H-derivative of its integrand, and the caps.
  const double dh = st.c1.slope(delta1);
  const double ddelta2 = dh / st.c2.slope(delta2);
  const double y1 = std::sin(delta1), c1 = std::sin(a1);
  const double y2 = st.k * std::sin(delta2), c2 = std::sin(a2);
  const double g0 = y1 * c1 / (s * y1 + c1),
               ge = y2 * c2 / (s * y2 + c2); // dx/dpsi at the ends (Q = s y + c)
  m.gap_slope = -ge * ddelta2 - g0 + dh * extent_dh - std::sin(delta1) - st.k * std::sin(delta2) * ddelta2;
  if (a1 <= 0.5 * pi && a2 <= 0.5 * pi)
    m.neck_radius = 2.0 * H / (1.0 + std::sqrt(1.0 + two_sh)); // y(psi = 0)
  else
    m.neck_radius = a1 > 0.5 * pi ? y1 : y2;
  return m;
}
// The fold of D(delta_1) at fixed suction: the rupture gap and the start of the stable branch.
struct Fold {
  double delta; // argmax D
  double gap;   // D_rupt
  double limit; // largest delta_1 in range
};

// Starting points from the toroidal law (same suction and contact angle), which is cheap and close: the
// fold's filling angle and, at a given gap, the stable toroidal filling angle. NaN where the toroidal law has
// none.
double toroidal_fold_angle(const Setup& st) {
  try {
    return toroidal_fold(st.k, st.s, st.contact).filling_angle_1;
  } catch (const InputError&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

double toroidal_angle(const Setup& st, double gap) {
  try {
    const ScaledState t = toroidal_bridge({st.k, gap, st.s, st.contact});
    return t.exists ? t.filling_angle_1 : std::numeric_limits<double>::quiet_NaN();
  } catch (const InputError&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

Fold find_fold(const Setup& st, const YoungLaplaceSettings& set) {
  const double limit = st.max_filling_angle();
  const auto slope = [&](double d) { return meniscus(st, d, set).gap_slope; };
  const double guess = toroidal_fold_angle(st);
  double lo = std::isfinite(guess) ? std::min(guess / 1.25, 0.5 * limit) : 0.25 * limit;
  double hi = std::min(1.5625 * lo, limit);
  double slope_lo = slope(lo), slope_hi = slope(hi);
  for (int i = 0; i < 60 && slope_lo <= 0.0; ++i) { // D already falling: the fold lies below
    hi = lo;
    slope_hi = slope_lo;
    lo *= 0.5;
    slope_lo = slope(lo);
  }
  if (!(slope_lo > 0.0))
    require_input(false, "young-laplace suction r1 Su / gamma", st.s,
                  "no bridge family with a rupture gap found at this suction and contact angle");
  while (slope_hi > 0.0 && hi < limit) { // D still rising: the fold lies above
    lo = hi;
    slope_lo = slope_hi;
    hi = std::min(2.0 * hi, limit);
    slope_hi = slope(hi);
  }
  if (slope_hi > 0.0) return {limit, meniscus(st, limit, set).gap, limit}; // D rises up to the range end
  const double d = find_root(slope, lo, hi, slope_lo, slope_hi, 1e-9, 0.0, "young-laplace rupture (fold)").x;
  return {d, meniscus(st, d, set).gap, limit};
}

// The fold depends on (ratio, suction, contact angle, settings) only, which a DEM step shares between many
// bridges: each thread keeps the last one. A pure function of its key, so cached and fresh values agree
// bitwise.
Fold cached_fold(const Setup& st, const YoungLaplaceSettings& set) {
  struct Cache {
    double k = std::nan(""), s = std::nan(""), contact = std::nan(""), quad = std::nan(""),
           root = std::nan("");
    Fold fold{};
  };
  thread_local Cache c;
  if (!(c.k == st.k && c.s == st.s && c.contact == st.contact && c.quad == set.quadrature_tolerance &&
        c.root == set.root_tolerance)) {
    c.fold = find_fold(st, set); // may throw: the cache then keeps its previous key and value
    c.k = st.k;
    c.s = st.s;
    c.contact = st.contact;
    c.quad = set.quadrature_tolerance;
    c.root = set.root_tolerance;
  }
  return c.fold;
}

// Newton on D(delta_1) = gap with the analytic slope, safeguarded by bisection inside [lo, hi] where
// D(lo) >= gap >= D(hi) (the stable branch: D falls with delta_1).
Meniscus solve_gap(const Setup& st, double gap, double lo, double hi, double guess,
                   const YoungLaplaceSettings& set) {
  Meniscus m = meniscus(st, guess > lo && guess < hi ? guess : 0.5 * (lo + hi), set);
  for (int it = 0; it < 100; ++it) {
    const double r = m.gap - gap;
    if (r > 0.0)
      lo = m.delta1;
    else
      hi = m.delta1;
    double next = m.delta1 - r / m.gap_slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(r) <= m.gap_noise) return m; // D is known no better than this
    const bool done = std::abs(next - m.delta1) <= set.root_tolerance * m.delta1;
    m = meniscus(st, next, set);
    if (done) return m;
  }
  return m;
}

// The solver proper; sphere 1 is the smaller one (ratio >= 1), so that the filling angle parametrising the
// family is the one that may pass 90 deg.
ScaledState solve_ordered(const ScaledQuery& q, const YoungLaplaceSettings& settings) {
  const Setup st(q.ratio, q.suction, q.contact_angle);
  const Fold fold = cached_fold(st, settings);
  if (q.gap > fold.gap) return {false, 0, 0, 0, 0, 0, fold.gap}; // past rupture: no bridge
  // Bracket the stable root: step beyond the fold until D < gap (D falls there), at most to the range end.
  double lo = fold.delta, hi = std::min(fold.delta + std::max(0.5 * fold.delta, 0.05), fold.limit);
  while (q.gap < fold.gap && meniscus(st, hi, settings).gap >= q.gap) {
    if (!(hi < fold.limit))
      require_input(false, "young-laplace gap / r1", q.gap,
                    "at this suction the bridge would need a filling angle beyond the law's range");
    lo = hi;
    hi = std::min(hi + 2.0 * (hi - fold.delta), fold.limit);
  }
  const Meniscus m = q.gap == fold.gap ? meniscus(st, fold.delta, settings)
                                       : solve_gap(st, q.gap, lo, hi, toroidal_angle(st, q.gap), settings);
  // Built-in check: the contact-point force on sphere 2 and the gorge force at the neck equal 2 pi H.
  const double y2 = st.k * std::sin(m.delta2);
  const double f2 = pi * y2 * y2 * st.s + 2.0 * pi * y2 * std::sin(m.delta2 + st.contact);
  const double rn = m.neck_radius;
  const bool neck_inside = m.delta1 + st.contact <= 0.5 * pi && m.delta2 + st.contact <= 0.5 * pi;
  const double f_neck = neck_inside ? pi * rn * rn * st.s + 2.0 * pi * rn : m.force;
  if (!(std::abs(f2 - m.force) <= 1e-9 * m.force && std::abs(f_neck - m.force) <= 1e-9 * m.force))
    throw CheckFailure("young-laplace bridge: contact-point forces and gorge force disagree");
  return {true, m.volume, m.force, m.delta1, m.delta2, m.neck_radius, fold.gap};
}

// The same bridge in units of r2 (sphere 2 as "sphere 1"): k -> 1/k, D -> D/k, s -> s k.
ScaledQuery swapped(const ScaledQuery& q) {
  return {1.0 / q.ratio, q.gap / q.ratio, q.suction * q.ratio, q.contact_angle};
}
} // namespace

double young_laplace_rupture_gap(double ratio, double s, double contact_angle,
                                 const YoungLaplaceSettings& settings) {
  if (ratio < 1.0) return ratio * cached_fold(Setup(1.0 / ratio, s * ratio, contact_angle), settings).gap;
  return cached_fold(Setup(ratio, s, contact_angle), settings).gap;
}

ScaledState young_laplace_bridge(const ScaledQuery& q, const YoungLaplaceSettings& settings) {
  if (q.ratio >= 1.0) return solve_ordered(q, settings);
  const ScaledState t = solve_ordered(swapped(q), settings);
  const double k = q.ratio;
  ScaledState out = t;
  out.volume = t.volume * k * k * k;
  out.force = t.force * k;
  out.filling_angle_1 = t.filling_angle_2;
  out.filling_angle_2 = t.filling_angle_1;
  out.neck_radius = t.neck_radius * k;
  out.rupture_gap = t.rupture_gap * k;
  return out;
}

BridgeState YoungLaplaceLaw::evaluate(const BridgeQuery& q) const {
  return unscale(young_laplace_bridge(scale(q), settings_), q.r1, q.surface_tension);
}

double YoungLaplaceLaw::rupture_gap(double r1, double r2, double suction, double contact_angle,
                                    double surface_tension) const {
  check_rupture_inputs(r1, r2, suction, contact_angle, surface_tension);
  return r1 * young_laplace_rupture_gap(r2 / r1, suction * r1 / surface_tension, contact_angle, settings_);
}

double young_laplace_max_filling_angle(double ratio, double s, double contact_angle) {
  return Setup(ratio, s, contact_angle).max_filling_angle();
}

Meniscus young_laplace_meniscus(double ratio, double s, double contact_angle, double delta1,
                                const YoungLaplaceSettings& settings) {
  return meniscus(Setup(ratio, s, contact_angle), delta1, settings);
}

} // namespace wetdem::bridge
