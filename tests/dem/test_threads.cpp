// OpenMP determinism: a quasi-static run with 1 and with 2 threads gives the same trajectory.
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "dem/partner_core_watch.hpp"
#include "dem/preparation.hpp"
#include "same_state.hpp"

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <omp.h>
#include <random>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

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

// A moving, colliding packing of `count` spheres with a thin skin: the pair list and the contact candidates
// go stale many times.
Simulation colliding(std::size_t count) {
  RandomPackingSpec spec;
  spec.count = count;
  spec.solid_fraction = 0.45;
  spec.seed = 7;
  Packing pk = random_loose_packing(SizeDistribution::beta(1e-4, 3e-4, 1.5, 2.0), spec);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Vec3& v : pk.particles.velocity) {
    const double x = u(rng), y = u(rng), z = u(rng);
    v = 0.5 * Vec3(x, y, z);
  }
  IntegrationParams params;
  params.skin = 4e-6;
  return Simulation(std::move(pk), ContactLaw{}, params);
}

// Every loop on the team however few its items (parallel_min_items() 0), while in scope.
struct EveryLoopOnTheTeam {
  std::size_t keep = parallel_min_items();
  EveryLoopOnTheTeam() { parallel_min_items() = 0; }
  ~EveryLoopOnTheTeam() { parallel_min_items() = keep; }
  EveryLoopOnTheTeam(const EveryLoopOnTheTeam&) = delete;
  EveryLoopOnTheTeam& operator=(const EveryLoopOnTheTeam&) = delete;
};

// `colliding(2000)` after `steps` lean steps on one thread: the reference of the team's runs.
Simulation colliding_on_one_thread(std::int64_t steps) {
  omp_set_num_threads(1);
  Simulation one = colliding(2000);
  one.run(steps);
  return one;
}

