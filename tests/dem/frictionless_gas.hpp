#pragma once
// Shared by the energy-conservation tests (test_contact.cpp: periodic cell; test_walls.cpp: walled box): a
// dense gas of 64 polydisperse spheres with random velocities (seed 5), mu = 0, no damping, run for `steps`
// steps. Reference: the initial total energy (every contact force is conservative). Leapfrog keeps the energy
// within O((omega dt)^2) = 1e-2 of the contact energy, a fraction of the total, with no drift.
#include "dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace wetdem::dem::test {

struct GasRun {
  double worst_relative_energy_error = 0.0; // max over the steps of |E - E0| / E0
  std::size_t contact_steps = 0;            // contacts summed over the steps
  std::size_t wall_contact_steps = 0;       // wall contacts summed over the steps
  std::vector<Vec3> final_positions;
};

inline GasRun run_frictionless_gas(const PeriodicCell& cell, int steps) {
  Packing pk{Particles{}, cell};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c) {
        pk.particles.add(2.5e-3 * Vec3(a + 0.5, b + 0.5, c + 0.5), 8e-4 + 3e-4 * u(rng));
        // Named draws in GCC's order (last argument first): argument evaluation order is unspecified (issue
        // #21).
        const double vz = u(rng) - 0.5, vy = u(rng) - 0.5, vx = u(rng) - 0.5;
        pk.particles.velocity.back() = Vec3(vx, vy, vz);
      }
  ContactLaw law;
  law.friction_angle = 0.0;
  IntegrationParams ip;
  ip.damping = 0.0;
  ip.timestep_safety = 0.1;
  Simulation sim(std::move(pk), law, ip);
  const auto energy = [&](const std::vector<Vec3>& before) {
    double ke = 0.0; // kinetic energy at the integer step: mean of the half-step velocities
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
      ke += 0.5 * sim.particles().mass[i] * (0.5 * (before[i] + sim.particles().velocity[i])).squaredNorm();
    return ke + sim.stats().elastic_energy;
  };
  auto before = sim.particles().velocity;
  sim.step();
  const double e0 = energy(before);
  GasRun r;
  for (int s = 0; s < steps; ++s) {
    before = sim.particles().velocity;
    sim.step();
    r.contact_steps += sim.stats().contacts;
    r.wall_contact_steps += sim.stats().wall_contacts;
    r.worst_relative_energy_error =
        std::max(r.worst_relative_energy_error, std::abs(energy(before) - e0) / e0);
  }
  r.final_positions = sim.particles().position;
  return r;
}

} // namespace wetdem::dem::test
