// DEM step throughput on dense random packings (Wang & Li 2015 contact law, periodic cell, Cundall damping).
//   bench_dem --benchmark_filter=Step
// Packings: random loose packing (beta PSD a = b = 1, d = 0.16-0.24 mm) expanded to 10 kPa at 0.5 deg with a
// fast servo (1e-4 strain per step), then tiled periodically (k x k x k copies of the cell) to reach the
// size:
//   1000 = 1000 x 1,  10000 = 1250 x 8,  40000 = 5000 x 8,  100008 = 3704 x 27.
// Counters: particle-steps/s, pair evaluations/s (Verlet-list pairs, skin included), contacts/s. Every
// iteration is 10 steps: last_only:0 calls step() 10 times (every StepStats diagnostic at every step, what
// each step cost before diagnostics were computed on demand), last_only:1 one run(10) (the diagnostics at its
// last step only, as relax() computes them at its checks). Beside each run: its CPU time per step
// ("ns/query") and its ratio to the first run of its N (Step/N:n/threads:1/last_only:0), measured in the same
// process. BoxStep: the same 1000- and 5000-sphere packings expanded in a box with rigid walls instead (not
// tiled): the cost of the walls, beside Step at the same size.
#include "bench_packings.hpp"
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "ratio_reporter.hpp"

#include <benchmark/benchmark.h>
#include <map>
#include <omp.h>

using namespace wetdem::dem;

namespace {
Packing dense_base(std::size_t n, Boundary boundary = Boundary::periodic) {
  RandomPackingSpec spec;
  spec.count = n;
  spec.seed = 2015;
  spec.boundary = boundary;
  return wetdem::bench::expanded_to_stress(
      random_loose_packing(SizeDistribution::beta(1.6e-4, 2.4e-4, 1, 1), spec), 10e3, 200000);
}

// Every iteration runs this many steps: one by one with all diagnostics (step(), diagnostics:every) or as
// one run() that computes them at its last step only (diagnostics:last).
constexpr int steps_per_iteration = 10;

const Packing& packing(std::int64_t n) {
  static std::map<std::int64_t, Packing> cache;
  const auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const std::map<std::int64_t, std::pair<std::size_t, int>> recipe{
      {1000, {1000, 1}}, {10000, {1250, 2}}, {40000, {5000, 2}}, {100008, {3704, 3}}};
  const auto [base, k] = recipe.at(n);
  return cache.emplace(n, wetdem::bench::tiled(dense_base(base), k, k, k)).first->second;
}

const Packing& box_packing(std::int64_t n) {
  static std::map<std::int64_t, Packing> cache;
  const auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  return cache.emplace(n, dense_base(static_cast<std::size_t>(n), Boundary::walls)).first->second;
}

void run_steps(benchmark::State& state, const Packing& pk) {
  const int threads = static_cast<int>(state.range(1));
  const bool every_step = state.range(2) == 0;
  omp_set_num_threads(threads);
  parallel_min_items() = threads > 1 ? 0 : 4096;
  Simulation sim(pk, ContactLaw{});
  sim.run(200); // settle the list and the contacts
  double pairs = 0.0, contacts = 0.0;
  for (auto _ : state) {
    if (every_step) {
      for (int s = 0; s < steps_per_iteration; ++s)
        sim.step();
    } else {
      sim.run(steps_per_iteration);
    }
    pairs += steps_per_iteration * static_cast<double>(sim.pair_state().pairs.size());
    contacts += steps_per_iteration * static_cast<double>(sim.stats().contacts);
  }
  state.counters["batch"] = steps_per_iteration; // the ratio reporter's CPU time per step
  const auto steps = steps_per_iteration * static_cast<double>(state.iterations());
  state.counters["particle_steps/s"] =
      benchmark::Counter(steps * static_cast<double>(sim.particles().size()), benchmark::Counter::kIsRate);
  state.counters["pair_evals/s"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  state.counters["contacts/s"] = benchmark::Counter(contacts, benchmark::Counter::kIsRate);
  state.counters["Z"] = 2.0 * contacts / (steps * static_cast<double>(sim.particles().size()));
  state.counters["rebuilds"] = static_cast<double>(sim.rebuilds());
  state.counters["wall_contacts"] = static_cast<double>(sim.stats().wall_contacts);
  parallel_min_items() = 4096;
}

void Step(benchmark::State& state) {
  run_steps(state, packing(state.range(0)));
}

void BoxStep(benchmark::State& state) {
  run_steps(state, box_packing(state.range(0)));
}
} // namespace

BENCHMARK(Step)
    ->ArgsProduct({{1000, 10000, 40000, 100008}, {1, 2}, {0, 1}})
    ->ArgNames({"N", "threads", "last_only"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BoxStep)
    ->ArgsProduct({{1000, 5000}, {1, 2}, {0, 1}})
    ->ArgNames({"N", "threads", "last_only"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

int main(int argc, char** argv) {
  return wetdem::bench::run_with_ratios(argc, argv, wetdem::bench::RatioMeasure::cpu_per_batch_item);
}
