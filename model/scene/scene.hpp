#pragma once
// A scene: what one `wetdem run` builds and runs, read from a TOML file. Only the sections a scene declares
// are built and run; everything is validated before any work (scene/parse.hpp). SI units inside; keys whose
// unit is not SI say it in their name (diameter_mm, suctions_kPa, contact_angle_deg). Every key and its
// default is declared once in scene/keys.hpp; the defaults below are taken from there (in SI).
#include "capillary/suction_test.hpp"
#include "dem/cell.hpp"
#include "dem/packing_numbering.hpp"
#include "io/packing_import.hpp"
#include "scene/keys.hpp"

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wetdem::scene {

// [packing] kind = "file": spheres of a packing made elsewhere (scene/packing_file.hpp), validated when read
struct PackingFileSpec {
  std::string path;                                   // key file, relative to the scene file
  io::PackingFormat format = io::PackingFormat::xyzr; // key format, default from the extension
  double unit = 0.0;                                  // m per length unit of the file (key file_unit_mm)
  std::optional<std::array<double, 3>> cell;          // m (key cell_mm); none: the LAMMPS box
  std::optional<std::array<double, 3>> origin;        // m (key cell_origin_mm); none: the box's lo, else 0
  double overlap_tolerance = key("packing", "overlap_tolerance").si_default(); // of the smaller radius
  bool wrap = false; // fold centres outside the cell into it
};

// [packing]
struct PackingSpec {
  enum class Kind { simple_cubic, fcc, random, snapshot, file };
  Kind kind = Kind::simple_cubic;
  int cells = 1;         // lattice cells per edge: n^3 spheres (simple cubic), 4 n^3 (fcc)
  double diameter = 0.0; // m
  double density = key("packing", "density").si_default(); // kg/m^3 (solid)
  // kind = "random" (dem/sample_preparation.hpp): count spheres from [packing.psd], seeded by [scene] seed
  std::size_t count = 0;
  double initial_solid_fraction = key("packing", "initial_solid_fraction").si_default(); // of the loose start
  std::string psd = "beta";                                    // [packing.psd] type: beta | sieve
  double d_min = 0.0, d_max = 0.0, beta_a = 1.0, beta_b = 1.0; // m (keys d_min_mm, d_max_mm), a, b
  std::vector<std::pair<double, double>> sieve; // (diameter m, percent passing by mass), key sieve_mm_percent
  // kind = "snapshot": the packing (positions, radii, velocities, cell, density) of a snapshot written by a
  // mechanics-only scene (io/snapshot.hpp), key file, relative to the scene file; prepared once, reused
  std::string snapshot_file;
  // key numbering: the particle order of the finished packing (dem/packing_numbering.hpp)
  dem::Numbering numbering = dem::Numbering::generation;
  PackingFileSpec from_file; // kind = "file"
};

// [preparation]: radius expansion of a random packing (Wang & Li 2015 section 4), then consolidations
struct PreparationSpec {
  double confining_stress = key("preparation", "confining_stress_kPa").si_default();             // Pa
  double generation_friction_angle = key("preparation", "generation_friction_deg").si_default(); // rad
  std::vector<double> consolidation; // Pa (key consolidate_kPa), in order
  bool restore_sizes = true;         // scale back to the sampled diameters after the expansion
  std::int64_t max_steps = static_cast<std::int64_t>(key("preparation", "max_steps").fallback); // per stage
  bool density_scaling = false; // inertial masses scaled to the largest sphere's critical step (dem::
                                // IntegrationParams::density_scaling): same equilibria, fewer steps
  dem::SpatialOrder spatial_order = dem::SpatialOrder::none; // memory order (dem/spatial_order.hpp)
};

// [particles]
struct ParticlesSpec {
  bool fixed = true; // frozen skeleton (the verification cases)
};

// [bridges]
struct BridgesSpec {
  std::string law = "toroidal";                                            // bridge::bridge_law_names()
  double contact_angle = key("bridges", "contact_angle_deg").si_default(); // rad
  double surface_tension = key("bridges", "surface_tension").si_default(); // N/m
  std::string table_file; // for law = "table", relative to the scene file
  // key network: which pairs hold a bridge on the drying path (capillary/bridge_network.hpp)
  capillary::BridgeNetworkRule network = capillary::BridgeNetworkRule::within_rupture;
};

// [fusion]
struct FusionSpec {
  capillary::FusionVariant variant = capillary::FusionVariant::paper;
  double max_me = 0.0; // 0: automatic ("auto")
  // key band_deg, rad: the band of a regularised rule (variant smooth or hysteresis; capillary/
  // fusion_regularised.hpp), refused with any other variant
  double band = capillary::default_fusion_band_deg * std::numbers::pi / 180.0;
  // key angle_rule: the fusion test's filling angles (capillary/fusion.hpp), counting variants only
  capillary::FusionAngleRule angle_rule = capillary::FusionAngleRule::own;
};

// [suction_test]
struct SuctionTestSpec {
  capillary::WettingPath path = capillary::WettingPath::drying;
  std::vector<double> suctions; // Pa, in the order applied
  capillary::Skeleton skeleton = capillary::Skeleton::fixed;
  double specific_gravity = key("suction_test", "specific_gravity").si_default();
};

// [contact]: the contact law of Wang & Li (2015) section 2.1 (eqs. 1-3)
struct ContactSpec {
  double modulus = key("contact", "modulus_MPa").si_default();             // E, Pa
  double stiffness_ratio = key("contact", "stiffness_ratio").si_default(); // alpha = kt / kn
  double friction_angle = key("contact", "friction_deg").si_default();     // phi, rad
};

// [boundary]: the periodic cell (default) or a box with rigid walls (key kind = "periodic" | "walls"; walls
// need [packing] kind = "random"), held at an isotropic confining stress by the servo (none: fixed
// cell/walls)
struct BoundarySpec {
  dem::Boundary kind = dem::Boundary::periodic;
  double confining_stress = key("boundary", "confining_stress_kPa").si_default(); // Pa, 0 = fixed cell
};

// [relaxation]: ends each suction step's mechanical relaxation (skeleton = "relaxed")
struct RelaxationSpec {
  double unbalanced_force = key("relaxation", "unbalanced_force").si_default();
  double kinetic_ratio = key("relaxation", "kinetic_ratio").si_default();
  dem::KineticMeasure kinetic_measure = dem::KineticMeasure::all; // [relaxation] kinetic_energy
  double stress_tolerance = key("relaxation", "stress_tolerance").si_default();
  double damping = key("relaxation", "damping").si_default();
  std::int64_t max_steps = static_cast<std::int64_t>(key("relaxation", "max_steps").fallback);
  bool density_scaling = false; // of each suction step's relaxation (not of [preparation], its own key)
  dem::SpatialOrder spatial_order = dem::SpatialOrder::none; // of each relaxation (dem/spatial_order.hpp)
};

// [output]
struct OutputSpec {
  bool vtk = false; // per-step particles and bridges (VTKHDF) beside the curve
};

struct Scene {
  std::string name; // [scene] name, default: the file's stem
  std::string file; // as given
  std::string text; // the whole file, stored in every output
  std::uint64_t seed = 1;
  PackingSpec packing;
  ParticlesSpec particles;
  std::optional<BridgesSpec> bridges;
  FusionSpec fusion;
  std::optional<SuctionTestSpec> suction_test;
  std::optional<ContactSpec> contact; // required by skeleton = "relaxed"
  BoundarySpec boundary;
  std::optional<RelaxationSpec> relaxation;   // defaults apply when skeleton = "relaxed" and it is absent
  std::optional<PreparationSpec> preparation; // required by [packing] kind = "random"
  OutputSpec output;
};

} // namespace wetdem::scene
