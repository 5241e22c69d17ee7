// Random packings in scenes: [packing] kind = "random", [packing.psd], [preparation]; and the mechanics-only
// run.
#include "bridge/law.hpp"
#include "capillary/suction_test.hpp"
#include "core/errors.hpp"
#include "dem/stress.hpp"
#include "io/snapshot.hpp"
#include "scene/parse.hpp"
#include "scene/scene_runner.hpp"
#include "scene/size_distribution.hpp"
#include "scene_edits.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace wetdem;
using Catch::Contains;

namespace {
const std::string random_scene = R"([scene]
seed = 7
[packing]
kind = "random"
count = 200
[packing.psd]
type = "beta"
d_min_mm = 0.16
d_max_mm = 0.24
a = 1
b = 1
[particles]
fixed = false
[contact]
friction_deg = 30
[preparation]
confining_stress_kPa = 10
generation_friction_deg = 0.5
consolidate_kPa = [20]
)";

scene::Scene parse(const std::string& text) {
  return scene::parse_scene(text, "random.toml");
}

std::string with(const std::string& from, const std::string& to) {
  return test::edited(random_scene, from, to);
}

// The random scene under a relaxed suction test with fusion `variant` and `relaxation` as its [relaxation].
std::string relaxed_scene(const std::string& variant, const std::string& relaxation) {
  return random_scene + "[bridges]\nlaw = \"toroidal\"\n[fusion]\nvariant = \"" + variant +
         "\"\nmax_me = 8\n[relaxation]\n" + relaxation +
         "\n[suction_test]\nskeleton = \"relaxed\"\nsuctions_kPa = [2]\n";
}
} // namespace

TEST_CASE("a random-packing scene is read with SI units", "[scene][random]") {
  const scene::Scene s = parse(random_scene);
  CHECK(s.packing.kind == scene::PackingSpec::Kind::random);
  CHECK(s.packing.count == 200);
  CHECK(s.packing.d_min == Approx(1.6e-4).epsilon(1e-15));
  REQUIRE(s.preparation);
  CHECK(s.preparation->confining_stress == 10e3);
  CHECK(s.preparation->consolidation == std::vector<double>{20e3});
  const scene::Scene sieve =
      parse(with("type = \"beta\"\nd_min_mm = 0.16\nd_max_mm = 0.24\na = 1\nb = 1",
                 "type = \"sieve\"\nsieve_mm_percent = [[0.1, 0], [0.2, 40], [0.3, 100]]"));
  REQUIRE(sieve.packing.sieve.size() == 3);
  CHECK(sieve.packing.sieve[1].first == Approx(2e-4).epsilon(1e-15));
  CHECK(sieve.packing.sieve[1].second == 40.0);
}

TEST_CASE("random-packing scenes reject bad input with file and line", "[scene][random]") {
  test::check_rejections(random_scene, "random.toml",
                         {{"count = 200", "count = 1", "random.toml:5: [packing] count = 1: 2 to 1e8"},
                          {"d_max_mm = 0.24", "d_max_mm = 0.1",
                           "random.toml:9: [packing.psd] d_max_mm = 0.1: a diameter > d_min_mm"},
                          {"a = 1", "aa = 1", "[packing.psd]"},
                          {"type = \"beta\"", "type = \"normal\"", "allowed are beta, sieve"},
                          {"type = \"beta\"\nd_min_mm = 0.16\nd_max_mm = 0.24\na = 1\nb = 1",
                           "type = \"sieve\"\nsieve_mm_percent = [[0.1, 0], [0.2, 60], [0.3, 50]]",
                           "random.toml:8: [packing.psd] sieve_mm_percent"},
                          {"generation_friction_deg = 0.5", "generation_friction_deg = 95",
                           "generation_friction_deg = 95: 0 <= phi < 90"},
                          {"consolidate_kPa = [20]", "consolidate_kPa = [20, -5]", "consolidate_kPa"}});
  CHECK_THROWS_WITH(parse(with("[preparation]\nconfining_stress_kPa = 10\ngeneration_friction_deg = 0.5\n"
                               "consolidate_kPa = [20]\n",
                               "")),
                    Contains("needs a [preparation] section"));
  CHECK_THROWS_WITH(scene::parse_scene(
                        "[packing]\nkind = \"fcc\"\ncells = 2\ndiameter_mm = 0.2\n[preparation]\n", "l.toml"),
                    Contains("needs [packing] kind = \"random\""));
}

