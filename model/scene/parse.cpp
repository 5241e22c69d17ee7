#include "scene/parse.hpp"

#include "bridge/law.hpp"
#include "core/errors.hpp"
#include "dem/psd.hpp"
#include "scene/section_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wetdem::scene {

namespace {
using capillary::FusionVariant;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

template <class Parse>
auto choice(SectionReader& r, const std::string& key, const std::string& fallback, Parse parse) {
  const std::string value = r.optional_string(key).value_or(fallback);
  try {
    return parse(value);
  } catch (const InputError& e) {
    r.reject(key, e.what());
  }
}

void read_scene_section(SectionReader r, Scene& s) {
  if (auto name = r.optional_string("name")) {
    r.require(!name->empty() && name->find('/') == std::string::npos, "name", "a non-empty name without '/'");
    s.name = *name;
  }
  s.seed = static_cast<std::uint64_t>(r.integer(key("scene", "seed")));
  r.finish();
}

void read_psd(SectionReader r, PackingSpec& p) {
  p.psd = r.optional_string("type").value_or("");
  if (p.psd == "beta") {
    constexpr const SceneKey& d_max = key("packing.psd", "d_max_mm");
    const double lo = r.number(key("packing.psd", "d_min_mm")), hi = r.number(d_max);
    r.require(hi > lo, "d_max_mm", std::string(d_max.allowed));
    p.d_min = to_si(Unit::mm, lo);
    p.d_max = to_si(Unit::mm, hi);
    p.beta_a = r.number(key("packing.psd", "a"));
    p.beta_b = r.number(key("packing.psd", "b"));
  } else if (p.psd == "sieve") {
    const toml::array* rows = r.optional_array("sieve_mm_percent");
    r.require(rows != nullptr, "sieve_mm_percent", "rows [diameter_mm, percent passing by mass]");
    for (const toml::node& row : *rows) {
      const toml::array* a = row.as_array();
      r.require(a && a->size() == 2 && (*a)[0].is_number() && (*a)[1].is_number(), "sieve_mm_percent",
                "every row is [diameter_mm, percent passing]");
      p.sieve.emplace_back(*(*a)[0].value<double>() * 1e-3, *(*a)[1].value<double>());
    }
    try {
      (void)dem::SizeDistribution::sieve(p.sieve); // monotone, 0 % first, 100 % last
    } catch (const InputError& e) {
      r.reject("sieve_mm_percent", e.what());
    }
  } else {
    r.reject("type", "allowed are beta, sieve");
  }
  r.finish();
}

// kind = "snapshot": file (relative to the scene file), which must exist; its contents are checked when read.
// Whether `path` names an existing regular file; false, not a filesystem_error, where the name cannot be
// looked up (too long, not a directory on the way, no permission): the caller's require() names the key.
bool is_existing_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

void read_packing_snapshot(SectionReader& r, PackingSpec& p) {
  const std::optional<std::string> file = r.optional_string("file");
  r.require(file && !file->empty(), "file",
            "kind = \"snapshot\" needs file = \"PATH.h5\" (a snapshot of a mechanics-only scene, relative to "
            "the scene file)");
  const std::filesystem::path fp(*file);
  p.snapshot_file =
      fp.is_absolute() ? fp.string() : (std::filesystem::path(r.file()).parent_path() / fp).string();
  r.require(is_existing_file(p.snapshot_file), "file",
            "an existing snapshot file (looked for " + p.snapshot_file + ")");
}

std::optional<std::array<double, 3>> read_triple(SectionReader& r, const SceneKey& k) {
  if (!r.has(k.name)) return std::nullopt;
  const std::vector<double> v = r.si_numbers(k);
  r.require(v.size() == 3, std::string(k.name), std::string(k.allowed));
  return std::array<double, 3>{v[0], v[1], v[2]};
}

// kind = "file": the packing file (relative to the scene file, which must exist), its format and unit, the
// cell; the spheres are read and checked when the scene runs (scene/packing_file.hpp).
void read_packing_file_keys(SectionReader& r, PackingSpec& p) {
  PackingFileSpec& f = p.from_file;
  const std::optional<std::string> file = r.optional_string("file");
  r.require(
      file && !file->empty(), "file",
      "kind = \"file\" needs file = \"PATH\" (x y z r text or a LAMMPS data file, relative to the scene "
      "file)");
  const std::filesystem::path fp(*file);
  f.path = fp.is_absolute() ? fp.string() : (std::filesystem::path(r.file()).parent_path() / fp).string();
  r.require(is_existing_file(f.path), "file", "an existing packing file (looked for " + f.path + ")");
  f.format =
      r.has("format") ? choice(r, "format", "", io::parse_packing_format) : io::packing_format_of(f.path);
  f.unit = r.si_number(key("packing", "file_unit_mm"));
  f.cell = read_triple(r, key("packing", "cell_mm"));
  f.origin = read_triple(r, key("packing", "cell_origin_mm"));
  r.require(f.cell || f.format == io::PackingFormat::lammps, "cell_mm",
            "an x y z r file carries no cell: give cell_mm = [lx, ly, lz] (the periodic cell's edges, mm)");
  f.overlap_tolerance = r.number(key("packing", "overlap_tolerance"));
  f.wrap = r.boolean(key("packing", "wrap"));
}

void read_packing(SectionReader r, PackingSpec& p) {
  const std::string kind = r.optional_string("kind").value_or("");
  if (kind == "snapshot") {
    p.kind = PackingSpec::Kind::snapshot;
    read_packing_snapshot(r, p);
    p.numbering = choice(r, "numbering", "generation", dem::parse_numbering);
    r.finish(); // density, count, cells: the snapshot's own
    return;
  }
  if (kind == "file") {
    p.kind = PackingSpec::Kind::file;
    read_packing_file_keys(r, p);
    p.density = r.si_number(key("packing", "density"));
    p.numbering = choice(r, "numbering", "generation", dem::parse_numbering);
    r.finish();
    return;
  }
  if (kind == "simple_cubic")
    p.kind = PackingSpec::Kind::simple_cubic;
  else if (kind == "fcc" || kind == "tetrahedral")
    p.kind = PackingSpec::Kind::fcc;
  else if (kind == "random")
    p.kind = PackingSpec::Kind::random;
  else
    r.reject("kind", "allowed are simple_cubic, fcc (alias tetrahedral), random, snapshot, file");
  if (p.kind == PackingSpec::Kind::random) {
    p.count = static_cast<std::size_t>(r.integer(key("packing", "count")));
    p.initial_solid_fraction = r.number(key("packing", "initial_solid_fraction"));
    const toml::table* psd = r.optional_table("psd");
    if (!psd) r.reject("psd", "kind = \"random\" needs a [packing.psd] table (type = \"beta\" or \"sieve\")");
    read_psd(SectionReader(*psd, "packing.psd", r.file()), p);
  } else {
    p.cells = static_cast<int>(r.integer(key("packing", "cells")));
    p.diameter = r.si_number(key("packing", "diameter_mm"));
  }
  p.density = r.si_number(key("packing", "density"));
  p.numbering = choice(r, "numbering", "generation", dem::parse_numbering);
  r.finish();
}

// The keys both DEM stages declare, [preparation] and [relaxation]: the step budget, the mass scaling and
// the memory order.
template <class Stage>
void read_stage_budget(SectionReader& r, Stage& x, const SceneKey& max_steps,
                       const SceneKey& density_scaling) {
  x.max_steps = r.integer(max_steps);
  x.density_scaling = r.boolean(density_scaling);
  x.spatial_order = choice(r, "spatial_order", "none", dem::parse_spatial_order);
}

void read_preparation(SectionReader r, PreparationSpec& x) {
  x.confining_stress = r.si_number(key("preparation", "confining_stress_kPa"));
  x.generation_friction_angle = r.si_number(key("preparation", "generation_friction_deg"));
  x.consolidation = r.si_numbers(key("preparation", "consolidate_kPa"));
  x.restore_sizes = r.boolean(key("preparation", "restore_sizes"));
  read_stage_budget(r, x, key("preparation", "max_steps"), key("preparation", "density_scaling"));
  r.finish();
}

// A section of one true/false key: [particles] fixed, [output] vtk.
bool read_flag_section(SectionReader r, const SceneKey& flag) {
  const bool value = r.boolean(flag);
  r.finish();
  return value;
}

void read_bridges(SectionReader r, BridgesSpec& b, const std::string& scene_file) {
  const auto& names = bridge::bridge_law_names();
  b.law = r.optional_string("law").value_or("toroidal");
  r.require(std::find(names.begin(), names.end(), b.law) != names.end(), "law", "allowed are " + join(names));
  b.contact_angle = r.si_number(key("bridges", "contact_angle_deg"));
  b.surface_tension = r.si_number(key("bridges", "surface_tension"));
  if (auto t = r.optional_string("table_file")) {
    const std::filesystem::path tp(*t);
    b.table_file =
        tp.is_absolute() ? tp.string() : (std::filesystem::path(scene_file).parent_path() / tp).string();
  }
  r.require(b.law != "table" || !b.table_file.empty(), "law", "law = \"table\" needs table_file");
  b.network = choice(r, "network", "within-rupture", capillary::parse_bridge_network_rule);
  r.finish();
}

// [fusion] band_deg (declared in keys.hpp): only for a rule that takes a band (fusion_rules()).
static_assert(key("fusion", "band_deg").fallback == capillary::default_fusion_band_deg,
              "the declared default band is the model's");
void read_fusion_band(SectionReader& r, FusionSpec& f) {
  const auto deg = r.optional_number(key("fusion", "band_deg"));
  if (!deg) return;
  std::string with_band;
  for (const capillary::FusionRule& rule : capillary::fusion_rules())
    if (rule.uses_band()) with_band += (with_band.empty() ? "" : ", ") + std::string(rule.name);
  r.require(capillary::fusion_rule(f.variant).uses_band(), "band_deg",
            "only with a variant that takes a band (" + with_band + ")");
  f.band = to_si(Unit::deg, *deg); // x * pi / 180, as before
}

void read_fusion(SectionReader r, FusionSpec& f) {
  f.variant = choice(r, "variant", "paper", capillary::parse_fusion_variant);
  if (r.has("max_me")) {
    if (auto s = r.node("max_me")->value_exact<std::string>()) {
      r.require(*s == "auto", "max_me", "a number >= 1 or \"auto\"");
      r.optional_string("max_me");
      f.max_me = 0.0;
    } else {
      f.max_me = r.number(key("fusion", "max_me"));
    }
  } else {
    r.optional_string("max_me");
  }
  read_fusion_band(r, f); // issue #16
  f.angle_rule = choice(r, "angle_rule", "own", capillary::parse_fusion_angle_rule);
  r.require(f.angle_rule == capillary::FusionAngleRule::own || !capillary::fusion_rule(f.variant).uses_band(),
            "angle_rule", "yade-id-order only with a counting variant (Yade's checkFusion counts)");
  r.finish();
}

std::vector<double> log_range(double lo, double hi, std::int64_t n) {
  std::vector<double> v;
  for (std::int64_t k = 0; k < n; ++k)
    v.push_back(n == 1 ? lo : lo * std::pow(hi / lo, static_cast<double>(k) / static_cast<double>(n - 1)));
  return v;
}

void read_suction_test(SectionReader r, SuctionTestSpec& t) {
  t.path = choice(r, "path", "drying", capillary::parse_wetting_path);
  t.skeleton = choice(r, "skeleton", "fixed", capillary::parse_skeleton);
  t.specific_gravity = r.number(key("suction_test", "specific_gravity"));
  constexpr const SceneKey& list_key = key("suction_test", "suctions_kPa");
  constexpr const SceneKey& lo_key = key("suction_test", "suction_min_kPa");
  constexpr const SceneKey& hi_key = key("suction_test", "suction_max_kPa");
  constexpr const SceneKey& n_key = key("suction_test", "points");
  const auto list = r.optional_number_array(std::string(list_key.name));
  const auto lo = r.optional_number(std::string(lo_key.name)),
             hi = r.optional_number(std::string(hi_key.name));
  const auto n = r.optional_integer(std::string(n_key.name));
  if (list) {
    r.require(!lo && !hi && !n, "suctions_kPa",
              "give either suctions_kPa or suction_min_kPa/suction_max_kPa/points");
    r.require(!list->empty(), "suctions_kPa", "at least one suction");
    for (double x : *list)
      r.check(list_key, x);
    for (double x : *list)
      t.suctions.push_back(to_si(list_key.unit, x));
  } else {
    r.require(lo && hi && n, "suction_min_kPa",
              "give suctions_kPa, or suction_min_kPa, suction_max_kPa and points");
    r.check(lo_key, *lo);
    r.require(std::isfinite(*hi) && *hi > *lo, "suction_max_kPa", std::string(hi_key.allowed));
    r.check(n_key, static_cast<double>(*n));
    t.suctions = log_range(to_si(Unit::kPa, *lo), to_si(Unit::kPa, *hi), *n);
    if (t.path == capillary::WettingPath::wetting) std::reverse(t.suctions.begin(), t.suctions.end());
  }
  const bool drying = t.path == capillary::WettingPath::drying;
  for (std::size_t k = 1; k < t.suctions.size(); ++k)
    r.require(drying ? t.suctions[k] > t.suctions[k - 1] : t.suctions[k] < t.suctions[k - 1], "suctions_kPa",
              drying ? "a drying path needs strictly increasing suctions"
                     : "a wetting path needs strictly decreasing suctions");
  r.finish();
}

void read_contact(SectionReader r, ContactSpec& c) {
  c.modulus = r.si_number(key("contact", "modulus_MPa"));
  c.stiffness_ratio = r.si_number(key("contact", "stiffness_ratio"));
  c.friction_angle = r.si_number(key("contact", "friction_deg"));
  r.finish();
}

void read_boundary(SectionReader r, BoundarySpec& b, PackingSpec::Kind packing) {
  b.kind = choice(r, "kind", "periodic", dem::parse_boundary);
  // The lattices fill the periodic cell exactly and are verified against closed forms for the infinite
  // lattice (every sphere with its full 6 or 12 contacts and bridges); in a box the surface spheres lose
  // those across the faces, and the fcc lattice's spheres (centres a/4 from the faces, r = 0.354 a) would
  // overlap the walls.
  r.require(b.kind == dem::Boundary::periodic || packing == PackingSpec::Kind::random, "kind",
            "kind = \"walls\" needs [packing] kind = \"random\" (the lattices fill the periodic cell)");
  b.confining_stress = r.si_number(key("boundary", "confining_stress_kPa"));
  r.finish();
}

void read_relaxation(SectionReader r, RelaxationSpec& x) {
  x.unbalanced_force = r.number(key("relaxation", "unbalanced_force"));
  x.kinetic_ratio = r.number(key("relaxation", "kinetic_ratio"));
  x.kinetic_measure = choice(r, "kinetic_energy", "all", dem::parse_kinetic_measure);
  x.stress_tolerance = r.number(key("relaxation", "stress_tolerance"));
  x.damping = r.number(key("relaxation", "damping"));
  read_stage_budget(r, x, key("relaxation", "max_steps"), key("relaxation", "density_scaling"));
  r.finish();
}

toml::table parse_toml(std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << file << ':' << e.source().begin.line << ": " << e.description();
    throw InputError(msg.str());
  }
}
} // namespace

