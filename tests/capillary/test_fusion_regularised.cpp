// The fusion-rule registry and the regularised rules (fusion_regularised.hpp, issue #16), on hand-built
// configurations whose answers follow from geometry, and against the paper's count: a band narrower than
// every margin of a network must give the paper's numbers to the bit (integral m_eff, the same eqs. 5 and 6).
#include "bridge/law.hpp"
#include "capillary/bridge_network.hpp"
#include "capillary/fusion_regularised.hpp"
#include "capillary/network_builder.hpp"
#include "capillary/suction_test.hpp"
#include "capillary/water_state.hpp"
#include "core/errors.hpp"
#include "dem/deterministic_sum.hpp"
#include "fusion_configurations.hpp"
#include "scene/parse.hpp"
#include "small_random_packing.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <omp.h>

using namespace wetdem;
using namespace wetdem::capillary;
using std::numbers::pi;
using testing::cubic_star;
using testing::deg;

namespace {

struct Evaluated {
  std::vector<int> m;
  std::vector<double> m_eff;
};
Evaluated evaluate(RegularisedFusion& f, const BridgeEnds& b, OverlapMeasure measure, double band,
                   std::size_t particles = 7) {
  Evaluated e;
  f.evaluate(particles, b, measure, band, e.m, e.m_eff);
  return e;
}
} // namespace

TEST_CASE("the fusion-rule registry: one row per variant, parsed and named from it", "[capillary][fusion]") {
  const auto rules = fusion_rules();
  REQUIRE(rules.size() == 6);
  for (std::size_t k = 0; k < rules.size(); ++k) {
    CHECK(static_cast<std::size_t>(rules[k].variant) == k); // enum order: fusion_rule() indexes the table
    CHECK(parse_fusion_variant(rules[k].name) == rules[k].variant);
    CHECK(to_string(rules[k].variant) == rules[k].name);
    CHECK(std::string(rules[k].source).size() > 10);
  }
  CHECK(fusion_variant_names() == "none, binary, reduce, paper, smooth, hysteresis");
  CHECK_THROWS_WITH(parse_fusion_variant("soft"), Catch::Contains("none, binary, reduce, paper, smooth"));
  // The paper's variant: eq. (6) force, the paper's count, eq. (5) (what network_builder used to
  // special-case).
  const FusionRule& paper = fusion_rule(FusionVariant::paper);
  CHECK(paper.force == FusedForce::reduced);
  CHECK(paper.measure == OverlapMeasure::count);
  CHECK(paper.redistributes_air);
  CHECK_FALSE(paper.uses_band());
  CHECK_FALSE(fusion_rule(FusionVariant::reduce).redistributes_air);
  CHECK(fusion_rule(FusionVariant::smooth).uses_band());
  CHECK(fusion_rule(FusionVariant::smooth).redistributes_air);
  CHECK(fusion_rule(FusionVariant::hysteresis).uses_band());
  // An integral real fusion number gives the int overload's bits.
  CHECK(fused_force(FusedForce::reduced, 0.3, 7.0) == fused_force(FusionVariant::paper, 0.3, 7));
  CHECK(fused_force(FusedForce::reduced, 2.0, 0.5) == 2.0 / 1.5);
}

TEST_CASE("the smooth weight ramps 0 -> 1 across the band, centred on first touch", "[capillary][fusion]") {
  const double b = 2 * deg;
  CHECK(ramp_weight(-b, b) == 0.0);
  CHECK(ramp_weight(-0.5 * b, b) == 0.0);
  CHECK(ramp_weight(0.0, b) == 0.5);
  CHECK(ramp_weight(0.25 * b, b) == 0.75);
  CHECK(ramp_weight(0.5 * b, b) == 1.0);
  CHECK(ramp_weight(3.0, b) == 1.0);
}

TEST_CASE("smooth rule on the simple cubic star: m_eff = 4 w(2 delta - 90 deg)", "[capillary][fusion]") {
  // Each bridge end on particle 0 meets the 4 perpendicular ends at margin s = 2 delta - 90 deg (the far
  // ends carry one bridge each): m = 4 H(s), m_eff = 4 w(s).
  RegularisedFusion f;
  const double band = 4 * deg;
  for (const double delta_deg : {40.0, 44.0, 44.5, 45.0, 45.5, 46.0, 50.0}) {
    CAPTURE(delta_deg);
    const Evaluated e = evaluate(f, cubic_star(delta_deg * deg), OverlapMeasure::ramp, band);
    const double s = (2 * delta_deg - 90) * deg;
    for (std::size_t k = 0; k < 6; ++k) {
      CHECK(e.m[k] == (s >= 0 ? 4 : 0));
      CHECK(e.m_eff[k] == Approx(4 * ramp_weight(s, band)).margin(1e-12));
    }
  }
  CHECK_THROWS_AS(evaluate(f, cubic_star(45 * deg), OverlapMeasure::ramp, 0.0), InputError);
}

