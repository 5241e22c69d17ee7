// The scene-key declarations (scene/keys.hpp): their defaults are the model's own, every declared key is
// read by the parser, and a declared range is what the parser enforces.
#include "dem/contact_law.hpp"
#include "dem/simulation.hpp"
#include "scene/keys.hpp"
#include "scene/parse.hpp"

#include <catch2/catch.hpp>
#include <numbers>
#include <set>
#include <string>

using namespace wetdem;
using Catch::Contains;

TEST_CASE("scene key defaults equal the model defaults they stand for", "[scene][keys]") {
  // Provenance: the model's default-constructed parameter structs; exact (the same expressions).
  const dem::ContactLaw law;
  const scene::ContactSpec contact;
  CHECK(contact.modulus == law.young);
  CHECK(contact.stiffness_ratio == law.stiffness_ratio);
  CHECK(contact.friction_angle == law.friction_angle);
  const dem::IntegrationParams integration;
  const dem::EquilibriumCriterion criterion;
  const scene::RelaxationSpec relaxation;
  CHECK(relaxation.damping == integration.damping);
  CHECK(relaxation.unbalanced_force == criterion.unbalanced_force);
  CHECK(relaxation.kinetic_ratio == criterion.kinetic_ratio);
  CHECK(relaxation.stress_tolerance == criterion.stress_tolerance);
}

TEST_CASE("an absent [contact] key takes its declared default", "[scene][keys]") {
  const scene::Scene s =
      scene::parse_scene("[packing]\nkind = \"simple_cubic\"\ncells = 2\ndiameter_mm = 0.2\n"
                         "[contact]\n",
                         "k.toml");
  REQUIRE(s.contact);
  CHECK(s.contact->friction_angle == scene::ContactSpec{}.friction_angle);
  CHECK(s.contact->friction_angle == 30.0 * std::numbers::pi / 180.0); // the documented 30 degrees
}

TEST_CASE("each declared section is one the parser knows, names are unique", "[scene][keys]") {
  std::set<std::string> seen;
  for (const scene::SceneKey& k : scene::scene_keys) {
    CHECK(seen.insert(std::string(k.section) + "." + std::string(k.name)).second);
    const std::string top(k.section.substr(0, k.section.find('.')));
    bool known = false;
    for (auto s : scene::scene_sections)
      known = known || s == top;
    CHECK(known);
    CHECK(!k.doc.empty());
    CHECK(!k.allowed.empty());
  }
}

TEST_CASE("a value outside a declared range is rejected with the declaration's message", "[scene][keys]") {
  const std::string base = "[packing]\nkind = \"simple_cubic\"\ncells = 2\ndiameter_mm = 0.2\n[contact]\n";
  CHECK_THROWS_WITH(scene::parse_scene(base + "friction_deg = 90\n", "k.toml"),
                    Contains("k.toml:6: [contact] friction_deg = 90: 0 <= phi < 90 degrees"));
  CHECK_THROWS_WITH(scene::parse_scene(base + "modulus_MPa = -1\n", "k.toml"),
                    Contains("[contact] modulus_MPa = -1: a contact modulus E > 0 in MPa"));
}
