// [packing] kind = "file" (scene/packing_file.hpp): x y z r text and LAMMPS data files as scene packings, and
// the errors that name the scene, the key and the packing file's line.
#include "core/errors.hpp"
#include "dem/packing_lattice.hpp"
#include "scene/packing_file.hpp"
#include "scene/parse.hpp"
#include "scene/scene_runner.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace wetdem;
using Catch::Contains;

namespace {
const std::filesystem::path source_dir = WETDEM_SOURCE_DIR;

struct TempDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("wetdem_test_packing_file_" + std::to_string(::getpid()));
  TempDir() { std::filesystem::create_directories(path); }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

const std::string wet = "[bridges]\nlaw = \"toroidal\"\n[fusion]\nvariant = \"paper\"\nmax_me = 8\n"
                        "[suction_test]\npath = \"wetting\"\nsuctions_kPa = [50, 5, 1, 0.2]\n";

std::string packing(const std::string& keys) {
  return "[packing]\nkind = \"file\"\n" + keys + "[particles]\nfixed = true\n" + wet;
}

dem::Packing built(const TempDir& d, const std::string& scene_text) {
  const std::string file = d.write("scene.toml", scene_text);
  const scene::Scene s = scene::load_scene(file);
  return scene::packing_from_file(s.packing, s.file);
}
} // namespace

TEST_CASE("an x y z r file and a LAMMPS data file give the lattice they hold, and its SWCC",
          "[scene][packing-file]") {
  // Reference: dem::simple_cubic_lattice(4, 0.1 mm), the packing both files were written from (the
  // example in mm with %g, the LAMMPS file in m with 17 digits and the box moved to [-0.4, 0.4] mm). The
  // centres differ from the lattice's by the decimal rounding of the files and of the unit and corner
  // arithmetic: a few ulp of 1e-4 m (ulp 1.4e-20 m), bounded here by 1e-18 m; the SWCC of these
  // touching-sphere lattices then agrees to 1e-12 relative (the bridge laws are smooth in the gap; the
  // contact tolerance takes the rounding of touching pairs' gaps).
  const dem::Packing lattice = dem::simple_cubic_lattice(4, 1e-4, 2650.0);
  TempDir d;
  const std::string example = (source_dir / "examples" / "packing-file.xyzr").string();
  const std::string lammps = (source_dir / "tests" / "scene" / "data" / "lattice-sc4-si.data").string();
  const std::string xyzr_scene =
      packing("file = \"" + example + "\"\nfile_unit_mm = 1\ncell_mm = [0.8, 0.8, 0.8]\n");
  const std::string lammps_scene = packing("file = \"" + lammps + "\"\nfile_unit_mm = 1000\n");
  scene::RunOptions o;
  o.out_dir = d.path / "lattice";
  const scene::RunSummary ref = scene::run_scene(
      scene::parse_scene("[packing]\nkind = \"simple_cubic\"\ncells = 4\ndiameter_mm = 0.2\n" + wet,
                         "l.toml"),
      o);
  for (const std::string& text : {xyzr_scene, lammps_scene}) {
    const dem::Packing pk = built(d, text);
    REQUIRE(pk.particles.size() == 64);
    CHECK(pk.cell.lengths().isApprox(lattice.cell.lengths(), 1e-15));
    for (std::size_t i = 0; i < 64; ++i) {
      CHECK((pk.particles.position[i] - lattice.particles.position[i]).norm() < 1e-18);
      CHECK(std::abs(pk.particles.radius[i] - 1e-4) < 1e-19);
    }
    o.out_dir = d.path / "file";
    const scene::RunSummary r = scene::run_scene(scene::load_scene(d.write("scene.toml", text)), o);
    REQUIRE(r.records.size() == ref.records.size());
    for (std::size_t k = 0; k < r.records.size(); ++k) {
      CHECK(r.records[k].bridges == ref.records[k].bridges);
      CHECK(r.records[k].saturation == Approx(ref.records[k].saturation).epsilon(1e-12));
      CHECK(r.records[k].suction_stress == Approx(ref.records[k].suction_stress).epsilon(1e-12));
    }
  }
}