// The end states of two runs of colliding(2000), bit for bit.
void check_same_end(const Simulation& one, const Simulation& other) {
  CHECK(one.steps_done() == other.steps_done());
  CHECK(one.rebuilds() == other.rebuilds());
  CHECK(one.stats().stress == other.stats().stress);
  CHECK(testing::same_particles(one.particles(), other.particles()));
  CHECK(one.particles().angular_velocity == other.particles().angular_velocity);
  CHECK(one.pair_state().shear_force == other.pair_state().shear_force);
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

TEST_CASE("lean steps on one team across steps give the bits of single full steps, through rebuilds and "
          "candidate renewals",
          "[dem][threads]") {
  // run() and relax() without a servo, walls or extra forces take their lean steps in one parallel region
  // (Simulation::team_steps: the drift check folded into the leapfrog, the list rebuilt or the candidates
  // renewed between two regions, the deferred terms in the layout). Reference: step() one at a time on one
  // thread (every diagnostic, stored pair forces gathered), the same build. A moving, colliding packing with
  // a thin skin, so that both the pair list and the candidates go stale many times inside the team's steps.
  const auto make = [] { return colliding(2000); };
  constexpr std::int64_t steps = 700;
  const std::size_t keep = parallel_min_items();
  parallel_min_items() = 0;
  omp_set_num_threads(1);
  Simulation reference = make();
  for (std::int64_t s = 0; s < steps; ++s)
    reference.step();
  const auto same = [&](const Simulation& other) {
    CHECK(reference.steps_done() == other.steps_done());
    CHECK(reference.time() == other.time());
    CHECK(reference.rebuilds() == other.rebuilds());
    CHECK(reference.stats().stress == other.stats().stress);
    CHECK(testing::same_particles(reference.particles(), other.particles()));
    CHECK(reference.particles().angular_velocity == other.particles().angular_velocity);
    CHECK(reference.pair_state().pairs == other.pair_state().pairs);
    CHECK(reference.pair_state().shear_force == other.pair_state().shear_force);
  };
  for (const int threads : {1, 2, 3}) {
    INFO("threads " << threads);
    omp_set_num_threads(threads);
    Simulation ran = make();
    ran.run(steps);
    same(ran);
    Simulation relaxed = make(); // checks every 37 steps that never hold: full steps between the teams
    EquilibriumCriterion c;
    c.unbalanced_force = 1e-300;
    c.check_every = 37;
    const RelaxResult r = relaxed.relax(c, steps);
    CHECK_FALSE(r.converged);
    same(relaxed);
  }
  parallel_min_items() = keep;
  REQUIRE(reference.rebuilds() > 10);
  REQUIRE(reference.candidate_renewals() > 10);
  INFO("rebuilds " << reference.rebuilds() << ", renewals " << reference.candidate_renewals());
  REQUIRE(reference.stats().contacts > 10);
}

TEST_CASE("lean team steps give the same bits whatever the threads' split of the pairs, fixed or timed",
          "[dem][threads][balance]") {
  // The team's pair ranges in fixed uneven fractions, and timed (dem/team_balance.hpp) from a badly uneven
  // start with a short window, so that the layout is re-split inside the runs; each run equals the 1-thread
  // run bit for bit (no result depends on the split).
  constexpr std::int64_t steps = 500;
  const EveryLoopOnTheTeam all;
  const Simulation one = colliding_on_one_thread(steps);
  struct Case {
    int threads;
    TeamBalance balance;
  };
  const std::vector<Case> cases{{2, {{0.2, 0.8}, false, 128}},
                                {2, {{0.75, 0.25}, false, 128}},
                                {3, {{0.5, 0.3, 0.2}, false, 128}},
                                {2, {{0.15, 0.85}, true, 8}},
                                {3, {{0.6, 0.25, 0.15}, true, 8}}};
  for (const Case& c : cases) {
    CAPTURE(c.threads, c.balance.split, c.balance.timed);
    omp_set_num_threads(c.threads);
    Simulation other = colliding(2000);
    other.set_team_balance(c.balance);
    other.set_team_pauses(false); // 3 threads on 2 cores would pause the team before it re-splits
    other.run(steps);
    if (c.balance.timed) {
      CHECK(other.team_rebalances() > 0); // re-split from the uneven start
    } else {
      CHECK(other.team_rebalances() == 0);
      CHECK(other.team_balance().split == c.balance.split);
    }
    check_same_end(one, other);
  }
  REQUIRE(one.rebuilds() > 5);
  REQUIRE(one.stats().contacts > 10);
}

TEST_CASE("a pause of the team runs its steps on one thread and then the team again, with the same bits",
          "[dem][threads][core-watch]") {
  // Simulation::pause_team(): what the team's barriers ask for when the other threads lack a core
  // (dem/partner_core_watch.hpp). Reference: run() on one thread. The pauses start inside run() calls, last
  // across a call's end and across rebuilds, and the team takes the steps after them (lean_steps).
  const EveryLoopOnTheTeam all;
  constexpr std::int64_t steps = 600;
  const Simulation one = colliding_on_one_thread(steps);
  std::vector<std::int64_t> rebuild_at; // the first three steps after step 60 whose check rebuilds the list
  {
    Simulation stepped = colliding(2000);
    for (std::int64_t s = 0; s < steps && rebuild_at.size() < 3; ++s) {
      const std::int64_t before = stepped.rebuilds();
      stepped.step();
      if (s > 60 && stepped.rebuilds() > before) rebuild_at.push_back(s);
    }
  }
  for (const int threads : {2, 3}) {
    CAPTURE(threads);
    omp_set_num_threads(threads);
    Simulation other = colliding(2000);
    other.set_team_pauses(false); // only the pauses asked here (3 threads on 2 cores would ask their own)
    const auto left_is = [&](std::int64_t n) { CHECK(other.team_paused_steps() == n); };
    other.run(50);
    other.pause_team(120);
    other.run(70);
    left_is(50);    // 70 of the 120 steps taken
    other.run(200); // 50 paused, then 150 on the team
    left_is(0);
    other.pause_team(7);
    other.run(steps - 320);
    left_is(0);
    CHECK(other.team_pauses() == 0); // none by the barriers
    check_same_end(one, other);
    // A pause that ends just before a step whose check rebuilds the list: the team's first step after it
    // checks the drift as a step on its own does (a step late, the list and the bits would differ).
    for (const std::int64_t r : rebuild_at) {
      CAPTURE(r);
      Simulation resumed = colliding(2000);
      resumed.set_team_pauses(false);
      resumed.run(40);
      resumed.pause_team(r - 40);
      resumed.run(steps - 40);
      check_same_end(one, resumed);
    }
  }
  REQUIRE(one.rebuilds() > 5);
  REQUIRE(rebuild_at.size() == 3);
}

#if defined(__linux__)
TEST_CASE("a team whose other thread shares its core with a busy thread pauses on one thread, with the same "
          "bits",
          "[dem][threads][core-watch]") {
  // The team's own pauses (dem/partner_core_watch.hpp): team thread 1 and a busy thread pinned to one CPU,
  // team thread 0 to another. Thread 1 then waits for its core about half the time, thread 0 waits for it at
  // every barrier, and the team pauses; the run keeps the 1-thread bits.
  cpu_set_t original;
  REQUIRE(pthread_getaffinity_np(pthread_self(), sizeof original, &original) == 0);
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE && cpus.size() < 2; ++c)
    if (CPU_ISSET(c, &original)) cpus.push_back(c);
  if (cpus.size() < 2 || !wetdem::dem::run_queue_delay_ns(wetdem::dem::current_thread_id())) {
    WARN("fewer than 2 CPUs, or no per-thread scheduler statistics: not checked");
    return;
  }
  const auto pin = [](int cpu) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    return pthread_setaffinity_np(pthread_self(), sizeof one, &one) == 0;
  };
  const EveryLoopOnTheTeam all;
  constexpr std::int64_t steps = 600;
  const Simulation one = colliding_on_one_thread(steps);
  // Every thread of OpenMP's pool that may serve as team thread 1 (the pool may hold more than two, from
  // earlier teams of OMP_NUM_THREADS) goes beside the busy thread; thread 0 (this one) stays apart.
  constexpr int pool = 8;
  omp_set_num_threads(2);
  std::atomic<int> pinned{0};
