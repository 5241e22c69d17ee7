// The options that emulate the paper's platform (issue #15): [bridges] network = "contacts", [fusion]
// angle_rule = "yade-id-order", [packing] numbering. Each on a hand-made configuration where it must change
// the result, and where it cannot matter (equal spheres; a touching pair), bitwise the default. References:
// the geometry written out below (closed form), not a run of the code.
#include "bridge/law.hpp"
#include "capillary/network_builder.hpp"
#include "core/errors.hpp"
#include "dem/packing_numbering.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace wetdem;
using namespace wetdem::capillary;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

// Two bridges on particle 1 (the middle one), branch directions 100 deg apart. Particle 0 and 2 at the far
// ends; angle_i / angle_j as given (rad).
BridgeEnds two_bridges_on_particle_1(double a01_on0, double a01_on1, double a12_on1, double a12_on2) {
  BridgeEnds b;
  const Eigen::Vector3d u(1, 0, 0), v(std::cos(100 * deg), std::sin(100 * deg), 0);
  b.push_back(0, 1, u, a01_on0, a01_on1); // bridge 0-1: from 0 towards 1 along u; seen from 1: -u
  b.push_back(1, 2, v, a12_on1, a12_on2); // bridge 1-2: from 1 along v
  return b;
}
} // namespace

TEST_CASE("angle_rule yade-id-order gives the larger filling angle to the lower index",
          "[fusion][platform]") {
  // Seen from particle 1 the two branch directions are -u and v: angle between them 80 deg.
  // Own angles on particle 1: 30 + 30 = 60 < 80: no fusion. Under yade-id-order bridge 0-1's end on 1 (the
  // higher index) takes the smaller angle min(60, 30) = 30, bridge 1-2's end on 1 (the lower index) takes
  // max(30, 60) = 60: 30 + 60 = 90 >= 80, the caps meet, m = 1 on both bridges.
  const BridgeEnds b = two_bridges_on_particle_1(60 * deg, 30 * deg, 30 * deg, 60 * deg);
  CHECK(fusion_numbers(3, b, FusionAngleRule::own) == std::vector<int>{0, 0});
  CHECK(fusion_numbers(3, b, FusionAngleRule::yade_id_order) == std::vector<int>{1, 1});
  CHECK(fusion_numbers(3, b) == fusion_numbers(3, b, FusionAngleRule::own)); // the default
  // The reverse: own angles on particle 1 meet (50 + 40 = 90 >= 80); under Yade's order particle 1 takes
  // min(20, 50) = 20 of bridge 0-1 (1 is its higher index) and max(40, 10) = 40 of 1-2: 60 < 80, no fusion.
  const BridgeEnds c = two_bridges_on_particle_1(20 * deg, 50 * deg, 40 * deg, 10 * deg);
  CHECK(fusion_numbers(3, c, FusionAngleRule::own) == std::vector<int>{1, 1});
  CHECK(fusion_numbers(3, c, FusionAngleRule::yade_id_order) == std::vector<int>{0, 0});
  // The larger angle is capped at 90 deg (Yade's Delta1): 100 deg on the lower end counts as 90.
  BridgeEnds big;
  big.push_back(0, 1, Eigen::Vector3d(1, 0, 0), 10 * deg, 100 * deg);
  CHECK(fusion_test_angle(big, 0, false, FusionAngleRule::yade_id_order) == pi / 2);
  CHECK(fusion_test_angle(big, 0, true, FusionAngleRule::yade_id_order) == 10 * deg);
  CHECK(fusion_test_angle(big, 0, true, FusionAngleRule::own) == 100 * deg);
}

TEST_CASE("angle_rule has no effect on equal spheres", "[fusion][platform]") {
  // Equal spheres: both ends of a bridge have the same angle, so the rule cannot matter (angles < 90 deg).
  // Three touching spheres in an equilateral triangle: each sees the other two 60 deg apart.
  const double r = 1e-4;
  const std::vector<double> radius(3, r);
  const std::vector<Eigen::Vector3d> x{{0, 0, 0}, {2 * r, 0, 0}, {r, std::sqrt(3.0) * r, 0}};
  const auto law = bridge::make_bridge_law("toroidal");
  CandidatePairs pairs;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      pairs.push_back(i, j, x[static_cast<std::size_t>(j)] - x[static_cast<std::size_t>(i)]);
  CapillarySettings own, yade;
  own.variant = yade.variant = FusionVariant::reduce;
  yade.angle_rule = FusionAngleRule::yade_id_order;
  for (double su : {300.0, 3000.0}) {
    const BridgeNetwork a = build_bridge_forces(*law, radius, pairs, su, own);
    const BridgeNetwork b = build_bridge_forces(*law, radius, pairs, su, yade);
    REQUIRE(a.size() == 3);
    REQUIRE(a.ends.angle_i[0] < pi / 2);                        // below Yade's 90 deg cap
    if (su == 300.0) CHECK(a.fusion == std::vector<int>(3, 2)); // caps meet: the rule had something to change
    CHECK(a.fusion == b.fusion);
    CHECK(a.force == b.force);
  }
}

