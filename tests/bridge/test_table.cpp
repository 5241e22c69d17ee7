// The table law against the Young-Laplace law it is generated from: exact at the nodes, <= 1e-4 between
// them, identical after an HDF5 round trip, identical on its cached (suction slice) and direct paths.
#include "bridge/law.hpp"
#include "bridge/table.hpp"
#include "bridge/young_laplace.hpp"
#include "core/errors.hpp"
#include "test_util.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <omp.h>
#include <random>
#include <string>

using namespace wetdem;
using namespace wetdem::bridge;
using wetdem::bridge::test::check_close;
using wetdem::bridge::test::rel;
using wetdem::bridge::test::small_table;

namespace {

std::string table_path() {
  return "test_bridge_table.h5";
} // in the test's working (build) folder
} // namespace

TEST_CASE("table reproduces young-laplace at its nodes", "[bridge][table]") {
  // At a node every Lagrange stencil weight is 0 or 1, so the table returns the stored young-laplace values:
  // tolerance 1e-12 (the stored roots V^(1/4), F^(1/2) squared back, and the node position recomputed).
  // w = 0 is the rupture gap itself, where either side may round to "just past rupture": w >= 1/32 here.
  const BridgeTable& t = small_table();
  for (int ik : {0, 4, 9})
    for (int is : {0, 13, 32})
      for (int iw : {1, 7, 32}) {
        const double k = std::exp(t.ln_ratio.at(ik)), s = std::exp(t.ln_suction.at(is)), w = t.w.at(iw);
        const double rupt = young_laplace_rupture_gap(k, s, 0.3);
        const double gap = rupt * (1.0 - w * w);
        const ScaledState ref = young_laplace_bridge({k, gap, s, 0.3});
        const ScaledState tab = interpolate_bridge(t, k, gap, s, 0.3);
        INFO("k " << k << " s " << s << " w " << w);
        REQUIRE(tab.exists);
        check_close(tab, ref, 1e-12);
      }
}

TEST_CASE("table interpolation error against young-laplace between the nodes", "[bridge][table]") {
  // 300 off-grid points, deterministic seed, over the table's domain with gaps up to 0.999 D_rupt. Reference:
  // young-laplace (accurate to ~1e-12). Tolerance: the law's promise, 1e-4 relative in V and F (measured on
  // this grid, see README: well below).
  const BridgeTable& t = small_table();
  std::mt19937_64 rng(20150101);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double max_v = 0, max_f = 0;
  for (int i = 0; i < 300; ++i) {
    const double k = std::exp(u(rng) * std::log(3.0)), s = std::exp(u(rng) * std::log(100.0));
    const double rupt = young_laplace_rupture_gap(k, s, 0.3);
    const double gap = 0.999 * u(rng) * rupt;
    const ScaledState ref = young_laplace_bridge({k, gap, s, 0.3});
    const ScaledState tab = interpolate_bridge(t, k, gap, s, 0.3);
    REQUIRE(tab.exists);
    max_v = std::max(max_v, rel(tab.volume, ref.volume));
    max_f = std::max(max_f, rel(tab.force, ref.force));
    CHECK(rel(tab.rupture_gap, ref.rupture_gap) <= 1e-6);
  }
  CHECK(max_v <= 1e-4);
  CHECK(max_f <= 1e-4);
}

