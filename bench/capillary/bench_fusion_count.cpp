// Cost of the fusion count (capillary::FusionCounter::count, Wang & Li 2015 section 2.3) on a realistic
// bridge set: the bridges of a relaxed polydisperse packing at 2 kPa (table law, drying path), as the DEM
// hook counts them every step.
//   bench_fusion_count [--benchmark_filter=...]
// Packing: WETDEM_FUSION_PACKING=FILE (a packing text file, bench/yade/packing_text.hpp; bench/yade/run.sh
// writes out/bench-yade/relaxed10000.txt), else prepared in-process as run.sh's: 1250 spheres, diameters
// 0.1-0.2 mm, beta(1, 1) by mass, seed 1, expanded to 10 kPa at 0.5 deg, tiled 2 x 2 x 2 (minutes). The table
// law reads WETDEM_BRIDGE_TABLE if set (bench_law.hpp). Families (the first run of each is its baseline,
// every run prints its ratio to it):
//   FusionCount/relaxed/reference     every ordered pair of ends on a particle by caps_meet, std::cos/sin
//   FusionCount/relaxed/own           FusionCounter::count, angle rule own (the DEM's default)
//   FusionCount/relaxed/yade_id_order the same, angle rule yade-id-order
// One thread (the count's own OpenMP region runs on one). Counters: bridges, ends, particles, ns_per_end.
#include "bench_law.hpp"
#include "bench_packings.hpp"
#include "capillary/bridge_network.hpp"
#include "capillary/fusion.hpp"
#include "capillary/fusion_caps.hpp"
#include "capillary/suction_test.hpp"
#include "dem/packing_random.hpp"
#include "packing_text.hpp"
#include "ratio_reporter.hpp"

#include <cmath>
#include <cstdlib>
#include <omp.h>

using namespace wetdem;

namespace {
constexpr double suction = 2000.0; // Pa, bench/yade/run.sh's relaxed suction

dem::Packing prepared() {
  if (const char* file = std::getenv("WETDEM_FUSION_PACKING")) return bench::read_packing_text(file);
  dem::RandomPackingSpec spec;
  spec.count = 1250;
  spec.seed = 1;
  const auto psd = dem::SizeDistribution::beta(1e-4, 2e-4, 1.0, 1.0);
  return bench::tiled(bench::expanded_to_stress(dem::random_loose_packing(psd, spec), 10e3, 400000), 2, 2, 2);
}

// The bridges of the packing (prepared once per process).
struct BridgeSet {
  std::size_t particles = 0;
  capillary::BridgeEnds ends;
};
const BridgeSet& bridge_set() {
  static const BridgeSet set = [] {
    const dem::Packing packing = prepared();
    const auto law = bench::make_bench_law("table");
    capillary::CapillarySettings s;
    s.variant = capillary::FusionVariant::reduce;
    const double range = capillary::bridge_search_range(*law, packing.particles.max_radius(), suction, s);
    const capillary::CandidatePairs pairs = capillary::candidate_pairs(packing, range, s.contact_tolerance);
    BridgeSet b;
    b.particles = packing.particles.size();
    b.ends = capillary::build_bridge_forces(*law, packing.particles.radius, pairs, suction, s).ends;
    return b;
  }();
  return set;
}

// The definition, one pair at a time: per particle, each end against every other bridge's end (caps_meet
// with the library's cos / sin): the baseline the counter is measured against.
void reference_count(const capillary::BridgeIncidence& inc, const capillary::BridgeEnds& b,
                     std::vector<int>& m) {
  std::fill(m.begin(), m.end(), 0);
  for (std::size_t p = 0; p + 1 < inc.offset.size(); ++p)
    for (std::uint32_t x = inc.offset[p]; x < inc.offset[p + 1]; ++x)
      for (std::uint32_t y = inc.offset[p]; y < inc.offset[p + 1]; ++y) {
        const std::uint32_t ex = inc.end[x], ey = inc.end[y];
        if (ex / 2 == ey / 2) continue; // a sphere's bridge to its own image
        const double sx = ex % 2 ? -1.0 : 1.0, sy = ey % 2 ? -1.0 : 1.0;
        const double dot = sx * sy * b.normal[ex / 2].dot(b.normal[ey / 2]);
        const double ax = capillary::fusion_test_angle(b, ex / 2, ex % 2 == 1,
                                                       capillary::FusionAngleRule::own),
                     ay = capillary::fusion_test_angle(b, ey / 2, ey % 2 == 1,
                                                       capillary::FusionAngleRule::own);
        m[ex / 2] +=
            capillary::detail::caps_meet(dot, ax, ay, std::cos(ax), std::sin(ax), std::cos(ay), std::sin(ay));
      }
}

void counters(benchmark::State& state, const BridgeSet& set) {
  const auto ends = static_cast<double>(2 * set.ends.size());
  state.counters["bridges"] = static_cast<double>(set.ends.size());
  state.counters["ends"] = ends;
  state.counters["particles"] = static_cast<double>(set.particles);
  state.counters["ns_per_end"] =
      benchmark::Counter(ends, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void Reference(benchmark::State& state) {
  const BridgeSet& set = bridge_set();
  capillary::BridgeIncidence inc;
  inc.update(set.particles, set.ends, false);
  std::vector<int> m(set.ends.size());
  for (auto _ : state) {
    reference_count(inc, set.ends, m);
    benchmark::DoNotOptimize(m.data());
  }
  counters(state, set);
}

void Counter(benchmark::State& state, capillary::FusionAngleRule rule) {
  omp_set_num_threads(1);
  const BridgeSet& set = bridge_set();
  capillary::FusionCounter counter;
  std::vector<int> m;
  for (auto _ : state) {
    counter.count(set.particles, set.ends, m, rule);
    benchmark::DoNotOptimize(m.data());
  }
  counters(state, set);
}
} // namespace

BENCHMARK(Reference)->Name("FusionCount/relaxed/reference")->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_CAPTURE(Counter, own, capillary::FusionAngleRule::own)
    ->Name("FusionCount/relaxed/own")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Counter, yade_id_order, capillary::FusionAngleRule::yade_id_order)
    ->Name("FusionCount/relaxed/yade_id_order")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

int main(int argc, char** argv) {
  return wetdem::bench::run_with_ratios(argc, argv);
}