Scene parse_scene(std::string_view text, const std::string& file_name) {
  const toml::table root = parse_toml(text, file_name);
  Scene s;
  s.file = file_name;
  s.text = std::string(text);
  s.name = std::filesystem::path(file_name).stem().string();

  const std::vector<std::string> sections(scene_sections.begin(), scene_sections.end());
  for (auto&& [k, v] : root) {
    const std::string name(k.str());
    const bool known = std::find(sections.begin(), sections.end(), name) != sections.end();
    if (!known || !v.is_table()) {
      std::ostringstream msg;
      msg << file_name << ':' << k.source().begin.line << ": "
          << (known ? "[" + name + "] must be a table" : "unknown section [" + name + "]")
          << "; allowed sections: " << join(sections);
      throw InputError(msg.str());
    }
  }
  const auto section = [&](const char* name) -> const toml::table* { return root[name].as_table(); };
  if (auto t = section("scene")) read_scene_section(SectionReader(*t, "scene", file_name), s);
  if (auto t = section("packing"))
    read_packing(SectionReader(*t, "packing", file_name), s.packing);
  else
    throw InputError(file_name + ": [packing] missing; every scene needs a packing");
  if (auto t = section("particles"))
    s.particles.fixed =
        read_flag_section(SectionReader(*t, "particles", file_name), key("particles", "fixed"));
  if (auto t = section("bridges")) {
    s.bridges.emplace();
    read_bridges(SectionReader(*t, "bridges", file_name), *s.bridges, file_name);
  }
  if (auto t = section("fusion")) {
    if (!s.bridges) throw InputError(file_name + ": [fusion] needs [bridges]");
    read_fusion(SectionReader(*t, "fusion", file_name), s.fusion);
  }
  if (auto t = section("suction_test")) {
    if (!s.bridges) throw InputError(file_name + ": [suction_test] needs [bridges]");
    s.suction_test.emplace();
    read_suction_test(SectionReader(*t, "suction_test", file_name), *s.suction_test);
    if (s.suction_test->skeleton == capillary::Skeleton::fixed && !s.particles.fixed)
      throw InputError(file_name + ": [suction_test] skeleton = \"fixed\" needs [particles] fixed = true");
  }
  if (auto t = section("contact")) read_contact(SectionReader(*t, "contact", file_name), s.contact.emplace());
  if (auto t = section("boundary"))
    read_boundary(SectionReader(*t, "boundary", file_name), s.boundary, s.packing.kind);
  if (auto t = section("relaxation"))
    read_relaxation(SectionReader(*t, "relaxation", file_name), s.relaxation.emplace());
  const bool relaxed = s.suction_test && s.suction_test->skeleton == capillary::Skeleton::relaxed;
  if (relaxed && !s.contact)
    throw InputError(file_name + ": skeleton = \"relaxed\" needs a [contact] section");
  if (relaxed && s.particles.fixed)
    throw InputError(file_name + ": skeleton = \"relaxed\" needs [particles] fixed = false");
  if (!relaxed && (s.relaxation || s.boundary.confining_stress > 0.0))
    throw InputError(file_name + ": [relaxation] and [boundary] confining_stress_kPa act only with "
                                 "[suction_test] skeleton = \"relaxed\"; remove them or relax the skeleton");
  if (auto t = section("output"))
    s.output.vtk = read_flag_section(SectionReader(*t, "output", file_name), key("output", "vtk"));
  if (auto t = section("preparation")) {
    if (s.packing.kind != PackingSpec::Kind::random)
      throw InputError(file_name + ": [preparation] (radius expansion) needs [packing] kind = \"random\"");
    read_preparation(SectionReader(*t, "preparation", file_name), s.preparation.emplace());
  }
  if (s.packing.kind == PackingSpec::Kind::random && !s.preparation)
    throw InputError(file_name +
                     ": [packing] kind = \"random\" needs a [preparation] section (radius expansion)");
  return s;
}

Scene load_scene(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), file.string());
}

} // namespace wetdem::scene
