#include "scene/packing_file.hpp"

#include "core/errors.hpp"
#include "dem/neighbours.hpp"
#include "core/number_text.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::scene {

namespace {

std::string where(const PackingFileSpec& f, std::size_t line) {
  return f.path + ":" + std::to_string(line);
}

// The cell in m: cell_mm, else the LAMMPS box; its low corner: cell_origin_mm, else the box's lo, else 0.
dem::PeriodicCell cell_of(const PackingFileSpec& f, const io::ImportedPacking& in, const std::string& scene,
                          dem::Vec3& origin) {
  dem::Vec3 lengths;
  for (int a = 0; a < 3; ++a) {
    const auto k = static_cast<std::size_t>(a);
    if (f.cell)
      lengths[a] = (*f.cell)[k];
    else if (in.box_lo)
      lengths[a] = ((*in.box_hi)[k] - (*in.box_lo)[k]) * f.unit;
    else
      throw InputError(scene + ": [packing] cell_mm: " + f.path +
                       " has no box bounds (xlo xhi, ylo yhi, zlo zhi): give cell_mm = [lx, ly, lz]");
    origin[a] = f.origin ? (*f.origin)[k] : (in.box_lo && !f.cell ? (*in.box_lo)[k] * f.unit : 0.0);
  }
  return dem::PeriodicCell(lengths);
}

// Every centre inside [0, L) once the cell's corner is subtracted, or folded in with wrap = true.
dem::Vec3 inside(const dem::PeriodicCell& cell, const dem::Vec3& x, const PackingFileSpec& f,
                 std::size_t line, const std::string& scene) {
  const dem::Vec3& L = cell.lengths();
  bool out = false;
  for (int a = 0; a < 3; ++a)
    out = out || !(x[a] >= 0.0 && x[a] < L[a]);
  if (!out) return x;
  if (f.wrap) return cell.wrap(x);
  throw InputError(
      where(f, line) + ": centre (" + number_text(x.x()) + ", " + number_text(x.y()) + ", " + number_text(x.z()) +
      ") m, relative to the cell's corner, lies outside the periodic cell [0, " + number_text(L.x()) + ") x [0, " +
      number_text(L.y()) + ") x [0, " + number_text(L.z()) + ") m of " + scene +
      " ([packing] cell_mm, cell_origin_mm); allowed: centres inside the cell, or wrap = true to "
      "fold them in");
}

// No two spheres (periodic images included) overlap by more than the tolerance times the smaller radius.
void check_overlaps(const dem::Packing& pk, const io::ImportedPacking& in, const PackingFileSpec& f,
                    const std::string& scene) {
  const dem::Particles& p = pk.particles;
  std::size_t bad = 0;
  const dem::Pair* worst = nullptr;
  double worst_ratio = 0.0;
  const std::vector<dem::Pair> pairs = dem::find_pairs(p, pk.cell, 0.0);
  for (const dem::Pair& pr : pairs) {
    const double ri = p.radius[pr.i], rj = p.radius[pr.j];
    const double gap = pk.cell.branch(p.position[pr.i], p.position[pr.j], pr.shift).norm() - ri - rj;
    const double ratio = -gap / std::min(ri, rj);
    if (ratio <= f.overlap_tolerance) continue;
    ++bad;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = &pr;
    }
  }
  if (bad == 0) return;
  throw InputError(
      where(f, in.line[worst->i]) + " and line " + std::to_string(in.line[worst->j]) +
      ": the spheres overlap by " + number_text(worst_ratio) + " of the smaller radius (" + std::to_string(bad) +
      " pair(s) over the tolerance); allowed: [packing] overlap_tolerance = " + number_text(f.overlap_tolerance) +
      " of " + scene + " (raise it, or check file_unit_mm and the cell)");
}
} // namespace

dem::Packing packing_from_file(const PackingSpec& spec, const std::string& scene_file) {
  const PackingFileSpec& f = spec.from_file;
  io::ImportedPacking in;
  try {
    in = io::read_packing_file(f.path, f.format);
  } catch (const InputError& e) {
    throw InputError(scene_file + ": [packing] file: " + e.what());
  }
  dem::Vec3 origin = dem::Vec3::Zero();
  dem::Packing pk;
  pk.cell = cell_of(f, in, scene_file, origin);
  for (std::size_t k = 0; k < in.radius.size(); ++k) {
    const dem::Vec3 x(in.centre[k][0] * f.unit, in.centre[k][1] * f.unit, in.centre[k][2] * f.unit);
    pk.particles.add(inside(pk.cell, x - origin, f, in.line[k], scene_file), in.radius[k] * f.unit);
  }
  pk.particles.set_density(spec.density);
  check_overlaps(pk, in, f, scene_file);
  return pk;
}

} // namespace wetdem::scene