#pragma omp parallel num_threads(pool)
  if (pin(cpus[omp_get_thread_num() == 0 ? 0 : 1])) ++pinned;
  std::atomic<bool> stop{false};
  std::thread hog([&] {
    if (pin(cpus[1])) ++pinned;
    while (!stop.load(std::memory_order_relaxed)) {
    }
  });
  Simulation team = colliding(2000);
  team.run(steps);
  // With the pauses off the team keeps its own steps: its timed split re-splits from an uneven start.
  Simulation unpaused = colliding(2000);
  unpaused.set_team_pauses(false);
  unpaused.set_team_balance({{0.85, 0.15}, true, 8});
  unpaused.run(steps);
  stop = true;
  hog.join();
#pragma omp parallel num_threads(pool)
  pthread_setaffinity_np(pthread_self(), sizeof original, &original);
  REQUIRE(pinned.load() >= 3); // this thread, the hog and at least one pool thread
  INFO("pauses " << team.team_pauses());
  CHECK(team.team_pauses() > 0);
  CHECK(team.team_steps_done() < steps - 8); // the first pause's 8 steps at least on one thread
  check_same_end(one, team);
  CHECK(unpaused.team_pauses() == 0);
  CHECK(unpaused.team_rebalances() > 0);
  CHECK(unpaused.team_steps_done() == steps - 1); // all but run()'s first (full) step
  check_same_end(one, unpaused);
}
#endif