TEST_CASE("density_scaling: off by default, on per [preparation] and [relaxation], booleans only",
          "[scene][random][mass]") {
  const scene::Scene plain = parse(random_scene);
  CHECK_FALSE(plain.preparation->density_scaling);
  const std::string prep_on =
      with("consolidate_kPa = [20]", "consolidate_kPa = [20]\ndensity_scaling = true");
  CHECK(parse(prep_on).preparation->density_scaling);
  const std::string relaxed = relaxed_scene("paper", "density_scaling = true");
  const scene::Scene r = parse(relaxed);
  REQUIRE(r.relaxation);
  CHECK(r.relaxation->density_scaling);
  CHECK_FALSE(r.preparation->density_scaling); // each stage has its own key
  CHECK_THROWS_WITH(parse(with("consolidate_kPa = [20]", "consolidate_kPa = [20]\ndensity_scaling = 1")),
                    Contains("random.toml:20: [preparation] density_scaling: must be true or false"));
  std::string bad = relaxed;
  bad.replace(bad.find("density_scaling = true"), 22, "density_scaling = \"yes\"");
  CHECK_THROWS_WITH(parse(bad), Contains("[relaxation] density_scaling: must be true or false"));
  CHECK_THROWS_WITH(parse(with("consolidate_kPa = [20]", "consolidate_kPa = [20]\ndensity_scale = true")),
                    Contains("random.toml:20: [preparation] density_scale"));
}

TEST_CASE("spatial_order: none by default, morton per [preparation] and [relaxation], the allowed named",
          "[scene][random][order]") {
  const scene::Scene plain = parse(random_scene);
  CHECK(plain.preparation->spatial_order == dem::SpatialOrder::none);
  CHECK(parse(with("consolidate_kPa = [20]", "consolidate_kPa = [20]\nspatial_order = \"morton\""))
            .preparation->spatial_order == dem::SpatialOrder::morton);
  const scene::Scene r = parse(relaxed_scene("paper", "spatial_order = \"morton\""));
  REQUIRE(r.relaxation);
  CHECK(r.relaxation->spatial_order == dem::SpatialOrder::morton);
  CHECK(r.preparation->spatial_order == dem::SpatialOrder::none); // each stage has its own key
  CHECK_THROWS_WITH(
      parse(with("consolidate_kPa = [20]", "consolidate_kPa = [20]\nspatial_order = \"peano\"")),
      Contains("random.toml:20: [preparation] spatial_order") &&
          Contains("allowed are none, morton, hilbert"));
}

TEST_CASE("[relaxation] kinetic_energy: all by default, coupled on request, the allowed named",
          "[scene][random][relax]") {
  const std::string relaxed = relaxed_scene("smooth", "kinetic_ratio = 1e-6");
  const scene::Scene plain = parse(relaxed);
  REQUIRE(plain.relaxation);
  CHECK(plain.relaxation->kinetic_measure == dem::KineticMeasure::all);
  std::string coupled = relaxed;
  coupled.replace(coupled.find("kinetic_ratio = 1e-6"), 20,
                  "kinetic_ratio = 1e-6\nkinetic_energy = \"coupled\"");
  const scene::Scene c = parse(coupled);
  CHECK(c.relaxation->kinetic_measure == dem::KineticMeasure::coupled);
  std::string bad = relaxed;
  bad.replace(bad.find("kinetic_ratio = 1e-6"), 20, "kinetic_energy = \"rotational\"");
  CHECK_THROWS_WITH(parse(bad),
                    Contains("[relaxation] kinetic_energy") && Contains("allowed are all, coupled"));
}

TEST_CASE("a mechanics-only random scene prepares the sample and writes a restartable snapshot",
          "[scene][random]") {
  const scene::Scene s = parse(random_scene);
  scene::RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / ("wetdem_test_random_" + std::to_string(::getpid()));
  const scene::RunSummary r = scene::run_scene(s, o);
  CHECK(r.particles == 200);
  // A dense random packing after expansion at 0.5 deg and consolidation to 20 kPa (observed 0.3673).
  CHECK(r.porosity > 0.34);
  CHECK(r.porosity < 0.40);
  REQUIRE(r.written.size() == 1);
  const io::Snapshot snap = io::read_snapshot(r.written[0]);
  CHECK(snap.info.scene_text == random_scene);
  REQUIRE(snap.dynamics);
  dem::Simulation sim = io::restart(snap);
  sim.run(5);
  for (int k = 0; k < 3; ++k)
    CHECK(sim.stats().stress(k, k) == Approx(20e3).epsilon(2e-2)); // servo's 1 % + 5 steps
}

