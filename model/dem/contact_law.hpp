#pragma once
// Linear spring - Coulomb friction contact of Wang & Li (2015) section 2.1:
//   kn = 2 E R1 R2 / (R1 + R2)          eq. (1)
//   ks = alpha kn                        eq. (2)
//   |Fs| <= mu Fn,  mu = tan(phi)        eq. (3)
// The paper's text calls R1 and R2 the "diameters" of the two spheres. We implement them as RADII, because
// (a) the paper computed with Yade, whose Ip2_FrictMat_FrictPhys uses kn = 2 E1 R1 E2 R2 / (E1 R1 + E2 R2)
// with the radii (equal moduli give eq. (1) with radii), and (b) the stated purpose of the form, "keep the
// macroscopic Young's modulus proportional to the contact modulus", holds either way: kn / d is size-free.
// With diameters every stiffness would be twice ours; the contact law is otherwise identical.
//
// One stateless kernel (contact_step) serves every contact: sphere-sphere pairs (dem/simulation.cpp) and
// sphere-wall contacts (dem/walls.cpp, the plane as the R2 -> infinity limit of eq. (1)). The shear history
// is the caller's: it keeps one shear force per contact and hands it to the kernel each step.
#include "dem/vec.hpp"

#include <numbers>

namespace wetdem::dem {

// Eqs. (1)-(2), the one definition both the scalar law (ContactLaw) and the vectorised pair kernel
// (dem/pair_kernel.cpp, whose lanes must give the scalar law's bits) use: kn of two spheres of radii r1, r2
// and modulus E, and ks = alpha kn.
inline double pair_normal_stiffness(double young, double r1, double r2) {
  return 2.0 * young * r1 * r2 / (r1 + r2); // eq. (1)
}
inline double tangential_stiffness(double stiffness_ratio, double kn) {
  return stiffness_ratio * kn; // eq. (2)
}

// The two springs of one contact, N/m.
struct ContactSprings {
  double kn = 0.0; // normal, eq. (1)
  double kt = 0.0; // tangential, eq. (2)
};

struct ContactLaw {
  double young = 50.0e6;                                   // contact modulus E, Pa (paper default 50 MPa)
  double stiffness_ratio = 0.4;                            // alpha = ks / kn (paper default 0.4)
  double friction_angle = 30.0 * std::numbers::pi / 180.0; // phi, rad

  // Throws InputError unless E > 0, alpha >= 0 and 0 <= phi < pi/2.
  void validate() const;
  double normal_stiffness(double r1, double r2) const { return pair_normal_stiffness(young, r1, r2); }
  // Eq. (1) against a plane (R2 -> infinity): 2 E r, also the bound of kn over every partner of a sphere.
  double plane_normal_stiffness(double r) const { return 2.0 * young * r; }
  double shear_stiffness(double r1, double r2) const {
    return tangential_stiffness(stiffness_ratio, normal_stiffness(r1, r2));
  }
  ContactSprings springs(double r1, double r2) const { return with_shear(normal_stiffness(r1, r2)); }
  ContactSprings plane_springs(double r) const { return with_shear(plane_normal_stiffness(r)); }
  double friction_coefficient() const; // eq. (3)

private:
  ContactSprings with_shear(double kn) const { return {kn, tangential_stiffness(stiffness_ratio, kn)}; }
};

// What the kernel returns for one contact in this step.
struct ContactResponse {
  double normal_force = 0.0;   // fn = kn overlap, N (repulsive, positive)
  double elastic_energy = 0.0; // J, normal and shear springs
};

// Keeps a shear force in the tangent plane of a rotated normal n (unit), magnitude kept (pairs: the normal
// turns with the branch vector; a wall's normal is fixed and needs no such step).
inline void rotate_shear(Vec3& fs, const Vec3& n) {
  const double old = fs.norm();
  if (old > 0.0) {
    fs -= fs.dot(n) * n;
    const double now = fs.norm();
    fs = now > 0.0 ? Vec3(fs * (old / now)) : Vec3::Zero();
  }
}

// One step of a contact with overlap > 0: the incremental shear force fs -= kt dt vt (vt: the tangential
// velocity of the contact point the force acts on, relative to its partner), capped at the Coulomb limit
// mu fn of eq. (3). Returns fn = kn overlap.
inline double contact_force_step(const ContactSprings& k, double mu, double overlap, const Vec3& vt,
                                 double dt, Vec3& fs) {
  fs -= k.kt * dt * vt;
  const double fn = k.kn * overlap;
  const double fs_max = mu * fn; // eq. (3), Coulomb limit
  const double fs_norm = fs.norm();
  if (fs_norm > fs_max) fs *= fs_max / fs_norm;
  return fn;
}

// The energy stored in both springs of a contact with normal force fn and shear force fs, J.
inline double contact_energy(const ContactSprings& k, double overlap, double fn, const Vec3& fs) {
  return 0.5 * fn * overlap + (k.kt > 0.0 ? 0.5 * fs.squaredNorm() / k.kt : 0.0);
}

// contact_force_step with the energy of the springs after it.
inline ContactResponse contact_step(const ContactSprings& k, double mu, double overlap, const Vec3& vt,
                                    double dt, Vec3& fs) {
  const double fn = contact_force_step(k, mu, overlap, vt, dt, fs);
  return {fn, contact_energy(k, overlap, fn, fs)};
}

} // namespace wetdem::dem