TEST_CASE("packing files: errors name the scene, the key, the file's line and what is allowed",
          "[scene][packing-file]") {
  TempDir d;
  const auto scene_with = [&](const std::string& spheres, const std::string& keys) {
    d.write("p.xyzr", spheres);
    return packing("file = \"p.xyzr\"\nfile_unit_mm = 1\n" + keys);
  };
  const std::string cell = "cell_mm = [1, 1, 1]\n";
  // parse time: the keys
  CHECK_THROWS_WITH(scene::load_scene(d.write("s.toml", scene_with("0.5 0.5 0.5 0.1\n", ""))),
                    Contains("cell_mm") && Contains("an x y z r file carries no cell"));
  CHECK_THROWS_WITH(
      scene::load_scene(d.write("s.toml", scene_with("0.5 0.5 0.5 0.1\n", "cell_mm = [1, 1]\n"))),
      Contains("s.toml:") && Contains("cell_mm") && Contains("three lengths > 0"));
  CHECK_THROWS_WITH(scene::load_scene(d.write("s.toml", packing("file = \"none.xyzr\"\nfile_unit_mm = 1\n"))),
                    Contains("[packing] file") && Contains("none.xyzr"));
  CHECK_THROWS_WITH(
      scene::load_scene(d.write("s.toml", scene_with("0.5 0.5 0.5 0.1\n", cell + "format = \"vtk\"\n"))),
      Contains("format") && Contains("xyzr"));
  CHECK_THROWS_WITH(
      scene::load_scene(d.write("s.toml", "[packing]\nkind = \"file\"\nfile = \"p.xyzr\"\n" + wet)),
      Contains("file_unit_mm") && Contains("missing"));
  CHECK_THROWS_WITH(
      scene::load_scene(d.write("s.toml", scene_with("0.5 0.5 0.5 0.1\n", cell + "overlap_tolerance = 1\n"))),
      Contains("overlap_tolerance = 1") && Contains("0 <= tolerance < 1"));
  // run time: the spheres
  CHECK_THROWS_WITH(built(d, scene_with("# two spheres\n0.5 0.5 0.5 0.1\n0.6 0.5 0.5 0.1\n", cell)),
                    Contains("p.xyzr:2 and line 3") && Contains("overlap by 1 of the smaller radius") &&
                        Contains("overlap_tolerance = 0.01") && Contains("scene.toml"));
  CHECK_NOTHROW(
      built(d, scene_with("0.5 0.5 0.5 0.1\n0.65 0.5 0.5 0.1\n", cell + "overlap_tolerance = 0.6\n")));
  CHECK_THROWS_WITH(built(d, scene_with("0.5 0.5 0.5 0.1\n1.2 0.5 0.5 0.1\n", cell)),
                    Contains("p.xyzr:2") && Contains("outside the periodic cell") && Contains("wrap = true"));
  const dem::Packing wrapped =
      built(d, scene_with("0.5 0.5 0.5 0.1\n1.25 -0.25 0.5 0.1\n", cell + "wrap = true\n"));
  CHECK(wrapped.particles.position[1].isApprox(dem::Vec3(0.25e-3, 0.75e-3, 0.5e-3), 1e-12));
  CHECK_THROWS_WITH(built(d, scene_with("0.5 0.5 0.5 0.1\n0.2 0.2 0.2 -0.1\n", cell)),
                    Contains("p.xyzr:2") && Contains("allowed: a radius > 0") && Contains("[packing] file"));
  CHECK_THROWS_WITH(built(d, scene_with("0.5 0.5 nan 0.1\n", cell)),
                    Contains("p.xyzr:1") && Contains("'nan' is not a finite number"));
  CHECK_THROWS_WITH(built(d, scene_with("0.5 0.5 0.5\n", cell)), Contains("p.xyzr:1") && Contains("x y z r"));
  // a LAMMPS file without a box, and no cell_mm
  d.write("nobox.data", "t\n\n1 atoms\n\nAtoms # sphere\n\n1 1 0.2 2650 0.5 0.5 0.5\n");
  CHECK_THROWS_WITH(built(d, packing("file = \"nobox.data\"\nfile_unit_mm = 1\n")),
                    Contains("cell_mm") && Contains("no box bounds"));
}