TEST_CASE("[boundary] kind: periodic by default, walls for random packings, errors with file and line",
          "[scene][random][walls]") {
  CHECK(parse(random_scene).boundary.kind == dem::Boundary::periodic);
  const std::string walls = random_scene + "[boundary]\nkind = \"walls\"\n";
  CHECK(parse(walls).boundary.kind == dem::Boundary::walls);
  CHECK_THROWS_WITH(parse(random_scene + "[boundary]\nkind = \"box\"\n"),
                    Contains("random.toml:21: [boundary] kind = \"box\": boundary kind 'box': allowed are "
                             "periodic, walls"));
  // Lattices need the periodic cell (scene/parse.cpp: closed-form references for the infinite lattice).
  CHECK_THROWS_WITH(
      scene::parse_scene(
          "[packing]\nkind = \"fcc\"\ncells = 2\ndiameter_mm = 0.2\n[boundary]\nkind = \"walls\"\n",
          "l.toml"),
      Contains("l.toml:6: [boundary] kind = \"walls\": kind = \"walls\" needs [packing] kind = \"random\""));
}

TEST_CASE("a mechanics-only scene in a box writes a snapshot with its walls", "[scene][random][walls]") {
  const std::string text = random_scene + "[boundary]\nkind = \"walls\"\n";
  scene::RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / ("wetdem_test_walls_" + std::to_string(::getpid()));
  const scene::RunSummary r = scene::run_scene(parse(text), o);
  REQUIRE(r.written.size() == 1);
  const io::Snapshot snap = io::read_snapshot(r.written[0]);
  std::filesystem::remove_all(o.out_dir);
  CHECK(snap.packing.cell.boundary() == dem::Boundary::walls);
  REQUIRE(snap.dynamics);
  CHECK(!snap.dynamics->state.wall_contacts.empty());
  dem::Simulation sim = io::restart(snap);
  sim.run(5);
  for (int k = 0; k < 3; ++k) // the wall servo held 20 kPa (criterion 1 %), 5 steps later still within 2 %
    CHECK(sim.stats().boundary_stress[k] == Approx(20e3).epsilon(2e-2));

  // The capillary network on the box packing: sphere-sphere bridges only (the walls are dry), no periodic
  // images (every branch is x_j - x_i exactly), porosity from the box volume.
  dem::Packing pk = snap.packing;
  pk.particles.freeze_all();
  const capillary::CandidatePairs pairs = capillary::candidate_pairs(pk, 2e-5, 1e-6);
  REQUIRE(pairs.size() > 0);
  bool direct = true;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    direct = direct && pairs.branch[k] == pk.particles.position[static_cast<std::size_t>(pairs.j[k])] -
                                              pk.particles.position[static_cast<std::size_t>(pairs.i[k])];
  CHECK(direct);
  capillary::SuctionTestSettings st;
  st.suctions = {2e3, 5e3};
  const auto records = capillary::run_suction_test(pk, *bridge::make_bridge_law("toroidal"), st);
  REQUIRE(records.size() == 2);
  CHECK(records[0].bridges > 0);
  CHECK(records[1].saturation > 0.0);
  CHECK(records[0].saturation > records[1].saturation); // drying: less water at the higher suction
  // Same formula n = 1 - V_s / V on the same numbers: round-off only.
  CHECK(records[0].porosity == Approx(dem::porosity(pk.particles, pk.cell.volume())).epsilon(1e-12));
}

