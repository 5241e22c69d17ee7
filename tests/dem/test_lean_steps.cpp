// Diagnostics on demand: the steps that report nothing (run() before its last step, relax() between its
// checks) skip the energies and force sums and, on one thread, add each pair's forces to its particles as
// they come (no store and gather); the trajectory must be the one of step(), which computes every diagnostic
// and gathers the stored pair forces, bit for bit (reference: step() itself, the same build).
#include "dem/packing_random.hpp"
#include "dem/simulation.hpp"
#include "same_state.hpp"

#include <catch2/catch.hpp>
#include <omp.h>

using namespace wetdem::dem;

namespace {
// Radius expansion, then the cell servo, then free settling without a servo: the lean steps of all three
// levels (servo sums in radius and cell mode, dynamics alone), with sliding contacts and turning normals.
Simulation run_phases(bool lean) {
  RandomPackingSpec spec;
  spec.count = 200;
  spec.seed = 3;
  Simulation sim(random_loose_packing(SizeDistribution::beta(1e-4, 3e-4, 1.5, 2.0), spec), ContactLaw{});
  const auto advance = [&](std::int64_t steps) {
    if (lean)
      sim.run(steps);
    else
      for (std::int64_t s = 0; s < steps; ++s)
        sim.step();
  };
  StressServo servo;
  servo.mode = ServoMode::radius;
  servo.target = 10e3;
  sim.set_servo(servo);
  advance(3000);
  servo.mode = ServoMode::cell;
  sim.set_servo(servo);
  advance(1000);
  sim.set_servo(StressServo{});
  advance(1000);
  return sim;
}
} // namespace

TEST_CASE("steps without diagnostics move the particles bitwise as steps with all of them", "[dem][lean]") {
  omp_set_num_threads(1);
  const Simulation lean = run_phases(true);
  const Simulation full = run_phases(false);
  REQUIRE(full.stats().contacts > 0);
  CHECK(lean.stats().contacts == full.stats().contacts);
  CHECK(lean.stats().stress == full.stats().stress);
  CHECK(lean.stats().elastic_energy == full.stats().elastic_energy);
  CHECK(lean.stats().kinetic_energy == full.stats().kinetic_energy);
  CHECK(lean.stats().unbalanced_force == full.stats().unbalanced_force);
  CHECK(lean.cell().lengths() == full.cell().lengths());
  CHECK(testing::same_particles(lean.particles(), full.particles()));
  CHECK(lean.particles().angular_velocity == full.particles().angular_velocity);
  CHECK(lean.pair_state().shear_force == full.pair_state().shear_force);
  CHECK(lean.rebuilds() == full.rebuilds());
}
