#include "io/suction_curve.hpp"

#include "core/errors.hpp"
#include "core/number_text.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_reader.hpp"
#include "io/hdf5_writer.hpp"

#include <array>
#include <cstdio>
#include <span>
#include <sstream>

namespace wetdem::io {

std::string suction_curve_csv(const std::vector<capillary::SuctionRecord>& records) {
  std::ostringstream out;
  out << suction_curve_columns << '\n';
  for (const auto& r : records)
    out << number_text(r.suction, round_trip_digits) << ',' << number_text(r.saturation, round_trip_digits)
        << ',' << number_text(r.water_content, round_trip_digits) << ','
        << number_text(r.volumetric_water_content, round_trip_digits) << ','
        << number_text(r.suction_stress, round_trip_digits) << ','
        << number_text(r.mean_fusion_number, round_trip_digits) << ',' << r.bridges << ','
        << number_text(r.porosity, round_trip_digits) << ',' << r.relaxation_steps << ','
        << (r.equilibrium ? 1 : 0) << ',' << number_text(r.unbalanced_force, round_trip_digits) << ','
        << number_text(r.min_unbalanced_force, round_trip_digits) << ','
        << number_text(r.kinetic_ratio, round_trip_digits) << '\n';
  return out.str();
}

namespace {
// The packing after the last step: centres folded into the periodic cell (as ParaView draws them), radii,
// the cell (issue #18: a run reopened in Python or ParaView).
void write_final_packing(Hdf5Writer& h5, const dem::Packing& pk, std::size_t steps) {
  const dem::Particles& p = pk.particles;
  std::vector<double> xyz;
  xyz.reserve(3 * p.size());
  for (const dem::Vec3& x : p.position) {
    const dem::Vec3 w = pk.cell.wrap(x);
    xyz.insert(xyz.end(), {w.x(), w.y(), w.z()});
  }
  const auto n = static_cast<std::uint64_t>(p.size());
  h5.group("/particles");
  h5.dataset("/particles/position", xyz, {n, 3});
  h5.dataset("/particles/radius", p.radius, {n});
  const std::int64_t after = static_cast<std::int64_t>(steps);
  h5.attribute("/particles", "after_step", std::span<const std::int64_t>(&after, 1));
  h5.attribute("/particles", "density", p.density);
  h5.group("/cell");
  h5.attribute("/cell", "boundary", std::string(dem::to_string(pk.cell.boundary())));
  const dem::Vec3 &L = pk.cell.lengths(), &o = pk.cell.origin();
  const std::array<double, 3> lengths{L.x(), L.y(), L.z()}, origin{o.x(), o.y(), o.z()};
  h5.dataset("/cell/lengths", lengths, {3});
  h5.dataset("/cell/origin", origin, {3});
}

void write_curve_h5(const std::filesystem::path& file, const RunMetadata& meta,
                    const std::vector<capillary::SuctionRecord>& records, const dem::Packing* packing) {
  Hdf5Writer h5(file);
  const auto n = static_cast<std::uint64_t>(records.size());
  const auto column = [&](const std::string& name, auto field) {
    std::vector<double> v;
    for (const auto& r : records)
      v.push_back(static_cast<double>(field(r)));
    h5.dataset("/curve/" + name, v, {n});
  };
  h5.group("/curve");
  column("suction_Pa", [](const auto& r) { return r.suction; });
  column("saturation", [](const auto& r) { return r.saturation; });
  column("water_content", [](const auto& r) { return r.water_content; });
  column("volumetric_water_content", [](const auto& r) { return r.volumetric_water_content; });
  column("suction_stress_Pa", [](const auto& r) { return r.suction_stress; });
  column("mean_fusion_number", [](const auto& r) { return r.mean_fusion_number; });
  column("bridges", [](const auto& r) { return r.bridges; });
  column("porosity", [](const auto& r) { return r.porosity; });
  column("coordination", [](const auto& r) { return r.coordination; });
  column("flooded_fraction", [](const auto& r) { return r.flooded_fraction; });
  column("overfilled", [](const auto& r) { return r.overfilled ? 1.0 : 0.0; });
  column("relaxation_steps", [](const auto& r) { return r.relaxation_steps; });
  column("equilibrium", [](const auto& r) { return r.equilibrium ? 1.0 : 0.0; });
  column("mean_stress_Pa", [](const auto& r) { return r.mean_stress; });
  column("unbalanced_force", [](const auto& r) { return r.unbalanced_force; });
  column("unbalanced_force_min", [](const auto& r) { return r.min_unbalanced_force; });
  column("kinetic_ratio", [](const auto& r) { return r.kinetic_ratio; });
  std::vector<double> stress;
  for (const auto& r : records)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        stress.push_back(r.capillary_stress(a, b));
  h5.dataset("/curve/capillary_stress_Pa", stress, {n, 3, 3});
  h5.attribute("/", "wetdem_version", version_string);
  h5.attribute("/", "scene_name", meta.scene_name);
  h5.attribute("/", "scene_text", meta.scene_text);
  h5.attribute("/", "bridge_law", meta.law);
  h5.attribute("/", "fusion_variant", meta.fusion_variant);
  h5.attribute("/", "path", meta.path);
  h5.attribute("/", "skeleton", meta.skeleton);
  h5.attribute("/", "max_me", meta.max_me);
  if (packing) write_final_packing(h5, *packing, records.size());
  h5.close();
}
} // namespace

void write_suction_curve(const std::filesystem::path& dir, const RunMetadata& meta,
                         const std::vector<capillary::SuctionRecord>& records, const dem::Packing* packing) {
  std::filesystem::create_directories(dir);
  AtomicFile h5(dir / (meta.scene_name + ".h5"));
  write_curve_h5(h5.temporary(), meta, records, packing);
  write_text_atomically(dir / (meta.scene_name + ".csv"), suction_curve_csv(records));
  h5.commit();
}

std::vector<capillary::SuctionRecord> read_suction_curve_records(const std::filesystem::path& file) {
  const Hdf5Reader h5(file);
  std::vector<std::uint64_t> dims;
  const std::size_t n = h5.doubles("/curve/suction_Pa", dims).size();
  std::vector<capillary::SuctionRecord> records(n);
  const auto column = [&](const std::string& name, auto assign) {
    const std::vector<double> v = h5.doubles("/curve/" + name, dims);
    if (v.size() != n) throw InputError(file.string() + ": /curve/" + name + " has the wrong length");
    for (std::size_t i = 0; i < n; ++i)
      assign(records[i], v[i]);
  };
  column("suction_Pa", [](auto& r, double x) { r.suction = x; });
  column("saturation", [](auto& r, double x) { r.saturation = x; });
  column("water_content", [](auto& r, double x) { r.water_content = x; });
  column("volumetric_water_content", [](auto& r, double x) { r.volumetric_water_content = x; });
  column("suction_stress_Pa", [](auto& r, double x) { r.suction_stress = x; });
  column("mean_fusion_number", [](auto& r, double x) { r.mean_fusion_number = x; });
  column("bridges", [](auto& r, double x) { r.bridges = static_cast<std::size_t>(x); });
  column("porosity", [](auto& r, double x) { r.porosity = x; });
  column("coordination", [](auto& r, double x) { r.coordination = x; });
  column("flooded_fraction", [](auto& r, double x) { r.flooded_fraction = x; });
  column("overfilled", [](auto& r, double x) { r.overfilled = x != 0.0; });
  column("relaxation_steps", [](auto& r, double x) { r.relaxation_steps = static_cast<std::int64_t>(x); });
  column("equilibrium", [](auto& r, double x) { r.equilibrium = x != 0.0; });
  column("mean_stress_Pa", [](auto& r, double x) { r.mean_stress = x; });
  column("unbalanced_force", [](auto& r, double x) { r.unbalanced_force = x; });
  column("unbalanced_force_min", [](auto& r, double x) { r.min_unbalanced_force = x; });
  column("kinetic_ratio", [](auto& r, double x) { r.kinetic_ratio = x; });
  const std::vector<double> stress = h5.doubles("/curve/capillary_stress_Pa", dims);
  if (stress.size() != 9 * n)
    throw InputError(file.string() + ": /curve/capillary_stress_Pa has the wrong shape");
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        records[i].capillary_stress(a, b) =
            stress[9 * i + 3 * static_cast<std::size_t>(a) + static_cast<std::size_t>(b)];
  return records;
}

} // namespace wetdem::io
