#pragma once
// Leapfrog with local non-viscous damping (Cundall & Strack 1979), one particle (the reference) or a range
// (vectorised across particles where the CPU has AVX-512, each lane the reference's operations in its order:
// the same bits; dem/leapfrog.cpp is compiled without FMA contraction, as the pair kernel).
#include "dem/pair_list.hpp"
#include "dem/particles.hpp"

#include <cmath>
#include <cstddef>

namespace wetdem::dem {

// What the leapfrog update of a particle reads besides the particle.
struct Motion {
  double dt = 0.0, damping = 0.0;
  const double* mass = nullptr;    // inertial (Simulation::inertial_mass)
  const double* inertia = nullptr; // inertial
};

// Particle i; a fixed particle moves with its prescribed velocity.
inline void move_particle(Particles& p, std::size_t i, const Motion& m) {
  const double alpha = m.damping;
  const auto damp = [alpha](const Vec3& f, const Vec3& v) {
    Vec3 out = f;
    for (int k = 0; k < 3; ++k) // sign(v) as 1, -1 or 0 without branches
      out[k] -= alpha * std::abs(f[k]) * static_cast<double>((v[k] > 0.0) - (v[k] < 0.0));
    return out;
  };
  if (!p.fixed[i]) {
    p.velocity[i] += m.dt / m.mass[i] * damp(p.force[i], p.velocity[i]);
    p.angular_velocity[i] += m.dt / m.inertia[i] * damp(p.torque[i], p.angular_velocity[i]);
  }
  p.position[i] += m.dt * p.velocity[i];
}

// Particles lo .. hi - 1, each as move_particle moves it.
void move_particles(Particles& p, std::size_t lo, std::size_t hi, const Motion& m);

// A reference the particles' drift is measured from (the pair list's, the contact candidates'): per particle
// its position and radius, and the scale of the positions (dem/pair_list.hpp reference_scale).
struct DriftReference {
  const Vec3* position = nullptr;
  const double* radius = nullptr;
  Vec3 scale = Vec3::Ones();
};
// The drift of particles lo .. hi - 1 from the references a and b, merged into da and db: add_drift's
// values for each particle (the same operations, vectorised across particles where the CPU has AVX-512),
// whose maxima are exact in any order.
void add_drifts(const Particles& p, std::size_t lo, std::size_t hi, const DriftReference& a, ListDrift& da,
                const DriftReference& b, ListDrift& db);

} // namespace wetdem::dem
