// The kinetic energy measure of the equilibrium criterion (EquilibriumCriterion::kinetic_measure): a sphere
// that no contact touches spins on undamped (no torque, and local damping is proportional to |torque|), so
// with every energy counted it holds the kinetic criterion forever at force balance; `coupled` leaves that
// spin out, and the spin of a one-contact sphere about its contact normal, and only those: translation and
// every other spin of a sphere in contact are still counted.
#include "core/errors.hpp"
#include "dem/simulation.hpp"

#include <catch2/catch.hpp>

using namespace wetdem::dem;

namespace {
constexpr double r = 1e-3, L = 0.02;

// Two fixed overlapping spheres (elastic energy > 0, no free particle pushed) and a free sphere, spinning
// at omega (rad/s), at `x` on the cell's axis (far from the pair, or touching the second of them).
Packing pair_and_spinner(double x, const Vec3& omega) {
  Packing pk{Particles{}, PeriodicCell(Vec3::Constant(L))};
  pk.particles.add(Vec3(0.25 * L, 0.5 * L, 0.5 * L), r);
  pk.particles.add(Vec3(0.25 * L + 2 * r - 2e-5, 0.5 * L, 0.5 * L), r);
  pk.particles.add(Vec3(x, 0.5 * L, 0.5 * L), r);
  pk.particles.fixed[0] = pk.particles.fixed[1] = 1;
  pk.particles.angular_velocity[2] = omega;
  return pk;
}

EquilibriumCriterion criterion(KineticMeasure m) {
  EquilibriumCriterion c;
  c.check_every = 10;
  c.kinetic_measure = m;
  return c;
}
} // namespace

TEST_CASE("a free spinner holds the kinetic criterion unless the measure is coupled", "[dem][relax]") {
  const Vec3 omega(3000.0, -1000.0, 2000.0); // kinetic energy ~2 x the elastic energy
  Simulation all(pair_and_spinner(0.75 * L, omega), ContactLaw{});
  const RelaxResult held = all.relax(criterion(KineticMeasure::all), 2000);
  CHECK_FALSE(held.converged);
  CHECK(held.unbalanced_force == 0.0); // force balance: nothing acts on the free sphere
  // The spin, its energy far above 1e-4 of the elastic energy, is not slowed at all: no torque to damp.
  CHECK(all.particles().angular_velocity[2] == omega);
  const double spin = 0.5 * all.particles().inertia[2] * omega.squaredNorm();
  CHECK(all.decoupled_spin_energy() == spin);
  CHECK(all.stats().kinetic_energy == spin);
  CHECK(held.kinetic_ratio == all.stats().kinetic_energy / all.stats().elastic_energy);
  CHECK(held.kinetic_ratio > 1e-4);

  Simulation coupled(pair_and_spinner(0.75 * L, omega), ContactLaw{});
  const RelaxResult settled = coupled.relax(criterion(KineticMeasure::coupled), 2000);
  REQUIRE(settled.converged);
  CHECK(settled.steps == 10); // the first check
  CHECK(settled.kinetic_ratio == 0.0);
  CHECK(coupled.kinetic_energy(KineticMeasure::coupled) == 0.0);
  CHECK(coupled.kinetic_energy(KineticMeasure::all) == spin);
  // The path is the same: the measure changes what is checked, never the dynamics.
  coupled.run(held.steps - settled.steps);
  CHECK(coupled.particles().angular_velocity[2] == all.particles().angular_velocity[2]);
  CHECK(coupled.particles().position == all.particles().position);
}

TEST_CASE("the coupled measure still counts translation and the spin of a sphere in contact",
          "[dem][relax]") {
  // Drifting free sphere: its translational energy counts in both measures.
  Packing drifting = pair_and_spinner(0.75 * L, Vec3::Zero());
  drifting.particles.velocity[2] = Vec3(0.0, 1.0, 0.0); // kinetic energy ~0.5 x the elastic energy
  Simulation drift(drifting, ContactLaw{});
  drift.step();
  CHECK(drift.decoupled_spin_energy() == 0.0);
  CHECK(drift.kinetic_energy(KineticMeasure::coupled) == drift.stats().kinetic_energy);
  CHECK_FALSE(drift.relax(criterion(KineticMeasure::coupled), 100).converged);

  // Spinning sphere pressed (overlap 1e-5 m) against the fixed second sphere: the contact's shear spring
  // acts on its spin, which is coupled and counted.
  const Vec3 omega(0.0, 0.0, 5.0);
  Simulation touching(pair_and_spinner(0.25 * L + 4 * r - 3e-5, omega), ContactLaw{});
  touching.step();
  REQUIRE(touching.stats().contacts == 2);
  CHECK(touching.decoupled_spin_energy() == 0.0);
  CHECK(touching.kinetic_energy(KineticMeasure::coupled) == touching.stats().kinetic_energy);
  CHECK(touching.particles().torque[2] != Vec3::Zero());
}

TEST_CASE("the spin of a one-contact sphere about its contact normal is decoupled, the rest is not",
          "[dem][relax]") {
  // The spinner touches the fixed second sphere along the x axis (normal n = x): its spin about x makes no
  // slip at the contact, no shear force, no torque, and is left out; its spin about z is counted.
  const double wx = 3000.0, wz = 2000.0;
  Simulation sim(pair_and_spinner(0.25 * L + 4 * r - 3e-5, Vec3(wx, 0.0, wz)), ContactLaw{});
  sim.step();
  REQUIRE(sim.stats().contacts == 2);
  const Particles& p = sim.particles();
  const Vec3 w = p.angular_velocity[2];
  CHECK(w.x() == wx); // the contact's torque -a n x f_s has no x component (and damping acts on torque)
  const double axial = 0.5 * p.inertia[2] * wx * wx;
  CHECK(sim.decoupled_spin_energy() == Approx(axial).epsilon(1e-12));
  CHECK(sim.kinetic_energy(KineticMeasure::coupled) ==
        Approx(sim.stats().kinetic_energy - axial).epsilon(1e-12));
  CHECK(sim.kinetic_energy(KineticMeasure::coupled) > 0.5 * p.inertia[2] * w.z() * w.z() * (1 - 1e-12));
}

TEST_CASE("kinetic energy measure names", "[dem][relax]") {
  CHECK(parse_kinetic_measure("all") == KineticMeasure::all);
  CHECK(parse_kinetic_measure("coupled") == KineticMeasure::coupled);
  CHECK(to_string(KineticMeasure::coupled) == "coupled");
  CHECK_THROWS_AS(parse_kinetic_measure("rotational"), wetdem::InputError);
}