TEST_CASE("hysteresis: fuse at +band, unfuse at -band, the previous state in between",
          "[capillary][fusion]") {
  RegularisedFusion f;
  const double band = 2 * deg;
  // (filling angle, expected m_eff): margins +1, -1, -2, +1, +2 deg in this order
  const std::pair<double, double> path[] = {{45.5, 4}, {44.5, 4}, {44.0, 0}, {45.5, 0}, {46.0, 4}};
  for (const auto& [delta_deg, expected] : path) {
    CAPTURE(delta_deg);
    const Evaluated e = evaluate(f, cubic_star(delta_deg * deg), OverlapMeasure::hysteresis, band);
    for (std::size_t k = 0; k < 6; ++k) {
      CHECK(e.m_eff[k] == expected);
      CHECK(e.m[k] == (delta_deg >= 45 ? 4 : 0)); // the paper's count alongside
    }
  }
  CHECK(f.history().started());
  CHECK(f.history().size() == 12); // 6 ends x 4 perpendicular partners / 2
}

TEST_CASE("a band narrower than every margin gives the paper's network to the bit", "[capillary][fusion]") {
  // Reference: the paper variant on the same packing and suction. The small random packing's smallest |s|
  // over its pairs of caps is far above 1e-9 deg, so w = H for every pair and m_eff = m exactly.
  const dem::Packing pk = test::small_random_packing();
  const auto law = bridge::make_bridge_law("toroidal");
  for (const double su : {3e2, 1e3, 3e3}) {
    CapillarySettings paper;
    const CandidatePairs pairs = candidate_pairs(
        pk, bridge_search_range(*law, pk.particles.max_radius(), su, paper), paper.contact_tolerance);
    const double pore = pk.cell.volume() - pk.particles.solid_volume();
    CapillarySettings smooth = paper;
    smooth.variant = FusionVariant::smooth;
    smooth.fusion_band = 1e-9 * deg;
    const BridgeNetwork a = build_bridge_network(*law, pk.particles.radius, pairs, su, paper, 8.0, pore);
    const BridgeNetwork b = build_bridge_network(*law, pk.particles.radius, pairs, su, smooth, 8.0, pore);
    CAPTURE(su);
    REQUIRE(a.size() == b.size());
    CHECK(mean_fusion_number(a.fusion) > 0.0);
    CHECK(a.fusion == b.fusion);
    for (std::size_t k = 0; k < a.size(); ++k)
      CHECK(b.fusion_weight[k] == static_cast<double>(a.fusion[k]));
    CHECK(a.force == b.force);
    CHECK(a.added_volume == b.added_volume);
    CHECK(a.air.saturation() == b.air.saturation());
    // A band of 4 deg moves them: m_eff is no longer integral everywhere.
    smooth.fusion_band = 4 * deg;
    const BridgeNetwork c = build_bridge_network(*law, pk.particles.radius, pairs, su, smooth, 8.0, pore);
    CHECK(c.fusion == a.fusion); // the paper's count is kept alongside
    CHECK(c.fusion_weight != b.fusion_weight);
  }
}

TEST_CASE("smooth fusion numbers do not depend on the thread count", "[capillary][fusion]") {
  const dem::Packing pk = test::small_random_packing();
  const auto law = bridge::make_bridge_law("toroidal");
  CapillarySettings s;
  s.variant = FusionVariant::smooth;
  s.fusion_band = 3 * deg;
  const CandidatePairs pairs =
      candidate_pairs(pk, bridge_search_range(*law, pk.particles.max_radius(), 2e3, s), s.contact_tolerance);
  dem::parallel_min_items() = 0;
  omp_set_num_threads(1);
  const BridgeNetwork one = build_bridge_forces(*law, pk.particles.radius, pairs, 2e3, s);
  omp_set_num_threads(2);
  const BridgeNetwork two = build_bridge_forces(*law, pk.particles.radius, pairs, 2e3, s);
  omp_set_num_threads(omp_get_num_procs());
  dem::parallel_min_items() = 4096;
  CHECK(one.fusion_weight == two.fusion_weight);
  CHECK(one.force == two.force);
  CHECK(mean_fusion_number(std::span<const double>(one.fusion_weight)) > 0.0);
}

TEST_CASE("[fusion] band_deg: only with a rule that takes a band, in range", "[capillary][fusion][scene]") {
  const std::string head = "[scene]\nname = \"s\"\n[packing]\nkind = \"simple_cubic\"\ncells = 2\n"
                           "diameter_mm = 0.2\n[bridges]\nlaw = \"toroidal\"\n[suction_test]\n"
                           "suctions_kPa = [1]\n[fusion]\n";
  const auto parse = [&](const std::string& fusion) { return scene::parse_scene(head + fusion, "f.toml"); };
  CHECK(parse("variant = \"smooth\"\n").fusion.band == Approx(default_fusion_band_deg * deg));
  CHECK(parse("variant = \"smooth\"\nband_deg = 0.5\n").fusion.band == Approx(0.5 * deg));
  CHECK(parse("variant = \"hysteresis\"\nband_deg = 1\n").fusion.variant == FusionVariant::hysteresis);
  CHECK_THROWS_WITH(parse("variant = \"paper\"\nband_deg = 1\n"),
                    Catch::Contains("band_deg") && Catch::Contains("smooth, hysteresis"));
  CHECK_THROWS_WITH(parse("variant = \"smooth\"\nband_deg = 0\n"), Catch::Contains("0 < band_deg <= 30"));
  CHECK_THROWS_WITH(parse("variant = \"smooth\"\nband_deg = 45\n"), Catch::Contains("0 < band_deg <= 30"));
}