TEST_CASE("a snapshot packing continues the prepared sample: same SWCC as preparing in the scene",
          "[scene][random][snapshot]") {
  // Reference: the same scene preparing its packing itself (kind = "random"); bitwise, since the snapshot
  // stores every double of the packing exactly (io/snapshot.hpp) and the suction test reads nothing else.
  const auto dir =
      std::filesystem::temp_directory_path() / ("wetdem_test_snapshot_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string prep_text = with("consolidate_kPa = [20]\n", ""); // 80 spheres: a few seconds of expansion
  prep_text.replace(prep_text.find("count = 200"), 11, "count = 80");
  scene::RunOptions o;
  o.out_dir = dir;
  const scene::RunSummary prep =
      scene::run_scene(scene::parse_scene(prep_text, (dir / "prep.toml").string()), o);
  REQUIRE(prep.written.size() == 1);
  CHECK(prep.written[0] == dir / "prep.h5");
  // Both skeletons: fixed (positions, radii, cell) and relaxed (the DEM continues from the stored
  // velocities).
  const std::string bridges = "[bridges]\nlaw = \"toroidal\"\n[fusion]\nvariant = \"paper\"\nmax_me = 8\n";
  const std::string fixed_test = "[particles]\nfixed = true\n[suction_test]\nsuctions_kPa = [1, 5, 20]\n";
  const std::string relaxed_test = "[particles]\nfixed = false\n[contact]\nfriction_deg = 30\n"
                                   "[relaxation]\nmax_steps = 100\n[suction_test]\nskeleton = \"relaxed\"\n"
                                   "suctions_kPa = [2, 10]\n";
  for (const std::string& test : {fixed_test, relaxed_test}) {
    std::string direct = prep_text + bridges + test;
    direct.erase(direct.find("[particles]\nfixed = false\n"), 26);      // the test's own [particles]
    direct.erase(direct.find("[contact]\nfriction_deg = 30\n"), 28);    // and [contact]
    if (test == fixed_test) direct += "[contact]\nfriction_deg = 30\n"; // preparation's contact law
    const std::string from_snapshot =
        "[scene]\nname = \"wet\"\n[packing]\nkind = \"snapshot\"\nfile = \"prep.h5\"\n" + bridges + test;
    o.out_dir = dir / "a";
    const scene::RunSummary a =
        scene::run_scene(scene::parse_scene(direct, (dir / "direct.toml").string()), o);
    o.out_dir = dir / "b";
    const scene::RunSummary b =
        scene::run_scene(scene::parse_scene(from_snapshot, (dir / "wet.toml").string()), o);
    CHECK(b.particles == a.particles);
    CHECK(b.porosity == a.porosity);
    REQUIRE(!a.records.empty());
    REQUIRE(b.records.size() == a.records.size());
    for (std::size_t k = 0; k < a.records.size(); ++k) {
      CHECK(b.records[k].saturation == a.records[k].saturation);
      CHECK(b.records[k].suction_stress == a.records[k].suction_stress);
      CHECK(b.records[k].bridges == a.records[k].bridges);
      CHECK(b.records[k].relaxation_steps == a.records[k].relaxation_steps);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("snapshot packings reject a missing file or key and extra packing keys", "[scene][snapshot]") {
  const auto parse_in = [](const std::string& text) {
    return scene::parse_scene(text, "/nonexistent/s.toml");
  };
  CHECK_THROWS_WITH(parse_in("[packing]\nkind = \"snapshot\"\n"),
                    Contains("kind = \"snapshot\" needs file = \"PATH.h5\""));
  CHECK_THROWS_WITH(
      parse_in("[packing]\nkind = \"snapshot\"\nfile = \"prep.h5\"\n"),
      Contains("file = \"prep.h5\": an existing snapshot file (looked for /nonexistent/prep.h5)"));
  CHECK_THROWS_WITH(parse_in("[packing]\nkind = \"cube\"\n"), Contains("random, snapshot"));
  // A name the file system cannot look up (longer than NAME_MAX: ENAMETOOLONG) is the same input error, not
  // a std::filesystem::filesystem_error (found by tests/fuzz), for a snapshot and for a packing file.
  // The scene's folder must exist: the lookup then reaches the long name (under /nonexistent it stops at
  // ENOENT first).
  const auto parse_here = [](const std::string& text) {
    return scene::parse_scene(text, (std::filesystem::temp_directory_path() / "s.toml").string());
  };
  const std::string long_name(300, 'x');
  CHECK_THROWS_AS(parse_here("[packing]\nkind = \"snapshot\"\nfile = \"" + long_name + ".h5\"\n"),
                  InputError);
  CHECK_THROWS_WITH(parse_here("[packing]\nkind = \"snapshot\"\nfile = \"" + long_name + ".h5\"\n"),
                    Contains("an existing snapshot file"));
  CHECK_THROWS_WITH(parse_here("[packing]\nkind = \"file\"\nfile = \"" + long_name + ".txt\"\n"),
                    Contains("xxx.txt"));
  const auto dir = std::filesystem::temp_directory_path();
  const std::string bad = (dir / ("wetdem_not_a_snapshot_" + std::to_string(::getpid()) + ".h5")).string();
  { std::ofstream(bad) << "not hdf5\n"; }
  const std::string scene_text = "[packing]\nkind = \"snapshot\"\nfile = \"" + bad + "\"\n";
  CHECK_THROWS_WITH(scene::parse_scene(scene_text + "count = 5\n", "s.toml"), Contains("count"));
  const scene::Scene s = scene::parse_scene(scene_text, "s.toml");
  CHECK(s.packing.snapshot_file == bad);
  CHECK_THROWS_WITH(scene::specific_surface(s.packing), Contains("the specific surface needs the PSD"));
  CHECK_THROWS_AS(scene::run_scene(s, scene::RunOptions{}), InputError); // read_snapshot: not a snapshot
  std::filesystem::remove(bad);
}
