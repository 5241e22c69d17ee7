#pragma once
// Every scene-file key, declared once: section, name, type, unit (as written in the file), default, range and
// what it means. The parser reads each key through its declaration (SectionReader::number(key), ...: type,
// default and range checked there, the error naming file:line, key, value and the allowed range), the spec
// structs take their defaults from it (scene.hpp), and docs/scene-keys.md is rendered from it
// (scene_keys_markdown(); the test scene-keys-doc fails when the file is out of date).
//
// A new key is one row below plus the line of its section's reader in parse.cpp that stores it
// (docs/extending.md, "A scene key"). key("section", "name") finds a row at compile time: a misspelt key does
// not compile.
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>

namespace wetdem::scene {

enum class KeyType { number, integer, boolean, string, choice, number_list, rows, table };
std::string_view to_string(KeyType t);

// The unit a value is written in; to_si converts it (the exact expressions the parser has always used, so
// parsed values are bitwise as before).
enum class Unit { none, mm, kPa, MPa, deg, kg_per_m3, N_per_m };
std::string_view to_string(Unit u);
constexpr double to_si(Unit u, double x) {
  switch (u) {
  case Unit::mm:
    return x * 1e-3;
  case Unit::kPa:
    return x * 1e3;
  case Unit::MPa:
    return x * 1e6;
  case Unit::deg:
    return x * std::numbers::pi / 180.0;
  default:
    return x;
  }
}

// A range of numbers, each end open or closed; infinite ends are unbounded. Values must be finite.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double x) const {
    return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
};
constexpr Range any() {
  return {};
}
constexpr Range above(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), true, false};
}
constexpr Range at_least(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false};
}
constexpr Range closed(double lo, double hi) {
  return {lo, hi, false, false};
}
constexpr Range closed_open(double lo, double hi) {
  return {lo, hi, false, true};
}
constexpr Range open_closed(double lo, double hi) {
  return {lo, hi, true, false};
}

inline constexpr double required = std::numeric_limits<double>::quiet_NaN();

struct SceneKey {
  std::string_view section; // "packing.psd" for a sub-table
  std::string_view name;
  KeyType type;
  Unit unit;
  double fallback;              // default as written in the file (numbers, integers, 0/1 for booleans);
                                // `required` (NaN): none (required, or the default is default_text)
  std::string_view default_doc; // the default when it is not a number (a string, "auto", "required ...")
  Range range;                  // numbers and integers: every value (list element) must lie in it
  std::string_view allowed;     // the message for a value out of range: what is allowed
  std::string_view doc;         // one line: what the key means
  constexpr double si_default() const { return to_si(unit, fallback); }
  bool has_default() const { return !std::isnan(fallback); }
};