TEST_CASE("table HDF5 round trip and the table law", "[bridge][table]") {
  const BridgeTable& t = small_table();
  write_bridge_table(t, table_path());
  const BridgeTable back = read_bridge_table(table_path());
  CHECK(back.nodes == t.nodes); // bit-for-bit
  CHECK(back.ln_rupture == t.ln_rupture);
  CHECK(back.grid.contact_angle == t.grid.contact_angle);
  CHECK(back.generator.quadrature_tolerance == t.generator.quadrature_tolerance);
  CHECK(back.generated_by.find("young-laplace") != std::string::npos);
  BridgeLawOptions opt;
  opt.table_file = table_path();
  const auto law = make_bridge_law("table", opt);
  CHECK(law->name() == "table");
  // SI query: r1 = 50 um, r2 = 100 um (k = 2), Su r1 / gamma = 20.
  const double r1 = 5e-5, g = 0.0728, su = 20.0 * g / r1;
  const double rupt = law->rupture_gap(r1, 2.0 * r1, su, 0.3, g);
  CHECK(rel(rupt / r1, young_laplace_rupture_gap(2.0, 20.0, 0.3)) <= 1e-6);
  const BridgeState a = law->evaluate({r1, 2.0 * r1, 0.4 * rupt, su, 0.3, g});
  const BridgeState b = law->evaluate({2.0 * r1, r1, 0.4 * rupt, su, 0.3, g}); // swapped spheres
  const ScaledState ref = young_laplace_bridge({2.0, 0.4 * rupt / r1, 20.0, 0.3});
  REQUIRE(a.exists);
  CHECK(rel(a.volume / (r1 * r1 * r1), ref.volume) <= 1e-4);
  CHECK(rel(a.force / (g * r1), ref.force) <= 1e-4);
  CHECK(a.volume == b.volume); // the table is indexed by the smaller sphere: swapping is exact
  CHECK(a.force == b.force);
  CHECK(a.filling_angle_1 == b.filling_angle_2);
  CHECK(a.filling_angle_2 == b.filling_angle_1);
  CHECK_FALSE(law->evaluate({r1, 2.0 * r1, 1.0001 * rupt, su, 0.3, g}).exists);
  std::remove(table_path().c_str());
}

TEST_CASE("table law: the cached suction slice gives bitwise the direct result", "[bridge][table]") {
  TableLaw law(small_table());
  const double s = 7.3;
  std::vector<BridgeState> first;
  for (int i = 0; i < 200; ++i) { // past the slice threshold: later calls use the cached slice
    const double k = 1.0 + 0.01 * i;
    const double rupt = law.rupture_gap(1.0, k, s, 0.3, 1.0);
    first.push_back(law.evaluate({1.0, k, 0.5 * rupt, s, 0.3, 1.0}));
  }
  for (int i = 0; i < 200; ++i) {
    const double k = 1.0 + 0.01 * i;
    const double rupt = interpolate_bridge(law.table(), k, 0.0, s, 0.3).rupture_gap;
    const ScaledState direct = interpolate_bridge(law.table(), k, 0.5 * rupt, s, 0.3);
    CHECK(first[static_cast<std::size_t>(i)].volume == direct.volume);
    CHECK(first[static_cast<std::size_t>(i)].force == direct.force);
    CHECK(first[static_cast<std::size_t>(i)].filling_angle_1 == direct.filling_angle_1);
  }
}

TEST_CASE("table law: outside the table is an InputError naming the value", "[bridge][table]") {
  TableLaw law(small_table());
  CHECK_THROWS_WITH(law.evaluate({1.0, 1.0, 0.0, 200.0, 0.3, 1.0}), Catch::Contains("Su / gamma"));
  CHECK_THROWS_WITH(law.evaluate({1.0, 1.0, 0.0, 0.5, 0.3, 1.0}), Catch::Contains("Su / gamma"));
  CHECK_THROWS_WITH(law.evaluate({1.0, 4.0, 0.0, 10.0, 0.3, 1.0}), Catch::Contains("ratio"));
  CHECK_THROWS_WITH(law.evaluate({1.0, 1.0, 0.0, 10.0, 0.0, 1.0}), Catch::Contains("contact angle"));
  CHECK_THROWS_WITH(read_bridge_table("no-such-table.h5"), Catch::Contains("no-such-table.h5"));
  CHECK_THROWS_WITH(make_bridge_law("table"), Catch::Contains("bridge-table"));
  BridgeTableGrid bad;
  bad.gap_nodes = 3;
  CHECK_THROWS_WITH(generate_bridge_table(bad), Catch::Contains("gap_nodes"));
}

TEST_CASE("table generation does not depend on the thread count", "[bridge][table]") {
  // Every node is computed on its own, so 1 and 2 threads give the same table bit for bit.
  const BridgeTableGrid g{.ratio_max = 2.0,
                          .ratio_nodes = 4,
                          .suction_min = 1.0,
                          .suction_max = 10.0,
                          .suction_nodes = 6,
                          .gap_nodes = 5};
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const BridgeTable one = generate_bridge_table(g);
  omp_set_num_threads(2);
  const BridgeTable two = generate_bridge_table(g);
  omp_set_num_threads(before);
  CHECK(one.nodes == two.nodes);
  CHECK(one.ln_rupture == two.ln_rupture);
}
