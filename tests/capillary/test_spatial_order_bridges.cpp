// The capillary bridges on a DEM that re-sorts its particles (dem/spatial_order.hpp): the pair histories
// follow the particles (CapillaryPairForces::permute), the records and the returned packing are by original
// id, and the sorted run is the same on 1 and 2 threads.
#include "bridge/law.hpp"
#include "capillary/capillary_forces.hpp"
#include "capillary/suction_test.hpp"
#include "dem/deterministic_sum.hpp"
#include "small_random_packing.hpp"

#include <catch2/catch.hpp>
#include <omp.h>

using namespace wetdem;
using namespace wetdem::capillary;

namespace {
// Two suctions of a relaxed skeleton on the loose packing (pulled together by its bridges); the hysteresis
// fusion rule keeps its fused cap pairs across steps and rebuilds.
struct Run {
  std::vector<SuctionRecord> records;
  dem::Packing packing;
};
Run relaxed(dem::SpatialOrder order, FusionVariant variant, int threads, std::int64_t steps) {
  omp_set_num_threads(threads);
  dem::parallel_min_items() = 256;
  Run r{{}, test::small_random_packing()};
  SuctionTestSettings s;
  s.skeleton = Skeleton::relaxed;
  s.capillary.variant = variant;
  s.suctions = {2000.0, 4000.0};
  s.relaxation.max_steps = steps;
  s.relaxation.integration.spatial_order = order;
  const auto law = bridge::make_bridge_law("toroidal");
  r.records = run_suction_test(r.packing, *law, s);
  omp_set_num_threads(omp_get_num_procs());
  dem::parallel_min_items() = 4096;
  return r;
}
} // namespace

TEST_CASE("a sorted relaxed suction test is identical on 1 and 2 threads",
          "[capillary][order][determinism]") {
  // Reference: the 1-thread sorted run; bitwise (the order is a function of the positions, every sum has a
  // fixed order).
  const Run one = relaxed(dem::SpatialOrder::morton, FusionVariant::hysteresis, 1, 300);
  const Run two = relaxed(dem::SpatialOrder::morton, FusionVariant::hysteresis, 2, 300);
  REQUIRE(one.records.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(one.records[k].relaxation_steps == two.records[k].relaxation_steps);
    CHECK(one.records[k].saturation == two.records[k].saturation);
    CHECK(one.records[k].suction_stress == two.records[k].suction_stress);
    CHECK(one.records[k].bridges == two.records[k].bridges);
  }
  CHECK(one.packing.particles.position == two.packing.particles.position);
}

TEST_CASE("sorted and unsorted relaxed suction tests agree to round-off, by original id",
          "[capillary][order]") {
  // Reference: the unsorted run. Both take the same per-pair forces; only the order of the terms of the sums
  // differs, so after a few steps the states differ by round-off grown over the steps (measured below 1e-15
  // of the cell here), while a particle or a pair history on the wrong index would move results by their
  // own size. Bound: 1e-12 relative, far above the round-off and far below any such error.
  for (FusionVariant v : {FusionVariant::reduce, FusionVariant::hysteresis}) {
    const Run none = relaxed(dem::SpatialOrder::none, v, 1, 40);
    const Run morton = relaxed(dem::SpatialOrder::morton, v, 1, 40);
    REQUIRE(none.records.size() == 2);
    for (std::size_t k = 0; k < 2; ++k) {
      CHECK(none.records[k].bridges == morton.records[k].bridges);
      CHECK(none.records[k].saturation == Approx(morton.records[k].saturation).epsilon(1e-12));
      CHECK(none.records[k].suction_stress == Approx(morton.records[k].suction_stress).epsilon(1e-12));
      CHECK(none.records[k].mean_fusion_number ==
            Approx(morton.records[k].mean_fusion_number).epsilon(1e-12));
    }
    const double L = none.packing.cell.lengths().maxCoeff();
    double moved = 0.0, differ = 0.0;
    const dem::Packing start = test::small_random_packing();
    for (std::size_t i = 0; i < none.packing.particles.size(); ++i) {
      moved = std::max(moved, (none.packing.particles.position[i] - start.particles.position[i]).norm());
      differ = std::max(differ,
                        (none.packing.particles.position[i] - morton.packing.particles.position[i]).norm());
    }
    CHECK(moved > 1e-6 * L); // the bridges moved the particles
    CHECK(differ <= 1e-12 * L);
    CHECK(none.packing.particles.radius == morton.packing.particles.radius); // by original id
  }
}

TEST_CASE("the bridges' pair histories follow a permutation of the particles", "[capillary][order]") {
  // Held pairs (network = "contacts") are keys i * 2^32 + j, kept sorted: relabelled, orientation kept.
  const auto law = bridge::make_bridge_law("toroidal");
  CapillaryPairForces bridges(*law, CapillarySettings{}, 2000.0, 1e-4);
  const auto key = [](std::uint64_t i, std::uint64_t j) { return i << 32 | j; };
  bridges.builder().held_pairs() = {key(0, 1), key(0, 3), key(2, 3)};
  const std::vector<std::uint32_t> new_from_old{3, 0, 1, 2}; // particle 0 -> 3, 1 -> 0, 2 -> 1, 3 -> 2
  bridges.permute(new_from_old);
  CHECK(bridges.builder().held_pairs() == std::vector<std::uint64_t>{key(1, 2), key(3, 0), key(3, 2)});
}