// The declarations, section by section, in the order of docs/scene-keys.md.
// clang-format off
inline constexpr std::array scene_keys{
  SceneKey{"scene", "name", KeyType::string, Unit::none, required, "the file's stem", any(), "a non-empty name without '/'", "name of the outputs (NAME.csv, NAME.h5)"},
  SceneKey{"scene", "seed", KeyType::integer, Unit::none, 1, "", at_least(0), "a whole number >= 0", "seed of every random draw (random packing)"},

  SceneKey{"packing", "kind", KeyType::choice, Unit::none, required, "required", any(), "simple_cubic, fcc (alias tetrahedral), random, snapshot, file", "lattice, random packing (radius expansion, [preparation]), the packing of a snapshot, or a packing file made elsewhere"},
  SceneKey{"packing", "cells", KeyType::integer, Unit::none, required, "required (lattices)", closed(1, 200), "lattice cells per edge, 1 to 200", "lattice cells per edge: n^3 spheres (simple cubic), 4 n^3 (fcc)"},
  SceneKey{"packing", "diameter_mm", KeyType::number, Unit::mm, required, "required (lattices)", above(0), "a diameter > 0 in mm", "sphere diameter of a lattice"},
  SceneKey{"packing", "count", KeyType::integer, Unit::none, required, "required (random)", closed(2, 1e8), "2 to 1e8 spheres", "number of spheres of a random packing, drawn from [packing.psd]"},
  SceneKey{"packing", "initial_solid_fraction", KeyType::number, Unit::none, 0.35, "", open_closed(0, 0.45), "0 < fraction <= 0.45 (random sequential addition)", "solid fraction of the loose start of a random packing"},
  SceneKey{"packing", "psd", KeyType::table, Unit::none, required, "required (random)", any(), "a [packing.psd] table", "the particle size distribution of a random packing"},
  SceneKey{"packing", "density", KeyType::number, Unit::kg_per_m3, 2650, "", above(0), "a solid density > 0 in kg/m^3", "solid density of the spheres"},
  SceneKey{"packing", "file", KeyType::string, Unit::none, required, "required (snapshot, file)", any(), "an existing snapshot or packing file", "kind = \"snapshot\": a snapshot of a mechanics-only scene; kind = \"file\": x y z r text (Yade ymport.text) or a LAMMPS data file (atom_style sphere); relative to the scene file"},
  SceneKey{"packing", "format", KeyType::choice, Unit::none, required, "from the extension (.data, .lmp, .lammps: lammps; else xyzr)", any(), "xyzr, yade (x y z r text), lammps (data file, atom_style sphere)", "kind = \"file\": the packing file's format"},
  SceneKey{"packing", "file_unit_mm", KeyType::number, Unit::mm, required, "required (file)", above(0), "a length > 0 in mm (1: the file is in mm; 1000: in m)", "kind = \"file\": the length unit of the file's numbers, in mm"},
  SceneKey{"packing", "cell_mm", KeyType::number_list, Unit::mm, required, "the LAMMPS box (required for x y z r files)", above(0), "three lengths > 0 in mm", "kind = \"file\": the periodic cell's edge lengths; overrides a LAMMPS file's box"},
  SceneKey{"packing", "cell_origin_mm", KeyType::number_list, Unit::mm, required, "the LAMMPS box's low corner, else [0, 0, 0]", any(), "three finite numbers in mm", "kind = \"file\": the cell's low corner in the file's coordinates (subtracted from every centre)"},
  SceneKey{"packing", "overlap_tolerance", KeyType::number, Unit::none, 0.01, "", closed_open(0, 1), "0 <= tolerance < 1 (a fraction of the smaller radius)", "kind = \"file\": largest overlap r_i + r_j - |x_i - x_j| allowed, over min(r_i, r_j)"},
  SceneKey{"packing", "wrap", KeyType::boolean, Unit::none, 0, "", any(), "true or false", "kind = \"file\": fold centres outside the periodic cell into it (Yade's periodic exports are not folded); false: such a centre is an error"},
  SceneKey{"packing", "numbering", KeyType::choice, Unit::none, required, "\"generation\"", any(), "generation, largest-first, shuffled", "particle order (which sphere of a pair has the lower index): as generated, by decreasing radius, or a permutation drawn from [scene] seed; applied to the finished packing"},

  SceneKey{"packing.psd", "type", KeyType::choice, Unit::none, required, "required", any(), "beta, sieve", "beta distribution between d_min_mm and d_max_mm, or a sieve curve"},
  SceneKey{"packing.psd", "d_min_mm", KeyType::number, Unit::mm, required, "required (beta)", above(0), "a diameter > 0 in mm", "smallest diameter"},
  SceneKey{"packing.psd", "d_max_mm", KeyType::number, Unit::mm, required, "required (beta)", above(0), "a diameter > d_min_mm in mm", "largest diameter (> d_min_mm)"},
  SceneKey{"packing.psd", "a", KeyType::number, Unit::none, required, "required (beta)", above(0), "a beta exponent > 0", "beta exponent a"},
  SceneKey{"packing.psd", "b", KeyType::number, Unit::none, required, "required (beta)", above(0), "a beta exponent > 0", "beta exponent b"},
  SceneKey{"packing.psd", "sieve_mm_percent", KeyType::rows, Unit::none, required, "required (sieve)", any(), "rows [diameter_mm, percent passing by mass]", "sieve curve: monotone, 0 % first, 100 % last"},

  SceneKey{"particles", "fixed", KeyType::boolean, Unit::none, 1, "", any(), "true or false", "frozen skeleton (the verification cases)"},

  SceneKey{"bridges", "law", KeyType::choice, Unit::none, required, "\"toroidal\"", any(), "the bridge laws (bridge/registry.cpp)", "the liquid bridge law"},
  SceneKey{"bridges", "contact_angle_deg", KeyType::number, Unit::deg, 0, "", closed_open(0, 90), "0 <= angle < 90 degrees", "solid-liquid contact angle"},
  SceneKey{"bridges", "surface_tension", KeyType::number, Unit::N_per_m, 0.0728, "", above(0), "a surface tension > 0 in N/m", "liquid surface tension"},
  SceneKey{"bridges", "table_file", KeyType::string, Unit::none, required, "required (law = \"table\")", any(), "an HDF5 file of `wetdem bridge-table`", "law = \"table\": the table, relative to the scene file"},
  SceneKey{"bridges", "network", KeyType::choice, Unit::none, required, "\"within-rupture\"", any(), "within-rupture, contacts", "drying path: a bridge at every pair within rupture, or (Yade's createDistantMeniscii = false) only where spheres touch, kept until rupture"},

  SceneKey{"fusion", "variant", KeyType::choice, Unit::none, required, "\"paper\"", any(), "capillary::parse_fusion_variant()", "fusion rule of Wang & Li (2015) section 2.3"},
  SceneKey{"fusion", "max_me", KeyType::number, Unit::none, required, "\"auto\"", at_least(1), "a number >= 1 or \"auto\"", "MaxMe, the fusion number that takes all the air; auto: from the packing"},
  SceneKey{"fusion", "band_deg", KeyType::number, Unit::deg, 1, "", open_closed(0, 30), "0 < band_deg <= 30 degrees (variants smooth, hysteresis)", "band of a regularised fusion rule: smooth ramps a cap pair's weight over it, hysteresis fuses at +band, unfuses at -band"},
  SceneKey{"fusion", "angle_rule", KeyType::choice, Unit::none, required, "\"own\"", any(), "own, yade-id-order (counting variants)", "filling angles of the fusion test: each end its own, or (Yade's checkFusion) the larger, capped at 90 deg, at the lower particle index"},

  SceneKey{"suction_test", "path", KeyType::choice, Unit::none, required, "\"drying\"", any(), "drying, wetting", "drying (increasing suctions) or wetting (decreasing)"},
  SceneKey{"suction_test", "skeleton", KeyType::choice, Unit::none, required, "\"fixed\"", any(), "fixed, relaxed", "frozen spheres, or a mechanical relaxation at every suction ([contact])"},
  SceneKey{"suction_test", "specific_gravity", KeyType::number, Unit::none, 2.65, "", above(0), "G_s > 0", "specific gravity of the solids G_s"},
  SceneKey{"suction_test", "suctions_kPa", KeyType::number_list, Unit::kPa, required, "or the three keys below", above(0), "every suction > 0 kPa", "the suctions in the order applied"},
  SceneKey{"suction_test", "suction_min_kPa", KeyType::number, Unit::kPa, required, "", above(0), "a suction > 0 kPa", "smallest of points log-spaced suctions"},
  SceneKey{"suction_test", "suction_max_kPa", KeyType::number, Unit::kPa, required, "", above(0), "a suction > suction_min_kPa", "largest of points log-spaced suctions"},
  SceneKey{"suction_test", "points", KeyType::integer, Unit::none, required, "", closed(1, 100000), "1 to 100000 log-spaced suctions", "number of log-spaced suctions"},

  SceneKey{"contact", "modulus_MPa", KeyType::number, Unit::MPa, 50, "", above(0), "a contact modulus E > 0 in MPa", "contact modulus E, Wang & Li (2015) eq. (1)"},
  SceneKey{"contact", "stiffness_ratio", KeyType::number, Unit::none, 0.4, "", at_least(0), "alpha = kt/kn >= 0", "alpha = kt / kn, eq. (2)"},
  SceneKey{"contact", "friction_deg", KeyType::number, Unit::deg, 30, "", closed_open(0, 90), "0 <= phi < 90 degrees", "friction angle phi, mu = tan(phi), eq. (3)"},

  SceneKey{"boundary", "kind", KeyType::choice, Unit::none, required, "\"periodic\"", any(), "periodic, walls", "periodic cell, or a box with rigid walls (random packings)"},
  SceneKey{"boundary", "confining_stress_kPa", KeyType::number, Unit::kPa, 0, "", at_least(0), "an isotropic stress >= 0 kPa (0: fixed cell)", "isotropic stress held by the servo during a relaxed suction test"},

  SceneKey{"relaxation", "unbalanced_force", KeyType::number, Unit::none, 1e-2, "", above(0), "a ratio > 0", "mean |net force| / mean |contact force| at equilibrium"},
  SceneKey{"relaxation", "kinetic_ratio", KeyType::number, Unit::none, 1e-4, "", above(0), "a ratio > 0", "kinetic / elastic energy at equilibrium"},
  SceneKey{"relaxation", "kinetic_energy", KeyType::choice, Unit::none, required, "\"all\"", any(), "all, coupled", "the kinetic energy of kinetic_ratio: all, or coupled (without the spin of spheres that no contact or torque acts on, which nothing can slow)"},
  SceneKey{"relaxation", "stress_tolerance", KeyType::number, Unit::none, 1e-2, "", above(0), "a ratio > 0", "|stress - target| / target at equilibrium (servo)"},
  SceneKey{"relaxation", "damping", KeyType::number, Unit::none, 0.7, "", closed_open(0, 1), "0 <= damping < 1", "Cundall local damping"},
  SceneKey{"relaxation", "max_steps", KeyType::integer, Unit::none, 200000, "", at_least(1), "a number of steps >= 1", "steps per suction at most"},
  SceneKey{"relaxation", "density_scaling", KeyType::boolean, Unit::none, 0, "", any(), "true or false", "inertial masses scaled to the largest sphere's critical step"},
  SceneKey{"relaxation", "spatial_order", KeyType::choice, Unit::none, required, "\"none\"", any(), "none, morton, hilbert", "memory order of the spheres: as numbered, or re-sorted along a Morton or Hilbert curve at every neighbour-list rebuild (faster on large packings; sums in another order, results move by round-off)"},

  SceneKey{"preparation", "confining_stress_kPa", KeyType::number, Unit::kPa, 10, "", above(0), "a radius-expansion target > 0 kPa", "mean stress the radius expansion stops at"},
  SceneKey{"preparation", "generation_friction_deg", KeyType::number, Unit::deg, 0.5, "", closed_open(0, 90), "0 <= phi < 90 degrees", "friction angle during the expansion (then [contact] friction_deg)"},
  SceneKey{"preparation", "consolidate_kPa", KeyType::number_list, Unit::kPa, required, "none", above(0), "every stress > 0 kPa", "isotropic consolidations after the expansion, in order"},
  SceneKey{"preparation", "restore_sizes", KeyType::boolean, Unit::none, 1, "", any(), "true or false", "scale back to the sampled diameters after the expansion"},
  SceneKey{"preparation", "max_steps", KeyType::integer, Unit::none, 2000000, "", at_least(1), "a number of steps >= 1", "steps per stage at most"},
  SceneKey{"preparation", "density_scaling", KeyType::boolean, Unit::none, 0, "", any(), "true or false", "density scaling of the preparation (same equilibria, fewer steps)"},
  SceneKey{"preparation", "spatial_order", KeyType::choice, Unit::none, required, "\"none\"", any(), "none, morton, hilbert", "memory order of the spheres during the preparation (as [relaxation] spatial_order)"},

  SceneKey{"output", "vtk", KeyType::boolean, Unit::none, 0, "", any(), "true or false", "per-step particles and bridges (VTKHDF) beside the curve"},
};
// clang-format on

// The declaration of [section] name; at compile time, a key that is not declared does not compile.
consteval const SceneKey& key(std::string_view section, std::string_view name) {
  for (const SceneKey& k : scene_keys)
    if (k.section == section && k.name == name) return k;
  throw "scene key not declared in scene/keys.hpp";
}

// The sections a scene file may have, in the order the parser reads them.
inline constexpr std::array<std::string_view, 11> scene_sections{
    "scene",   "packing",  "particles",  "bridges", "fusion",     "suction_test",
    "contact", "boundary", "relaxation", "output",  "preparation"};

// docs/scene-keys.md: one table per section, from the declarations.
std::string scene_keys_markdown();

} // namespace wetdem::scene
