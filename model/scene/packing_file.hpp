#pragma once
// [packing] kind = "file": the packing of a file made elsewhere (io/packing_import.hpp: x y z r text, Yade's
// ymport.text layout, or a LAMMPS data file of atom_style sphere) in the periodic cell of the scene (cell_mm,
// cell_origin_mm) or of the file (a LAMMPS box). Lengths are scaled by file_unit_mm, centres moved by the
// cell's low corner. Checked before any work, each error an InputError naming the scene file, the key and
// the packing file's line: a centre outside the cell (unless wrap = true folds it in), two spheres
// overlapping by more than overlap_tolerance times the smaller radius, and what the reader refuses (a radius
// <= 0, a number that is not finite, a short row, a count that differs from the header).
#include "dem/packing.hpp"
#include "scene/scene.hpp"

namespace wetdem::scene {

dem::Packing packing_from_file(const PackingSpec& spec, const std::string& scene_file);

} // namespace wetdem::scene
