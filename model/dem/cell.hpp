#pragma once
// The cell: an orthorhombic box with one of two boundaries.
//  - periodic (default): [0, L1) x [0, L2) x [0, L3) repeated in space. A pair interaction is identified by
//    (i, j, shift): particle i and the image of j displaced by shift .* L. Homogeneous deformation (strain
//    control, stress servo) changes L and maps positions affinely, so the integer shifts stay valid.
//  - walls: the box [origin, origin + L] bounded by six rigid planar walls (dem/walls.hpp); no images (every
//    shift is zero, wrap() is the identity). The stress servo moves the walls (set_box); the particles are
//    not mapped.
#include "core/enum_names.hpp"
#include "dem/particles.hpp"
#include "dem/vec.hpp"

#include <string>
#include <string_view>

namespace wetdem::dem {

enum class Boundary { periodic, walls };
inline constexpr EnumNames<Boundary, 2> boundary_names{
    "boundary kind", {{{Boundary::periodic, "periodic"}, {Boundary::walls, "walls"}}}};
// "periodic" | "walls" (boundary_names); parse throws InputError naming the allowed values.
Boundary parse_boundary(const std::string& name);
std::string_view to_string(Boundary b);

class PeriodicCell {
public:
  PeriodicCell() = default;
  // Throws InputError unless every length is finite and > 0 (and the origin finite; periodic: zero).
  explicit PeriodicCell(const Vec3& lengths, Boundary boundary = Boundary::periodic,
                        const Vec3& origin = Vec3::Zero());

  Boundary boundary() const { return boundary_; }
  bool periodic() const { return boundary_ == Boundary::periodic; }
  // Lower corner of the box: the lower walls' positions (walls); zero for a periodic cell.
  const Vec3& origin() const { return origin_; }
  const Vec3& lengths() const { return L_; }
  double volume() const { return L_.prod(); }

  // Displacement of the image `shift`: shift .* L.
  Vec3 image_offset(const Shift& shift) const { return shift.cast<double>().cwiseProduct(L_); }
  // Branch vector from particle i to the image `shift` of particle j: xj + shift .* L - xi.
  Vec3 branch(const Vec3& xi, const Vec3& xj, const Shift& shift) const {
    return xj + image_offset(shift) - xi;
  }
  // The shift that gives the shortest branch vector (minimum image convention); zero with walls.
  Shift minimum_image_shift(const Vec3& xi, const Vec3& xj) const;
  Vec3 minimum_image_branch(const Vec3& xi, const Vec3& xj) const {
    return branch(xi, xj, minimum_image_shift(xi, xj));
  }

  // Position folded into [0, L); `moved` (if given) receives the shift that was subtracted:
  // wrapped = x - moved .* L. With walls: x itself, moved = 0.
  Vec3 wrap(const Vec3& x, Shift* moved = nullptr) const;

  // Homogeneous strain rate (diagonal of the velocity gradient, 1/s). The velocity of a material point is
  // the particle's fluctuating velocity plus strain_rate .* x; relative velocities across a pair include
  // strain_rate .* branch.
  const Vec3& strain_rate() const { return strain_rate_; }
  void set_strain_rate(const Vec3& rate) { strain_rate_ = rate; }

  // New lengths; positions of `p` are mapped affinely (x_k *= Lnew_k / Lold_k), and so is the origin of a
  // box (a uniform scaling of the whole scene). Throws InputError unless > 0.
  void set_lengths(const Vec3& lengths, Particles& p);
  // Applies strain_rate over dt: L_k *= (1 + rate_k dt), positions affinely (periodic cell).
  void deform(double dt, Particles& p);
  // Walls only: moves the walls to the box [origin, origin + lengths]; particles stay. Throws InputError for
  // a periodic cell or lengths <= 0.
  void set_box(const Vec3& origin, const Vec3& lengths);

private:
  Vec3 L_ = Vec3::Ones();
  Vec3 origin_ = Vec3::Zero();
  Vec3 strain_rate_ = Vec3::Zero();
  Boundary boundary_ = Boundary::periodic;
};

} // namespace wetdem::dem
