#pragma once
// Packings made elsewhere, read as sphere centres and radii (issue #18, packing import):
//   xyzr    text, one sphere per line "x y z r" (blanks or commas between), '#' comments: the format of
//   Yade's
//           ymport.text / export.text (x y z r) and of most packing generators;
//   lammps  a LAMMPS data file of atom_style sphere: the header's "N atoms" and "xlo xhi" / "ylo yhi" /
//           "zlo zhi" box, and the "Atoms" section's rows "id type diameter density x y z [ix iy iz]"
//           (radius = diameter / 2; rows in id order).
// The numbers are returned as written (no unit applied: the caller scales, e.g. by the scene's unit key).
// Every error is an InputError naming the file, the line and what is allowed: a missing or short row, a
// number that is not finite, a radius <= 0, a count that differs from the header, no spheres at all.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wetdem::io {

enum class PackingFormat { xyzr, lammps };

// "xyzr" (alias "yade") | "lammps"; InputError listing them otherwise.
PackingFormat parse_packing_format(std::string_view name);
// From the extension: .data / .lmp / .lammps -> lammps, otherwise xyzr.
PackingFormat packing_format_of(const std::filesystem::path& file);

struct ImportedPacking {
  std::vector<std::array<double, 3>> centre;
  std::vector<double> radius;
  std::vector<std::size_t> line; // the line of the file each sphere was read from (1-based)
  // LAMMPS: the box of the header (lo, hi per axis); xyzr: none (the caller gives the cell).
  std::optional<std::array<double, 3>> box_lo, box_hi;
  // LAMMPS: the per-atom density column (kg/m^3 in SI units); empty for xyzr.
  std::vector<double> density;
};

ImportedPacking read_packing_file(const std::filesystem::path& file, PackingFormat format);
ImportedPacking parse_packing_text(std::string_view text, PackingFormat format, const std::string& source);

} // namespace wetdem::io