TEST_CASE("network contacts: a gap within rupture holds no bridge unless it was a contact",
          "[network][platform]") {
  // Particles 0-1 touch; 1-2 are 2 um apart (within the toroidal rupture gap at 1 kPa for r = 0.1 mm, about
  // 0.2 r).
  const double r = 1e-4, gap = 2e-6, su = 1000.0;
  const std::vector<double> radius{r, r, r};
  CandidatePairs touching_then_gap;
  touching_then_gap.push_back(0, 1, Eigen::Vector3d(2 * r, 0, 0));
  touching_then_gap.push_back(1, 2, Eigen::Vector3d(2 * r + gap, 0, 0));
  const auto law = bridge::make_bridge_law("toroidal");
  REQUIRE(law->rupture_gap(r, r, su, 0.0, 0.0728) > gap);
  CapillarySettings within, contacts;
  contacts.network = BridgeNetworkRule::contacts;
  const BridgeNetwork a = build_bridge_forces(*law, radius, touching_then_gap, su, within);
  const BridgeNetwork b = build_bridge_forces(*law, radius, touching_then_gap, su, contacts);
  CHECK(a.size() == 2);
  REQUIRE(b.size() == 1); // only the contact
  CHECK(b.ends.i[0] == 0);
  CHECK(b.ends.j[0] == 1);
  CHECK(b.pendular_volume[0] == a.pendular_volume[0]); // the same bridge, bitwise

  // A bridge formed at contact is kept while the spheres separate within rupture (Yade keeps the
  // interaction), and lost at rupture; it does not form again without a new contact.
  NetworkBuilder builder;
  BridgeNetwork net;
  CandidatePairs pair;
  pair.push_back(0, 1, Eigen::Vector3d(2 * r, 0, 0));
  builder.build_forces(*law, radius, pair, su, contacts, net);
  CHECK(net.size() == 1);
  pair.branch[0] = Eigen::Vector3d(2 * r + gap, 0, 0); // separated, within rupture: kept
  builder.build_forces(*law, radius, pair, su, contacts, net);
  CHECK(net.size() == 1);
  pair.branch[0] = Eigen::Vector3d(2 * r + 0.9 * r, 0, 0); // past rupture: gone
  builder.build_forces(*law, radius, pair, su, contacts, net);
  CHECK(net.size() == 0);
  pair.branch[0] = Eigen::Vector3d(2 * r + gap, 0, 0); // back within rupture, no contact: no bridge
  builder.build_forces(*law, radius, pair, su, contacts, net);
  CHECK(net.size() == 0);
  pair.branch[0] = Eigen::Vector3d(2 * r, 0, 0); // a new contact: a new bridge
  builder.build_forces(*law, radius, pair, su, contacts, net);
  CHECK(net.size() == 1);
}

TEST_CASE("network contacts has no effect where every candidate touches", "[network][platform]") {
  const double r = 1e-4;
  const std::vector<double> radius{r, 2 * r, r};
  CandidatePairs pairs;
  pairs.push_back(0, 1, Eigen::Vector3d(3 * r, 0, 0));
  pairs.push_back(1, 2, Eigen::Vector3d(0, 3 * r, 0));
  const auto law = bridge::make_bridge_law("toroidal");
  CapillarySettings within, contacts;
  contacts.network = BridgeNetworkRule::contacts;
  const BridgeNetwork a = build_bridge_forces(*law, radius, pairs, 2000.0, within);
  const BridgeNetwork b = build_bridge_forces(*law, radius, pairs, 2000.0, contacts);
  CHECK(a.size() == 2);
  CHECK(a.pendular_volume == b.pendular_volume);
  CHECK(a.force == b.force);
  CHECK(a.fusion == b.fusion);
}

TEST_CASE("numbering reorders the particles, not the packing", "[packing][platform]") {
  dem::Particles p;
  const std::vector<double> radii{1e-4, 3e-4, 2e-4, 3e-4, 1e-4};
  for (std::size_t k = 0; k < radii.size(); ++k)
    p.add(dem::Vec3(static_cast<double>(k), 0, 0), radii[k]);
  CHECK(dem::particle_order(p, dem::Numbering::generation, 7) == std::vector<std::size_t>{0, 1, 2, 3, 4});
  // decreasing radius, ties in generation order
  CHECK(dem::particle_order(p, dem::Numbering::largest_first, 7) == std::vector<std::size_t>{1, 3, 2, 0, 4});
  const auto s7 = dem::particle_order(p, dem::Numbering::shuffled, 7);
  CHECK(s7 == dem::particle_order(p, dem::Numbering::shuffled, 7)); // the seed decides
  CHECK(s7 != dem::particle_order(p, dem::Numbering::shuffled, 8));
  std::vector<std::size_t> sorted = s7;
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == std::vector<std::size_t>{0, 1, 2, 3, 4}); // a permutation
  dem::Particles q = p;
  dem::renumber(q, dem::particle_order(p, dem::Numbering::largest_first, 7));
  CHECK(q.radius == std::vector<double>{3e-4, 3e-4, 2e-4, 1e-4, 1e-4});
  CHECK(q.position[0].x() == 1.0);
  CHECK(q.mass[0] == p.mass[1]);
  CHECK_THROWS_AS(dem::renumber(q, {0, 0, 1, 2, 3}), InputError);
  CHECK_THROWS_AS(dem::parse_numbering("random"), InputError);
  CHECK(dem::to_string(dem::parse_numbering("largest-first")) == "largest-first");
}
