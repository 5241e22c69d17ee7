// Cost of the capillary bridges in a relaxed skeleton: the bridges act as DEM pair forces every DEM step
// (capillary::CapillaryPairForces on dem::Simulation), so their per-step cost adds to the DEM's.
//   bench_relaxed_step [--benchmark_filter=...]
// Packings: random loose packing (diameters 0.1-0.2 mm, beta(1, 1) by mass, seed 2015) expanded to 10 kPa at
// 0.5 deg, then tiled periodically to the size (1000 = 1000 x 1, 10000 = 1250 x 8), held at 10 kPa by the
// cell servo; table law, drying path, variant reduce, suction 2 kPa; 300 steps with the bridges before
// timing. Families (the first run of each is its baseline, every run prints its ratio to it):
//   RelaxedStep/N/capillary/threads/last_only   10 DEM steps, without (capillary:0) and with the bridges, by
//                                     step() (last_only:0) or run(10) (last_only:1); CPU time per step
//   CapillaryAdd/N/threads            the bridges alone (CapillaryPairForces::add on the step's pair list)
// Counters: bridges, Verlet candidates. The table law reads WETDEM_BRIDGE_TABLE if set;
// WETDEM_BENCH_PACKINGS=DIR keeps the prepared packings in DIR.
#include "bench_law.hpp"
#include "bench_packings.hpp"
#include "capillary/capillary_forces.hpp"
#include "dem/deterministic_sum.hpp"
#include "dem/packing_random.hpp"
#include "packing_text.hpp"
#include "ratio_reporter.hpp"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <omp.h>

using namespace wetdem;

namespace {
constexpr double suction = 2000.0; // Pa
// Each RelaxedStep iteration: this many steps, by step() (every diagnostic, last_only:0) or one run()
// (diagnostics at its last step only, as relax() between its checks; last_only:1).
constexpr int steps_per_iteration = 10;

dem::Packing expanded(std::size_t n) {
  dem::RandomPackingSpec spec;
  spec.count = n;
  spec.seed = 2015;
  return bench::expanded_to_stress(
      dem::random_loose_packing(dem::SizeDistribution::beta(1e-4, 2e-4, 1, 1), spec), 10e3, 200000);
}

dem::Packing prepared(std::int64_t n) {
  const std::map<std::int64_t, std::pair<std::size_t, int>> recipe{{1000, {1000, 1}}, {10000, {1250, 2}}};
  const auto [base, k] = recipe.at(n);
  return bench::tiled(expanded(base), k, k, k);
}

// Prepared once per process; with WETDEM_BENCH_PACKINGS=DIR kept in DIR/relaxed-N.txt across runs (the
// preparation takes minutes, longer under valgrind).
const dem::Packing& packing(std::int64_t n) {
  static std::map<std::int64_t, dem::Packing> cache;
  if (const auto it = cache.find(n); it != cache.end()) return it->second;
  const char* dir = std::getenv("WETDEM_BENCH_PACKINGS");
  if (!dir) return cache.emplace(n, prepared(n)).first->second;
  const std::string file = std::string(dir) + "/relaxed-" + std::to_string(n) + ".txt";
  if (!std::filesystem::exists(file)) bench::write_packing_text(file, prepared(n));
  return cache.emplace(n, bench::read_packing_text(file)).first->second;
}

// A simulation of packing n under the 10 kPa servo with the bridges attached and settled for 300 steps.
struct Relaxed {
  std::unique_ptr<bridge::BridgeLaw> law = bench::make_bench_law("table");
  capillary::CapillarySettings settings;
  dem::Simulation sim;
  std::unique_ptr<capillary::CapillaryPairForces> bridges;
  explicit Relaxed(std::int64_t n, bool capillary) : sim(packing(n), dem::ContactLaw{}) {
    settings.variant = capillary::FusionVariant::reduce;
    dem::StressServo servo;
    servo.mode = dem::ServoMode::cell;
    servo.target = 10e3;
    sim.set_servo(servo);
    bridges = std::make_unique<capillary::CapillaryPairForces>(*law, settings, suction,
                                                               sim.particles().max_radius());
    if (capillary) sim.set_extra_forces(bridges.get());
    sim.run(300);
  }
};

void set_threads(int threads) {
  omp_set_num_threads(threads);
  dem::parallel_min_items() = threads > 1 ? 0 : 4096;
}

void counters(benchmark::State& state, const Relaxed& r) {
  state.counters["bridges"] = static_cast<double>(r.bridges->force_count());
  state.counters["candidates"] = static_cast<double>(r.sim.pair_state().pairs.size());
}

void RelaxedStep(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(2)));
  const bool every_step = state.range(3) == 0;
  Relaxed r(state.range(0), state.range(1) == 1);
  for (auto _ : state) {
    if (every_step) {
      for (int s = 0; s < steps_per_iteration; ++s)
        r.sim.step();
    } else {
      r.sim.run(steps_per_iteration);
    }
  }
  counters(state, r);
  state.counters["batch"] = steps_per_iteration; // the ratio reporter's CPU time per step
  set_threads(omp_get_num_procs());
}

void CapillaryAdd(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(1)));
  Relaxed r(state.range(0), true);
  const dem::ForceContext ctx{r.sim.cell(), r.sim.pair_state().pairs, r.sim.time(), r.sim.timestep()};
  for (auto _ : state) {
    dem::StressAccumulator stress;
    r.bridges->add(ctx, r.sim.particles(), stress);
    benchmark::DoNotOptimize(stress.sum.data());
  }
  counters(state, r);
  set_threads(omp_get_num_procs());
}
} // namespace

BENCHMARK(RelaxedStep)
    ->ArgsProduct({{1000, 10000}, {0, 1}, {1, 2}, {0, 1}})
    ->ArgNames({"N", "capillary", "threads", "last_only"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(CapillaryAdd)
    ->ArgsProduct({{1000, 10000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

int main(int argc, char** argv) {
  return wetdem::bench::run_with_ratios(argc, argv, wetdem::bench::RatioMeasure::cpu_per_batch_item);
}
