// Properties every suction-controlled bridge law must have, checked for each law of the registry
// (bridge/registry.hpp) whose row asks for them: results depend only on (r2/r1, D/r1, Su r1/gamma, theta_c);
// swapping the spheres swaps delta_1 and delta_2. A new law's row picks these tests up by itself.
#include "bridge/law.hpp"
#include "bridge/registry.hpp"
#include "test_util.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

using namespace wetdem::bridge;
using wetdem::bridge::test::check_close;
using wetdem::bridge::test::rel;

namespace {

std::vector<std::string> suction_laws() {
  std::vector<std::string> names;
  for (const BridgeLawRow& row : bridge_laws())
    if (row.contract_tests) names.emplace_back(row.name);
  return names;
}

struct Case {
  double r2, gap, s, theta;
};
const Case cases[] = {
    {1.0, 0.0, 10.0, 0.0}, {2.5, 0.01, 3.0, 0.3}, {7.0, 0.002, 300.0, 0.6}, {1.5, 0.0, 0.05, 0.1}};
} // namespace

TEST_CASE("bridge laws depend only on the dimensionless groups", "[bridge][properties]") {
  // The same dimensionless bridge at r1 = 1 m, gamma = 1 N/m and at r1 = 3.7e-5 m, gamma = 0.0728 N/m:
  // V / r1^3, F / (gamma r1), angles, r_n / r1, D_rupt / r1 agree to 1e-12 (the scaled inputs differ by a few
  // roundings; the laws' roots are well conditioned away from the fold).
  for (const auto& name : suction_laws()) {
    const auto law = make_bridge_law(name);
    for (const Case c : cases) {
      const double r1 = 3.7e-5, g = 0.0728;
      const BridgeState a = law->evaluate({1.0, c.r2, c.gap, c.s, c.theta, 1.0});
      const BridgeState b = law->evaluate({r1, c.r2 * r1, c.gap * r1, c.s * g / r1, c.theta, g});
      INFO(name << " r2 " << c.r2 << " gap " << c.gap << " s " << c.s);
      REQUIRE(a.exists);
      REQUIRE(b.exists);
      CHECK(rel(b.volume / (r1 * r1 * r1), a.volume) <= 1e-12);
      CHECK(rel(b.force / (g * r1), a.force) <= 1e-12);
      CHECK(rel(b.filling_angle_1, a.filling_angle_1) <= 1e-12);
      CHECK(rel(b.filling_angle_2, a.filling_angle_2) <= 1e-12);
      CHECK(rel(b.neck_radius / r1, a.neck_radius) <= 1e-12);
      CHECK(rel(b.rupture_gap / r1, a.rupture_gap) <= 1e-12);
    }
  }
}

TEST_CASE("swapping the spheres swaps the filling angles and nothing else", "[bridge][properties]") {
  // Tolerance 1e-12: the swapped problem is scaled by the other radius, so it differs by roundings only.
  for (const auto& name : suction_laws()) {
    const auto law = make_bridge_law(name);
    for (const Case c : cases) {
      const BridgeState a = law->evaluate({1.0, c.r2, c.gap, c.s, c.theta, 1.0});
      const BridgeState b = law->evaluate({c.r2, 1.0, c.gap, c.s, c.theta, 1.0});
      INFO(name << " r2 " << c.r2 << " gap " << c.gap << " s " << c.s);
      REQUIRE(a.exists == b.exists);
      BridgeState a_swapped = a;
      std::swap(a_swapped.filling_angle_1, a_swapped.filling_angle_2);
      check_close(b, a_swapped, 1e-12);
      CHECK(rel(b.neck_radius, a.neck_radius) <= 1e-12);
    }
  }
}

TEST_CASE("the per-thread branch caches do not change results", "[bridge][properties]") {
  // young-laplace and toroidal cache the fold and validity limit per (ratio, suction, contact angle):
  // alternating keys (misses) and repeated ones (hits) give bitwise the same bridges and rupture gaps.
  for (const auto& name : suction_laws()) {
    const auto law = make_bridge_law(name);
    const BridgeQuery a{1.0, 2.0, 0.01, 30.0, 0.3, 1.0}, b{1.0, 1.0, 0.0, 5.0, 0.0, 1.0};
    const BridgeState a1 = law->evaluate(a), b1 = law->evaluate(b), a2 = law->evaluate(a),
                      a3 = law->evaluate(a);
    INFO(name);
    CHECK(a1.volume == a2.volume);
    CHECK(a2.volume == a3.volume);
    CHECK(a1.force == a3.force);
    CHECK(a1.rupture_gap == a3.rupture_gap);
    CHECK(a1.filling_angle_2 == a3.filling_angle_2);
    CHECK(b1.volume != a1.volume);
    CHECK(law->rupture_gap(1.0, 2.0, 30.0, 0.3, 1.0) == a1.rupture_gap);
  }
}

TEST_CASE("the registry lists the laws make_bridge_law builds, under their own names", "[bridge][registry]") {
  REQUIRE(suction_laws().size() >= 2); // toroidal and young-laplace at least
  for (const BridgeLawRow& row : bridge_laws()) {
    INFO(row.name);
    CHECK(!row.summary.empty());
    if (row.name == "table")
      continue; // needs a table file (tests/bridge/test_table.cpp, test_table_memo.cpp)
    const auto law = make_bridge_law(row.name);
    CHECK(law->name() == row.name);
    // The memo each law declares for evaluate_pairs fits the one the caller holds per pair.
    CHECK(law->pair_memo_values() >= 0);
    CHECK(law->pair_memo_values() <= PairMemo::capacity);
  }
  CHECK_THROWS_WITH(make_bridge_law("circle"),
                    Catch::Contains("young-laplace, table, toroidal, willett, rabinovich, mikami"));
}
