// io/packing_import: x y z r text (Yade's ymport.text layout) and LAMMPS data files (atom_style sphere).
// The numbers are exact decimal fractions with short binary forms, so the reads are compared exactly.
#include "core/errors.hpp"
#include "io/packing_import.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;
using namespace wetdem::io;

TEST_CASE("xyzr text: blanks, commas, comments, blank lines", "[io][packing_import]") {
  const auto p = parse_packing_text("# x y z r (Yade export.text)\n"
                                    "0 0 0 0.5\n\n"
                                    "1.5, 0.25, -2   0.125  # a comment\n"
                                    "\t3 4 5 1.25 7\n",
                                    PackingFormat::xyzr, "in.txt");
  REQUIRE(p.radius.size() == 3);
  CHECK(p.centre[1] == std::array<double, 3>{1.5, 0.25, -2.0});
  CHECK(p.radius == std::vector<double>{0.5, 0.125, 1.25});
  CHECK_FALSE(p.box_lo.has_value());
  CHECK(p.density.empty());
}

TEST_CASE("xyzr text: bad rows are named by file and line", "[io][packing_import]") {
  CHECK_THROWS_WITH(parse_packing_text("0 0 0 1\n1 2 3\n", PackingFormat::xyzr, "in.txt"),
                    Catch::Contains("in.txt:2: 3 numbers: allowed: x y z r"));
  CHECK_THROWS_WITH(parse_packing_text("0 0 0 -1\n", PackingFormat::xyzr, "in.txt"),
                    Catch::Contains("in.txt:1: radius") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(parse_packing_text("0 0 nan 1\n", PackingFormat::xyzr, "in.txt"),
                    Catch::Contains("in.txt:1: z 'nan' is not a finite number"));
  CHECK_THROWS_WITH(parse_packing_text("# nothing\n", PackingFormat::xyzr, "in.txt"),
                    Catch::Contains("in.txt: no spheres"));
}

TEST_CASE("LAMMPS data, atom_style sphere: box, diameters, densities", "[io][packing_import]") {
  const char* data = "LAMMPS data file via write_data\n\n"
                     "3 atoms\n1 atom types\n\n"
                     "0 2 xlo xhi\n-1 1 ylo yhi\n0.5 4.5 zlo zhi\n\n"
                     "Atoms # sphere\n\n"
                     "1 1 0.5 2650 0.25 0 1 0 0 0\n"
                     "2 1 1 2650 1 0.5 2\n"
                     "3 1 0.25 1000 1.75 -0.5 4\n\n"
                     "Velocities\n\n1 0 0 0 0 0 0\n";
  const auto p = parse_packing_text(data, PackingFormat::lammps, "in.data");
  REQUIRE(p.radius.size() == 3);
  CHECK(p.radius == std::vector<double>{0.25, 0.5, 0.125});
  CHECK(p.centre[2] == std::array<double, 3>{1.75, -0.5, 4.0});
  CHECK(p.density == std::vector<double>{2650, 2650, 1000});
  REQUIRE(p.box_lo.has_value());
  CHECK(*p.box_lo == std::array<double, 3>{0.0, -1.0, 0.5});
  CHECK(*p.box_hi == std::array<double, 3>{2.0, 1.0, 4.5});
}

TEST_CASE("LAMMPS data: what is refused", "[io][packing_import]") {
  CHECK_THROWS_WITH(parse_packing_text("t\n2 atoms\nAtoms # sphere\n1 1 1 1 0 0 0\n", PackingFormat::lammps, "a.data"),
                    Catch::Contains("a.data: the header says 2 atoms, the Atoms section has 1"));
  CHECK_THROWS_WITH(parse_packing_text("t\n1 atoms\nAtoms # atomic\n1 1 0 0 0\n", PackingFormat::lammps, "a.data"),
                    Catch::Contains("a.data:3: Atoms # atomic: allowed: atom_style sphere"));
  CHECK_THROWS_WITH(parse_packing_text("t\n1 atoms\nAtoms\n1 1 0 0 0\n", PackingFormat::lammps, "a.data"),
                    Catch::Contains("a.data:4: 5 columns"));
  CHECK_THROWS_WITH(parse_packing_text("t\nAtoms\n", PackingFormat::lammps, "a.data"),
                    Catch::Contains("no 'N atoms' header line"));
}

TEST_CASE("packing formats by name and extension", "[io][packing_import]") {
  CHECK(parse_packing_format("yade") == PackingFormat::xyzr);
  CHECK(parse_packing_format("lammps") == PackingFormat::lammps);
  CHECK_THROWS_WITH(parse_packing_format("vtk"), Catch::Contains("allowed: xyzr (alias yade), lammps"));
  CHECK(packing_format_of("a/b.data") == PackingFormat::lammps);
  CHECK(packing_format_of("spheres.txt") == PackingFormat::xyzr);
  CHECK_THROWS_WITH(read_packing_file("/no/such/packing.txt", PackingFormat::xyzr),
                    Catch::Contains("/no/such/packing.txt: cannot be opened"));
}
