// The Yade-format tables (bridge/yade_tables.hpp): the structure Yade 2023.02a's capillary law needs to load
// them (bench/yade/README.md, "Yade's table format"), and values equal to the law in Yade's normalisation (by
// the larger radius R2, force by 2 pi gamma R2, angles in degrees).
#include "bridge/law.hpp"
#include "bridge/yade_tables.hpp"
#include "bridge/young_laplace.hpp"
#include "test_util.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace wetdem::bridge;
using wetdem::bridge::test::rel;

namespace {
std::vector<double> numbers_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<double> v;
  for (double x; in >> x;)
    v.push_back(x);
  return v;
}
} // namespace

TEST_CASE("Yade M(r=...) tables: Yade's structure, rupture rows, values of the law", "[bridge][yade]") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wetdem-test-yade-tables-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  YadeTableGrid g;
  g.distances = 6;
  g.pressures = 16;
  g.p_min = 0.05;
  g.p_max = 1e3;
  g.contact_angle = 0.2;
  const auto law = make_bridge_law("young-laplace");
  const YadeTableReport rep = write_yade_tables(*law, dir.string(), g);
  REQUIRE(rep.paths.size() == 10);
  CHECK(rep.paths[2] == (dir / "M(r=1.25)").string());
  CHECK(rep.out_of_range == 0);
  long rows_read = 0;
  for (std::size_t f = 0; f < rep.paths.size(); ++f) {
    const double ratio = std::stod(yade_ratio_names()[f]);
    std::ifstream in(rep.paths[f]);
    std::string line;
    REQUIRE(std::getline(in, line));
    CHECK(line == yade_ratio_names()[f]); // the ratio as Yade's file name spells it
    REQUIRE(std::getline(in, line));
    const int blocks = std::stoi(line);
    CHECK(blocks >= 2);
    CHECK(blocks <= g.distances);
    double last_d = -1.0;
    for (int b = 0; b < blocks; ++b) {
      REQUIRE(std::getline(in, line));
      const std::vector<double> header = numbers_of(line);
      REQUIRE(header.size() == 8); // Yade reads 8 numbers per line; 6 made it abort ("Will segfault")
      const int n = static_cast<int>(header[0]);
      CHECK(n >= 2); // Yade interpolates within a block: it needs two rows
      for (std::size_t k = 1; k < 8; ++k)
        CHECK(header[k] == 0.0);
      double last_p = -1.0, d = 0.0;
      for (int i = 0; i < n; ++i) {
        REQUIRE(std::getline(in, line));
        const std::vector<double> row = numbers_of(line);
        REQUIRE(row.size() == 8);
        ++rows_read;
        if (i == 0) d = row[0];
        CHECK(row[0] == d); // one D* per block
        const double p = row[1];
        CHECK(p > last_p); // strictly increasing P* within a block
        last_p = p;
        CHECK(row[6] == 0.0);
        CHECK(row[7] == 0.0);
        // Reference: young-laplace in units of R1 = 1 (an independent route through the scaled solver),
        // converted to Yade's normalisation; 17 significant digits round-trip, the scalings differ by a few
        // ulps: 1e-12. Skipped at P* = 0 (the null bridge) and at the rupture row (checked below).
        if (p > 0.0 && i + 1 < n) {
          const ScaledState ref = young_laplace_bridge({ratio, d * ratio, p / ratio, g.contact_angle});
          REQUIRE(ref.exists);
          CHECK(rel(row[2], ref.volume / (ratio * ratio * ratio)) <= 1e-12);
          CHECK(rel(row[3], ref.force / (2.0 * std::numbers::pi * ratio)) <= 1e-12);
          CHECK(rel(row[4], ref.filling_angle_1 * 180.0 / std::numbers::pi) <= 1e-12);
          CHECK(rel(row[5], ref.filling_angle_2 * 180.0 / std::numbers::pi) <= 1e-12);
        }
      }
      CHECK(d > last_d);           // strictly increasing D* between blocks
      if (b == 0) CHECK(d == 0.0); // Yade indexes gaps below the first block out of bounds
      last_d = d;
      // The block's last row is the gap's rupture suction (bisection to 1e-12 in P*): there the law's rupture
      // gap equals D*, unless the gap outlives the grid's last P*.
      if (last_p < g.p_max && d > 0.0)
        CHECK(rel(law->rupture_gap(1.0 / ratio, 1.0, last_p, g.contact_angle, 1.0), d) <= 1e-9);
    }
    CHECK_FALSE(std::getline(in, line)); // nothing after the last block
  }
  CHECK(rows_read == rep.rows);
  std::filesystem::remove_all(dir);
}

TEST_CASE("Yade M(r=...) tables: a bad grid names the option", "[bridge][yade]") {
  const auto law = make_bridge_law("toroidal");
  YadeTableGrid g;
  g.distances = 1;
  CHECK_THROWS_WITH(write_yade_tables(*law, ".", g), Catch::Contains("--distances"));
  g = {};
  g.p_max = g.p_min;
  CHECK_THROWS_WITH(write_yade_tables(*law, ".", g), Catch::Contains("--p-max"));
  g = {};
  g.contact_angle = 2.0;
  CHECK_THROWS_WITH(write_yade_tables(*law, ".", g), Catch::Contains("--contact-angle"));
}
