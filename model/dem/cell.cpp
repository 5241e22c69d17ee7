#include "dem/cell.hpp"

#include "core/errors.hpp"

#include <cmath>

namespace wetdem::dem {

namespace {
void require_lengths(const Vec3& L) {
  require_positive("cell length L1", L.x());
  require_positive("cell length L2", L.y());
  require_positive("cell length L3", L.z());
}
} // namespace

Boundary parse_boundary(const std::string& name) {
  return boundary_names.parse(name);
}

std::string_view to_string(Boundary b) {
  return boundary_names.name(b);
}

PeriodicCell::PeriodicCell(const Vec3& lengths, Boundary boundary, const Vec3& origin)
    : L_(lengths), origin_(origin), boundary_(boundary) {
  require_lengths(L_);
  require_input(origin_.allFinite() && (boundary_ == Boundary::walls || origin_ == Vec3::Zero()),
                "cell origin", origin_.norm(), "must be finite, and zero for a periodic cell");
}

Shift PeriodicCell::minimum_image_shift(const Vec3& xi, const Vec3& xj) const {
  if (!periodic()) return Shift::Zero();
  Shift s;
  for (int k = 0; k < 3; ++k)
    s[k] = -static_cast<int>(std::lround((xj[k] - xi[k]) / L_[k]));
  return s;
}

Vec3 PeriodicCell::wrap(const Vec3& x, Shift* moved) const {
  if (!periodic()) {
    if (moved) *moved = Shift::Zero();
    return x;
  }
  Vec3 w;
  Shift s;
  for (int k = 0; k < 3; ++k) {
    s[k] = static_cast<int>(std::floor(x[k] / L_[k]));
    w[k] = x[k] - s[k] * L_[k];
    if (w[k] >= L_[k]) { // round-off: x just below a multiple of L
      w[k] -= L_[k];
      ++s[k];
    }
    if (w[k] < 0.0) w[k] = 0.0;
  }
  if (moved) *moved = s;
  return w;
}

void PeriodicCell::set_lengths(const Vec3& lengths, Particles& p) {
  require_lengths(lengths);
  const Vec3 ratio = lengths.cwiseQuotient(L_);
  for (auto& x : p.position)
    x = x.cwiseProduct(ratio);
  origin_ = origin_.cwiseProduct(ratio);
  L_ = lengths;
}

void PeriodicCell::set_box(const Vec3& origin, const Vec3& lengths) {
  require_input(!periodic(), "cell boundary", 0.0, "set_box moves walls: only for a box with walls");
  require_lengths(lengths);
  require_input(origin.allFinite(), "box origin", origin.norm(), "must be finite");
  origin_ = origin;
  L_ = lengths;
}

void PeriodicCell::deform(double dt, Particles& p) {
  set_lengths(L_.cwiseProduct(Vec3::Ones() + dt * strain_rate_), p);
}

} // namespace wetdem::dem
