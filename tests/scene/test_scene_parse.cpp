// Scene validation: every rejection names the file, the line, the key and what is allowed, before any work.
#include "core/errors.hpp"
#include "scene/parse.hpp"
#include "scene_edits.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;
using Catch::Contains;

namespace {
const std::string good = R"(
[scene]
name = "sc"
seed = 3
[packing]
kind = "simple_cubic"
cells = 3
diameter_mm = 0.2
[bridges]
law = "toroidal"
contact_angle_deg = 0
[fusion]
variant = "paper"
max_me = "auto"
[suction_test]
path = "drying"
suctions_kPa = [0.5, 1, 2]
)";

scene::Scene parse(const std::string& text) {
  return scene::parse_scene(text, "test.toml");
}

// The good scene with its first `from` replaced by `to`.
std::string with(const std::string& from, const std::string& to) {
  return test::edited(good, from, to);
}
} // namespace

TEST_CASE("a valid scene is read with SI units", "[scene]") {
  const scene::Scene s = parse(good);
  CHECK(s.name == "sc");
  CHECK(s.seed == 3);
  CHECK(s.packing.diameter == Approx(2e-4));
  CHECK(s.packing.cells == 3);
  REQUIRE(s.suction_test);
  CHECK(s.suction_test->suctions == std::vector<double>{500.0, 1000.0, 2000.0});
  CHECK(s.fusion.max_me == 0.0);
  CHECK(s.text == good);
}

TEST_CASE("log-spaced suction ranges follow the path", "[scene]") {
  const std::string range = "suction_min_kPa = 0.1\nsuction_max_kPa = 100\npoints = 4";
  const scene::Scene dry = parse(with("suctions_kPa = [0.5, 1, 2]", range));
  CHECK(dry.suction_test->suctions.front() == Approx(100.0));
  CHECK(dry.suction_test->suctions.back() == Approx(1e5));
  std::string w = with("suctions_kPa = [0.5, 1, 2]", range);
  w.replace(w.find("\"drying\""), 8, "\"wetting\"");
  CHECK(parse(w).suction_test->suctions.front() == Approx(1e5));
}

TEST_CASE("unknown keys and sections are rejected with their line", "[scene]") {
  CHECK_THROWS_WITH(
      parse(with("cells = 3", "cells = 3\ncell_count = 3")),
      Contains("test.toml:8: [packing] cell_count: unknown key; allowed: kind, cells, diameter_mm, density"));
  CHECK_THROWS_WITH(parse(good + "\n[solver]\nx = 1\n"), Contains("unknown section [solver]"));
}

TEST_CASE("missing values, wrong types and impossible values", "[scene]") {
  test::check_rejections(
      good, "test.toml",
      {{"diameter_mm = 0.2", "", "[packing] diameter_mm: missing"},
       {"cells = 3", "cells = \"three\"", "test.toml:7: [packing] cells: must be a whole number"},
       {"diameter_mm = 0.2", "diameter_mm = -0.2", "diameter_mm = -0.2: a diameter > 0 in mm"},
       {"law = \"toroidal\"", "law = \"magic\"", "law = \"magic\": allowed are young-laplace"},
       {"variant = \"paper\"", "variant = \"jiang\"", "none, binary, reduce, paper"},
       {"max_me = \"auto\"", "max_me = 0.5", "max_me = 0.5: a number >= 1 or \"auto\""},
       {"[0.5, 1, 2]", "[2, 1, 0.5]", "drying path needs strictly increasing"},
       {"[0.5, 1, 2]", "[0.5, -1, 2]", "every suction > 0 kPa"},
       {"contact_angle_deg = 0", "contact_angle_deg = 95", "0 <= angle < 90"},
       {"kind = \"simple_cubic\"", "kind = \"hexagonal\"", "allowed are simple_cubic, fcc"}});
  CHECK_THROWS_WITH(parse("[packing\nkind = 1"), Contains("test.toml:1:"));
  CHECK_THROWS_AS(parse("[bridges]\nlaw = \"toroidal\"\n"), InputError); // no packing
}

TEST_CASE("the platform options (issue #15) are read, defaulted and checked", "[scene]") {
  const scene::Scene d = parse(good);
  CHECK(d.packing.numbering == dem::Numbering::generation);
  CHECK(d.bridges->network == capillary::BridgeNetworkRule::within_rupture);
  CHECK(d.fusion.angle_rule == capillary::FusionAngleRule::own);
  std::string s = with("diameter_mm = 0.2", "diameter_mm = 0.2\nnumbering = \"largest-first\"");
  s.replace(s.find("contact_angle_deg = 0"), 21, "contact_angle_deg = 0\nnetwork = \"contacts\"");
  s.replace(s.find("max_me = \"auto\""), 15, "max_me = \"auto\"\nangle_rule = \"yade-id-order\"");
  const scene::Scene p = parse(s);
  CHECK(p.packing.numbering == dem::Numbering::largest_first);
  CHECK(p.bridges->network == capillary::BridgeNetworkRule::contacts);
  CHECK(p.fusion.angle_rule == capillary::FusionAngleRule::yade_id_order);
  test::check_rejections(
      good, "test.toml",
      {{"diameter_mm = 0.2", "diameter_mm = 0.2\nnumbering = \"random\"",
        "allowed are generation, largest-first, shuffled"},
       {"contact_angle_deg = 0", "network = \"touching\"", "allowed are within-rupture, contacts"},
       {"max_me = \"auto\"", "angle_rule = \"yade\"", "allowed are own, yade-id-order"},
       {"variant = \"paper\"", "variant = \"smooth\"\nangle_rule = \"yade-id-order\"",
        "yade-id-order only with a counting variant"}});
}
