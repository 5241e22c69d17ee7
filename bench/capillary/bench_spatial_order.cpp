// Spatial order (dem/spatial_order.hpp, issue #20 item 2): the DEM step on a packing in a spatially coherent
// order against the same packing in random order, without and with the Morton re-sort at every rebuild.
//   bench_spatial_order [--benchmark_filter=...]
// Packings: random loose packing (beta(1, 1) by mass, d = 0.16-0.24 mm, seed 2015) expanded to 10 kPa
// (bench_packings.hpp), tiled periodically: 100008 = 3704 x 27, 1000000 = 1000 x 1000. Tiled, a packing is
// in a spatially coherent order (copy by copy); input:1 shuffles it (dem::Numbering::shuffled, seed 1), the
// order a generator drawing positions at random gives. order:0 keeps the memory order (spatial_order none),
// order:1 sorts along the Morton curve, order:2 along the Hilbert curve. Families, dry (DryOrder) and with bridges (BridgeOrder: toroidal law, or
// WETDEM_BENCH_LAW=table with WETDEM_BRIDGE_TABLE; drying path, variant reduce, suction 2 kPa), no servo:
//   {Dry,Bridge}Order/N/input/order   run(10) after 20 settling steps; CPU time per step, and its ratio to
//                                     the family's first run (coherent input, no sort)
//   Rebuild/N/order                   what the sort adds to a neighbour-list rebuild: a Simulation built on
//   the
//                                     shuffled packing (one rebuild: fold, [sort,] pair search), per build
// Counters: pairs, bridges, rebuilds.
#include "bench_law.hpp"
#include "bench_packings.hpp"
#include "capillary/capillary_forces.hpp"
#include "dem/packing_numbering.hpp"
#include "dem/packing_random.hpp"
#include "ratio_reporter.hpp"

#include <cstdlib>
#include <map>
#include <memory>

using namespace wetdem;

namespace {
constexpr int steps_per_iteration = 10;
constexpr int settling_steps = 20;

const dem::Packing& tiled_packing(std::int64_t n) {
  static std::map<std::int64_t, dem::Packing> cache;
  if (const auto it = cache.find(n); it != cache.end()) return it->second;
  const std::map<std::int64_t, std::pair<std::size_t, int>> recipe{{100008, {3704, 3}},
                                                                   {1000000, {1000, 10}}};
  const auto [base, k] = recipe.at(n);
  dem::RandomPackingSpec spec;
  spec.count = base;
  spec.seed = 2015;
  const dem::Packing start = bench::expanded_to_stress(
      dem::random_loose_packing(dem::SizeDistribution::beta(1.6e-4, 2.4e-4, 1, 1), spec), 10e3, 200000);
  return cache.emplace(n, bench::tiled(start, k, k, k)).first->second;
}

dem::Packing input(std::int64_t n, bool shuffled) {
  dem::Packing pk = tiled_packing(n);
  if (shuffled) dem::renumber(pk.particles, dem::particle_order(pk.particles, dem::Numbering::shuffled, 1));
  return pk;
}

void run_order(benchmark::State& state, bool with_bridges) {
  dem::IntegrationParams params;
  params.spatial_order = static_cast<dem::SpatialOrder>(state.range(2)); // 0 none, 1 morton, 2 hilbert
  dem::Simulation sim(input(state.range(0), state.range(1) == 1), dem::ContactLaw{}, params);
  const char* law_name = std::getenv("WETDEM_BENCH_LAW");
  const auto law = bench::make_bench_law(law_name ? law_name : "toroidal");
  capillary::CapillarySettings settings;
  settings.variant = capillary::FusionVariant::reduce;
  std::unique_ptr<capillary::CapillaryPairForces> bridges;
  if (with_bridges) {
    bridges = std::make_unique<capillary::CapillaryPairForces>(*law, settings, 2000.0,
                                                               sim.particles().max_radius());
    sim.set_extra_forces(bridges.get());
  }
  sim.run(settling_steps);
  for (auto _ : state)
    sim.run(steps_per_iteration);
  state.counters["batch"] = steps_per_iteration; // the ratio reporter's CPU time per step
  state.counters["pairs"] = static_cast<double>(sim.pair_state().pairs.size());
  state.counters["bridges"] = bridges ? static_cast<double>(bridges->force_count()) : 0.0;
  state.counters["rebuilds"] = static_cast<double>(sim.rebuilds());
  sim.set_extra_forces(nullptr);
}

void DryOrder(benchmark::State& state) {
  run_order(state, false);
}
void BridgeOrder(benchmark::State& state) {
  run_order(state, true);
}

void Rebuild(benchmark::State& state) {
  dem::IntegrationParams params;
  params.spatial_order = state.range(1) == 1 ? dem::SpatialOrder::morton : dem::SpatialOrder::none;
  const dem::Packing pk = input(state.range(0), true);
  for (auto _ : state) {
    dem::Simulation sim(pk, dem::ContactLaw{}, params);
    benchmark::DoNotOptimize(sim.pair_state().pairs.data());
  }
}

void arguments(benchmark::internal::Benchmark* b) {
  b->ArgNames({"N", "input", "order"})->Unit(benchmark::kMillisecond)->UseRealTime();
  for (std::int64_t n : {100008, 1000000})
    for (int shuffled : {0, 1})
      for (int order : {0, 1, 2})
        b->Args({n, shuffled, order});
}
} // namespace

BENCHMARK(DryOrder)->Apply(arguments);
BENCHMARK(BridgeOrder)->Apply(arguments);
BENCHMARK(Rebuild)
    ->ArgsProduct({{100008, 1000000}, {0, 1}})
    ->ArgNames({"N", "order"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

int main(int argc, char** argv) {
  return wetdem::bench::run_with_ratios(argc, argv, wetdem::bench::RatioMeasure::cpu_per_batch_item);
}
