// Density (mass) scaling for quasi-static runs (IntegrationParams::density_scaling): every sphere gets the
// critical step of the largest one, the true masses stay in the particles and in the reported kinetic
// energy, a radius expansion reaches the same target state in fewer steps, and 1 and 2 threads agree.
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "dem/preparation.hpp"
#include "dem/simulation.hpp"
#include "same_state.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <omp.h>

using namespace wetdem::dem;

namespace {
// A polydisperse loose packing, span d_max / d_min = 5 (uniform beta, a = b = 1).
Packing loose(std::size_t count, std::uint64_t seed) {
  RandomPackingSpec spec;
  spec.count = count;
  spec.seed = seed;
  return random_loose_packing(SizeDistribution::beta(0.1e-3, 0.5e-3, 1.0, 1.0), spec);
}

ContactLaw generation_law() {
  ContactLaw law; // E 50 MPa, alpha 0.4
  law.friction_angle = 0.5 * std::acos(-1.0) / 180.0;
  return law;
}

IntegrationParams scaled(bool on) {
  IntegrationParams p;
  p.density_scaling = on;
  return p;
}
} // namespace

TEST_CASE("density scaling: every sphere gets the largest sphere's critical step", "[dem][mass]") {
  const Packing packing = loose(250, 3);
  const ContactLaw law = generation_law();
  const Simulation plain(packing, law, scaled(false));
  const Simulation sim(packing, law, scaled(true));
  const Particles& p = sim.particles();
  const double tc_largest = std::sqrt(p.mass[0] / (2.0 * law.young * p.radius[0])) * p.max_radius() /
                            p.radius[0]; // sqrt(m / (2 E r)) is proportional to r for one density
  const auto m = sim.inertial_mass();
  const auto inertia = sim.inertial_inertia();
  REQUIRE(m.size() == p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    // m' = 2 E r tc^2 then sqrt(m' / (2 E r)): a handful of roundings, 1e-14 = ~50 ulp.
    CHECK(std::sqrt(m[i] / (2.0 * law.young * p.radius[i])) == Approx(tc_largest).epsilon(1e-14));
    CHECK(m[i] >= p.mass[i] * (1.0 - 1e-14)); // scaling only adds inertia (equality for the largest)
    CHECK(inertia[i] / m[i] == Approx(p.inertia[i] / p.mass[i]).epsilon(1e-14)); // same 2/5 r^2
    CHECK(p.mass[i] == packing.particles.mass[i]); // the particles keep their true masses, bitwise
  }
  CHECK(sim.timestep() == Approx(sim.params().timestep_safety * tc_largest).epsilon(1e-14));
  // Without scaling the smallest sphere sets dt: the ratio is r_max / r_min (same round-off argument).
  CHECK(sim.timestep() / plain.timestep() == Approx(p.max_radius() / p.min_radius()).epsilon(1e-13));
  CHECK(plain.inertial_mass().data() == plain.particles().mass.data()); // off: the true masses themselves
}

TEST_CASE("density scaling: the reported kinetic energy uses the true masses, the criterion the scaled ones",
          "[dem][mass]") {
  Simulation sim(loose(250, 3), generation_law(), scaled(true));
  Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s = static_cast<double>(i % 7) - 3.0;
    p.velocity[i] = Vec3(1e-3 * s, -2e-3, 0.5e-3 * s);
    p.angular_velocity[i] = Vec3(0.0, 3.0 * s, 1.0);
  }
  sim.step(); // loose start (no overlaps, no servo): zero forces, velocities unchanged by the damped update
  REQUIRE(sim.stats().contacts == 0);
  const auto m = sim.inertial_mass();
  const auto inertia = sim.inertial_inertia();
  double truth = 0.0, inertial = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    truth +=
        0.5 * (p.mass[i] * p.velocity[i].squaredNorm() + p.inertia[i] * p.angular_velocity[i].squaredNorm());
    inertial += 0.5 * (m[i] * p.velocity[i].squaredNorm() + inertia[i] * p.angular_velocity[i].squaredNorm());
  }
  // Reference: direct sums in another order; 250 positive terms, relative round-off <= 250 eps ~ 6e-14.
  CHECK(sim.stats().kinetic_energy == Approx(truth).epsilon(1e-13));
  CHECK(sim.stats().inertial_kinetic_energy == Approx(inertial).epsilon(1e-13));
  CHECK(sim.stats().inertial_kinetic_energy > 1.5 * sim.stats().kinetic_energy); // span 5: small grains 25x
}

TEST_CASE("radius expansion with and without density scaling reaches the same state, in fewer steps",
          "[dem][mass]") {
  const double target = 10e3; // Pa, the paper's confining stress
  const EquilibriumCriterion c;
  PreparationResult r[2];
  for (int on = 0; on < 2; ++on) {
    Simulation sim(loose(250, 3), generation_law(), scaled(on == 1));
    r[on] = expand_radii_to_stress(sim, target, c, 2000000);
    std::printf("radius expansion, 250 spheres, span 5, density scaling %s: %lld steps, porosity %.4f, "
                "coordination %.3f\n",
                on ? "on " : "off", static_cast<long long>(r[on].steps), r[on].porosity, r[on].coordination);
    CHECK(r[on].converged);
    CHECK(r[on].mean_stress == Approx(target).epsilon(c.stress_tolerance)); // the criterion's 1 %
  }
  std::printf("step ratio scaled / unscaled: %.3f\n",
              static_cast<double>(r[1].steps) / static_cast<double>(r[0].steps));
  // Same equilibrium problem, different path (a different inertia per grain) => a different random packing:
  // the porosities differ by the realisation-to-realisation scatter of a 250-sphere packing. Measured with
  // seeds 3, 6, 7 and both paths: porosities 0.2985-0.3141, standard deviation ~0.006 per realisation, so
  // ~0.008 for a difference of two; 0.015 is about 2 of those (seed 3: 0.2985 unscaled, 0.3047 scaled).
  CHECK(std::abs(r[1].porosity - r[0].porosity) < 0.015);
  // dt grows by r_max / r_min (~5 here) but the servo's cap of 2e-5 radius strain per step bounds the
  // expansion from below (~11000 steps for solid fraction 0.35 -> 0.69) and the settling decides the rest.
  // Measured, seeds 3 / 6 / 7: 68100 / >300000 (rattler, not converged) / 107200 steps unscaled, 32250 /
  // 33150 / 29550 scaled. The claim tested: fewer steps.
  CHECK(r[1].steps < r[0].steps);
}

TEST_CASE("density-scaled radius expansion: 1 and 2 threads bitwise identical", "[dem][mass][threads]") {
  const auto run = [](int threads) {
    omp_set_num_threads(threads);
    Simulation sim(loose(250, 3), generation_law(), scaled(true));
    StressServo servo;
    servo.mode = ServoMode::radius;
    servo.target = 10e3;
    servo.max_strain_per_step = 2e-5;
    sim.set_servo(servo);
    sim.run(3000);
    return sim;
  };
  // Fixed-order reductions (as in test_threads): identical, not merely equal to round-off. Force every
  // loop parallel.
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0;
  const Simulation a = run(1);
  const Simulation b = run(2);
  parallel_min_items() = keep;
  REQUIRE(a.stats().contacts > 0); // the packing is loaded: forces act
  CHECK(a.timestep() == b.timestep());
  CHECK(a.stats().inertial_kinetic_energy == b.stats().inertial_kinetic_energy);
  CHECK(testing::same_particles(a.particles(), b.particles()));
}
