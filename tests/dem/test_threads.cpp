// OpenMP determinism: a quasi-static run with 1 and with 2 threads gives the same trajectory.
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "dem/preparation.hpp"
#include "same_state.hpp"

#include <catch2/catch.hpp>
#include <omp.h>
#include <vector>

using namespace wetdem::dem;

namespace {
// A loose random packing of `count` spheres with the radius-expansion servo to 10 kPa switched on.
Simulation expanding(std::size_t count, std::uint64_t seed) {
  RandomPackingSpec spec;
  spec.count = count;
  spec.seed = seed;
  Simulation sim(random_loose_packing(SizeDistribution::beta(1e-4, 3e-4, 1.5, 2.0), spec), ContactLaw{});
  StressServo servo;
  servo.mode = ServoMode::radius;
  servo.target = 10e3;
  sim.set_servo(servo);
  return sim;
}

Simulation run_with(int threads) {
  omp_set_num_threads(threads);
  Simulation sim = expanding(200, 3);
  sim.run(4000);
  StressServo servo = sim.servo();
  servo.mode = ServoMode::cell;
  sim.set_servo(servo);
  sim.run(1000);
  return sim;
}
} // namespace

TEST_CASE("1 and 2 threads give bitwise identical quasi-static runs", "[dem][threads]") {
  // Every reduction has a fixed order (per-pair forces, per-particle sums over a fixed incidence order,
  // chunked sums), so the results are identical, not merely equal to round-off. Force every loop parallel.
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0;
  const Simulation one = run_with(1);
  const Simulation two = run_with(2);
  parallel_min_items() = keep;
  REQUIRE(one.stats().contacts > 0);
  CHECK(one.stats().stress == two.stats().stress);
  CHECK(one.cell().lengths() == two.cell().lengths());
  CHECK(testing::same_particles(one.particles(), two.particles()));
  CHECK(one.pair_state().shear_force == two.pair_state().shear_force);
}

TEST_CASE("1, 2 and 3 threads give bitwise identical runs across the threads' pair ranges",
          "[dem][threads]") {
  // With several threads each owns a contiguous range of pair chunks (sum_chunk pairs) and adds the terms of
  // the particles whose first pair lies in it directly, the others after the loop (ForceSink::split): enough
  // pairs for 3 threads to get a range each, steps with and without a servo.
  const auto run = [](int threads) {
    omp_set_num_threads(threads);
    RandomPackingSpec spec;
    spec.count = 2000;
    spec.solid_fraction = 0.4;
    spec.seed = 5;
    IntegrationParams params;
    params.skin = 1e-4; // a wide list: many pairs without contact between those with
    Simulation sim(random_loose_packing(SizeDistribution::beta(1e-4, 3e-4, 1.5, 2.0), spec), ContactLaw{},
                   params);
    StressServo servo;
    servo.mode = ServoMode::radius;
    servo.target = 10e3;
    sim.set_servo(servo);
    sim.run(600);
    sim.set_servo(StressServo{});
    sim.run(100);
    return sim;
  };
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0;
  const Simulation one = run(1), two = run(2), three = run(3);
  parallel_min_items() = keep;
  REQUIRE(one.pair_state().pairs.size() > 3 * sum_chunk);
  REQUIRE(one.stats().contacts > 0);
  for (const Simulation* other : {&two, &three}) {
    CHECK(one.stats().stress == other->stats().stress);
    CHECK(testing::same_particles(one.particles(), other->particles()));
    CHECK(one.pair_state().shear_force == other->pair_state().shear_force);
  }
}

TEST_CASE("a step inside another parallel region (a team smaller than asked) gives the same bits",
          "[dem][threads]") {
  // Two simulations stepped at once from an outer 2-thread region: each step's own region gets fewer threads
  // than omp_get_max_threads() asks for (nested parallelism inactive), so its threads take the layout's
  // shares in turn (dem/thread_layout.hpp), and find_pairs its blocks of i (before, blocks beyond the team
  // were skipped: pairs went missing); the results equal a plain 1-thread run's.
  const auto make = [] { return expanding(300, 11); };
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0;
  omp_set_num_threads(1);
  Simulation one = make();
  one.run(800);
  omp_set_num_threads(2);
  std::vector<Simulation> nested;
  nested.push_back(make());
  nested.push_back(make());
#pragma omp parallel for num_threads(2)
  for (int k = 0; k < 2; ++k)
    nested[static_cast<std::size_t>(k)].run(800);
  parallel_min_items() = keep;
  REQUIRE(one.stats().contacts > 0);
  for (const Simulation& other : nested) {
    CHECK(one.stats().stress == other.stats().stress);
    CHECK(testing::same_particles(one.particles(), other.particles()));
    CHECK(one.pair_state().pairs == other.pair_state().pairs); // find_pairs: every block of i, too
    CHECK(one.pair_state().shear_force == other.pair_state().shear_force);
  }
}
